// Independent numeric reference implementation of the geometric mechanics of wheeled planar
// serial chains ("snake robots"), used by the tests to validate generated kernels.
//
// Written from the physics only (no generator code): all derivatives are exact, computed by
// nested forward-mode automatic differentiation (dual.h); linear systems are solved by pivoted
// elimination. Templated internals (usable on Dual scalars) live in reference-inl.h.
//
// Conventions (all indices are 0-based):
// - Links are listed head (front) to tail; link j has a frame at its centre with the x-axis along
//   the link pointing towards the head, world heading phi_j, u_j = (cos phi_j, sin phi_j),
//   n_j = (-sin phi_j, cos phi_j).
// - Joint j (j = 0..s-1, s = n-1) joins the rear end of link j (centre_j - l_j/2 u_j) to the
//   front end of link j+1 (centre_{j+1} + l_{j+1}/2 u_{j+1}); r_j = joint_signs[j] *
//   (phi_j - phi_{j+1}).
// - Chain::body_link is the 0-based index into Chain::links of the link carrying the body frame;
//   the frame origin is centre_b + body_position * u_b and its heading is theta = phi_b.
// - q = (x, y, theta, r_0 .. r_{s-1}) (size 3+s); the shape-field index i of VectorField,
//   LieBracket, HeightFunction is 0-based (X_i moves r_i).
// - Wheel contact point: centre + wheel_position * u + wheel_lateral * n; rolling heading
//   psi = phi + axle_angle; no-slip row: v_contact . (sin psi, -cos psi) = 0. Rows of omega are
//   the wheels in link order, head to tail.
// - Lie bracket of vector fields on q-space: [X, Y] = (DY) X - (DX) Y.
// - Errors: malformed input (sizes, indices, signs, wheel count != 3 where required) throws
//   std::invalid_argument; a singular constraint block or KKT system throws std::runtime_error.
#ifndef LOCOGEN_TESTS_REFERENCE_REFERENCE_H_
#define LOCOGEN_TESTS_REFERENCE_REFERENCE_H_

#include <Eigen/Dense>
#include <vector>

