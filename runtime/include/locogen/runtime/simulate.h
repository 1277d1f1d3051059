// Simulation of a wheeled chain on SE(2) x shape (docs/dynamics.md, "Simulation").
//
// Gait-driven (SimulateKinematic): the shape follows a prescribed r(t) and the body moves by the
// reconstruction equation gdot = g xi, integrated on SE(2) with the Runge-Kutta-Munthe-Kaas
// method of order 4 and the exact SE(2) exponential (so g stays on the group exactly). For a
// principally kinematic system xi = K(r) rdot; for a system with momentum (m = 3 - k > 0 of its
// group motions free of wheel constraints) xi = K(r) rdot + Gamma(r) p, and the momentum p is
// integrated with the same RK4 stages from the momentum equation pdot(r, rdot, p)
// (docs/mixed-systems.md). The first-order (Stokes) prediction of the net displacement comes from
// the height functions.
//
// Singular crossings (principally kinematic systems). Where the path meets the singular set with
// a shape velocity in the removable direction (numerator and determinant of K rdot vanish
// together, e.g. every circle about the paper snake's straight shape crosses alpha1 = alpha2 that
// way), xi(t) has a limit and the run integrates through: evaluations with |det| below 1e-7 of the
// largest |det| seen use the limit, estimated from samples at t +- d, t +- 2d (d = 1e-3 of a step,
// Richardson, O(d^4)). If the samples on the two sides disagree (a pole), the run stops with a
// SingularEvent naming t and r. A sign change of the determinant inside a step is located by
// bisection and checked the same way. A system with momentum stops where the reconstruction is
// singular.
//
// Torque-driven (SimulateDynamic): the reduced dynamics, the momentum equation and the
// reconstruction equation together, state (g, r, rdot, p), by Boost.Odeint's error-controlled
// Dormand-Prince 5(4) method, with g kept on the group (the Lie-algebra increment is integrated
// and folded into g after every step). A system without shape variables integrates (g, p).
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "locogen/runtime/gait.h"
#include "locogen/runtime/model.h"
#include "locogen/runtime/status.h"

