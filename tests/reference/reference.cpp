// Reference implementation: double-valued entry points over the templated internals.
// Conventions are stated in reference.h.
#include "reference.h"

#include <cstddef>
#include <stdexcept>
#include <string>

#include "reference-inl.h"

namespace locogen::reference {
namespace {

using internal::MatX;
using internal::VecX;

// q = (0, 0, theta, r).
Eigen::VectorXd ShapeToQ(const Chain& chain, const Eigen::VectorXd& r, double theta = 0) {
  ValidateChain(chain);
  if (r.size() != NumShapes(chain)) throw std::invalid_argument("r must have size s");
  Eigen::VectorXd q = Eigen::VectorXd::Zero(3 + r.size());
  q(2) = theta;
  q.tail(r.size()) = r;
  return q;
}

void CheckQ(const Chain& chain, const Eigen::VectorXd& q) {
  ValidateChain(chain);
  if (q.size() != 3 + NumShapes(chain)) throw std::invalid_argument("q must have size 3 + s");
}

void CheckShapeIndex(const Chain& chain, int i) {
  if (i < 0 || i >= NumShapes(chain)) {
    throw std::invalid_argument("shape index " + std::to_string(i) + " out of range");
  }
}

// The terms of the constrained equations of motion at (q, qdot):
//   M qdd + c = B tau + omega^T lambda,   omega qdd + omegadot_qdot = 0,
// with c = Mdot qdot - dT/dq (dM/dq by AD) and omegadot_qdot = (d omega/dt) qdot (AD along qdot).
struct EquationsOfMotion {
  Eigen::MatrixXd m, omega;
  Eigen::VectorXd c, omegadot_qdot;
};

template <typename MassFn>
EquationsOfMotion Assemble(const Chain& chain, const MassFn& mass, const Eigen::VectorXd& q,
                           const Eigen::VectorXd& qdot) {
  const Eigen::Index n = q.size();
  EquationsOfMotion e;
  e.m = mass(q);
  Eigen::MatrixXd mdot = Eigen::MatrixXd::Zero(n, n);
  Eigen::VectorXd dtdq(n);
  for (Eigen::Index k = 0; k < n; ++k) {
    const Eigen::MatrixXd dmk = internal::TangentOf(mass(internal::SeedUnit(q, k)));
    mdot += dmk * qdot(k);
    dtdq(k) = 0.5 * qdot.dot(dmk * qdot);
  }
  e.c = mdot * qdot - dtdq;
  e.omega = internal::ConstraintMatrixT(chain, q);
  const auto omega_fn = [&chain](const auto& qq) { return internal::ConstraintMatrixT(chain, qq); };
  e.omegadot_qdot = internal::DirectionalDerivative(omega_fn, q, qdot) * qdot;
  return e;
}

template <typename MassFn>
Eigen::VectorXd Forward(const Chain& chain, const MassFn& mass, const Eigen::VectorXd& r,
                        const Eigen::VectorXd& rdot, const Eigen::VectorXd& tau, double theta) {
  const Eigen::VectorXd q = ShapeToQ(chain, r, theta);
  const Eigen::Index s = r.size(), n = q.size();
  if (rdot.size() != s || tau.size() != s) throw std::invalid_argument("rdot, tau: size s");
  const Eigen::VectorXd qdot = FullVelocity(chain, q, rdot);
  const EquationsOfMotion e = Assemble(chain, mass, q, qdot);
  const Eigen::Index k = e.omega.rows();
  // [ M  -omega^T ] [qdd   ]   [ B tau - c      ]
  // [ omega   0   ] [lambda] = [ -omegadot qdot ]
  Eigen::MatrixXd kkt = Eigen::MatrixXd::Zero(n + k, n + k);
  kkt.topLeftCorner(n, n) = e.m;
  kkt.topRightCorner(n, k) = -e.omega.transpose();
  kkt.bottomLeftCorner(k, n) = e.omega;
  Eigen::VectorXd rhs(n + k);
  rhs.head(n) = -e.c;
  rhs.segment(3, s) += tau;
  rhs.tail(k) = -e.omegadot_qdot;
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(kkt);
  if (!lu.isInvertible()) throw std::runtime_error("ForwardDynamics: singular KKT system");
  return lu.solve(rhs).head(n);
}

template <typename MassFn>
Eigen::VectorXd Inverse(const Chain& chain, const MassFn& mass, const Eigen::VectorXd& r,
                        const Eigen::VectorXd& rdot, const Eigen::VectorXd& rddot, double theta) {
  const Eigen::VectorXd q = ShapeToQ(chain, r, theta);
  const Eigen::Index s = r.size(), n = q.size();
  if (rdot.size() != s || rddot.size() != s) throw std::invalid_argument("rdot, rddot: size s");
  const Eigen::VectorXd qdot = FullVelocity(chain, q, rdot);
  const EquationsOfMotion e = Assemble(chain, mass, q, qdot);
  const Eigen::Index k = e.omega.rows();
  // Unknowns z = (qdd_group (3), lambda (k), tau (s)); qdd = (qdd_group, rddot):
  //   M_g qdd_g - omega^T lambda - B tau = -c - M_r rddot
  //   omega_g qdd_g                      = -omegadot qdot - omega_r rddot
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n + k, 3 + k + s);
  a.topLeftCorner(n, 3) = e.m.leftCols(3);
  a.block(0, 3, n, k) = -e.omega.transpose();
  a.block(3, 3 + k, s, s) = -Eigen::MatrixXd::Identity(s, s);
  a.bottomLeftCorner(k, 3) = e.omega.leftCols(3);
  Eigen::VectorXd rhs(n + k);
  rhs.head(n) = -e.c - e.m.rightCols(s) * rddot;
  rhs.tail(k) = -e.omegadot_qdot - e.omega.rightCols(s) * rddot;
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(a);
  if (a.rows() != a.cols() || !lu.isInvertible()) {
    throw std::runtime_error("InverseDynamics: singular system");
  }
  return lu.solve(rhs).tail(s);
}

const auto kLinkMass = [](const Chain& chain) {
  return [&chain](const auto& q) { return internal::FullMassMatrixT(chain, q); };
};
const auto kBodyMass = [](const Eigen::MatrixXd& mb) {
  return [&mb](const auto& q) { return internal::BodyMassMatrixT(mb, q); };
};

void CheckBodyLagrangian(const Chain& chain, const Eigen::MatrixXd& mb) {
  const Eigen::Index n = 3 + NumShapes(chain);
  if (mb.rows() != n || mb.cols() != n) throw std::invalid_argument("Mb must be (3+s)x(3+s)");
  if ((mb - mb.transpose()).norm() > 1e-12 * mb.norm()) {
    throw std::invalid_argument("Mb must be symmetric");
  }
}

}  // namespace