namespace locogen::reference {

struct Link {
  double length;
  bool has_wheel = false;
  double wheel_position = 0, wheel_lateral = 0, axle_angle = 0;
  double mass = 0, inertia = 0, com = 0;  // com: centre of mass along the link from its centre
};

struct Chain {
  std::vector<Link> links;       // head to tail, >= 2 entries
  std::vector<int> joint_signs;  // links.size() - 1 entries, each +1 or -1
  int body_link;                 // 0-based index into links
  double body_position = 0;      // along the body link from its centre, towards the head
};

// Relative threshold for singularity of the 3x3 group block A of omega: BodyVelocityMatrix and
// friends throw std::runtime_error when |det A| <= kSingularTolerance * prod_c |A column c|
// (the Hadamard bound, so the test is scale invariant and 0 <= ratio <= 1).
inline constexpr double kSingularTolerance = 1e-12;

int NumShapes(const Chain& chain);  // s = n - 1
int NumWheels(const Chain& chain);  // k
// Throws std::invalid_argument if the chain is malformed.
void ValidateChain(const Chain& chain);

// ---- Kinematics ------------------------------------------------------------------------------
// World contact points, 2 x k (column w = wheel w in link order).
Eigen::MatrixXd ContactPoints(const Chain& chain, const Eigen::VectorXd& q);
// d(contact point of wheel w)/dq by AD, 2 x (3+s).
Eigen::MatrixXd ContactPointJacobian(const Chain& chain, const Eigen::VectorXd& q, int wheel);
// Pfaffian constraint matrix omega(q), k x (3+s).
Eigen::MatrixXd ConstraintMatrix(const Chain& chain, const Eigen::VectorXd& q);
// K(r), 3 x s, xi = K rdot (requires exactly 3 wheels).
Eigen::MatrixXd BodyVelocityMatrix(const Chain& chain, const Eigen::VectorXd& r);
// W(q), 3 x s, (xdot, ydot, thetadot) = W rdot.
Eigen::MatrixXd WorldVelocityMatrix(const Chain& chain, const Eigen::VectorXd& q);
// dW/dq_k by AD, 3 x s.
Eigen::MatrixXd WorldVelocityMatrixDerivative(const Chain& chain, const Eigen::VectorXd& q, int k);
// qdot = (W(q) rdot, rdot).
Eigen::VectorXd FullVelocity(const Chain& chain, const Eigen::VectorXd& q,
                             const Eigen::VectorXd& rdot);
// det of the first 3 columns of omega at q = (0, 0, 0, r) (no singularity check).
double ConstraintDeterminant(const Chain& chain, const Eigen::VectorXd& r);

// ---- Vector fields and brackets ----------------------------------------------------------------
// X_i(q) = (column i of W(q), e_i) in R^{3+s}.
Eigen::VectorXd VectorField(const Chain& chain, const Eigen::VectorXd& q, int i);
// [X_i, X_j] = (D X_j) X_i - (D X_i) X_j.
Eigen::VectorXd LieBracket(const Chain& chain, const Eigen::VectorXd& q, int i, int j);
// [X_i, [X_j, X_k]].
Eigen::VectorXd LieBracket3(const Chain& chain, const Eigen::VectorXd& q, int i, int j, int k);
// s = 2 only: det[X_0, X_1, [X_0,X_1], [X_0,[X_0,X_1]], [X_1,[X_0,X_1]]] (columns).
double LarcDeterminant(const Chain& chain, const Eigen::VectorXd& q);
// s = 2 only: det of the first three components of X_0, X_1, [X_0,X_1] (columns).
double FiberControllabilityDeterminant(const Chain& chain, const Eigen::VectorXd& q);
// Body-frame group part of [X_i, X_j] at q = (0, 0, 0, r).
Eigen::Vector3d HeightFunction(const Chain& chain, const Eigen::VectorXd& r, int i, int j);

// ---- Dynamics (torques tau on the shape variables, B = [0_{3 x s}; I_s]) -------------------
// T = 1/2 qdot^T M(q) qdot from the link masses and inertias.
Eigen::MatrixXd FullMassMatrix(const Chain& chain, const Eigen::VectorXd& q);
double KineticEnergy(const Chain& chain, const Eigen::VectorXd& q, const Eigen::VectorXd& qdot);
// Constrained forward dynamics at q = (0, 0, theta, r), qdot = FullVelocity(q, rdot): returns
// qdd (size 3+s) of M qdd + c = B tau + omega^T lambda, omega qdd + omegadot qdot = 0.
Eigen::VectorXd ForwardDynamics(const Chain& chain, const Eigen::VectorXd& r,
                                const Eigen::VectorXd& rdot, const Eigen::VectorXd& tau,
                                double theta = 0);
// Same with T = 1/2 v^T Mb v, v = (xi_x, xi_y, xi_theta, rdot), Mb constant symmetric.
Eigen::VectorXd ForwardDynamicsBodyLagrangian(const Chain& chain, const Eigen::MatrixXd& Mb,
                                              const Eigen::VectorXd& r, const Eigen::VectorXd& rdot,
                                              const Eigen::VectorXd& tau, double theta = 0);
// Torques tau producing the shape acceleration rddot (inverse of ForwardDynamics).
Eigen::VectorXd InverseDynamics(const Chain& chain, const Eigen::VectorXd& r,
                                const Eigen::VectorXd& rdot, const Eigen::VectorXd& rddot,
                                double theta = 0);
// Inverse of ForwardDynamicsBodyLagrangian.
Eigen::VectorXd InverseDynamicsBodyLagrangian(const Chain& chain, const Eigen::MatrixXd& Mb,
                                              const Eigen::VectorXd& r, const Eigen::VectorXd& rdot,
                                              const Eigen::VectorXd& rddot, double theta = 0);

// The paper's 3-link snake: links of length L, wheels at the link centres with axle angle 0,
// joint signs +1, body frame at the centre of the middle link (body_link = 1).
Chain PaperSnake(double L, double m1, double m2, double m3, double J1, double J2, double J3);

}  // namespace locogen::reference

#endif  // LOCOGEN_TESTS_REFERENCE_REFERENCE_H_
