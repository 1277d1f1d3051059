// Gait design: the multi-start SLSQP driver (NLopt), the starts, and the first-order optimality
// measure (gait_optimization.h).
#include "locogen/runtime/gait_optimization.h"

#include <nlopt.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include <Eigen/Dense>

#include "gait_optimization_internal.h"

namespace locogen::runtime {
namespace {

// Constraints are solved as c + kMargin <= 0, so that the result satisfies c <= 0 strictly.
constexpr double kMargin = 1e-9;
// NLopt's feasibility tolerance per constraint (on c + kMargin) for the point it returns.
constexpr double kConstraintTolerance = 0;
// Constraints with c + kMargin above this count as active in the optimality measure.
constexpr double kActive = -1e-7;
// Random candidates per start (each shrunk up to kShrinks times towards its mean shape).
constexpr int kStartCandidates = 200;
constexpr int kShrinks = 4;
// SLSQP runs per start: while the optimality measure is above kGaitKktTolerance and evaluations
// remain, SLSQP restarts from the best result so far (a fresh quasi-Newton matrix).
constexpr int kRestarts = 4;
// A point whose path falls below kReject min_det is rejected (the objective returns -inf): the body
// velocity grows like 1 / det next to the singular set, and the unbounded objective there would
// draw SQP steps across it.
constexpr double kReject = 0.5;
// SLSQP is stopped at an iterate whose optimality measure is below this (a tenth of the
// convergence threshold).
constexpr double kStopKkt = 0.1 * kGaitKktTolerance;
// Objective values within this (relative) count as equal when results are compared: they differ
// by what the feasibility margin allows, and the smaller optimality measure decides.
constexpr double kValueTie = 1e-8;
// Refinement of the reported minimum of the normalised determinant.
constexpr int kReportIntervals = 4096;

// SplitMix64: the start's random stream from (seed, start index), independent of the threads.
std::uint64_t Mix(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

class Random {
 public:
  Random(std::uint64_t seed, std::uint64_t stream) : state_(Mix(seed) ^ Mix(stream + 0x632be59bd9b4e019ULL)) {}
  /// Uniform in [lo, hi).
  double Uniform(double lo, double hi) {
    state_ = Mix(state_);
    return lo + (hi - lo) * static_cast<double>(state_ >> 11) * 0x1.0p-53;
  }

 private:
  std::uint64_t state_;
};

double MaxOf(const std::vector<double>& v) { return v.empty() ? -HUGE_VAL : *std::max_element(v.begin(), v.end()); }

// A random gait of the problem's order that satisfies the constraints (mean shape uniform in
// [-0.6 B, 0.6 B], harmonic k of amplitude up to A / k^2, A uniform in [0.05 B, 0.4 B]); if no
// candidate does, the one of smallest violation, with *feasible false.
std::vector<double> RandomStart(const GaitProblem& p, int s, std::uint64_t seed, int index, GaitConstraints& cons,
                                bool* feasible) {
  Random rng(seed, static_cast<std::uint64_t>(index));
  const int n_series = 2 * p.order + 1;
  std::vector<double> x(static_cast<std::size_t>(GaitCoefficientCount(s, p.order))),
      best = x, c(static_cast<std::size_t>(cons.size()));
  double best_violation = HUGE_VAL;
  for (int candidate = 0; candidate < kStartCandidates; ++candidate) {
    const double amplitude = rng.Uniform(0.05, 0.4) * p.bound;
    for (int i = 0; i < s; ++i) {
      double* xi = x.data() + static_cast<std::ptrdiff_t>(i) * n_series;
      xi[0] = rng.Uniform(-0.6, 0.6) * p.bound;
      for (int k = 1; k <= p.order; ++k) {
        xi[k] = rng.Uniform(-1, 1) * amplitude / (k * k);
        xi[p.order + k] = rng.Uniform(-1, 1) * amplitude / (k * k);
      }
    }
    for (int shrink = 0; shrink <= kShrinks; ++shrink) {
      cons.Evaluate(x.data(), c.data(), nullptr);
      const double violation = MaxOf(c);
      if (violation <= 0) {
        *feasible = true;
        return x;
      }
      if (violation < best_violation) {
        best_violation = violation;
        best = x;
      }
      for (std::size_t m = 0; m < x.size(); ++m) {
        if (m % static_cast<std::size_t>(n_series) != 0) x[m] *= 0.5;
      }
    }
  }
  *feasible = false;
  return best;
}

// Lawson-Hanson non-negative least squares: min |A l - b| over l >= 0.
Eigen::VectorXd Nnls(const Eigen::MatrixXd& A, const Eigen::VectorXd& b) {
  const Eigen::Index m = A.cols();
  Eigen::VectorXd l = Eigen::VectorXd::Zero(m);
  std::vector<bool> in_p(static_cast<std::size_t>(m), false);
  const double tol = 1e-12 * std::max(1.0, A.cwiseAbs().maxCoeff()) * std::max(1.0, b.cwiseAbs().maxCoeff());
  for (int outer = 0; outer < 3 * m + 3; ++outer) {
    const Eigen::VectorXd w = A.transpose() * (b - A * l);
    Eigen::Index t = -1;
    for (Eigen::Index j = 0; j < m; ++j) {
      if (!in_p[static_cast<std::size_t>(j)] && w(j) > tol && (t < 0 || w(j) > w(t))) t = j;
    }
    if (t < 0) break;
    in_p[static_cast<std::size_t>(t)] = true;
    for (int inner = 0; inner < 3 * m + 3; ++inner) {
      std::vector<Eigen::Index> idx;
      for (Eigen::Index j = 0; j < m; ++j) {
        if (in_p[static_cast<std::size_t>(j)]) idx.push_back(j);
      }
      Eigen::MatrixXd ap(A.rows(), static_cast<Eigen::Index>(idx.size()));
      for (std::size_t k = 0; k < idx.size(); ++k) ap.col(static_cast<Eigen::Index>(k)) = A.col(idx[k]);
      const Eigen::VectorXd zp = ap.completeOrthogonalDecomposition().solve(b);
      Eigen::VectorXd z = Eigen::VectorXd::Zero(m);
      for (std::size_t k = 0; k < idx.size(); ++k) z(idx[k]) = zp(static_cast<Eigen::Index>(k));
      double alpha = 1;
      for (const Eigen::Index j : idx) {
        if (z(j) <= 0) alpha = std::min(alpha, l(j) / (l(j) - z(j)));
      }
      l += alpha * (z - l);
      if (alpha >= 1) break;
      for (const Eigen::Index j : idx) {
        if (l(j) <= 1e-15) {
          l(j) = 0;
          in_p[static_cast<std::size_t>(j)] = false;
        }
      }
    }
  }
  return l;
}

// The coefficient box: |c_i| <= B, |a_ik|, |b_ik| <= 4 B / pi (implied by |r_i| <= B, never active
// at a feasible point; it keeps SLSQP's steps in range).
void Box(const GaitProblem& p, int s, std::vector<double>* lb, std::vector<double>* ub) {
  const int n_series = 2 * p.order + 1;
  lb->resize(static_cast<std::size_t>(s * n_series));
  ub->resize(lb->size());
  for (std::size_t m = 0; m < lb->size(); ++m) {
    const double w = m % static_cast<std::size_t>(n_series) == 0 ? p.bound : 4 * p.bound / std::numbers::pi;
    (*lb)[m] = -w;
    (*ub)[m] = w;
  }
}

// The optimality measure (KktResidual) of the problem SLSQP solves at x: objective e, constraints
// c with Jacobian jac (m x n, row-major), and the box as rows of c <= 0.
double Optimality(const GaitEvaluation& e, std::vector<double> c, std::vector<double> jac, const double* x,
                  const std::vector<double>& lb, const std::vector<double>& ub) {
  const std::size_t n = lb.size();
  for (std::size_t j = 0; j < n; ++j) {
    for (const double sign : {1.0, -1.0}) {
      c.push_back(sign > 0 ? x[j] - ub[j] : lb[j] - x[j]);
      for (std::size_t k = 0; k < n; ++k) jac.push_back(k == j ? sign : 0.0);
    }
  }
  return KktResidual(e.objective, e.d_objective, c, jac);
}

// One start's state, shared with the NLopt callbacks. NLopt asks for the objective and then for
// the constraints at the same point; both are evaluated in the objective's call (the constraints
// first: a point whose path falls far below min_det is rejected without integrating it) and
// cached per point.
struct Start {
  Start(const GaitDesignModel& model, const GaitProblem& problem)
      : evaluator(model, problem),
        constraints(model, problem, kMargin),
        plain(model, problem),
        n(static_cast<std::size_t>(evaluator.num_coefficients())),
        m(static_cast<std::size_t>(constraints.size())),
        reject_above(kReject * problem.min_det + kMargin) {}

  // The largest determinant constraint (with the margin) at the cached point.
  double DetViolation() const {
    return *std::max_element(c.begin() + (constraints.size() - constraints.det_intervals()), c.end());
  }

  GaitEvaluator evaluator;
  GaitConstraints constraints;  // with the margin (what SLSQP solves)
  GaitConstraints plain;        // without (what the result must satisfy)
  std::size_t n, m;
  double reject_above;  // a determinant constraint above this rejects the point (RunStart sets it)
  // The point of the cached values; the objective there (with gradients: SLSQP asks for the
  // gradient at each accepted point right after evaluating its value there) and the constraints
  // (c, and the Jacobian if has_jacobian).
  std::vector<double> at;
  GaitEvaluation value;
  bool rejected = false;
  std::vector<double> c, jacobian;
  bool has_jacobian = false;
  int evaluations = 0;
  int iterates = 0;  // distinct points SLSQP asked the gradient at
  std::vector<double> last_iterate;
  // The last accepted iterate that satisfies the constraints without the margin: the result of a
  // converging SLSQP run (NLopt's own result is its best feasible point by value, which favours
  // early points that use up the feasibility tolerance over later ones closer to optimality).
  std::vector<double> last_feasible;
  std::vector<double> history;
  // The run (RunStart sets them): SLSQP is stopped at the first iterate that satisfies the
  // constraints with an optimality measure below kStopKkt (its last steps would gain nothing).
  nlopt_opt opt = nullptr;
  std::vector<double> lb, ub;
  bool optimal = false;

  bool Cached(const double* x) const { return at.size() == n && std::equal(at.begin(), at.end(), x); }

  void Constraints(const double* x, bool with_jacobian) {
    c.resize(m);
    jacobian.resize(with_jacobian ? m * n : 0);
    constraints.Evaluate(x, c.data(), with_jacobian ? jacobian.data() : nullptr);
    has_jacobian = with_jacobian;
  }

  // Evaluates at x (once per point): the constraints, then, unless the point is rejected, the
  // objective with its gradient.
  void At(const double* x, bool with_jacobian) {
    if (Cached(x)) {
      if (with_jacobian && !has_jacobian) Constraints(x, true);
      return;
    }
    at.assign(x, x + n);
    Constraints(x, with_jacobian);
    rejected = DetViolation() > reject_above;
    if (!rejected) {
      value = evaluator.Evaluate(x, true);
      ++evaluations;
    }
  }
};

double ObjectiveCallback(unsigned n, const double* x, double* grad, void* data) {
  Start& st = *static_cast<Start*>(data);
  st.At(x, grad != nullptr);
  const GaitEvaluation& e = st.value;
  // Rejected, or the path meets the singular set: -inf makes SLSQP's line search shrink its step
  // tenfold (and NLopt skips the constraints there).
  if (st.rejected || !e.ok) {
    if (grad != nullptr) std::fill(grad, grad + n, 0.0);
    return -HUGE_VAL;
  }
  if (grad != nullptr) {
    std::copy(e.d_objective.data(), e.d_objective.data() + n, grad);
    if (st.last_iterate.size() != n || !std::equal(x, x + n, st.last_iterate.begin())) {
      st.last_iterate.assign(x, x + n);
      ++st.iterates;
      st.history.push_back(e.objective);
      if (MaxOf(st.c) <= kMargin) {
        st.last_feasible = st.last_iterate;
        if (Optimality(e, st.c, st.jacobian, x, st.lb, st.ub) <= kStopKkt) {
          st.optimal = true;
          nlopt_force_stop(st.opt);
        }
      }
    }
  }
  return e.objective;
}

void ConstraintCallback(unsigned m, double* result, unsigned n, const double* x, double* grad, void* data) {
  Start& st = *static_cast<Start*>(data);
  st.At(x, grad != nullptr);
  std::copy(st.c.begin(), st.c.end(), result);
  if (grad != nullptr) std::copy(st.jacobian.begin(), st.jacobian.begin() + static_cast<std::ptrdiff_t>(m * n), grad);
}

const char* ResultName(nlopt_result r) {
  switch (r) {
    case NLOPT_SUCCESS: return "success";
    case NLOPT_STOPVAL_REACHED: return "stop value reached";
    case NLOPT_FTOL_REACHED: return "objective tolerance reached";
    case NLOPT_XTOL_REACHED: return "coefficient tolerance reached";
    case NLOPT_MAXEVAL_REACHED: return "evaluation limit reached";
    case NLOPT_MAXTIME_REACHED: return "time limit reached";
    case NLOPT_ROUNDOFF_LIMITED: return "roundoff limited";
    case NLOPT_FORCED_STOP: return "forced stop";
    case NLOPT_OUT_OF_MEMORY: return "out of memory";
    case NLOPT_INVALID_ARGS: return "invalid arguments";
    case NLOPT_FAILURE: break;
    default: break;
  }
  return "failure";
}

// A candidate result x of a start: feasibility (without the margin), objective and the optimality
// measure for the problem SLSQP solved (constraints with the margin, and the box).
GaitStartResult Assess(Start& st, const std::vector<double>& x) {
  GaitStartResult r;
  r.x = x;
  const int n = st.evaluator.num_coefficients(), m = st.constraints.size();
  std::vector<double> c(static_cast<std::size_t>(m)), jac(static_cast<std::size_t>(m) * static_cast<std::size_t>(n));
  const bool defined = st.plain.Evaluate(x.data(), c.data(), nullptr);
  r.max_violation = std::max(0.0, MaxOf(c));
  const GaitEvaluation e = st.evaluator.Evaluate(x.data(), true);
  r.kkt_residual = HUGE_VAL;
  if (!defined || !e.ok) return r;
  r.feasible = r.max_violation == 0;
  r.value = e.objective;
  st.constraints.Evaluate(x.data(), c.data(), jac.data());
  r.kkt_residual = std::max(Optimality(e, std::move(c), std::move(jac), x.data(), st.lb, st.ub), r.max_violation);
  return r;
}

// a is a better result than b: feasible first, then a higher objective, where values within
// kValueTie (relative) count as equal and the smaller optimality measure wins.
bool Better(const GaitStartResult& a, const GaitStartResult& b) {
  if (a.feasible != b.feasible) return a.feasible;
  const double tie = kValueTie * std::max(1.0, std::abs(b.value));
  if (std::abs(a.value - b.value) > tie) return a.value > b.value;
  return a.kkt_residual < b.kkt_residual;
}

GaitStartResult RunStart(const GaitDesignModel& model, const GaitProblem& p, const GaitOptimizationOptions& o,
                         const std::vector<double>& x0) {
  const int s = model.shape_dim;
  Start st(model, p);
  Box(p, s, &st.lb, &st.ub);
  std::vector<double> x = x0;
  for (std::size_t m = 0; m < x.size(); ++m) x[m] = std::clamp(x[m], st.lb[m], st.ub[m]);
  GaitStartResult best = Assess(st, x);  // the box never cuts a feasible start (see Box)
  const bool initial_feasible = best.feasible;
  std::string status = "the start's path meets the singular set";
  nlopt_result result = NLOPT_FAILURE;
  int remaining = o.max_evaluations;
  if (best.kkt_residual < HUGE_VAL) {  // the objective is defined at the start
    // An infeasible start may lie below the rejection level: accept what is no worse.
    st.Constraints(x.data(), false);
    st.reject_above = std::max(st.reject_above, st.DetViolation());
    const std::vector<double> tol(static_cast<std::size_t>(st.constraints.size()), kConstraintTolerance);
    for (int round = 0; round < kRestarts && remaining > 0; ++round) {
      const std::vector<double> before = best.x;
      x = best.x;
      nlopt_opt opt = nlopt_create(NLOPT_LD_SLSQP, static_cast<unsigned>(x.size()));
      nlopt_set_lower_bounds(opt, st.lb.data());
      nlopt_set_upper_bounds(opt, st.ub.data());
      nlopt_set_max_objective(opt, ObjectiveCallback, &st);
      nlopt_add_inequality_mconstraint(opt, static_cast<unsigned>(st.constraints.size()), ConstraintCallback, &st,
                                       tol.data());
      nlopt_set_ftol_rel(opt, o.ftol_rel);
      nlopt_set_xtol_rel(opt, o.xtol_rel);
      nlopt_set_maxeval(opt, remaining);
      double f = 0;
      st.last_feasible.clear();
      st.opt = opt;
      result = nlopt_optimize(opt, x.data(), &f);
      remaining -= nlopt_get_numevals(opt);
      nlopt_destroy(opt);
      st.opt = nullptr;
      status = st.optimal ? "first-order optimal" : ResultName(result);
      for (const std::vector<double>* candidate : {&x, &st.last_feasible}) {
        if (candidate->empty() || *candidate == best.x) continue;
        GaitStartResult r = Assess(st, *candidate);
        if (Better(r, best)) best = std::move(r);
      }
      // Done when first-order optimal, out of evaluations, or where the run did not move (a
      // restart from the same point would repeat it).
      if (best.kkt_residual <= kGaitKktTolerance || result == NLOPT_MAXEVAL_REACHED || best.x == before) break;
    }
  }
  GaitStartResult out = std::move(best);
  out.initial = x0;
  out.initial_feasible = initial_feasible;
  out.status = status;
  out.converged = out.feasible && out.kkt_residual <= kGaitKktTolerance;
  out.iterations = std::max(0, st.iterates - 1);
  out.evaluations = st.evaluations;
  out.solver_evaluations = o.max_evaluations - remaining;
  out.history = std::move(st.history);
  return out;
}

void Validate(const GaitDesignModel& model, const GaitProblem& p, const GaitOptimizationOptions& o) {
  const auto fail = [](const std::string& why) { throw std::invalid_argument("OptimizeGait: " + why); };
  if (model.shape_dim < 2) fail("the model needs at least two shape variables");
  if (const std::string q = MissingQuantity(model, p); !q.empty()) fail("the model has no " + q);
  if (p.order < 1) fail("order must be at least 1");
  if (!(p.bound > 0) || !std::isfinite(p.bound)) fail("bound must be positive");
  if (!(p.min_det > 0 && p.min_det < 1)) fail("min_det must be in (0, 1)");
  if (p.steps < 1) fail("steps must be at least 1");
  if (p.direction < 0 || p.direction > 2 || std::abs(p.sign) != 1) fail("bad direction");
  if (o.starts < 1 || o.max_evaluations < 1) fail("starts and max_evaluations must be at least 1");
  const std::size_t n = static_cast<std::size_t>(GaitCoefficientCount(model.shape_dim, p.order));
  const auto check = [&](const std::vector<double>& x) {
    if (x.size() != n || !std::all_of(x.begin(), x.end(), [](double v) { return std::isfinite(v); })) {
      fail("a start has the wrong size or a coefficient that is not finite");
    }
  };
  if (o.initial) check(*o.initial);
  for (const auto& w : o.warm_starts) check(w);
}

}  // namespace

double KktResidual(double f, const Eigen::VectorXd& grad, const std::vector<double>& c,
                   const std::vector<double>& jacobian) {
  const Eigen::Index n = grad.size();
  std::vector<std::size_t> active;
  for (std::size_t i = 0; i < c.size(); ++i) {
    if (c[i] >= kActive) active.push_back(i);
  }
  Eigen::MatrixXd a(n, static_cast<Eigen::Index>(active.size()));
  for (std::size_t k = 0; k < active.size(); ++k) {
    for (Eigen::Index j = 0; j < n; ++j) {
      const std::size_t at = active[k] * static_cast<std::size_t>(n) + static_cast<std::size_t>(j);
      a(j, static_cast<Eigen::Index>(k)) = jacobian[at];
    }
  }
  const Eigen::VectorXd residual = active.empty() ? grad : Eigen::VectorXd(grad - a * Nnls(a, grad));
  const double scale = std::max({grad.cwiseAbs().maxCoeff(), std::abs(f), std::numeric_limits<double>::min()});
  const double violation = std::max(0.0, MaxOf(c));
  return std::max(residual.cwiseAbs().maxCoeff() / scale, violation);
}

GaitOptimizationResult OptimizeGait(const GaitDesignModel& model, const GaitProblem& p,
                                    const GaitOptimizationOptions& o) {
  Validate(model, p, o);
  const auto begin = std::chrono::steady_clock::now();
  const int s = model.shape_dim;
  // The starts: the initial gait, the warm starts that are feasible, then random ones.
  std::vector<std::vector<double>> starts;
  std::vector<bool> random_feasible;
  if (o.initial) starts.push_back(*o.initial);
  {
    GaitConstraints cons(model, p);
    std::vector<double> c(static_cast<std::size_t>(cons.size()));
    for (const auto& w : o.warm_starts) {
      if (static_cast<int>(starts.size()) < o.starts && cons.Evaluate(w.data(), c.data(), nullptr) && MaxOf(c) <= 0) {
        starts.push_back(w);
      }
    }
    for (int k = static_cast<int>(starts.size()); k < o.starts; ++k) {
      bool feasible = false;
      starts.push_back(RandomStart(p, s, o.seed, k, cons, &feasible));
      random_feasible.push_back(feasible);
    }
  }
  GaitOptimizationResult out;
  out.starts.resize(starts.size());
  std::vector<std::string> errors(starts.size());
  const bool parallel = o.parallel && model.thread_safe;
  const int count = static_cast<int>(starts.size());
#pragma omp parallel for schedule(dynamic, 1) if (parallel)
  for (int k = 0; k < count; ++k) {
    try {
      out.starts[static_cast<std::size_t>(k)] = RunStart(model, p, o, starts[static_cast<std::size_t>(k)]);
    } catch (const std::exception& e) {  // nothing may leave an OpenMP region
      errors[static_cast<std::size_t>(k)] = e.what();
    }
  }
  for (const std::string& e : errors) {
    if (!e.empty()) throw std::runtime_error("OptimizeGait: " + e);
  }
  for (int k = 0; k < count; ++k) {
    const GaitStartResult& r = out.starts[static_cast<std::size_t>(k)];
    out.evaluations += r.evaluations;
    out.solver_evaluations += r.solver_evaluations;
    if (r.feasible && (out.best < 0 || Better(r, out.starts[static_cast<std::size_t>(out.best)]))) out.best = k;
  }
  out.found = out.best >= 0;
  if (out.found) {
    const std::vector<double>& x = out.starts[static_cast<std::size_t>(out.best)].x;
    GaitEvaluator evaluator(model, p);
    out.optimum = evaluator.Evaluate(x.data(), true);
    GaitConstraints cons(model, p);
    out.min_normalized_determinant = cons.MinNormalizedDeterminant(x.data(), kReportIntervals);
    out.max_abs_shape = cons.MaxAbsShape(x.data());
  } else {
    const bool any_random_feasible =
        std::find(random_feasible.begin(), random_feasible.end(), true) != random_feasible.end();
    out.failure = "none of the " + std::to_string(count) + " starts reached a gait that satisfies the constraints";
    if (!random_feasible.empty() && !any_random_feasible) {
      out.failure += "; no random gait (" + std::to_string(kStartCandidates) +
                     " candidates per start) kept |r_i| <= bound and the normalized determinant above min_det";
    }
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  return out;
}

}  // namespace locogen::runtime