int NumShapes(const Chain& chain) { return static_cast<int>(chain.links.size()) - 1; }

int NumWheels(const Chain& chain) {
  int k = 0;
  for (const Link& link : chain.links) k += link.has_wheel ? 1 : 0;
  return k;
}

void ValidateChain(const Chain& chain) {
  const int n = static_cast<int>(chain.links.size());
  if (n < 2) throw std::invalid_argument("a chain needs at least 2 links");
  if (static_cast<int>(chain.joint_signs.size()) != n - 1) {
    throw std::invalid_argument("joint_signs must have links - 1 entries");
  }
  for (int sign : chain.joint_signs) {
    if (sign != 1 && sign != -1) throw std::invalid_argument("joint signs must be +1 or -1");
  }
  if (chain.body_link < 0 || chain.body_link >= n) {
    throw std::invalid_argument("body_link out of range (0-based)");
  }
}

Eigen::MatrixXd ContactPoints(const Chain& chain, const Eigen::VectorXd& q) {
  CheckQ(chain, q);
  const Eigen::VectorXd v = internal::ContactVector(chain, q);
  return v.reshaped(2, v.size() / 2);
}

Eigen::MatrixXd ContactPointJacobian(const Chain& chain, const Eigen::VectorXd& q, int wheel) {
  CheckQ(chain, q);
  if (wheel < 0 || wheel >= NumWheels(chain)) throw std::invalid_argument("bad wheel index");
  const auto contact = [&chain](const auto& qq) { return internal::ContactVector(chain, qq); };
  return internal::JacobianAD(contact, q).middleRows(2 * wheel, 2);
}

