// Independent numeric reference implementation of the geometric mechanics of wheeled planar
// serial chains ("snake robots", carts, boards), used by the tests to validate generated kernels.
//
// Written from the physics only (no generator code): world-frame positions of the links, wheels
// and rotors, exact derivatives by nested forward-mode automatic differentiation (dual.h), linear
// systems by pivoted elimination, and the dynamics as a full-coordinate Lagrange-d'Alembert
// system with multipliers. Templated internals (usable on Dual scalars) live in reference-inl.h.
//
// Conventions (all indices are 0-based):
// - Links are listed head (front) to tail; link j has a frame at its centre with the x-axis along
//   the link pointing towards the head, world heading phi_j, u_j = (cos phi_j, sin phi_j),
//   n_j = (-sin phi_j, cos phi_j).
// - Joint j (j = 0..links-2) joins the rear end of link j (centre_j - l_j/2 u_j) to the front end
//   of link j+1 (centre_{j+1} + l_{j+1}/2 u_{j+1}); its shape variable is
//   r_j = joint_signs[j] * (phi_j - phi_{j+1}).
// - Shape r = (joints, steering variables, rotor angles), s = NumShapes entries.
// - Chain::body_link is the 0-based index into Chain::links of the link carrying the body frame;
//   the frame origin is centre_b + body_position * u_b and its heading is theta = phi_b.
// - q = (x, y, theta, r) (size 3+s); the shape-field index i of VectorField, LieBracket,
//   HeightFunction is 0-based (X_i moves r_i).
// - Wheel contact point: centre + position * u + lateral * n (it does not move with steering);
//   rolling heading psi = phi + axle_angle + sum_k steering[k] * (steering variable k); no-slip
//   row: v_contact . (sin psi, -cos psi) = 0. Rows of omega are the wheels in link order (each
//   link's wheels in list order), head to tail; k = NumWheels rows, 0 <= k <= 3.
// - Kinetic energy: each link 1/2 m |v_com|^2 + 1/2 J phidot^2; each wheel assembly
//   1/2 J_w psidot^2 (about the vertical axis through its contact point, turning with psi); each
//   rotor 1/2 J_r (phi_link + angle)dot^2.
// - Body velocity xi = (R(theta)^T (xdot, ydot), thetadot); mu = dl/dxi = blkdiag(R^T, 1) times the
//   group part of M_full(q) qdot (the world momenta conjugate to x, y, theta).
// - Momentum directions E(r) (3 x m, m = 3 - k), a basis of the body-frame kernel of the wheel
//   rows' group parts w_i, chosen as docs/mixed-systems.md states: k = 2: w_1 x w_2 over its
//   common factor (Chain::basis_divisor, restated by hand per model); k = 1: the
//   rolling direction (rho, 0) and the spin about the contact point c, (c_y, -c_x, 1); k = 0: I.
//   The momentum is p = E^T mu.
// - Lie bracket of vector fields on q-space: [X, Y] = (DY) X - (DX) Y.
// - Errors: malformed input (sizes, indices, signs, more than 3 wheels) throws
//   std::invalid_argument; a singular constraint block or KKT system throws std::runtime_error.
#ifndef LOCOGEN_TESTS_REFERENCE_REFERENCE_H_
#define LOCOGEN_TESTS_REFERENCE_REFERENCE_H_

#include <Eigen/Dense>
#include <vector>

