// `locogen optimize-gait`: the Fourier gait of best displacement or efficiency under shape bounds and
// a minimum normalised determinant (runtime/gait_optimization.h, docs/gait-optimization.md). One JSON
// object on stdout; --out writes the optimum as a gait file that simulate and report read.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <iostream>
#include <numbers>

#include <CLI/CLI.hpp>

#include "commands.h"
#include "locogen/models/builtin.h"
#include "locogen/runtime/gait_optimization.h"
#include "locogen/runtime/text.h"
#include "report/text.h"

namespace locogen::cli {
namespace {

constexpr int kMaxOrder = 16;
constexpr int kMaxStarts = 1000;
constexpr int kMaxSteps = 1000000;
constexpr int kMaxEvaluationsPerStart = 1000000;
constexpr std::size_t kMaxSweep = 100;

struct Settings {
  runtime::GaitProblem problem;
  runtime::GaitOptimizationOptions options;
  std::string objective, direction, metric;
  std::vector<double> sweep;  ///< bounds (empty: the one of --bound)
};

/// The value of the choice named `value` of `option`; a usage error naming the choices otherwise
/// ("--metric must be mass or identity, got 'x'"; `note` after the choices, `given` the text as
/// the user wrote it, if it differs from `value`).
template <typename T>
T Choose(const char* option, const std::string& value, std::initializer_list<std::pair<const char*, T>> choices,
         const std::string& note = "", const std::string& given = "") {
  std::string names;
  std::size_t i = 0;
  for (const auto& [name, v] : choices) {
    if (value == name) return v;
    names += std::string(i == 0 ? "" : i + 1 == choices.size() ? " or " : ", ") + name;
    ++i;
  }
  throw UsageError(std::string(option) + " must be " + names + note + ", got '" + (given.empty() ? value : given) +
                   "'");
}

runtime::GaitProblem ParseProblem(const OptimizeGaitArgs& a, Settings* s) {
  runtime::GaitProblem p;
  p.objective = Choose<runtime::GaitObjective>(
      "--objective", a.objective,
      {{"displacement", runtime::GaitObjective::kDisplacement}, {"efficiency", runtime::GaitObjective::kEfficiency}});
  const bool signed_direction = !a.direction.empty() && (a.direction[0] == '-' || a.direction[0] == '+');
  p.sign = signed_direction && a.direction[0] == '-' ? -1 : 1;
  p.direction = Choose<int>("--direction", signed_direction ? a.direction.substr(1) : a.direction,
                            {{"x", 0}, {"y", 1}, {"theta", 2}}, ", optionally signed (-x)", a.direction);
  p.metric = Choose<runtime::GaitMetric>(
      "--metric", a.metric, {{"mass", runtime::GaitMetric::kMass}, {"identity", runtime::GaitMetric::kIdentity}});
  if (a.order < 1 || a.order > kMaxOrder) throw UsageError("--order must be in 1.." + std::to_string(kMaxOrder));
  p.order = a.order;
  p.bound = ParseNumber(a.bound, "--bound");
  if (!(p.bound > 0 && p.bound <= 2 * std::numbers::pi)) throw UsageError("--bound must be in (0, 2 pi] (radians)");
  p.min_det = ParseNumber(a.min_det, "--min-det");
  if (!(p.min_det > 0 && p.min_det < 1)) {
    throw UsageError(
        "--min-det must be in (0, 1): the normalized determinant is at most 1, and 0 is the singular "
        "set");
  }
  if (a.steps < 1 || a.steps > kMaxSteps) throw UsageError("--steps must be in 1.." + std::to_string(kMaxSteps));
  p.steps = a.steps;
  s->objective = a.objective;
  s->direction = a.direction;
  s->metric = a.metric;
  return p;
}

// --seed: a decimal number in 0 .. 2^64 - 1 (exactly: a double would round it).
std::uint64_t ParseSeed(const std::string& text) {
  std::uint64_t seed = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, seed);
  if (text.empty() || ec != std::errc() || ptr != end) {
    throw UsageError("--seed: '" + text + "' is not a whole number in 0 .. 18446744073709551615");
  }
  return seed;
}

Settings Parse(const OptimizeGaitArgs& a) {
  Settings s;
  s.problem = ParseProblem(a, &s);
  if (a.starts < 1 || a.starts > kMaxStarts) throw UsageError("--starts must be in 1.." + std::to_string(kMaxStarts));
  if (a.max_evaluations < 1 || a.max_evaluations > kMaxEvaluationsPerStart) {
    throw UsageError("--max-evaluations must be in 1.." + std::to_string(kMaxEvaluationsPerStart));
  }
  if (!a.initial.empty() && !a.initial_file.empty()) {
    throw UsageError("give at most one of --initial and --initial-file");
  }
  s.options.starts = a.starts;
  s.options.seed = ParseSeed(a.seed);
  s.options.max_evaluations = a.max_evaluations;
  if (!a.sweep_bound.empty()) {
    s.sweep = ParseList(a.sweep_bound, "--sweep-bound");
    if (s.sweep.empty() || s.sweep.size() > kMaxSweep) {
      throw UsageError("--sweep-bound takes 1.." + std::to_string(kMaxSweep) + " bounds");
    }
    for (double b : s.sweep) {
      if (!(b > 0 && b <= 2 * std::numbers::pi)) throw UsageError("--sweep-bound: every bound must be in (0, 2 pi]");
    }
  }
  return s;
}

// The quantities, at the parameters: a built-in model's compiled kernels (thread-safe), or a
// --spec model's in-process evaluation (CLN: one thread).
runtime::GaitDesignModel DesignModel(const OptimizeGaitArgs& a, ModelHandle& m, const std::vector<double>& params) {
  if (a.spec.empty()) {
    const runtime::ModelInfo* info = runtime::FindModel(models::BuiltinModels(), a.model);
    return runtime::GaitDesignFromSource(runtime::RegistrySource(*info, params), true);
  }
  runtime::QuantitySource src;
  src.shape_dim = static_cast<int>(m.shape_names().size());
  const std::size_t s = static_cast<std::size_t>(src.shape_dim);
  src.find = [&m, params, s](std::string_view name) -> runtime::BoundQuantity {
    const std::string q(name);
    if (!m.FindQuantity(q)) return {};
    return [&m, q, params, s](const runtime::EvalArgs& args, double* out, double* det) {
      runtime::EvalInputs in;
      in.shape.assign(args.shape, args.shape + s);
      in.params = params;
      in.tolerance = args.tolerance;
      const runtime::EvalResult v = m.Evaluate(q, in);
      std::copy(v.values.begin(), v.values.end(), out);
      *det = v.determinant;
      return v.status;
    };
  };
  return runtime::GaitDesignFromSource(src, false);
}

// Refuses models the kinematic reconstruction does not describe.
void CheckModel(ModelHandle& m, const runtime::GaitDesignModel& dm, const runtime::GaitProblem& p) {
  const ModelFacts f = FactsOf(m);
  if (f.shape_dim < 2) {
    throw UsageError("model " + m.name() + " has " + std::to_string(f.shape_dim) +
                     " shape variable(s): a gait needs at least two (a loop in the shape space)");
  }
  if (f.momentum_dim > 0) {
    throw UsageError("model " + m.name() + " is a " + f.system() + " system (momentum dimension " +
                     std::to_string(f.momentum_dim) +
                     "): optimize-gait uses the kinematic reconstruction "
                     "xi = K(r) rdot and needs three wheel constraints (a principally kinematic system)");
  }
  if (const std::string q = runtime::MissingQuantity(dm, p); !q.empty()) {
    throw UsageError("model " + m.name() + " has no " + q +
                     (q.rfind("mass", 0) == 0 ? " (no link masses): use --metric identity" : ""));
  }
}

// The initial gait's coefficients (projected on --order harmonics), or nullopt.
std::optional<std::vector<double>> Initial(const OptimizeGaitArgs& a, const ModelHandle& m, int order) {
  if (a.initial.empty() && a.initial_file.empty()) return std::nullopt;
  const std::unique_ptr<runtime::Gait> gait = OpenGait(m, a.initial, a.initial_file);
  constexpr int kSamples = 1024;
  for (int k = 0; k <= kSamples; ++k) {
    const double t = runtime::kGaitPeriod * k / kSamples;
    if (const std::string problem = runtime::GaitUndefinedAt(*gait, t, m.shape_names()); !problem.empty()) {
      throw UsageError("the initial gait: " + problem);
    }
  }
  std::vector<double> x = runtime::ProjectGait(*gait, order, kSamples);
  RequireFinite(x.data(), x.size(), "initial gait's Fourier coefficients");
  return x;
}

// Why the initial gait is infeasible ("" if it is not).
std::string InitialProblem(const runtime::GaitDesignModel& dm, const runtime::GaitProblem& p,
                           const std::vector<double>& x) {
  runtime::GaitConstraints c(dm, p);
  const double det = c.MinNormalizedDeterminant(x.data(), 4096), shape = c.MaxAbsShape(x.data());
  std::string why;
  if (!(det >= p.min_det)) {
    why = "its normalized determinant falls to " + report::Short(det) + " < --min-det " + report::Short(p.min_det);
  }
  if (!(shape <= p.bound)) {
    why += (why.empty() ? "it reaches |r_i| = " : " and it reaches |r_i| = ") + report::Short(shape) + " > --bound " +
           report::Short(p.bound);
  }
  return why;
}

// The Fourier coefficients, as the gait files name them: {"alpha1": {"a0", "cos", "sin"}, ...}.
Json GaitJson(const runtime::FourierGait& gait) {
  Json g = Json::object();
  for (std::size_t i = 0; i < gait.names().size(); ++i) {
    const runtime::FourierGait::Series& s = gait.series()[i];
    g[gait.names()[i]] = Json{{"a0", s.a0}, {"cos", s.cos}, {"sin", s.sin}};
  }
  return g;
}

std::string List(const std::vector<double>& v) {
  std::string s = "[";
  for (std::size_t k = 0; k < v.size(); ++k) s += (k ? ", " : "") + runtime::FormatNumber(v[k]);
  return s + "]";
}

// The gait file of docs/gaits.md (Fourier form), every coefficient with 17 digits (exact).
void WriteGaitFile(const std::string& path, const Json& result, const runtime::FourierGait& gait) {
  std::ofstream f(path);
  f << "# locogen optimize-gait: " << result["objective"].get<std::string>() << " along "
    << result["direction"].get<std::string>() << ", metric " << result["metric"].get<std::string>() << ", order "
    << result["order"].get<int>() << ", bound " << report::Short(result["bound"].get<double>()) << ", min-det "
    << report::Short(result["min_det"].get<double>()) << "\n"
    << "# value " << report::Short(result["value"].get<double>()) << ", cost "
    << report::Short(result["cost"].get<double>()) << "\n"
    << "gait: fourier\nshape:\n";
  for (std::size_t i = 0; i < gait.names().size(); ++i) {
    const runtime::FourierGait::Series& s = gait.series()[i];
    f << "  " << gait.names()[i] << ": {a0: " << runtime::FormatNumber(s.a0) << ", cos: " << List(s.cos)
      << ", sin: " << List(s.sin) << "}\n";
  }
  if (!f) throw UsageError("cannot write " + path);
}

// The file of sweep member k (1-based): gait.yaml -> gait-1.yaml.
std::string SweepPath(const std::string& out, std::size_t k) {
  const std::filesystem::path p(out);
  return (p.parent_path() / (p.stem().string() + "-" + std::to_string(k) + p.extension().string())).string();
}

void CheckOut(const std::string& out) {
  if (out.empty()) return;
  const std::filesystem::path p(out);
  const std::filesystem::path dir = p.has_parent_path() ? p.parent_path() : std::filesystem::path(".");
  std::error_code ec;
  if (std::filesystem::is_directory(p, ec)) throw UsageError("--out: " + out + " is a directory");
  if (!std::filesystem::is_directory(dir, ec)) throw UsageError("--out: directory " + dir.string() + " does not exist");
}

// One optimum: the keys of the issue, then the details (per start, history).
Json ResultJson(const Settings& s, const runtime::GaitProblem& p, const runtime::GaitOptimizationResult& r,
                const runtime::FourierGait& gait, const ModelHandle& m) {
  const runtime::GaitStartResult& best = r.starts[static_cast<std::size_t>(r.best)];
  const runtime::GaitEvaluation& e = r.optimum;
  const double component = p.sign * e.displacement(p.direction);
  Json out{{"model", m.name()},    {"objective", s.objective}, {"direction", s.direction},
           {"metric", s.metric},   {"order", p.order},         {"bound", p.bound},
           {"min_det", p.min_det}, {"steps", p.steps},         {"value", e.objective}};
  out["net_displacement_world"] = std::vector<double>(e.displacement.data(), e.displacement.data() + 3);
  out["cost"] = e.cost;
  out["efficiency"] = component / e.cost;
  out["gait"] = GaitJson(gait);
  out["min_normalized_determinant"] = r.min_normalized_determinant;
  out["max_abs_shape"] = r.max_abs_shape;
  out["iterations"] = best.iterations;
  out["evaluations"] = r.solver_evaluations;  // what --max-evaluations bounds (per start)
  out["objective_evaluations"] = r.evaluations;
  out["starts"] = static_cast<int>(r.starts.size());
  out["seed"] = s.options.seed;
  out["converged"] = best.converged;
  out["kkt_residual"] = best.kkt_residual;
  out["status"] = best.status;
  out["seconds"] = r.seconds;
  out["evaluations_per_second"] = r.seconds > 0 ? static_cast<double>(r.evaluations) / r.seconds : 0.0;
  out["best_start"] = r.best;
  out["history"] = best.history;
  Json starts = Json::array();
  for (const runtime::GaitStartResult& st : r.starts) {
    Json j{{"initial_feasible", st.initial_feasible}, {"feasible", st.feasible}, {"converged", st.converged}};
    if (st.feasible) j["value"] = st.value;
    j["kkt_residual"] = st.kkt_residual;
    j["iterations"] = st.iterations;
    j["evaluations"] = st.solver_evaluations;
    j["objective_evaluations"] = st.evaluations;
    j["status"] = st.status;
    j["history"] = st.history;
    starts.push_back(j);
  }
  out["per_start"] = starts;
  for (const auto& v : {e.objective, e.cost, component / e.cost, r.min_normalized_determinant, best.kkt_residual}) {
    RequireFinite(&v, 1, "optimum");
  }
  RequireFinite(e.displacement.data(), 3, "net displacement");
  return out;
}

// The RKMK4 error of the optimum's net displacement, estimated as `simulate` does (against a run at
// half the steps), and the smallest |constraint determinant| at its nodes: the optimizer maximises
// the discrete reconstruction at --steps, whose error grows where the gait comes close to the
// singular set. A warning above runtime::kAccuracyTarget.
void AddAccuracy(ModelHandle& m, const std::vector<double>& params, const runtime::GaitProblem& p,
                 const runtime::FourierGait& gait, bool sweep, Json* out) {
  runtime::SimulationOptions o;
  o.steps_per_period = p.steps;
  o.estimate_error = true;
  const runtime::SimulationResult r = runtime::SimulateKinematic(m.Kinematic(params), gait, o);
  if (r.estimated_error) (*out)["estimated_error"] = *r.estimated_error;
  (*out)["min_abs_determinant"] = r.min_abs_determinant;
  if (!r.accuracy_warning.empty()) {
    std::cerr << "locogen: warning: " << (sweep ? "--bound " + report::Short(p.bound) + ": " : "") << r.accuracy_warning
              << "\n";
    (*out)["accuracy_warning"] = r.accuracy_warning;
  }
}

}  // namespace