Eigen::MatrixXd ConstraintMatrix(const Chain& chain, const Eigen::VectorXd& q) {
  CheckQ(chain, q);
  return internal::ConstraintMatrixT(chain, q);
}

Eigen::MatrixXd BodyVelocityMatrix(const Chain& chain, const Eigen::VectorXd& r) {
  // W(q) = blkdiag(R(theta), 1) K(r); at theta = 0 the two coincide.
  return internal::WorldVelocityMatrixT(chain, ShapeToQ(chain, r));
}

Eigen::MatrixXd WorldVelocityMatrix(const Chain& chain, const Eigen::VectorXd& q) {
  CheckQ(chain, q);
  return internal::WorldVelocityMatrixT(chain, q);
}

Eigen::MatrixXd WorldVelocityMatrixDerivative(const Chain& chain, const Eigen::VectorXd& q, int k) {
  CheckQ(chain, q);
  if (k < 0 || k >= q.size()) throw std::invalid_argument("coordinate index out of range");
  return internal::TangentOf(internal::WorldVelocityMatrixT(chain, internal::SeedUnit(q, k)));
}

Eigen::VectorXd FullVelocity(const Chain& chain, const Eigen::VectorXd& q,
                             const Eigen::VectorXd& rdot) {
  CheckQ(chain, q);
  if (rdot.size() != NumShapes(chain)) throw std::invalid_argument("rdot must have size s");
  Eigen::VectorXd qdot(q.size());
  qdot.head(3) = WorldVelocityMatrix(chain, q) * rdot;
  qdot.tail(rdot.size()) = rdot;
  return qdot;
}

double ConstraintDeterminant(const Chain& chain, const Eigen::VectorXd& r) {
  const Eigen::MatrixXd omega = ConstraintMatrix(chain, ShapeToQ(chain, r));
  if (omega.rows() != 3) throw std::invalid_argument("ConstraintDeterminant needs 3 wheels");
  return omega.leftCols(3).determinant();
}

Eigen::VectorXd VectorField(const Chain& chain, const Eigen::VectorXd& q, int i) {
  CheckQ(chain, q);
  CheckShapeIndex(chain, i);
  return internal::VectorFieldT(chain, q, i);
}

Eigen::VectorXd LieBracket(const Chain& chain, const Eigen::VectorXd& q, int i, int j) {
  CheckQ(chain, q);
  CheckShapeIndex(chain, i);
  CheckShapeIndex(chain, j);
  return internal::BracketOf(internal::Field(chain, i), internal::Field(chain, j))(q);
}

Eigen::VectorXd LieBracket3(const Chain& chain, const Eigen::VectorXd& q, int i, int j, int k) {
  CheckQ(chain, q);
  CheckShapeIndex(chain, i);
  CheckShapeIndex(chain, j);
  CheckShapeIndex(chain, k);
  using internal::BracketOf;
  using internal::Field;
  return BracketOf(Field(chain, i), BracketOf(Field(chain, j), Field(chain, k)))(q);
}