namespace locogen::runtime {

// ---- model callbacks (double precision) ----------------------------------------------------------

/// One quantity of a model at fixed parameters: evaluates into `out` (rows*cols values,
/// row-major) at `args` (whose `params` are ignored: they are bound), and writes the constraint
/// determinant to `det`.
using BoundQuantity = std::function<Status(const EvalArgs& args, double* out, double* det)>;

/// A model's quantities by name at fixed parameters: the registry's compiled kernels
/// (RegistrySource) or any other evaluator of the same quantities (the CLI's in-process
/// derivation of a spec). The simulators' callbacks are built from it.
struct QuantitySource {
  int shape_dim = 0;
  /// m, the columns of `momentum-basis` (0 for a principally kinematic system).
  int momentum_dim = 0;
  /// The quantity called `name`; an empty function if the model has none.
  std::function<BoundQuantity(std::string_view name)> find;
};

/// The quantities of a built-in or generated model's registry entry at `params`.
QuantitySource RegistrySource(const ModelInfo& model, const std::vector<double>& params);

/// What both simulators need. Every callback returns kSingular where its quantity is not
/// defined; `p` has momentum_dim values (null when momentum_dim = 0).
struct MotionCallbacks {
  int shape_dim = 0;
  int momentum_dim = 0;
  /// xi = K(r) rdot + Gamma(r) p; det = the constraint determinant.
  std::function<Status(const double* r, const double* rdot, const double* p, double* xi, double* det)> body_velocity;
  /// pdot from the momentum equation (empty when momentum_dim = 0).
  std::function<Status(const double* r, const double* rdot, const double* p, double* pdot)> momentum_equation;
  /// The momentum of a body velocity: p = E(r)^T (M_xixi xi + M_xir rdot) (momentum_dim values),
  /// and the wheel constraints' residual omega_xi xi + omega_r rdot (3 - momentum_dim values, zero
  /// if xi is admissible) with its scale |omega_xi,w| |xi| + |omega_r,w| |rdot| (Euclidean norms of
  /// the row's parts and of the velocities), for a relative test. Empty when momentum_dim = 0.
  std::function<Status(const double* r, const double* rdot, const double* xi, double* p, double* residual,
                       double* residual_scale)>
      momentum_of_body_velocity;
  /// Centre of mass in the body frame (2 values).
  std::function<Status(const double* r, double* c)> center_of_mass;
};

/// What the gait-driven simulator needs.
struct KinematicModel : MotionCallbacks {
  /// K(r), 3 x s row-major; det = the constraint determinant (the p = 0 part for systems with
  /// momentum).
  std::function<Status(const double* r, double* K, double* det)> body_velocity_matrix;
  /// Height functions, one row [Hx, Hy, Htheta] per pair i < j (row-major, s(s-1)/2 x 3).
  std::function<Status(const double* r, double* H)> height_function;
};

/// The callbacks of a model's quantities; height_function is empty if the model has none.
KinematicModel KinematicFromSource(const QuantitySource& source);
/// KinematicFromSource(RegistrySource(model, params)).
KinematicModel FromRegistry(const ModelInfo& model, const std::vector<double>& params);

// ---- gait-driven simulation ---------------------------------------------------------------------

struct SimulationOptions {
  int periods = 1;
  int steps_per_period = 1000;
  double period = kGaitPeriod;
  bool record = false;  ///< keep the trajectory (one sample per step)
  /// p(0) (momentum_dim values; empty: 0, from rest).
  std::vector<double> initial_momentum;
  /// Also integrate at about half the steps (twice for one step per period) and estimate the
  /// error of the net displacement from the difference (RKMK4 is of order 4); sets
  /// SimulationResult::estimated_error and, above kAccuracyTarget, accuracy_warning.
  bool estimate_error = false;
};

/// The relative accuracy a gait run's net displacement is checked against (estimate_error).
inline constexpr double kAccuracyTarget = 1e-8;

struct TrajectorySample {
  double t;
  Eigen::Vector3d g;  ///< (x, y, theta) of the body frame, world = initial body frame
  std::vector<double> r;
  Eigen::Vector3d xi;     ///< body velocity
  std::vector<double> p;  ///< momentum (empty without momentum)
};

/// Where a run stops early.
struct SingularEvent {
  double t = 0;
  std::vector<double> r;
  /// True if the body velocity stays bounded approaching t (the numerator vanishes with the
  /// determinant: a removable singularity along this path).
  bool removable = false;
  /// True if the run stopped not at the singular set but because a value is not finite: the
  /// gait or torque law is undefined there, or the state or body velocity overflowed (huge
  /// parameters, gaits or torques; a diverging integration).
  bool non_finite = false;
  /// True if the run stopped at its work bound (DynamicOptions::max_evaluations) or because the
  /// step size fell to the rounding level: stiff or blowing-up input.
  bool work_bound = false;
  std::string message;
};

struct SimulationResult {
  Eigen::Vector3d net_displacement_body = Eigen::Vector3d::Zero();   ///< g(0)^{-1} g(T)
  Eigen::Vector3d net_displacement_world = Eigen::Vector3d::Zero();  ///< g(T) - g(0)
  Eigen::Vector2d com_displacement = Eigen::Vector2d::Zero();        ///< world (= initial body) frame
  double path_length = 0;                                            ///< of the body-frame origin in the plane
  double min_abs_determinant = 0;
  /// Crossings of the singular set in the removable direction (integrated through).
  int removable_crossings = 0;
  /// Stage evaluations on or next to the singular set replaced by the limit along the path.
  int regularised_evaluations = 0;
  int periods = 0;
  int steps = 0;  ///< steps per period (gait); output samples (torque-driven)
  std::vector<TrajectorySample> trajectory;
  std::optional<SingularEvent> singular;  ///< set if the run stopped early
  /// xi and p at the end (p empty without momentum).
  Eigen::Vector3d body_velocity_final = Eigen::Vector3d::Zero();
  std::vector<double> momentum_final;
  /// estimate_error: |g_N - g_M| / |1 - (N/M)^4| (N, M the two step counts) relative to the
  /// larger of |net displacement| and the path length; nullopt if not estimated (or the second
  /// run stopped).
  std::optional<double> estimated_error;
  /// Non-empty if estimated_error exceeds kAccuracyTarget: says so and how many steps suffice.
  std::string accuracy_warning;
};

/// Integrates from g = identity (and p = initial_momentum) at t = 0 to t = periods * period.
/// Non-finite gait values and body velocities stop the run with a SingularEvent (non_finite set)
/// whose message says so. Throws std::invalid_argument unless periods >= 1, steps_per_period >= 1
/// and initial_momentum is empty or has momentum_dim finite values.
SimulationResult SimulateKinematic(const KinematicModel& model, const Gait& gait, const SimulationOptions& options);

/// First-order prediction of the body-frame net displacement over one period, by Stokes:
///   sum_{i<j} integral of H_ij over the cone spanned from the gait's mean shape to the curve,
/// with `radial` Gauss-Legendre points and `samples` points in t. Exact to first order in the
/// enclosed area (agrees with the simulation up to higher-order terms for small gaits).
/// Returns nullopt if the cone meets the singular set (the constraint determinant changes sign
/// between the apex and a quadrature node or the curve), or for a system with momentum (the
/// momentum a gait builds up moves the body at the same order).
std::optional<Eigen::Vector3d> StokesPrediction(const KinematicModel& model, const Gait& gait, int samples = 512,
                                                double period = kGaitPeriod);

// ---- torque-driven simulation ---------------------------------------------------------------

/// What the torque-driven simulator needs.
struct DynamicModel : MotionCallbacks {
  /// rddot = forward dynamics(r, rdot, p, tau); det = the constraint determinant. Empty if the
  /// model has no dynamics (and always for shape_dim = 0, which needs none).
  std::function<Status(const double* r, const double* rdot, const double* p, const double* tau, double* rddot,
                       double* det)>
      forward_dynamics;
  /// T = 1/2 v^T M(r) v, v = (xi, rdot).
  std::function<Status(const double* r, const double* rdot, const double* p, double* T)> kinetic_energy;
};

/// The callbacks of a model's quantities. forward_dynamics (shape_dim > 0) and kinetic_energy
/// are empty if the model has no dynamics.
DynamicModel DynamicFromSource(const QuantitySource& source);
/// DynamicFromSource(RegistrySource(model, params)).
DynamicModel DynamicFromRegistry(const ModelInfo& model, const std::vector<double>& params);

/// Joint torques as functions of time (e.g. an ExpressionGait over the names tau1, tau2, ...),
/// or as a feedback law of the state.
using TorqueLaw = std::function<void(double t, const double* r, const double* rdot, double* tau)>;

/// The default work bound of a torque-driven run: right-hand-side evaluations.
inline constexpr long long kDefaultMaxEvaluations = 2000000;

struct DynamicOptions {
  double duration = 1;
  /// Output intervals: the trajectory has one sample at t = k duration / steps (k = 0..steps),
  /// and no integration step crosses a sample time, so duration / steps is also the largest step.
  int steps = 1000;
  std::vector<double> initial_shape, initial_shape_velocity;
  /// p(0) (momentum_dim values; empty: 0).
  std::vector<double> initial_momentum;
  bool record = false;
  /// Local error per step: |err_i| <= absolute_tolerance + relative_tolerance (|z_i| + h |z_i'|)
  /// for every state component z_i = (r, rdot, p, work, the step's group increment).
  double relative_tolerance = 1e-12;
  double absolute_tolerance = 1e-15;
  /// Work bound: the run stops (SingularEvent::work_bound) before exceeding this many
  /// right-hand-side evaluations.
  long long max_evaluations = kDefaultMaxEvaluations;
};

struct DynamicResult : SimulationResult {
  double energy_initial = 0;
  double energy_final = 0;
  double work = 0;  ///< integral of tau . rdot dt
  std::vector<double> final_shape, final_shape_velocity;
  long long steps_taken = 0;  ///< accepted integration steps
  long long evaluations = 0;  ///< right-hand-side evaluations (accepted, rejected and failed steps)
  /// The largest local error estimate of an accepted step relative to the state:
  /// relative_tolerance x max_i |err_i| / (absolute_tolerance + relative_tolerance (|z_i| + h |z_i'|)).
  double max_error_estimate = 0;
};

/// Integrates the reduced dynamics, the momentum equation and the reconstruction equation
/// together from g = identity. Stops with a SingularEvent if a state meets the singular set, or
/// (non_finite set) if the torque law returns non-finite values or the state stops being finite,
/// or (work_bound set) at max_evaluations or when the step size falls to the rounding level of t.
/// Throws std::invalid_argument unless steps >= 1, the duration is finite and positive, the
/// initial state has shape_dim (and momentum_dim, or none) finite values, and the model has
/// dynamics.
DynamicResult SimulateDynamic(const DynamicModel& model, const TorqueLaw& torque, const DynamicOptions& options);

/// One row "t,x,y,theta,r...,xi_x,xi_y,xi_theta" per sample, with a header line; for a run with
/// momentum the columns p1..pm follow.
std::string TrajectoryCsv(const SimulationResult& result, const std::vector<std::string>& shape_names);

}  // namespace locogen::runtime