namespace locogen::reference {

struct Wheel {
  double position = 0;          // along the link from its centre, towards the head
  double lateral = 0;           // to the left of the link axis
  double axle_angle = 0;        // constant part of the rolling direction relative to the link
  std::vector<int> steering{};  // integer coefficients of the steering variables (missing = 0)
  double inertia = 0;           // wheel assembly about the vertical axis through the contact point
};

struct Link {
  double length;
  double mass = 0, inertia = 0, com = 0;  // com: centre of mass along the link from its centre
  std::vector<Wheel> wheels{};
};

struct Rotor {
  int link;            // 0-based index into Chain::links
  double inertia = 0;  // about its (vertical) axis; its angle is relative to the link
};

// A factor cos(r_shape + phase) of a two-wheel chain's w_1 x w_2 (Chain::basis_divisor).
struct CosineFactor {
  int shape;
  double phase = 0;
};

struct Chain {
  std::vector<Link> links;       // head to tail, >= 1 entry
  std::vector<int> joint_signs;  // links.size() - 1 entries, each +1 or -1
  int body_link;                 // 0-based index into links
  double body_position = 0;      // along the body link from its centre, towards the head
  int num_steering = 0;          // steering variables (shape entries after the joints)
  std::vector<Rotor> rotors;     // rotor angles are the last shape entries
  // Two wheels: the common factor of w_1 x w_2 that the momentum basis leaves out (its zeros are
  // not zeros of the line ker W, which extends through them), restated by hand per model:
  // E = (w_1 x w_2) / (basis_scale prod cos(r_j + phase_j)). Empty and 1: E = w_1 x w_2.
  std::vector<CosineFactor> basis_divisor{};
  double basis_scale = 1;
};

// Relative threshold for singularity of the wheel rows' group parts W (k x 3): the
// reconstruction throws std::runtime_error when sqrt(det(W W^T)) <= kSingularTolerance *
// prod_i |W row i| (the Hadamard bound: scale invariant, 0 <= RankRatio <= 1).
inline constexpr double kSingularTolerance = 1e-12;

int NumShapes(const Chain& chain);   // s = joints + steering variables + rotors
int NumWheels(const Chain& chain);   // k
int NumMomenta(const Chain& chain);  // m = 3 - k
// Throws std::invalid_argument if the chain is malformed.
void ValidateChain(const Chain& chain);

// ---- Kinematics ------------------------------------------------------------------------------
// World contact points, 2 x k (column w = wheel w in link order).
Eigen::MatrixXd ContactPoints(const Chain& chain, const Eigen::VectorXd& q);
// d(contact point of wheel w)/dq by AD, 2 x (3+s).
Eigen::MatrixXd ContactPointJacobian(const Chain& chain, const Eigen::VectorXd& q, int wheel);
// Pfaffian constraint matrix omega(q), k x (3+s).
Eigen::MatrixXd ConstraintMatrix(const Chain& chain, const Eigen::VectorXd& q);
// sqrt(det(W W^T)) / prod |W rows| of the group block W (k x 3) at q = (0, 0, 0, r); 1 if k = 0.
double RankRatio(const Chain& chain, const Eigen::VectorXd& r);
// The rank condition of the group block W at q = (0, 0, 0, r) (no singularity check): det W for
// k = 3, |E|^2 for k = 2 (the Gram determinant det(W W^T) over the basis divisor squared), the
// Gram determinant for k = 1 (1 for k = 0).
double ConstraintDeterminant(const Chain& chain, const Eigen::VectorXd& r);
// E(r), 3 x m (see the conventions above).
Eigen::MatrixXd MomentumBasis(const Chain& chain, const Eigen::VectorXd& r);

// ---- Reconstruction: the group velocity from (rdot, p) ----------------------------------------
// Solves the k constraint rows and the m momentum rows p = E^T mu (mu from FullMassMatrix) for
// the group velocity. World frame at q: qdot = (W rdot + G p, rdot).
Eigen::VectorXd FullVelocity(const Chain& chain, const Eigen::VectorXd& q, const Eigen::VectorXd& rdot,
                             const Eigen::VectorXd& p);
// p = 0 (the only motion for k = 3).
Eigen::VectorXd FullVelocity(const Chain& chain, const Eigen::VectorXd& q, const Eigen::VectorXd& rdot);
// Body velocity xi from (r, rdot, p).
Eigen::Vector3d BodyVelocity(const Chain& chain, const Eigen::VectorXd& r, const Eigen::VectorXd& rdot,
                             const Eigen::VectorXd& p);
// K(r), 3 x s: xi = K rdot at p = 0.
Eigen::MatrixXd BodyVelocityMatrix(const Chain& chain, const Eigen::VectorXd& r);
// Gamma(r), 3 x m: xi = K rdot + Gamma p.
Eigen::MatrixXd MomentumConnection(const Chain& chain, const Eigen::VectorXd& r);
// W(q), 3 x s, (xdot, ydot, thetadot) = W rdot at p = 0.
Eigen::MatrixXd WorldVelocityMatrix(const Chain& chain, const Eigen::VectorXd& q);
// dW/dq_k by AD, 3 x s.
Eigen::MatrixXd WorldVelocityMatrixDerivative(const Chain& chain, const Eigen::VectorXd& q, int k);
// p = E(r)^T blkdiag(R(theta)^T, 1) (M_full(q) qdot)_{0..2}.
Eigen::VectorXd Momentum(const Chain& chain, const Eigen::VectorXd& q, const Eigen::VectorXd& qdot);

// ---- Vector fields and brackets (of the p = 0 motion) ------------------------------------------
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
// T = 1/2 qdot^T M(q) qdot from the link masses and inertias, wheel and rotor inertias.
Eigen::MatrixXd FullMassMatrix(const Chain& chain, const Eigen::VectorXd& q);
double KineticEnergy(const Chain& chain, const Eigen::VectorXd& q, const Eigen::VectorXd& qdot);

// A state of the reduced system: q = (0, 0, theta, r), qdot = FullVelocity(q, rdot, p).
struct State {
  Eigen::VectorXd r, rdot;
  Eigen::VectorXd p;  // m entries; empty means 0
  double theta = 0;
};
Eigen::VectorXd StateQ(const Chain& chain, const State& x);
Eigen::VectorXd StateQdot(const Chain& chain, const State& x);

// Constrained forward dynamics: qdd (size 3+s) of M qdd + c = B tau + omega^T lambda,
// omega qdd + omegadot qdot = 0.
Eigen::VectorXd ForwardDynamics(const Chain& chain, const State& x, const Eigen::VectorXd& tau);
// The torques tau and the accelerations qdd = (world group part, rddot) that produce rddot.
struct InverseSolution {
  Eigen::VectorXd tau, qdd;
};
InverseSolution InverseDynamics(const Chain& chain, const State& x, const Eigen::VectorXd& rddot);
// pdot = d/dt (E(r)^T mu) along the full-coordinate motion (tau = 0; pdot does not depend on it).
Eigen::VectorXd MomentumRate(const Chain& chain, const State& x);
// xidot = d/dt (blkdiag(R^T, 1) qdot_g) for the motion with shape acceleration rddot.
Eigen::Vector3d BodyAcceleration(const Chain& chain, const State& x, const Eigen::VectorXd& rddot);
// Mt = S^T M S at theta = 0, S = [K; I]: the kinetic energy of the p = 0 motion is
// 1/2 rdot^T Mt rdot.
Eigen::MatrixXd ConstrainedMassMatrix(const Chain& chain, const Eigen::VectorXd& r);

// The same at p = 0 (principally kinematic chains), q = (0, 0, theta, r).
Eigen::VectorXd ForwardDynamics(const Chain& chain, const Eigen::VectorXd& r, const Eigen::VectorXd& rdot,
                                const Eigen::VectorXd& tau, double theta = 0);
Eigen::VectorXd InverseDynamics(const Chain& chain, const Eigen::VectorXd& r, const Eigen::VectorXd& rdot,
                                const Eigen::VectorXd& rddot, double theta = 0);
// With T = 1/2 v^T Mb v, v = (xi_x, xi_y, xi_theta, rdot), Mb constant symmetric (k = 3 only).
Eigen::VectorXd ForwardDynamicsBodyLagrangian(const Chain& chain, const Eigen::MatrixXd& Mb, const Eigen::VectorXd& r,
                                              const Eigen::VectorXd& rdot, const Eigen::VectorXd& tau,
                                              double theta = 0);
// Inverse of ForwardDynamicsBodyLagrangian.
Eigen::VectorXd InverseDynamicsBodyLagrangian(const Chain& chain, const Eigen::MatrixXd& Mb, const Eigen::VectorXd& r,
                                              const Eigen::VectorXd& rdot, const Eigen::VectorXd& rddot,
                                              double theta = 0);

// The paper's 3-link snake: links of length L, wheels at the link centres with axle angle 0,
// joint signs +1, body frame at the centre of the middle link (body_link = 1).
Chain PaperSnake(double L, double m1, double m2, double m3, double J1, double J2, double J3);

}  // namespace locogen::reference

#endif  // LOCOGEN_TESTS_REFERENCE_REFERENCE_H_
