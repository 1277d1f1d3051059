// Reference implementation: double-valued entry points of the kinematics, the reconstruction and
// the brackets over the templated internals. Conventions are stated in reference.h.
#include "reference.h"

#include <cstddef>
#include <stdexcept>
#include <string>

#include "reference-inl.h"

namespace locogen::reference {
namespace {

using internal::CheckQ;
using internal::ShapeToQ;

void CheckShapeIndex(const Chain& chain, int i) {
  if (i < 0 || i >= NumShapes(chain)) {
    throw std::invalid_argument("shape index " + std::to_string(i) + " out of range");
  }
}

void CheckVelocities(const Chain& chain, const Eigen::VectorXd& rdot, const Eigen::VectorXd& p) {
  if (rdot.size() != NumShapes(chain)) throw std::invalid_argument("rdot must have size s");
  if (p.size() != NumMomenta(chain)) throw std::invalid_argument("p must have size 3 - k");
}

}  // namespace

int NumShapes(const Chain& chain) {
  return static_cast<int>(chain.links.size()) - 1 + chain.num_steering + static_cast<int>(chain.rotors.size());
}

int NumWheels(const Chain& chain) {
  int k = 0;
  for (const Link& link : chain.links) k += static_cast<int>(link.wheels.size());
  return k;
}

int NumMomenta(const Chain& chain) { return 3 - NumWheels(chain); }

void ValidateChain(const Chain& chain) {
  const int n = static_cast<int>(chain.links.size());
  if (n < 1) throw std::invalid_argument("a chain needs at least 1 link");
  if (static_cast<int>(chain.joint_signs.size()) != n - 1) {
    throw std::invalid_argument("joint_signs must have links - 1 entries");
  }
  for (int sign : chain.joint_signs) {
    if (sign != 1 && sign != -1) throw std::invalid_argument("joint signs must be +1 or -1");
  }
  if (chain.body_link < 0 || chain.body_link >= n) {
    throw std::invalid_argument("body_link out of range (0-based)");
  }
  if (NumWheels(chain) > 3) throw std::invalid_argument("more than 3 wheels (over-constrained)");
  if (chain.num_steering < 0) throw std::invalid_argument("negative number of steering variables");
  for (const Link& link : chain.links) {
    for (const Wheel& wheel : link.wheels) {
      if (static_cast<int>(wheel.steering.size()) > chain.num_steering) {
        throw std::invalid_argument("a wheel steers by more variables than the chain has");
      }
    }
  }
  for (const Rotor& rotor : chain.rotors) {
    if (rotor.link < 0 || rotor.link >= n) throw std::invalid_argument("rotor link out of range");
  }
  for (const CosineFactor& f : chain.basis_divisor) {
    if (f.shape < 0 || f.shape >= NumShapes(chain)) throw std::invalid_argument("basis divisor shape out of range");
  }
  if (chain.basis_scale == 0) throw std::invalid_argument("basis_scale must be nonzero");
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

double RankRatio(const Chain& chain, const Eigen::VectorXd& r) {
  return internal::RankRatioOf(ConstraintMatrix(chain, ShapeToQ(chain, r)).leftCols(3));
}

double ConstraintDeterminant(const Chain& chain, const Eigen::VectorXd& r) {
  const Eigen::MatrixXd w = ConstraintMatrix(chain, ShapeToQ(chain, r)).leftCols(3);
  if (w.rows() == 2) return MomentumBasis(chain, r).squaredNorm();
  return w.rows() == 3 ? w.determinant() : (w * w.transpose()).determinant();
}

Eigen::MatrixXd MomentumBasis(const Chain& chain, const Eigen::VectorXd& r) {
  ShapeToQ(chain, r);
  return internal::MomentumBasisT<double>(chain, r);
}

Eigen::VectorXd FullVelocity(const Chain& chain, const Eigen::VectorXd& q, const Eigen::VectorXd& rdot,
                             const Eigen::VectorXd& p) {
  CheckQ(chain, q);
  CheckVelocities(chain, rdot, p);
  const Eigen::MatrixXd wg = internal::ReconstructionT(chain, q);
  Eigen::VectorXd qdot(q.size());
  qdot.head(3) = wg.leftCols(rdot.size()) * rdot + wg.rightCols(p.size()) * p;
  qdot.tail(rdot.size()) = rdot;
  return qdot;
}

Eigen::VectorXd FullVelocity(const Chain& chain, const Eigen::VectorXd& q, const Eigen::VectorXd& rdot) {
  return FullVelocity(chain, q, rdot, Eigen::VectorXd::Zero(NumMomenta(chain)));
}

Eigen::Vector3d BodyVelocity(const Chain& chain, const Eigen::VectorXd& r, const Eigen::VectorXd& rdot,
                             const Eigen::VectorXd& p) {
  // At theta = 0 the world and body frames agree.
  return FullVelocity(chain, ShapeToQ(chain, r), rdot, p).head(3);
}

Eigen::MatrixXd BodyVelocityMatrix(const Chain& chain, const Eigen::VectorXd& r) {
  return internal::WorldVelocityMatrixT(chain, ShapeToQ(chain, r));
}

Eigen::MatrixXd MomentumConnection(const Chain& chain, const Eigen::VectorXd& r) {
  return internal::ReconstructionT(chain, ShapeToQ(chain, r)).rightCols(NumMomenta(chain));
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

Eigen::VectorXd Momentum(const Chain& chain, const Eigen::VectorXd& q, const Eigen::VectorXd& qdot) {
  CheckQ(chain, q);
  if (qdot.size() != q.size()) throw std::invalid_argument("qdot must have the size of q");
  return internal::MomentumT<double>(chain, q, qdot);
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

Chain PaperSnake(double L, double m1, double m2, double m3, double J1, double J2, double J3) {
  Chain chain;
  const double masses[3] = {m1, m2, m3};
  const double inertias[3] = {J1, J2, J3};
  for (std::size_t j = 0; j < 3; ++j) {
    chain.links.push_back({.length = L, .mass = masses[j], .inertia = inertias[j], .com = 0, .wheels = {Wheel{}}});
  }
  chain.joint_signs = {1, 1};
  chain.body_link = 1;
  chain.body_position = 0;
  return chain;
}

}  // namespace locogen::reference
