// Kinematic simulation of a principally kinematic system along a gait r(t):
// the reconstruction equation gdot = g xi, xi = K(r) rdot, integrated on SE(2) with the
// Runge-Kutta-Munthe-Kaas method of order 4 and the exact SE(2) exponential (so g stays on the
// group exactly), and the first-order (Stokes) prediction of the net displacement from the height
// functions.
//
// Singular crossings. Where the path meets the singular set with a shape velocity in the
// removable direction (numerator and determinant of K rdot vanish together, e.g. every circle
// about the paper snake's straight shape crosses alpha1 = alpha2 that way), xi(t) has a limit and
// the run integrates through: evaluations with |det| below 1e-7 of the largest |det| seen use the
// limit, estimated from samples at t +- d, t +- 2d (d = 1e-3 of a step, Richardson, O(d^4)). If
// the samples on the two sides disagree (a pole), the run stops with a SingularEvent naming t
// and r. A sign change of the determinant inside a step is located by bisection and checked the
// same way.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "locogen/runtime/gait.h"
#include "locogen/runtime/model.h"
#include "locogen/runtime/status.h"

namespace locogen::runtime {

/// What the simulator needs from a model (double precision). Every callback returns kSingular
/// (and writes `det`) where the quantity is not defined.
struct KinematicModel {
  int shape_dim = 0;
  /// K(r), 3 x s row-major; det = the constraint determinant.
  std::function<Status(const double* r, double* K, double* det)> body_velocity_matrix;
  /// Height functions, one row [Hx, Hy, Htheta] per pair i < j (row-major, s(s-1)/2 x 3).
  std::function<Status(const double* r, double* H)> height_function;
  /// Centre of mass in the body frame (2 values).
  std::function<Status(const double* r, double* c)> center_of_mass;
};

/// The callbacks of a built-in or generated model's registry entry.
KinematicModel FromRegistry(const ModelInfo& model, const std::vector<double>& params);

struct SimulationOptions {
  int periods = 1;
  int steps_per_period = 1000;
  double period = kGaitPeriod;
  bool record = false;  ///< keep the trajectory (one sample per step)
};

struct TrajectorySample {
  double t;
  Eigen::Vector3d g;       ///< (x, y, theta) of the body frame, world = initial body frame
  std::vector<double> r;
  Eigen::Vector3d xi;      ///< body velocity
};

/// Where a gait meets the singular set.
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
  std::string message;
};

struct SimulationResult {
  Eigen::Vector3d net_displacement_body = Eigen::Vector3d::Zero();   ///< g(0)^{-1} g(T)
  Eigen::Vector3d net_displacement_world = Eigen::Vector3d::Zero();  ///< g(T) - g(0)
  Eigen::Vector2d com_displacement = Eigen::Vector2d::Zero();        ///< world (= initial body) frame
  double path_length = 0;  ///< of the body-frame origin in the plane
  double min_abs_determinant = 0;
  /// Crossings of the singular set in the removable direction (integrated through).
  int removable_crossings = 0;
  /// Stage evaluations on or next to the singular set replaced by the limit along the path.
  int regularised_evaluations = 0;
  int periods = 0;
  int steps = 0;           ///< steps per period
  std::vector<TrajectorySample> trajectory;
  std::optional<SingularEvent> singular;  ///< set if the run stopped at the singular set
};

/// Integrates from g = identity at t = 0 to t = periods * period. Non-finite gait values and body
/// velocities stop the run with a SingularEvent (non_finite set) whose message says so. Throws
/// std::invalid_argument unless periods >= 1 and steps_per_period >= 1.
SimulationResult SimulateKinematic(const KinematicModel& model, const Gait& gait,
                                   const SimulationOptions& options);

/// First-order prediction of the body-frame net displacement over one period, by Stokes:
///   sum_{i<j} integral of H_ij over the cone spanned from the gait's mean shape to the curve,
/// with `radial` Gauss-Legendre points and `samples` points in t. Exact to first order in the
/// enclosed area (agrees with the simulation up to higher-order terms for small gaits).
/// Returns nullopt if the cone meets the singular set (the constraint determinant changes sign
/// between the apex and a quadrature node or the curve): the prediction does not apply there.
std::optional<Eigen::Vector3d> StokesPrediction(const KinematicModel& model, const Gait& gait,
                                                int samples = 512, double period = kGaitPeriod);

// ---- torque-driven simulation ---------------------------------------------------------------

/// What the dynamic simulator needs (double precision).
struct DynamicModel {
  int shape_dim = 0;
  /// rddot = forward dynamics(r, rdot, tau); det = the constraint determinant.
  std::function<Status(const double* r, const double* rdot, const double* tau, double* rddot, double* det)>
      forward_dynamics;
  /// xi = K(r) rdot.
  std::function<Status(const double* r, const double* rdot, double* xi)> body_velocity;
  /// T = 1/2 rdot^T Mt(r) rdot.
  std::function<Status(const double* r, const double* rdot, double* T)> kinetic_energy;
  std::function<Status(const double* r, double* c)> center_of_mass;
};

/// The callbacks of a registry entry; forward_dynamics is empty if the model has no dynamics.
DynamicModel DynamicFromRegistry(const ModelInfo& model, const std::vector<double>& params);

/// Joint torques as functions of time (e.g. an ExpressionGait over the names tau1, tau2, ...),
/// or as a feedback law of the state.
using TorqueLaw = std::function<void(double t, const double* r, const double* rdot, double* tau)>;

struct DynamicOptions {
  double duration = 1;
  int steps = 1000;  ///< classical RK4 on (r, rdot, work) with RKMK4 for g, fixed step
  std::vector<double> initial_shape, initial_shape_velocity;
  bool record = false;
};

struct DynamicResult : SimulationResult {
  double energy_initial = 0;
  double energy_final = 0;
  double work = 0;  ///< integral of tau . rdot dt
  std::vector<double> final_shape, final_shape_velocity;
};

/// Integrates the reduced base dynamics and the reconstruction equation together from g =
/// identity. Stops with a SingularEvent if a state meets the singular set, or (non_finite set)
/// if the torque law returns non-finite values or the state stops being finite. Throws
/// std::invalid_argument unless steps >= 1, the duration is finite and positive and the initial
/// state has shape_dim finite values.
DynamicResult SimulateDynamic(const DynamicModel& model, const TorqueLaw& torque, const DynamicOptions& options);

/// One row "t,x,y,theta,r...,xi_x,xi_y,xi_theta" per sample, with a header line.
std::string TrajectoryCsv(const SimulationResult& result, const std::vector<std::string>& shape_names);

}  // namespace locogen::runtime
