// Accuracy of the compiled double kernels against the same IR evaluated in CLN at 50 digits
// (docs/accuracy.md). For every built-in model the spec is derived in-process, every quantity's
// IR is evaluated exactly (from the exact rational values of the double inputs) and compared with
// the registry's kernel at the same inputs. Errors are normwise relative,
//     err = max_i |kernel_i - exact_i| / max_i |exact_i|,
// reported in units of machine epsilon (max and median over a point set) and bounded per quantity.
//
// Point sets (fixed seeds, so failures reproduce):
//   ordinary      shapes uniform in [-pi, pi] away from the singular set, random theta, unit-scale
//                 shape velocities / accelerations / torques, parameters at their defaults for
//                 even-numbered points and randomly scaled by [1/2, 2] for odd ones;
//   near-diagonal (3-link models) alpha2 = alpha1 + s 1e-3 u, u in [0.5, 2], s = +-1;
//   near-pi-1/2   (3-link models) alpha_j = s (pi - 1e-3 u), the other joint ordinary.
// For the 3-link models the ordinary set excludes |sin((a1-a2)/2)|, |cos(a1/2)|, |cos(a2/2)| <
// 1e-2; for the larger models it excludes a Hadamard ratio |det w_g| / prod |rows of w_g| < 1e-2
// of the SE(2) block of the constraint matrix (theta = 0). Points where a kernel reports
// kSingular are skipped for that kernel and counted (none is expected: the sets stay far outside
// the guard's tolerance, so a skip fails the test).
//
// The benchmarked kernels of the 3-link models are also computed the numeric way a user would write
// them (bench/numeric_baselines.cpp: Eigen LU and inverse of the numerically built constraint
// matrix, forward AD, the full-coordinate Lagrange-multiplier solve) and each kernel must never be
// less accurate than the better of the two (max over each set, with a floor of 4 eps).
//
// LOCOGEN_ACCURACY_SCALE=<k> multiplies the number of points (longer local runs); the default
// keeps the whole test well under a minute in Release.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <map>
#include <memory>
#include <numbers>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Dense>

#include "bench_variants.h"
#include "locogen/eval/evaluator.h"
#include "locogen/driver/pipeline.h"
#include "locogen/models/builtin.h"
#include "locogen/runtime/model.h"

