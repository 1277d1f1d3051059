// Shared fixtures of the stage tests (tests/generator/<stage>_test.cpp): a derivation run stage by
// stage, numeric values of ring elements and of the IR at random states, and the independent
// numerics the stages are checked against (planar forward kinematics from the spec in doubles,
// central differences).
#pragma once

#include <memory>
#include <random>
#include <string>
#include <vector>

#include <ginac/ginac.h>
#include <gtest/gtest.h>

#include "locogen/brackets/brackets.h"
#include "locogen/connection/connection.h"
#include "locogen/constraints/constraints.h"
#include "locogen/inertia/inertia.h"
#include "locogen/kinematics/kinematics.h"
#include "locogen/pipeline/derived_model.h"
#include "locogen/plan/plan.h"
#include "locogen/spec/model_spec.h"
#include "locogen/symbolic/context.h"
#include "locogen/symbolic/half_angle.h"

namespace locogen::gen::stage_test {

/// `relative` under the source directory.
std::string SourcePath(const std::string& relative);

/// The regular expression of a corpus spec's first line `# expect: REGEX` (tests/specs/*/).
std::string ExpectedDiagnostic(const std::string& relative);

/// A parsed spec and its derivation context, and the exact stages as far as they ran.
struct StageRun : ExactStages {
  std::unique_ptr<HalfAngleForms> forms;
  Plan plan;
};

/// Parses the spec file at `relative` (under the source directory). `forms` knows no
/// determinant factors yet; `plan` is the default (closed forms) with the spec's shape dimension.
StageRun Parse(const std::string& relative);
/// Parse(), kinematics and constraints; `forms` with the determinant's factors, as Derive()
/// makes it for principally kinematic systems (the stage tests' models).
StageRun Constrained(const std::string& relative);
/// Constrained(), the Lagrangian, the connection and MakePlan, as Derive() runs them.
StageRun Exact(const std::string& relative, const DeriveOptions& options = {});

/// The kernel-phase stages in Derive()'s order under `plan` (the link poses on the IR always).
struct KernelRun {
  std::vector<IrPose> poses;
  ConstraintsIR constraints;
  LagrangianIR lagrangian;
  ConnectionIR connection;
  BracketsIR brackets;
};
KernelRun RunKernel(StageRun& run, const Plan& plan);

/// The quantity `name` of `quantities`; fails the test (and throws) if there is none.
const Quantity& Find(const std::vector<Quantity>& quantities, const std::string& name);

/// A point of the state space: every kernel input.
struct State {
  std::vector<double> shape, params, rdot, rddot, tau;
  double theta = 0;
};

/// Shapes and velocities uniform in [-2, 2], theta in [-3, 3], torques small, parameters within
/// 20 % of their defaults. `away_from_singular`: redraws the shape until the determinant of the
/// wheels' group block (HandConstraintRows) is at least 0.1 of its Hadamard bound.
State RandomState(const StageRun& run, std::mt19937& rng, bool away_from_singular = true);

/// Every IR variable's value at x (indexed like Context::vars()); inputs x leaves empty are 0.
std::vector<double> VarValues(const Context& ctx, const State& x);
std::vector<double> EvaluateAt(const Context& ctx, const State& x, const std::vector<ir::Expr>& roots);
double EvaluateAt(const Context& ctx, const State& x, ir::Expr root);

/// Ring elements at x: t_j = tan(r_j / 2), the parameters, derived ring variables from their IR.
std::vector<double> RingValues(const Context& ctx, const State& x, const std::vector<GiNaC::ex>& ring);
double RingValue(const Context& ctx, const State& x, const GiNaC::ex& e);

/// max_i |a_i - b_i| <= tolerance * max(max_i |b_i|, floor).
::testing::AssertionResult Close(const std::vector<double>& a, const std::vector<double>& b, double tolerance,
                                 double floor = 1e-300);

// ---- independent numerics: the chain in doubles, from the spec's conventions ------------------

/// A spec expression at the given parameter values and shape (steered axles).
double SpecValue(const ModelSpec& spec, const std::vector<double>& params, const std::vector<double>& shape,
                 const GiNaC::ex& e);

/// A planar pose (x, y, theta) of the body frame.
struct Pose {
  double x = 0, y = 0, theta = 0;
};

struct HandWheel {
  int link = 0;
  double x = 0, y = 0;  ///< contact point
  double heading = 0;   ///< of the rolling direction
};

/// World geometry of the chain with its body frame at `pose`: r_i = sign_i (phi_i - phi_{i+1}),
/// joint i at the rear end of link i and the front end of link i + 1, wheels at `position` along and
/// `lateral` to the left of their link, rolling along the link axis turned by `axle_angle`.
struct HandChain {
  std::vector<double> heading, cx, cy;  ///< per link: heading and centre
  std::vector<double> comx, comy;       ///< centre of mass
  std::vector<HandWheel> wheels;        ///< in link order
};
HandChain HandGeometry(const ModelSpec& spec, const std::vector<double>& params, const std::vector<double>& shape,
                       const Pose& pose = {});

/// The body-frame constraint rows from the hand geometry: for each wheel, with n the axle
/// direction (sin psi, -cos psi), [n_x, n_y, n . J w, n . dw/dr_j ...], dw/dr_j by central
/// differences.
std::vector<std::vector<double>> HandConstraintRows(const ModelSpec& spec, const std::vector<double>& params,
                                                    const std::vector<double>& shape);

/// 3x3 body twists (vx, vy, omega) as se(2) matrices: the commutator [hat u, hat v], by matrices.
std::vector<double> Se2Commutator(const std::vector<double>& u, const std::vector<double>& v);

}  // namespace locogen::gen::stage_test
