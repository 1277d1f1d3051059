// The interpretive baseline: GiNaC evaluating the symbolic expressions numerically. The model
// is derived in-process once (from the spec text in the registry), the naive expressions are
// built from it (the same ones `locogen_naive_gen` prints), and every evaluation substitutes
// GiNaC::numeric values for the inputs and calls evalf().
#include <cstdio>
#include <cstdlib>
#include <memory>

#include <ginac/ginac.h>

#include "bench_variants.h"
#include "naive_emitter.h"
#include "locogen/pipeline/derived_model.h"
#include "locogen/spec/spec_parser.h"

namespace locogen::bench {
namespace {

struct EvalfState {
  gen::DerivedModel model;
  gen::NaiveModel naive;
};

EvalfState& State() {
  static EvalfState* state = [] {
    auto* s =
        new EvalfState{gen::Derive(gen::ParseSpecText(snake::Info().spec_text, "models/three_link_snake.yaml")), {}};
    s->naive = gen::BuildNaiveModel(s->model);
    return s;
  }();
  return *state;
}

}  // namespace

int EvalfQuantity(const std::string& function) {
  const gen::NaiveModel& n = State().naive;
  for (std::size_t i = 0; i < n.quantities.size(); ++i) {
    if (n.quantities[i].function == function) return static_cast<int>(i);
  }
  std::fprintf(stderr, "locogen_bench: no naive quantity %s\n", function.c_str());
  std::abort();
}

int EvalfSize(int q) { return static_cast<int>(State().naive.quantities[static_cast<std::size_t>(q)].entries.size()); }

void Evalf(int q, const Sample& s, double* out) {
  const gen::NaiveModel& n = State().naive;
  const gen::NaiveQuantity& nq = n.quantities[static_cast<std::size_t>(q)];
  GiNaC::exmap values;
  for (std::size_t j = 0; j < n.r.size(); ++j) {
    const auto k = static_cast<Eigen::Index>(j);
    values[n.r[j]] = GiNaC::numeric(s.r(k));
    if (nq.rdot) values[n.rdot[j]] = GiNaC::numeric(s.rdot(k));
    if (nq.rddot) values[n.rddot[j]] = GiNaC::numeric(s.rddot(k));
    if (nq.tau) values[n.tau[j]] = GiNaC::numeric(s.tau(k));
  }
  for (std::size_t k = 0; k < n.p.size(); ++k) values[n.p[k]] = GiNaC::numeric(s.p[k]);
  if (nq.theta) values[n.theta] = GiNaC::numeric(s.theta);
  for (std::size_t i = 0; i < nq.entries.size(); ++i) {
    const GiNaC::ex v = nq.entries[i].subs(values, GiNaC::subs_options::no_pattern).evalf();
    if (!GiNaC::is_a<GiNaC::numeric>(v)) {
      std::fprintf(stderr, "locogen_bench: evalf of %s did not give a number\n", nq.function.c_str());
      std::abort();
    }
    out[i] = GiNaC::ex_to<GiNaC::numeric>(v).to_double();
  }
}

}  // namespace locogen::bench