int RunOptimizeGait(const OptimizeGaitArgs& a) {
  Settings s = Parse(a);
  CheckOut(a.out);
  // A sweep writes files the user did not name: never over one of theirs without --force.
  for (std::size_t k = 1; !a.out.empty() && !a.force && k <= s.sweep.size(); ++k) {
    std::error_code ec;
    if (std::filesystem::exists(SweepPath(a.out, k), ec)) {
      throw UsageError("--out: the sweep writes " + SweepPath(a.out, 1) + " .. " + SweepPath(a.out, s.sweep.size()) +
                       ", and " + SweepPath(a.out, k) + " exists; move it or give --force to overwrite it");
    }
  }
  auto m = Open(a.model, a.spec);
  const std::vector<double> params = Params(*m, a.params);
  const runtime::GaitDesignModel dm = DesignModel(a, *m, params);
  CheckModel(*m, dm, s.problem);
  s.options.initial = Initial(a, *m, s.problem.order);
  const std::vector<double> bounds = s.sweep.empty() ? std::vector<double>{s.problem.bound} : s.sweep;
  Json family = Json::array();
  std::vector<double> previous;
  double seconds = 0;
  long long evaluations = 0;
  int found = 0;
  for (std::size_t k = 0; k < bounds.size(); ++k) {
    runtime::GaitProblem p = s.problem;
    p.bound = bounds[k];
    runtime::GaitOptimizationOptions o = s.options;
    if (!previous.empty()) o.warm_starts = {previous};  // the previous optimum of the family, if feasible
    const runtime::GaitOptimizationResult r = runtime::OptimizeGait(dm, p, o);
    seconds += r.seconds;
    evaluations += r.solver_evaluations;
    if (!r.found) {
      std::string why = "no feasible gait found for --bound " + report::Short(p.bound) + ": " + r.failure;
      if (o.initial) {
        if (const std::string problem = InitialProblem(dm, p, *o.initial); !problem.empty()) {
          why += "; the initial gait is infeasible: " + problem;
        }
      }
      why += " (lower --min-det, raise --bound or give a feasible --initial gait)";
      if (s.sweep.empty()) throw UsageError(why);
      family.push_back(Json{{"bound", p.bound}, {"found", false}, {"reason", why}});
      continue;
    }
    ++found;
    const std::vector<double>& x = r.starts[static_cast<std::size_t>(r.best)].x;
    previous = x;
    const runtime::FourierGait gait = runtime::GaitFromCoefficients(x, p.order, m->shape_names());
    Json result = ResultJson(s, p, r, gait, *m);
    AddAccuracy(*m, params, p, gait, !s.sweep.empty(), &result);
    if (o.initial && !r.starts.front().initial_feasible) {
      std::cerr << "locogen: warning: the initial gait is infeasible (" << InitialProblem(dm, p, *o.initial)
                << "); the optimum comes from start " << r.best << "\n";
    }
    if (!a.out.empty()) {
      const std::string path = s.sweep.empty() ? a.out : SweepPath(a.out, k + 1);
      WriteGaitFile(path, result, gait);
      result["gait_file"] = path;
    }
    if (s.sweep.empty()) {
      Print(result);
      return 0;
    }
    result["found"] = true;
    family.push_back(result);
  }
  if (found == 0) throw UsageError("no feasible gait for any bound of --sweep-bound");
  Json out{{"model", m->name()},       {"objective", s.objective},     {"direction", s.direction}, {"metric", s.metric},
           {"order", s.problem.order}, {"min_det", s.problem.min_det}, {"sweep", "bound"},         {"values", bounds}};
  out["starts"] = s.options.starts;
  out["seed"] = s.options.seed;
  out["family"] = family;
  out["evaluations"] = evaluations;
  out["seconds"] = seconds;
  Print(out);
  return 0;
}