double LarcDeterminant(const Chain& chain, const Eigen::VectorXd& q) {
  CheckQ(chain, q);
  if (NumShapes(chain) != 2) throw std::invalid_argument("LarcDeterminant needs s = 2");
  Eigen::Matrix<double, 5, 5> a;
  a.col(0) = VectorField(chain, q, 0);
  a.col(1) = VectorField(chain, q, 1);
  a.col(2) = LieBracket(chain, q, 0, 1);
  a.col(3) = LieBracket3(chain, q, 0, 0, 1);
  a.col(4) = LieBracket3(chain, q, 1, 0, 1);
  return a.fullPivLu().determinant();
}

double FiberControllabilityDeterminant(const Chain& chain, const Eigen::VectorXd& q) {
  CheckQ(chain, q);
  if (NumShapes(chain) != 2) {
    throw std::invalid_argument("FiberControllabilityDeterminant needs s = 2");
  }
  Eigen::Matrix3d a;
  a.col(0) = VectorField(chain, q, 0).head(3);
  a.col(1) = VectorField(chain, q, 1).head(3);
  a.col(2) = LieBracket(chain, q, 0, 1).head(3);
  return a.determinant();
}

Eigen::Vector3d HeightFunction(const Chain& chain, const Eigen::VectorXd& r, int i, int j) {
  // At theta = 0, blkdiag(R(theta), 1)^T is the identity.
  return LieBracket(chain, ShapeToQ(chain, r), i, j).head(3);
}

Eigen::MatrixXd FullMassMatrix(const Chain& chain, const Eigen::VectorXd& q) {
  CheckQ(chain, q);
  return internal::FullMassMatrixT(chain, q);
}

double KineticEnergy(const Chain& chain, const Eigen::VectorXd& q, const Eigen::VectorXd& qdot) {
  if (qdot.size() != q.size()) throw std::invalid_argument("qdot must have the size of q");
  return 0.5 * qdot.dot(FullMassMatrix(chain, q) * qdot);
}

Eigen::VectorXd ForwardDynamics(const Chain& chain, const Eigen::VectorXd& r,
                                const Eigen::VectorXd& rdot, const Eigen::VectorXd& tau,
                                double theta) {
  return Forward(chain, kLinkMass(chain), r, rdot, tau, theta);
}

Eigen::VectorXd ForwardDynamicsBodyLagrangian(const Chain& chain, const Eigen::MatrixXd& Mb,
                                              const Eigen::VectorXd& r, const Eigen::VectorXd& rdot,
                                              const Eigen::VectorXd& tau, double theta) {
  ValidateChain(chain);
  CheckBodyLagrangian(chain, Mb);
  return Forward(chain, kBodyMass(Mb), r, rdot, tau, theta);
}

Eigen::VectorXd InverseDynamics(const Chain& chain, const Eigen::VectorXd& r,
                                const Eigen::VectorXd& rdot, const Eigen::VectorXd& rddot,
                                double theta) {
  return Inverse(chain, kLinkMass(chain), r, rdot, rddot, theta);
}

Eigen::VectorXd InverseDynamicsBodyLagrangian(const Chain& chain, const Eigen::MatrixXd& Mb,
                                              const Eigen::VectorXd& r, const Eigen::VectorXd& rdot,
                                              const Eigen::VectorXd& rddot, double theta) {
  ValidateChain(chain);
  CheckBodyLagrangian(chain, Mb);
  return Inverse(chain, kBodyMass(Mb), r, rdot, rddot, theta);
}

Chain PaperSnake(double L, double m1, double m2, double m3, double J1, double J2, double J3) {
  Chain chain;
  const double masses[3] = {m1, m2, m3};
  const double inertias[3] = {J1, J2, J3};
  for (std::size_t j = 0; j < 3; ++j) {
    Link link{.length = L};
    link.has_wheel = true;
    link.mass = masses[j];
    link.inertia = inertias[j];
    chain.links.push_back(link);
  }
  chain.joint_signs = {1, 1};
  chain.body_link = 1;
  chain.body_position = 0;
  return chain;
}

}  // namespace locogen::reference