namespace locogen::gen {
namespace {

using GiNaC::numeric;

constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr double kPi = std::numbers::pi;
constexpr int kDigits = 50;

// ---- inputs ---------------------------------------------------------------------------------

struct Config {
  std::vector<double> shape;
  double theta = 0;
  std::vector<double> params;
  std::vector<double> rdot, rddot, tau;
  std::vector<double> p;  ///< momentum (systems with momentum)
};

enum class PointSet { kOrdinary, kNearDiagonal, kNearPi1, kNearPi2 };

const char* SetName(PointSet s) {
  switch (s) {
    case PointSet::kOrdinary: return "ordinary";
    case PointSet::kNearDiagonal: return "near-diagonal";
    case PointSet::kNearPi1: return "near-pi-1";
    case PointSet::kNearPi2: return "near-pi-2";
  }
  return "?";
}

// The exact rational value of a finite double (as the evaluator takes its inputs).
numeric Exact(double x) {
  if (x == 0) return 0;
  int e = 0;
  const double m = std::frexp(x, &e);
  const auto mi = static_cast<long long>(std::ldexp(m, 53));
  return numeric(mi) * GiNaC::pow(numeric(2), numeric(e - 53));
}

// An exact value as an unevaluated double-double hi + lo (|lo| <= ulp(hi) / 2).
struct DoubleDouble {
  double hi = 0, lo = 0;
};
DoubleDouble Split(const numeric& v) {
  DoubleDouble d;
  d.hi = v.to_double();
  if (std::isfinite(d.hi)) d.lo = (v - Exact(d.hi)).to_double();
  return d;
}

// ---- the model under test --------------------------------------------------------------------

struct KernelQuantity {
  const runtime::QuantityInfo* rt = nullptr;
  const Quantity* gq = nullptr;
  std::size_t offset = 0;  ///< first entry in Harness::roots (kernels) or of the source quantity
  std::size_t size = 0;
  int source_rows = 0, source_cols = 0;  ///< for post-processed quantities (singular values)
};

struct Harness {
  const runtime::ModelInfo* info = nullptr;
  DerivedModel model;
  std::vector<ir::Expr> roots;  ///< every kernel quantity's entries, concatenated
  std::vector<KernelQuantity> quantities;
  bool three_link = false;
  int momentum_dim = 0;
};

std::string ModelPath(const std::string& name) { return std::string(LOCOGEN_SOURCE_DIR) + "/models/" + name + ".yaml"; }

std::unique_ptr<Harness> MakeHarness(const std::string& name) {
  auto h = std::make_unique<Harness>();
  h->info = runtime::FindModel(models::BuiltinModels(), name);
  if (h->info == nullptr) return nullptr;
  h->model = DeriveSpecFile(ModelPath(name));
  h->three_link = h->info->shape_dim == 2 && name.rfind("three_link_snake", 0) == 0;
  h->momentum_dim = h->model.plan.momentum_dim;
  std::map<std::string, std::size_t> offsets;
  for (const runtime::QuantityInfo& q : h->info->quantities) {
    const Quantity* gq = h->model.Find(q.name);
    if (gq == nullptr || !gq->has_kernel()) continue;
    offsets[q.name] = h->roots.size();
    h->roots.insert(h->roots.end(), gq->entries.begin(), gq->entries.end());
  }
  for (const runtime::QuantityInfo& q : h->info->quantities) {
    KernelQuantity k;
    k.rt = &q;
    k.gq = h->model.Find(q.name);
    if (k.gq == nullptr) continue;
    k.size = static_cast<std::size_t>(q.rows * q.cols);
    if (k.gq->has_kernel()) {
      k.offset = offsets.at(q.name);
    } else {
      const Quantity* src = h->model.Find(k.gq->derived_from);
      if (src == nullptr || k.gq->postprocess != "singular-values" || !offsets.count(src->name)) continue;
      k.offset = offsets.at(src->name);
      k.source_rows = src->rows;
      k.source_cols = src->cols;
    }
    h->quantities.push_back(k);
  }
  return h;
}

std::vector<double> IrVariables(const Harness& h, const Config& c) {
  const Context& ctx = *h.model.ctx;
  std::vector<double> vars(ctx.vars().size(), 0.0);
  for (std::size_t v = 0; v < vars.size(); ++v) {
    const VarInfo& info = ctx.vars()[v];
    const auto i = static_cast<std::size_t>(info.index);
    switch (info.kind) {
      case VarKind::kShape: vars[v] = c.shape.at(i); break;
      case VarKind::kTheta: vars[v] = c.theta; break;
      case VarKind::kParam: vars[v] = c.params.at(i); break;
      case VarKind::kShapeVelocity: vars[v] = c.rdot.at(i); break;
      case VarKind::kShapeAcceleration: vars[v] = c.rddot.at(i); break;
      case VarKind::kTorque: vars[v] = c.tau.at(i); break;
      case VarKind::kMomentum: vars[v] = c.p.at(i); break;
    }
  }
  return vars;
}

runtime::EvalArgs ArgsOf(const Config& c) {
  runtime::EvalArgs a;
  a.shape = c.shape.data();
  a.theta = c.theta;
  a.params = c.params.data();
  a.shape_velocity = c.rdot.data();
  a.shape_acceleration = c.rddot.data();
  a.torque = c.tau.data();
  a.momentum = c.p.empty() ? nullptr : c.p.data();
  return a;
}

// ---- point sets -------------------------------------------------------------------------------

double HadamardRatio(const Harness& h, const Config& c) {
  const runtime::QuantityInfo* q = runtime::FindQuantity(*h.info, "constraint-matrix");
  if (q == nullptr) return 1;
  std::vector<double> out(static_cast<std::size_t>(q->rows * q->cols));
  Config body = c;
  body.theta = 0;
  q->eval(ArgsOf(body), out.data(), nullptr);
  Eigen::MatrixXd w =
      Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(out.data(), q->rows, q->cols);
  // sqrt(det(W W^T)) / prod |rows| of the group block W (k x 3): |det W| / prod for k = 3.
  const Eigen::MatrixXd g = w.leftCols(3);
  double rows = 1;
  for (Eigen::Index i = 0; i < g.rows(); ++i) rows *= g.row(i).norm();
  return std::sqrt(std::abs((g * g.transpose()).determinant())) / rows;
}

bool OrdinaryShape(const Harness& h, const Config& c) {
  if (h.three_link) {
    const double a1 = c.shape[0], a2 = c.shape[1];
    return std::abs(std::sin((a1 - a2) / 2)) >= 1e-2 && std::abs(std::cos(a1 / 2)) >= 1e-2 &&
           std::abs(std::cos(a2 / 2)) >= 1e-2;
  }
  return HadamardRatio(h, c) >= 1e-2;
}

std::vector<Config> MakePoints(const Harness& h, PointSet set, int count, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> angle(-kPi, kPi), unit(-1.0, 1.0), u(0.5, 2.0);
  std::uniform_real_distribution<double> log_scale(-std::log(2.0), std::log(2.0));
  std::bernoulli_distribution coin(0.5);
  const int s = h.info->shape_dim;
  std::vector<Config> points;
  int attempts = 0;
  while (static_cast<int>(points.size()) < count && attempts++ < 100 * count) {
    Config c;
    for (int j = 0; j < s; ++j) c.shape.push_back(angle(rng));
    c.theta = angle(rng);
    const bool scaled = points.size() % 2 == 1;
    for (const runtime::ParameterInfo& p : h.info->params) {
      c.params.push_back(scaled ? p.default_value * std::exp(log_scale(rng)) : p.default_value);
    }
    for (int j = 0; j < s; ++j) {
      c.rdot.push_back(unit(rng));
      c.rddot.push_back(unit(rng));
      c.tau.push_back(unit(rng));
    }
    // Momentum of the size the shape motion gives these robots (masses 0.05 kg, lengths 0.1 m,
    // unit rates): 1e-2 in each component, so that neither part of a mixed result dominates.
    for (int i = 0; i < h.momentum_dim; ++i) c.p.push_back(1e-2 * unit(rng));
    const double sign = coin(rng) ? 1.0 : -1.0;
    switch (set) {
      case PointSet::kOrdinary: break;
      case PointSet::kNearDiagonal: {
        c.shape[1] = c.shape[0] + sign * 1e-3 * u(rng);
        if (std::abs(std::cos(c.shape[0] / 2)) < 1e-2 || std::abs(std::cos(c.shape[1] / 2)) < 1e-2) continue;
        break;
      }
      case PointSet::kNearPi1:
      case PointSet::kNearPi2: {
        const std::size_t j = set == PointSet::kNearPi1 ? 0 : 1;
        c.shape[j] = sign * (kPi - 1e-3 * u(rng));
        const double a1 = c.shape[0], a2 = c.shape[1];
        const double other = c.shape[1 - j];
        if (std::abs(std::sin((a1 - a2) / 2)) < 1e-2 || std::abs(std::cos(other / 2)) < 1e-2) continue;
        break;
      }
    }
    if (h.info->check_params(c.params.data()) != nullptr) continue;
    if (set == PointSet::kOrdinary && !OrdinaryShape(h, c)) continue;
    points.push_back(std::move(c));
  }
  return points;
}

// ---- the numeric approach (3-link models) -----------------------------------------------------

// What a user writes without locogen (bench/numeric_baselines.cpp, the benchmarks' EigenInverse and
// EigenLU variants): the constraint matrix built numerically and solved with Eigen, brackets and
// height functions by forward AD of that solve, the dynamics by the full-coordinate
// Lagrange-multiplier solve. The kinematic ones need only the link length; the dynamics are those
// of three_link_snake's exact link Lagrangian (its parameters are bench::Params).
bool IsDynamics(const std::string& function) {
  return function == "MassMatrix" || function == "ForwardDynamics" || function == "InverseDynamics";
}

// The baselines' sample for configuration `c` of `h`'s model, or nullopt where kernel `function`
// has no baseline for this model (any kernel of the larger models, the dynamics of the paper model).
std::optional<bench::Sample> NumericSample(const Harness& h, const std::string& function, const Config& c) {
  if (!h.three_link) return std::nullopt;
  const bool exact_lagrangian = std::string(h.info->name) == "three_link_snake";
  if (IsDynamics(function) && !exact_lagrangian) return std::nullopt;
  bench::Sample s;
  s.r << c.shape[0], c.shape[1];
  s.rdot << c.rdot[0], c.rdot[1];
  s.rddot << c.rddot[0], c.rddot[1];
  s.tau << c.tau[0], c.tau[1];
  s.theta = c.theta;
  if (exact_lagrangian) {
    s.params = bench::Params{c.params[0], c.params[1], c.params[2], c.params[3], c.params[4], c.params[5], c.params[6]};
  } else {
    s.params = bench::Params::Defaults();
    s.params.L = c.params.at(static_cast<std::size_t>(runtime::FindParameter(*h.info, "L")));
  }
  return s;
}

// ---- measurement ---------------------------------------------------------------------------------

struct Stats {
  std::vector<double> errors;  ///< in eps
  double max = 0;
  std::size_t worst = 0;  ///< index into the point set
  int skipped = 0;        ///< kSingular
  void Add(double e, std::size_t point) {
    if (errors.empty() || e > max) {
      max = e;
      worst = point;
    }
    errors.push_back(e);
  }
  double Median() const {
    if (errors.empty()) return 0;
    std::vector<double> v = errors;
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
    return v[v.size() / 2];
  }
};

// Normwise relative error of `kernel` against the exact values, in eps, relative to at least
// `floor`. The normalised determinant is at most 1 and identically 1 on open sets (where the terms
// of a factor share their sign), its gradient 0 there by cancellation: that gradient's errors are
// relative to 1 (ScaleFloor), not to its rounded zero.
double ErrorInEps(const std::vector<double>& kernel, const std::vector<DoubleDouble>& exact, double floor = 0) {
  double diff = 0, scale = floor;
  for (std::size_t i = 0; i < kernel.size(); ++i) {
    diff = std::max(diff, std::abs((kernel[i] - exact[i].hi) - exact[i].lo));
    scale = std::max(scale, std::abs(exact[i].hi));
  }
  if (scale == 0) return diff == 0 ? 0 : std::numeric_limits<double>::infinity();
  return diff / scale / kEps;
}

double ScaleFloor(const std::string& quantity) { return quantity == "normalized-determinant-gradient" ? 1 : 0; }

std::vector<DoubleDouble> ExactSingularValues(const std::vector<DoubleDouble>& m, int rows, int cols) {
  Eigen::Matrix<long double, Eigen::Dynamic, Eigen::Dynamic> a(rows, cols);
  for (int i = 0; i < rows; ++i) {
    for (int j = 0; j < cols; ++j) {
      const DoubleDouble& d = m[static_cast<std::size_t>(i * cols + j)];
      a(i, j) = static_cast<long double>(d.hi) + static_cast<long double>(d.lo);
    }
  }
  Eigen::JacobiSVD<decltype(a)> svd(a);
  std::vector<DoubleDouble> out;
  for (Eigen::Index k = 0; k < svd.singularValues().size(); ++k) {
    const long double v = svd.singularValues()(k);
    const auto hi = static_cast<double>(v);
    out.push_back({hi, static_cast<double>(v - static_cast<long double>(hi))});
  }
  return out;
}

// The exact values of every kernel root at IR variable values `vars`.
std::vector<DoubleDouble> ExactRoots(const Harness& h, const std::vector<double>& vars) {
  const std::vector<numeric> values = EvaluateIRExact(h.model.graph(), h.roots, vars, kDigits);
  std::vector<DoubleDouble> exact(values.size());
  std::transform(values.begin(), values.end(), exact.begin(), Split);
  return exact;
}

// The reference values of quantity `q` from the exact roots.
std::vector<DoubleDouble> Reference(const KernelQuantity& q, const std::vector<DoubleDouble>& exact) {
  const auto first = exact.begin() + static_cast<std::ptrdiff_t>(q.offset);
  if (q.gq->has_kernel()) return {first, first + static_cast<std::ptrdiff_t>(q.size)};
  const std::vector<DoubleDouble> src(first, first + q.source_rows * q.source_cols);
  return ExactSingularValues(src, q.source_rows, q.source_cols);
}

struct Measured {
  std::vector<Config> points;
  std::map<std::string, Stats> stats;                        ///< by quantity
  std::map<std::string, Stats> numeric_lu, numeric_inverse;  ///< the numeric approach, by quantity
};

Measured Measure(const Harness& h, std::vector<Config> points) {
  Measured m;
  m.points = std::move(points);
  for (std::size_t p = 0; p < m.points.size(); ++p) {
    const Config& c = m.points[p];
    const std::vector<DoubleDouble> exact = ExactRoots(h, IrVariables(h, c));
    const runtime::EvalArgs args = ArgsOf(c);
    for (const KernelQuantity& q : h.quantities) {
      std::vector<double> out(q.size);
      double det = 0;
      const runtime::Status st = q.rt->eval(args, out.data(), &det);
      Stats& stats = m.stats[q.rt->name];
      if (st != runtime::Status::kOk) {
        ++stats.skipped;
        continue;
      }
      const std::vector<DoubleDouble> ref = Reference(q, exact);
      stats.Add(ErrorInEps(out, ref, ScaleFloor(q.rt->name)), p);
      if (const std::optional<bench::Sample> ns = NumericSample(h, q.gq->function, c)) {
        const std::vector<double> lu = bench::NumericKernel(q.gq->function, bench::Solve::kLU, *ns);
        if (!lu.empty()) {
          m.numeric_lu[q.rt->name].Add(ErrorInEps(lu, ref), p);
          m.numeric_inverse[q.rt->name].Add(
              ErrorInEps(bench::NumericKernel(q.gq->function, bench::Solve::kInverse, *ns), ref), p);
        }
      }
    }
  }
  return m;
}

// Sensitivity of every quantity at configuration `c` to 1-ulp perturbations of every input (by
// index into h.quantities): the largest normwise relative change (in eps) of its exact value over a
// few random perturbations. An error of the order of the sensitivity is what any algorithm working
// on rounded inputs would make; an error far above it is a weakness of the generated form.
std::vector<double> Sensitivities(const Harness& h, const Config& c, unsigned seed) {
  const std::vector<double> vars = IrVariables(h, c);
  const std::vector<DoubleDouble> exact = ExactRoots(h, vars);
  std::mt19937 rng(seed);
  std::bernoulli_distribution coin(0.5);
  std::vector<std::vector<DoubleDouble>> refs;
  for (const KernelQuantity& q : h.quantities) refs.push_back(Reference(q, exact));
  std::vector<double> worst(h.quantities.size(), 0.0);
  for (int trial = 0; trial < 8; ++trial) {
    std::vector<double> perturbed = vars;
    for (double& x : perturbed) {
      if (x != 0) x = std::nextafter(x, coin(rng) ? HUGE_VAL : -HUGE_VAL);
    }
    const std::vector<DoubleDouble> moved = ExactRoots(h, perturbed);
    for (std::size_t k = 0; k < h.quantities.size(); ++k) {
      const std::vector<DoubleDouble> now = Reference(h.quantities[k], moved);
      std::vector<double> hi(now.size());
      for (std::size_t i = 0; i < now.size(); ++i) hi[i] = now[i].hi;
      worst[k] = std::max(worst[k], ErrorInEps(hi, refs[k], ScaleFloor(h.quantities[k].rt->name)));
    }
  }
  return worst;
}

// ---- bounds ---------------------------------------------------------------------------------------

// The target for the closed-form kinematic quantities of the 3-link models.
constexpr double kTarget = 1e-13;

bool IsClosedFormKinematic(const std::string& q) {
  static const char* const kNames[] = {"constraint-matrix",
                                       "body-velocity-matrix",
                                       "world-velocity-matrix",
                                       "local-connection",
                                       "constraint-determinant",
                                       "lie-bracket",
                                       "larc-determinant",
                                       "fiber-controllability-determinant",
                                       "link-poses",
                                       "center-of-mass"};
  if (q.rfind("height-function", 0) == 0) return true;
  return std::find(std::begin(kNames), std::end(kNames), q) != std::end(kNames);
}

// Measured bounds (normwise relative) for everything outside the target: about three times the
// largest error measured with LOCOGEN_ACCURACY_SCALE=5 (five times the default points; the
// default set is a prefix of it), rounded up to 1, 2 or 5 times a power of ten. docs/accuracy.md
// lists the measurements. Columns: the 3-link models on the ordinary, near-diagonal and near-pi
// sets (ignored where the target applies), offset_wheel_snake and five_link_snake (ordinary).
struct MeasuredBound {
  const char* quantity;
  double ordinary3, diagonal3, pi3, offset, five;
};
constexpr double kT = kTarget;
constexpr MeasuredBound kMeasured[] = {
    // quantity                            ordinary3 diagonal3  pi3    offset  five
    {"constraint-matrix", kT, kT, kT, 5e-15, 5e-15},
    {"body-velocity-matrix", kT, kT, kT, 1e-14, 2e-14},
    {"world-velocity-matrix", kT, kT, kT, 1e-14, 2e-14},
    {"local-connection", kT, kT, kT, 1e-14, 2e-14},
    {"constraint-determinant", kT, kT, kT, 1e-14, 2e-14},
    {"lie-bracket", kT, kT, kT, 5e-14, 1e-12},
    {"height-function", kT, kT, kT, 5e-14, 5e-14},
    {"height-function-exterior-derivative", kT, kT, kT, 5e-13, 5e-14},
    {"height-function-bracket-term", kT, kT, kT, 5e-14, 2e-14},
    {"larc-determinant", kT, kT, kT, 5e-13, 0},
    {"fiber-controllability-determinant", kT, kT, kT, 5e-14, 0},
    {"larc-matrix", 5e-15, 5e-15, 5e-15, 1e-13, 5e-14},
    {"larc-singular-values", 5e-15, 5e-15, 5e-15, 1e-13, 5e-14},
    {"lagrangian-matrix", 1e-15, 1e-15, 1e-15, 5e-16, 1e-15},
    {"mass-matrix", 5e-15, 1e-14, 5e-15, 5e-14, 5e-14},
    {"paper-eq21-mass-matrix", 5e-14, 1e-14, 5e-15, 1e-13, 5e-14},
    {"coriolis", 2e-12, 2e-15, 1e-15, 5e-13, 5e-14},
    {"nonholonomic-term", 5e-12, 2e-15, 2e-15, 5e-13, 1e-13},
    {"forward-dynamics", 1e-13, 5e-13, 1e-13, 2e-13, 1e-13},
    {"inverse-dynamics", 5e-13, 2e-14, 1e-15, 1e-13, 1e-13},
    {"kinetic-energy", 1e-13, 5e-16, 1e-15, 5e-14, 5e-14},
    {"body-velocity", 5e-14, 1e-15, 5e-16, 5e-14, 1e-13},
    {"body-acceleration", 2e-13, 5e-15, 5e-16, 2e-13, 1e-13},
    {"link-poses", kT, kT, kT, 1e-15, 5e-16},
    {"center-of-mass", kT, kT, kT, 5e-14, 5e-14},
    {"normalized-determinant", 2e-15, 2e-15, 2e-15, 1e-14, 2e-14},
    {"normalized-determinant-gradient", 1e-13, 2e-15, 2e-15, 5e-14, 5e-14},
    {"body-velocity-matrix-jacobian", 5e-15, 5e-15, 5e-15, 2e-14, 5e-14},
    {"mass-matrix-jacobian", 2e-14, 1e-14, 5e-15, 5e-14, 5e-14},
};

// The systems with momentum (ordinary set; momentum inputs 1e-2 per component), measured the
// same way.
struct ModelBound {
  const char* model;
  const char* quantity;
  double bound;
};
// Quantities whose errors were all 0 (constants, identically zero entries) get 1e-16.
constexpr ModelBound kMeasuredMomentum[] = {
    {"two_wheel_snake", "constraint-matrix", 2e-15},
    {"two_wheel_snake", "body-velocity-matrix", 5e-14},
    {"two_wheel_snake", "world-velocity-matrix", 5e-14},
    {"two_wheel_snake", "local-connection", 5e-14},
    {"two_wheel_snake", "body-velocity-matrix-jacobian", 1e-13},
    {"two_wheel_snake", "momentum-basis", 5e-14},
    {"two_wheel_snake", "momentum-connection", 1e-13},
    {"two_wheel_snake", "constraint-determinant", 1e-12},
    {"two_wheel_snake", "normalized-determinant", 1e-12},
    {"two_wheel_snake", "normalized-determinant-gradient", 2e-14},
    {"two_wheel_snake", "height-function", 2e-13},
    {"two_wheel_snake", "height-function-exterior-derivative", 2e-13},
    {"two_wheel_snake", "height-function-bracket-term", 1e-13},
    {"two_wheel_snake", "lagrangian-matrix", 5e-16},
    {"two_wheel_snake", "momentum-equation", 5e-13},
    {"two_wheel_snake", "mass-matrix", 5e-14},
    {"two_wheel_snake", "mass-matrix-jacobian", 2e-13},
    {"two_wheel_snake", "coriolis", 2e-13},
    {"two_wheel_snake", "nonholonomic-term", 5e-13},
    {"two_wheel_snake", "forward-dynamics", 5e-14},
    {"two_wheel_snake", "inverse-dynamics", 1e-13},
    {"two_wheel_snake", "kinetic-energy", 5e-14},
    {"two_wheel_snake", "body-velocity", 2e-14},
    {"two_wheel_snake", "body-acceleration", 2e-13},
    {"two_wheel_snake", "link-poses", 1e-15},
    {"two_wheel_snake", "center-of-mass", 5e-14},
    {"roller_racer", "constraint-matrix", 2e-15},
    {"roller_racer", "body-velocity-matrix", 5e-13},
    {"roller_racer", "world-velocity-matrix", 5e-13},
    {"roller_racer", "local-connection", 5e-13},
    {"roller_racer", "body-velocity-matrix-jacobian", 1e-12},
    {"roller_racer", "momentum-basis", 5e-15},
    {"roller_racer", "momentum-connection", 5e-13},
    {"roller_racer", "constraint-determinant", 1e-13},
    {"roller_racer", "normalized-determinant", 1e-13},
    {"roller_racer", "normalized-determinant-gradient", 2e-15},
    {"roller_racer", "lagrangian-matrix", 1e-15},
    {"roller_racer", "momentum-equation", 5e-14},
    {"roller_racer", "scaled-momentum-factor", 2e-13},
    {"roller_racer", "mass-matrix", 1e-12},
    {"roller_racer", "mass-matrix-jacobian", 2e-12},
    {"roller_racer", "coriolis", 2e-13},
    {"roller_racer", "nonholonomic-term", 1e-13},
    {"roller_racer", "forward-dynamics", 1e-13},
    {"roller_racer", "inverse-dynamics", 2e-13},
    {"roller_racer", "kinetic-energy", 1e-13},
    {"roller_racer", "body-velocity", 5e-14},
    {"roller_racer", "body-acceleration", 1e-13},
    {"roller_racer", "link-poses", 1e-15},
    {"roller_racer", "center-of-mass", 5e-14},
    {"snakeboard", "constraint-matrix", 2e-15},
    {"snakeboard", "body-velocity-matrix", 5e-15},
    {"snakeboard", "world-velocity-matrix", 5e-15},
    {"snakeboard", "local-connection", 5e-15},
    {"snakeboard", "body-velocity-matrix-jacobian", 1e-14},
    {"snakeboard", "momentum-basis", 5e-14},
    {"snakeboard", "momentum-connection", 5e-14},
    {"snakeboard", "constraint-determinant", 1e-13},
    {"snakeboard", "normalized-determinant", 5e-14},
    {"snakeboard", "normalized-determinant-gradient", 1e-15},
    {"snakeboard", "height-function", 5e-15},
    {"snakeboard", "height-function-exterior-derivative", 5e-15},
    {"snakeboard", "height-function-bracket-term", 1e-16},
    {"snakeboard", "lagrangian-matrix", 2e-16},
    {"snakeboard", "momentum-equation", 5e-13},
    {"snakeboard", "scaled-momentum-factor", 5e-14},
    {"snakeboard", "mass-matrix", 2e-15},
    {"snakeboard", "mass-matrix-jacobian", 1e-12},
    {"snakeboard", "coriolis", 1e-13},
    {"snakeboard", "nonholonomic-term", 1e-13},
    {"snakeboard", "forward-dynamics", 5e-15},
    {"snakeboard", "inverse-dynamics", 2e-14},
    {"snakeboard", "kinetic-energy", 5e-14},
    {"snakeboard", "body-velocity", 1e-13},
    {"snakeboard", "body-acceleration", 1e-13},
    {"snakeboard", "link-poses", 1e-16},
    {"snakeboard", "center-of-mass", 1e-16},
    {"chaplygin_sleigh", "constraint-matrix", 5e-16},
    {"chaplygin_sleigh", "momentum-basis", 1e-16},
    {"chaplygin_sleigh", "momentum-connection", 1e-15},
    {"chaplygin_sleigh", "constraint-determinant", 1e-16},
    {"chaplygin_sleigh", "normalized-determinant", 1e-16},
    {"chaplygin_sleigh", "lagrangian-matrix", 2e-16},
    {"chaplygin_sleigh", "momentum-equation", 2e-15},
    {"chaplygin_sleigh", "kinetic-energy", 2e-15},
    {"chaplygin_sleigh", "body-velocity", 1e-15},
    {"chaplygin_sleigh", "body-acceleration", 2e-15},
    {"chaplygin_sleigh", "link-poses", 1e-16},
    {"chaplygin_sleigh", "center-of-mass", 1e-16},
    {"floating_snake", "body-velocity-matrix", 5e-15},
    {"floating_snake", "world-velocity-matrix", 5e-15},
    {"floating_snake", "local-connection", 5e-15},
    {"floating_snake", "body-velocity-matrix-jacobian", 1e-14},
    {"floating_snake", "momentum-basis", 1e-16},
    {"floating_snake", "momentum-connection", 5e-15},
    {"floating_snake", "normalized-determinant", 1e-16},
    {"floating_snake", "normalized-determinant-gradient", 1e-16},
    {"floating_snake", "height-function", 2e-12},
    {"floating_snake", "height-function-exterior-derivative", 5e-14},
    {"floating_snake", "height-function-bracket-term", 2e-14},
    {"floating_snake", "lagrangian-matrix", 5e-16},
    {"floating_snake", "momentum-equation", 1e-13},
    {"floating_snake", "mass-matrix", 1e-14},
    {"floating_snake", "mass-matrix-jacobian", 5e-14},
    {"floating_snake", "coriolis", 1e-13},
    {"floating_snake", "nonholonomic-term", 5e-13},
    {"floating_snake", "forward-dynamics", 5e-14},
    {"floating_snake", "inverse-dynamics", 1e-13},
    {"floating_snake", "kinetic-energy", 1e-14},
    {"floating_snake", "body-velocity", 2e-14},
    {"floating_snake", "body-acceleration", 1e-13},
    {"floating_snake", "link-poses", 5e-16},
    {"floating_snake", "center-of-mass", 1e-13},
};

// Known misses of the target among the quantities it applies to, reported to the generator's
// owner (docs/accuracy.md, "Misses"). Each keeps a measured bound so that it cannot get worse
// unnoticed; the table prints KNOWN MISS. LOCOGEN_ACCURACY_STRICT=1 enforces the target instead.
// (Measured with LOCOGEN_ACCURACY_SCALE=5: 1.6e4 eps ordinary, 1.1e3 eps near the diagonal.)
struct KnownMiss {
  const char* model;
  const char* quantity;
  PointSet set;
  double bound;
};
constexpr KnownMiss kKnownMisses[] = {
    // The centre of mass vanishes on a1 = -a2 when m1 = m3 (the defaults): the value cancels,
    // the error does not (sensitivity at the worst point >= the error; no generic form helps).
    {"three_link_snake", "center-of-mass", PointSet::kOrdinary, 1e-11},
    {"three_link_snake", "center-of-mass", PointSet::kNearDiagonal, 1e-12},
};

bool Strict() {
  const char* s = std::getenv("LOCOGEN_ACCURACY_STRICT");
  return s != nullptr && std::string(s) == "1";
}

bool TargetApplies(const std::string& model, const std::string& quantity) {
  return model.rfind("three_link_snake", 0) == 0 && IsClosedFormKinematic(quantity);
}

const KnownMiss* FindKnownMiss(const std::string& model, const std::string& quantity, PointSet set) {
  for (const KnownMiss& k : kKnownMisses) {
    if (model == k.model && quantity == k.quantity && set == k.set) return &k;
  }
  return nullptr;
}

// The enforced bound: the tables' measured one, else the target (a quantity the tables do not
// list, a new one for example, must meet it).
double Bound(const std::string& model, const std::string& quantity, PointSet set) {
  if (TargetApplies(model, quantity)) {
    const KnownMiss* miss = FindKnownMiss(model, quantity, set);
    return miss != nullptr && !Strict() ? miss->bound : kTarget;
  }
  for (const MeasuredBound& b : kMeasured) {
    if (quantity != b.quantity) continue;
    if (model.rfind("three_link_snake", 0) == 0) {
      return set == PointSet::kOrdinary ? b.ordinary3 : set == PointSet::kNearDiagonal ? b.diagonal3 : b.pi3;
    }
    if (model == "offset_wheel_snake") return b.offset;
    if (model == "five_link_snake") return b.five;
  }
  for (const ModelBound& b : kMeasuredMomentum) {
    if (model == b.model && quantity == b.quantity) return b.bound;
  }
  return kTarget;
}

std::string Describe(const Config& c) {
  std::ostringstream o;
  o.precision(17);
  auto list = [&](const std::vector<double>& v) {
    for (std::size_t i = 0; i < v.size(); ++i) o << (i ? "," : "") << v[i];
  };
  o << "shape=";
  list(c.shape);
  o << " theta=" << c.theta << " params=";
  list(c.params);
  o << " rdot=";
  list(c.rdot);
  o << " rddot=";
  list(c.rddot);
  o << " tau=";
  list(c.tau);
  return o.str();
}

// A seed from a name, the same on every platform (std::hash is not).
unsigned Fnv1a(const std::string& s) {
  std::uint32_t h = 2166136261u;
  for (const char ch : s) {
    h ^= static_cast<unsigned char>(ch);
    h *= 16777619u;
  }
  return h;
}

int Scale() {
  const char* s = std::getenv("LOCOGEN_ACCURACY_SCALE");
  if (s == nullptr) return 1;
  const int k = std::atoi(s);
  return k > 0 ? k : 1;
}

// ---- the test ----------------------------------------------------------------------------------

struct Case {
  const char* model;
  PointSet set;
  int count;
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.model << "/" << SetName(c.set); }

class AccuracyTest : public ::testing::TestWithParam<Case> {};

TEST_P(AccuracyTest, KernelsMatchFiftyDigitReference) {
  const Case& tc = GetParam();
  const std::unique_ptr<Harness> h = MakeHarness(tc.model);
  ASSERT_NE(h, nullptr) << tc.model << " is not a built-in model";
  const unsigned seed = Fnv1a(std::string(tc.model) + "/" + SetName(tc.set));
  const std::vector<Config> points = MakePoints(*h, tc.set, tc.count * Scale(), seed);
  ASSERT_EQ(static_cast<int>(points.size()), tc.count * Scale()) << "could not draw the point set";
  const Measured m = Measure(*h, points);

  std::printf(
      "\n%s, %s: %zu points (errors in eps = %.3g; normwise relative; sens = sensitivity to 1-ulp "
      "input perturbations at the worst point)\n",
      tc.model, SetName(tc.set), points.size(), kEps);
  std::printf("  %-36s %2s %11s %10s %11s %9s %11s %7s\n", "quantity", "cf", "max", "median", "sens@worst", "err/sens",
              "bound", "skipped");
  // The sensitivities at every point where some kernel misses the target (and at each worst
  // point): how much of each miss the problem's own conditioning explains.
  std::map<std::size_t, std::vector<double>> sens_at;
  for (const KernelQuantity& q : h->quantities) {
    const Stats& s = m.stats.at(q.rt->name);
    for (std::size_t p = 0; p < s.errors.size(); ++p) {
      if (s.errors[p] * kEps > kTarget || (p == s.worst && !s.errors.empty())) sens_at[p];
    }
  }
  for (auto& [p, v] : sens_at) v = Sensitivities(*h, m.points[p], seed);
  std::string worst_lines;
  for (std::size_t qi = 0; qi < h->quantities.size(); ++qi) {
    const KernelQuantity& q = h->quantities[qi];
    const std::string name = q.rt->name;
    const Stats& s = m.stats.at(name);
    const double bound = Bound(tc.model, name, tc.set);
    const bool known_miss = TargetApplies(tc.model, name) && FindKnownMiss(tc.model, name, tc.set) != nullptr;
    const double sens = s.errors.empty() ? 0 : sens_at.at(s.worst)[qi];
    // Above the target: the largest error / sensitivity ratio (1 = explained by the conditioning).
    double excess = 0;
    for (std::size_t p = 0; p < s.errors.size(); ++p) {
      if (s.errors[p] * kEps > kTarget) excess = std::max(excess, s.errors[p] / std::max(sens_at.at(p)[qi], 1.0));
    }
    const char* flag = s.max * kEps > bound                   ? "  FAIL"
                       : known_miss && s.max * kEps > kTarget ? "  KNOWN MISS (target 1e-13)"
                       : known_miss                           ? "  known miss (within the target on these points)"
                       : s.max * kEps > kTarget               ? "  above 1e-13"
                                                              : "";
    std::printf("  %-36s %2s %11.3g %10.3g %11.3g %9.3g %11.3g %7d%s\n", name.c_str(), q.gq->closed_form ? "y" : "n",
                s.max, s.Median(), sens, excess, bound / kEps, s.skipped, flag);
    RecordProperty("excess." + name, std::to_string(excess));
    if (s.max * kEps > kTarget) {
      worst_lines += "  " + name + ": " + Describe(m.points[s.worst]) + "\n";
    }
    RecordProperty("max_eps." + name, std::to_string(s.max));
    RecordProperty("median_eps." + name, std::to_string(s.Median()));
    EXPECT_LE(s.max * kEps, bound) << tc.model << " " << name << " on " << SetName(tc.set) << ": max error " << s.max
                                   << " eps at " << Describe(m.points[s.worst]);
    // A kernel that is singular on an ordinary point would be a wrong guard.
    EXPECT_EQ(s.skipped, 0) << tc.model << " " << name << " reported kSingular on " << s.skipped << " points of "
                            << SetName(tc.set);
  }
  if (!m.numeric_lu.empty()) {
    std::printf("  the numeric approach on the same points (max / median; Eigen LU, Eigen inverse):\n");
  }
  for (const auto& [name, lu] : m.numeric_lu) {
    const Stats& inv = m.numeric_inverse.at(name);
    const Stats& k = m.stats.at(name);
    std::printf("  %-36s    %11.3g %10.3g %11.3g %10.3g\n", ("(numeric " + name + ")").c_str(), lu.max, lu.Median(),
                inv.max, inv.Median());
    RecordProperty("max_eps.numeric-lu." + name, std::to_string(lu.max));
    RecordProperty("max_eps.numeric-inverse." + name, std::to_string(inv.max));
    // Never less accurate than what a user would write (the better of the two variants), with a
    // floor of 4 eps.
    const double numeric = std::min(lu.max, inv.max);
    EXPECT_LE(k.max, std::max(numeric, 4.0))
        << "the " << name << " kernel is less accurate than the numeric approach on " << SetName(tc.set)
        << ": kernel max " << k.max << " eps at " << Describe(m.points[k.worst]) << "; numeric max " << numeric
        << " eps";
  }
  if (!worst_lines.empty()) std::printf("  worst points of the quantities above 1e-13:\n%s", worst_lines.c_str());
}

INSTANTIATE_TEST_SUITE_P(
    Builtin, AccuracyTest,
    ::testing::Values(
        Case{"three_link_snake", PointSet::kOrdinary, 10000}, Case{"three_link_snake", PointSet::kNearDiagonal, 2000},
        Case{"three_link_snake", PointSet::kNearPi1, 2000}, Case{"three_link_snake", PointSet::kNearPi2, 2000},
        Case{"three_link_snake_paper", PointSet::kOrdinary, 10000},
        Case{"three_link_snake_paper", PointSet::kNearDiagonal, 2000},
        Case{"three_link_snake_paper", PointSet::kNearPi1, 2000},
        Case{"three_link_snake_paper", PointSet::kNearPi2, 2000}, Case{"offset_wheel_snake", PointSet::kOrdinary, 300},
        Case{"five_link_snake", PointSet::kOrdinary, 300}, Case{"two_wheel_snake", PointSet::kOrdinary, 300},
        Case{"roller_racer", PointSet::kOrdinary, 300}, Case{"snakeboard", PointSet::kOrdinary, 300},
        Case{"chaplygin_sleigh", PointSet::kOrdinary, 300}, Case{"floating_snake", PointSet::kOrdinary, 300}),
    [](const ::testing::TestParamInfo<Case>& param_info) {
      std::string name = std::string(param_info.param.model) + "_" + SetName(param_info.param.set);
      std::replace(name.begin(), name.end(), '-', '_');
      return name;
    });

}  // namespace
}  // namespace locogen::gen