CLI::App* AddOptimizeGaitCommand(CLI::App& app, OptimizeGaitArgs& a) {
  CLI::App* c = app.add_subcommand("optimize-gait", "the Fourier gait of best displacement or efficiency (JSON)");
  AddModelOptions(c, a.model, a.spec);
  // Under their headings in --help: what is optimised, over which gaits, from where, how long.
  const std::string objective = "Objective", gaits = "Gaits searched", starts = "Starts", budget = "Budget";
  c->add_option("--objective", a.objective, "displacement | efficiency")->required()->group(objective);
  c->add_option("--direction", a.direction, "x | y | theta, optionally signed: -x")->required()->group(objective);
  c->add_option("--metric", a.metric, "cost metric: mass (Mt, default) | identity")->group(objective);
  c->add_option("--order", a.order, "harmonics per shape variable (default 2)")->group(gaits);
  c->add_option("--bound", a.bound, "|r_i| <= B [rad] (default 2.5)")->group(gaits);
  c->add_option("--min-det", a.min_det, "normalized determinant kept above this along the gait (default 0.05)")
      ->group(gaits);
  c->add_option("--sweep-bound", a.sweep_bound, "B1,B2,...: one optimum per bound (a family)")
      ->check(NonEmpty())
      ->group(gaits);
  c->add_option("--initial", a.initial, "a first start: 'alpha1 = EXPR; alpha2 = EXPR' (projected on --order)")
      ->group(starts);
  c->add_option("--initial-file", a.initial_file, "a first start from a gait file")->group(starts);
  c->add_option("--starts", a.starts, "starts (default 8; deterministic for --seed)")->group(starts);
  c->add_option("--seed", a.seed, "seed of the random starts: 0 .. 2^64 - 1 (default 0)")->group(starts);
  c->add_option("--steps", a.steps, "RKMK4 steps per period (default 1000, as simulate)")->group(budget);
  c->add_option("--max-evaluations", a.max_evaluations, "objective evaluations per start (default 1000)")
      ->group(budget);
  AddParamOption(c, a.params);
  c->add_option("--out", a.out, "write the optimal gait file here (a sweep: FILE-1.yaml, FILE-2.yaml, ...)")
      ->check(NonEmpty());
  c->add_flag("--force", a.force, "a sweep may overwrite existing FILE-1.yaml, FILE-2.yaml, ...");
  return c;
}

}  // namespace locogen::cli
