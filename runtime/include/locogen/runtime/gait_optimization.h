// Gait design for principally kinematic systems (docs/gait-optimization.md): the Fourier gait
// that maximises a component of the net displacement, or that component per unit cost, subject to
// shape bounds and a minimum normalised constraint determinant along the whole path.
//
//   r_i(t) = c_i + sum_{k=1..N} (a_ik cos kt + b_ik sin kt),  t in [0, 2 pi)
//   net displacement g(2 pi) from g(0) = identity by the RKMK4 reconstruction of SimulateKinematic
//   cost  L = integral sqrt(rdot^T G(r) rdot) dt,  G = Mt (mass metric) or I
//   objective  g_d(2 pi) (displacement) or g_d(2 pi) / L (efficiency), d = x, y or theta, signed
//   constraints  |r_i(t)| <= B and normalized-determinant(r(t)) >= d_min for every t
//
// The objective's gradient with respect to every coefficient is exact for the discrete map: the
// forward sensitivities of the RKMK4 steps (stages, the truncated dexp^{-1}, the exact exponential
// and the composition), with dK/dr and dMt/dr from the generated Jacobian kernels. The optimizer is
// NLopt's SLSQP, from several deterministic starts run in parallel (OpenMP).
//
// Coefficient vector layout (GaitCoefficients): per shape variable i, 2N + 1 entries
//   x[i (2N+1)] = c_i,  x[i (2N+1) + k] = a_ik,  x[i (2N+1) + N + k] = b_ik  (k = 1..N).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "locogen/runtime/gait.h"
#include "locogen/runtime/simulate.h"

namespace locogen::runtime {

/// The quantities gait design needs, at fixed parameters (a QuantitySource's entries of the same
/// names). mass_matrix and its Jacobian are needed only for the mass metric.
struct GaitDesignModel {
  int shape_dim = 0;
  BoundQuantity body_velocity_matrix;             ///< K (3 x s)
  BoundQuantity body_velocity_matrix_jacobian;    ///< dK_aj/dr_i at row 3 i + a, column j ((3 s) x s)
  BoundQuantity mass_matrix;                      ///< Mt (s x s)
  BoundQuantity mass_matrix_jacobian;             ///< dMt_ab/dr_i at row s i + a, column b ((s s) x s)
  BoundQuantity normalized_determinant;           ///< 1 x 1
  BoundQuantity normalized_determinant_gradient;  ///< 1 x s
  /// False if the callbacks must not run on several threads at once (an in-process derivation
  /// evaluated in CLN); the starts then run one after another.
  bool thread_safe = true;
};

/// The entries of `source` by name; absent quantities give empty callbacks (see MissingQuantity).
GaitDesignModel GaitDesignFromSource(const QuantitySource& source, bool thread_safe);

enum class GaitObjective : std::uint8_t { kDisplacement, kEfficiency };
enum class GaitMetric : std::uint8_t { kMass, kIdentity };

struct GaitProblem {
  GaitObjective objective = GaitObjective::kEfficiency;
  int direction = 0;  ///< component of g(2 pi): 0 x, 1 y, 2 theta
  double sign = 1;    ///< +1 or -1 (--direction -x)
  GaitMetric metric = GaitMetric::kMass;
  int order = 2;       ///< N, harmonics per shape variable
  double bound = 2.5;  ///< B [rad]
  double min_det = 0.05;
  int steps = 1000;  ///< RKMK4 steps per period (as SimulationOptions::steps_per_period)
};

/// The name of a quantity `model` lacks for `problem` ("" if it has them all).
std::string MissingQuantity(const GaitDesignModel& model, const GaitProblem& problem);

/// Number of coefficients: shape_dim (2 order + 1).
int GaitCoefficientCount(int shape_dim, int order);
/// The coefficient vector of a Fourier gait (truncated or zero-padded to `order` harmonics).
std::vector<double> GaitCoefficients(const FourierGait& gait, int order);
/// The Fourier gait of a coefficient vector.
FourierGait GaitFromCoefficients(const std::vector<double>& x, int order, const std::vector<std::string>& names);
/// The orthogonal projection of any gait on the series of `order` harmonics (its truncated Fourier
/// series, from `samples` equally spaced samples of one period; exact for a Fourier gait of at most
/// samples / 2 - 1 harmonics). Non-finite samples give non-finite coefficients.
std::vector<double> ProjectGait(const Gait& gait, int order, int samples = 1024);

/// Values of one evaluation of the reconstruction (and their gradients, n = coefficient count).
struct GaitEvaluation {
  bool ok = false;  ///< false: the path meets the singular set or a value is not finite
  Eigen::Vector3d displacement = Eigen::Vector3d::Zero();  ///< g(2 pi) = (x, y, theta)
  double cost = 0;
  double objective = 0;                                     ///< signed component (displacement) or component / cost
  Eigen::Matrix<double, 3, Eigen::Dynamic> d_displacement;  ///< 3 x n (if gradients were asked)
  Eigen::VectorXd d_cost, d_objective;                      ///< n
};

/// The objective by the discrete reconstruction: RKMK4 exactly as SimulateKinematic takes its
/// steps (stages at t, t + h/2, t + h; xi = K(r) rdot), the cost by the trapezoidal rule (spectral
/// for a smooth periodic integrand) on the same 2 steps nodes, t_j = j h / 2. Not thread-safe
/// (buffers); one per thread.
class GaitEvaluator {
 public:
  GaitEvaluator(const GaitDesignModel& model, const GaitProblem& problem);
  ~GaitEvaluator();
  GaitEvaluator(const GaitEvaluator&) = delete;
  GaitEvaluator& operator=(const GaitEvaluator&) = delete;

