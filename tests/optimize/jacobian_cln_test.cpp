// The derivative kernels gait design uses (body-velocity-matrix-jacobian, mass-matrix-jacobian,
// normalized-determinant-gradient) against CLN at 50 digits, for every built-in model that has
// them: (1) the compiled kernel against the same IR evaluated exactly, and (2) the exact IR of the
// Jacobian against central differences of the exact IR of the matrix itself (step 2^-30, so the
// truncation error, about 1e-19 relative, and the 50-digit rounding are far below the bound): the
// kernels are the derivatives of K, Mt and the normalised determinant, not just self-consistent.
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "locogen/eval/evaluator.h"
#include "locogen/driver/pipeline.h"
#include "locogen/models/builtin.h"
#include "locogen/symbolic/context.h"

namespace locogen::gen {
namespace {

using GiNaC::numeric;

constexpr int kDigits = 50;
constexpr int kPoints = 40;

struct Pair {
  const char* matrix;
  const char* jacobian;
  /// Lower bound of the scale errors are relative to. The normalised determinant is at most 1 and
  /// is identically 1 on open sets where the terms of a factor share their sign (|f| = scale(f)),
  /// so its gradient vanishes there by cancellation: relative to 1, not to the rounded zero.
  double scale_floor;
};
constexpr Pair kPairs[] = {{"body-velocity-matrix", "body-velocity-matrix-jacobian", 0},
                           {"mass-matrix", "mass-matrix-jacobian", 0},
                           {"normalized-determinant", "normalized-determinant-gradient", 1}};

// The exact rational value of a finite double (the evaluator takes its inputs so).
numeric Rational(double x) {
  if (x == 0) return 0;
  int e = 0;
  const double mant = std::frexp(x, &e);
  return numeric(static_cast<long long>(std::ldexp(mant, 53))) * GiNaC::pow(numeric(2), numeric(e - 53));
}

std::vector<double> Vars(const DerivedModel& m, const std::vector<double>& shape, const std::vector<double>& params) {
  std::vector<double> vars(m.ctx->vars().size(), 0.0);
  for (std::size_t v = 0; v < vars.size(); ++v) {
    const VarInfo& info = m.ctx->vars()[v];
    const auto i = static_cast<std::size_t>(info.index);
    if (info.kind == VarKind::kShape) vars[v] = shape.at(i);
    if (info.kind == VarKind::kParam) vars[v] = params.at(i);
  }
  return vars;
}

std::vector<numeric> Exact(const DerivedModel& m, const Quantity& q, const std::vector<double>& shape,
                           const std::vector<double>& params) {
  return EvaluateIRExact(m.graph(), q.entries, Vars(m, shape, params), kDigits);
}

// max |a - b| / max(max |b|, floor).
double Relative(const std::vector<double>& a, const std::vector<numeric>& b, double floor) {
  double diff = 0, scale = floor;
  for (std::size_t k = 0; k < a.size(); ++k) {
    diff = std::max(diff, std::abs(a[k] - b[k].to_double()));
    scale = std::max(scale, std::abs(b[k].to_double()));
  }
  return scale == 0 ? diff : diff / scale;
}

TEST(JacobianKernels, AgainstClnAndCentralDifferences) {
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> angle(-2.5, 2.5);
  int compared = 0;
  for (const runtime::ModelInfo* info : models::BuiltinModels()) {
    if (info->shape_dim < 1 || runtime::FindQuantity(*info, "body-velocity-matrix-jacobian") == nullptr) continue;
    const DerivedModel m = DeriveSpecFile(std::string(LOCOGEN_SOURCE_DIR) + "/models/" + info->name + ".yaml");
    std::vector<double> params;
    for (const runtime::ParameterInfo& p : info->params) params.push_back(p.default_value);
    const int s = info->shape_dim;
    for (const Pair& pair : kPairs) {
      const runtime::QuantityInfo* jq = runtime::FindQuantity(*info, pair.jacobian);
      const Quantity* mg = m.Find(pair.matrix);
      const Quantity* jg = m.Find(pair.jacobian);
      if (jq == nullptr || mg == nullptr || jg == nullptr) continue;
      const std::size_t entries = mg->entries.size();
      double worst_kernel = 0, worst_derivative = 0;
      for (int point = 0; point < kPoints; ++point) {
        std::vector<double> r(static_cast<std::size_t>(s));
        for (double& v : r) v = angle(rng);
        runtime::EvalArgs args;
        args.shape = r.data();
        args.params = params.data();
        std::vector<double> kernel(static_cast<std::size_t>(jq->rows * jq->cols));
        double det = 0;
        if (jq->eval(args, kernel.data(), &det) != runtime::Status::kOk) continue;
        const std::vector<numeric> exact = Exact(m, *jg, r, params);
        // Away from the kinks of |f| (a factor of the normalised determinant at 0) and from poles.
        const std::vector<numeric> value = Exact(m, *mg, r, params);
        if (std::abs(value[0].to_double()) < 1e-3 || std::abs(value[0].to_double()) > 1e6) continue;
        worst_kernel = std::max(worst_kernel, Relative(kernel, exact, pair.scale_floor));
        // Row s i + a / 3 i + a (or entry i for the gradient) holds d(entry a)/dr_i.
        std::vector<numeric> fd(exact.size());
        for (int i = 0; i < s; ++i) {
          std::vector<double> rp = r, rm = r;
          rp[static_cast<std::size_t>(i)] += 0x1p-30;
          rm[static_cast<std::size_t>(i)] -= 0x1p-30;
          const std::vector<numeric> vp = Exact(m, *mg, rp, params), vm = Exact(m, *mg, rm, params);
          const numeric step = Rational(rp[static_cast<std::size_t>(i)]) - Rational(rm[static_cast<std::size_t>(i)]);
          for (std::size_t e = 0; e < entries; ++e) {
            fd[static_cast<std::size_t>(i) * entries + e] = (vp[e] - vm[e]) / step;
          }
        }
        std::vector<double> exact_d(exact.size());
        for (std::size_t k = 0; k < exact.size(); ++k) exact_d[k] = exact[k].to_double();
        worst_derivative = std::max(worst_derivative, Relative(exact_d, fd, pair.scale_floor));
        ++compared;
      }
      // The offset-wheel snake's mass-matrix-jacobian is the worst: 2.8e-13 (about 1300 eps) measured.
      EXPECT_LT(worst_kernel, 1e-12) << info->name << " " << pair.jacobian << " kernel vs CLN";
      EXPECT_LT(worst_derivative, 1e-12) << info->name << " " << pair.jacobian << " vs central differences";
    }
  }
  EXPECT_GT(compared, 100);
}

}  // namespace
}  // namespace locogen::gen