  int num_coefficients() const noexcept;
  /// Evaluates at coefficients `x`; with `gradients` also the exact derivatives.
  GaitEvaluation Evaluate(const double* x, bool gradients);

 private:
  struct Impl;
  Impl* impl_;
};

/// The path constraints c(x) <= 0 (GaitProblem's bound and min_det), each the extremum of its
/// function over one interval of a uniform partition of [0, 2 pi): per shape variable max r_i - B
/// and -B - min r_i over each of bound_intervals intervals (the extremum located exactly: the root
/// of the time derivative between the interval's ends), then d_min - min normalized-determinant(r(t))
/// over each of det_intervals intervals. The normalised determinant is only piecewise smooth (flat
/// at 1 where the terms of a factor share their sign), so each of its intervals is sampled at 9
/// points and refined where it is steep; a sign change of the constraint determinant between
/// samples counts as a crossing of the singular set (f = 0 there). Each constraint has the gradient
/// of its function at the extremum (Danskin). See docs/gait-optimization.md. Not thread-safe.
class GaitConstraints {
 public:
  /// `margin` is added to every constraint (c + margin <= 0: a strictly feasible result).
  GaitConstraints(const GaitDesignModel& model, const GaitProblem& problem, double margin = 0);
  ~GaitConstraints();
  GaitConstraints(const GaitConstraints&) = delete;
  GaitConstraints& operator=(const GaitConstraints&) = delete;

  int size() const noexcept;
  int bound_intervals() const noexcept;
  int det_intervals() const noexcept;
  /// c (size() values) and, if `jacobian` is not null, dc/dx (size() x n, row-major). False if
  /// the normalised determinant could not be evaluated (c is then filled with +1).
  bool Evaluate(const double* x, double* c, double* jacobian);
  /// The smallest normalised determinant along the path (refined on `intervals` intervals).
  double MinNormalizedDeterminant(const double* x, int intervals);
  /// max_i max_t |r_i(t)|, exact (refined extrema of the trigonometric polynomial).
  double MaxAbsShape(const double* x);

 private:
  struct Impl;
  Impl* impl_;
};

// ---- the optimizer ------------------------------------------------------------------------------

struct GaitOptimizationOptions {
  int starts = 8;
  std::uint64_t seed = 0;
  /// Optional first start (a coefficient vector of the problem's order); the others are random.
  std::optional<std::vector<double>> initial;
  /// Extra starts tried before the random ones (a sweep's previous optimum); used if feasible.
  std::vector<std::vector<double>> warm_starts;
  /// NLopt's evaluations per start (maxeval, over the restarts): the run's work bound.
  int max_evaluations = 1000;
  /// Stop when an iteration changes the objective by less than this (relative) or every
  /// coefficient by less than xtol_rel (relative).
  double ftol_rel = 1e-13;
  double xtol_rel = 1e-11;
  /// Run the starts in parallel (OpenMP), if the model is thread-safe.
  bool parallel = true;
};

/// First-order optimality below this counts as converged (kkt_residual).
inline constexpr double kGaitKktTolerance = 1e-6;

struct GaitStartResult {
  std::vector<double> initial, x;
  bool initial_feasible = false;
  bool feasible = false;
  bool converged = false;  ///< feasible, and kkt_residual at most kGaitKktTolerance
  double value = 0;        ///< the objective at x (meaningful when feasible)
  double kkt_residual = 0;
  double max_violation = 0;  ///< max(0, max c(x)) without margin
  int iterations = 0;        ///< SLSQP iterations (over its restarts)
  int evaluations = 0;       ///< objective evaluations with gradient (points rejected before are not counted)
  int solver_evaluations = 0;  ///< NLopt's evaluations over the restarts: what max_evaluations bounds
  /// Why the start stopped: "first-order optimal" (kkt_residual below kGaitKktTolerance / 10 at an
  /// iterate), NLopt's stop reason in words, or "the start's path meets the singular set".
  std::string status;
  std::vector<double> history;  ///< objective at the start and after every iteration
};

struct GaitOptimizationResult {
  bool found = false;  ///< some start ended feasible
  int best = -1;       ///< index into starts of the optimum
  std::vector<GaitStartResult> starts;
  GaitEvaluation optimum;  ///< at starts[best].x, with gradients
  double min_normalized_determinant = 0;
  double max_abs_shape = 0;
  long long evaluations = 0;         ///< objective evaluations over every start
  long long solver_evaluations = 0;  ///< NLopt's evaluations over every start (each at most max_evaluations)
  double seconds = 0;
  /// Why no feasible gait was found (when !found).
  std::string failure;
};

/// Runs the multi-start optimisation: SLSQP from every start (a point whose path falls below
/// min_det / 2 is rejected: the objective returns -inf), each start's result the better of NLopt's
/// and SLSQP's last feasible iterate, the optimum the best start's (values within 1e-8 relative
/// are ties, decided by the smaller kkt_residual). Throws std::invalid_argument for a bad problem (order < 1,
/// shape_dim < 2, bound or min_det out of range, a missing quantity, an initial vector of the wrong
/// size or not finite).
GaitOptimizationResult OptimizeGait(const GaitDesignModel& model, const GaitProblem& problem,
                                    const GaitOptimizationOptions& options);

/// The first-order optimality measure at x: with the nearly active constraints A (c_i >= -1e-7)
/// and multipliers lambda >= 0 from non-negative least squares on grad f = J_A^T lambda,
///   max( |grad f - J_A^T lambda|_inf / max(|grad f|_inf, |f|), max(0, max_i c_i) ).
double KktResidual(double f, const Eigen::VectorXd& grad, const std::vector<double>& c,
                   const std::vector<double>& jacobian);

}  // namespace locogen::runtime
