// Templated internals of the reference implementation: the templates run on double and on
// (nested) Dual scalars, so derivatives of any order are obtained by evaluating on duals; the
// few double-only helpers are the rank test and the argument checks of the entry points.
// Conventions are those stated in reference.h.
#ifndef LOCOGEN_TESTS_REFERENCE_REFERENCE_INL_H_
#define LOCOGEN_TESTS_REFERENCE_REFERENCE_INL_H_

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "dual.h"
#include "reference.h"

namespace locogen::reference::internal {

template <typename T>
using VecX = Eigen::Matrix<T, Eigen::Dynamic, 1>;
template <typename T>
using MatX = Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>;

// ---- AD helpers --------------------------------------------------------------------------------

// q + eps * w.
template <typename T>
VecX<Dual<T>> Seed(const VecX<T>& q, const VecX<T>& w) {
  VecX<Dual<T>> out(q.size());
  for (Eigen::Index i = 0; i < q.size(); ++i) out(i) = Dual<T>(q(i), w(i));
  return out;
}

// q + eps * e_k.
template <typename T>
VecX<Dual<T>> SeedUnit(const VecX<T>& q, Eigen::Index k) {
  VecX<Dual<T>> out(q.size());
  for (Eigen::Index i = 0; i < q.size(); ++i) out(i) = Dual<T>(q(i), T(i == k ? 1 : 0));
  return out;
}

// Elementwise tangent / primal parts (one nesting level).
template <typename T, int R, int C>
Eigen::Matrix<T, R, C> TangentOf(const Eigen::Matrix<Dual<T>, R, C>& m) {
  Eigen::Matrix<T, R, C> out(m.rows(), m.cols());
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    for (Eigen::Index j = 0; j < m.cols(); ++j) out(i, j) = m(i, j).d[0];
  }
  return out;
}
template <typename T, int R, int C>
Eigen::Matrix<T, R, C> PrimalOf(const Eigen::Matrix<Dual<T>, R, C>& m) {
  Eigen::Matrix<T, R, C> out(m.rows(), m.cols());
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    for (Eigen::Index j = 0; j < m.cols(); ++j) out(i, j) = m(i, j).v;
  }
  return out;
}

// Primal double values of a matrix of any scalar.
template <typename Derived>
Eigen::MatrixXd ValuesOf(const Eigen::MatrixBase<Derived>& m) {
  Eigen::MatrixXd out(m.rows(), m.cols());
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    for (Eigen::Index j = 0; j < m.cols(); ++j) out(i, j) = Value(m(i, j));
  }
  return out;
}

// Jacobian of a vector function f (callable on VecX<Dual<T>>) at q, by one dual pass per column.
template <typename F, typename T>
MatX<T> JacobianAD(const F& f, const VecX<T>& q) {
  MatX<T> jac;
  for (Eigen::Index k = 0; k < q.size(); ++k) {
    const VecX<Dual<T>> y = f(SeedUnit(q, k));
    if (k == 0) jac.resize(y.size(), q.size());
    jac.col(k) = TangentOf(y);
  }
  return jac;
}

// Directional derivative Df(q) w of a vector- or matrix-valued f.
template <typename F, typename T>
auto DirectionalDerivative(const F& f, const VecX<T>& q, const VecX<T>& w) {
  return TangentOf(f(Seed(q, w)));
}

// ---- Linear algebra on any scalar --------------------------------------------------------------

// Solves A X = B by Gaussian elimination with partial (row) pivoting; pivots are chosen on the
// primal values, so on duals this yields the exact derivative of the solution. Throws
// std::runtime_error on an exactly zero pivot.
template <typename T>
MatX<T> SolvePivoted(MatX<T> a, MatX<T> b) {
  const Eigen::Index n = a.rows();
  if (a.cols() != n || b.rows() != n) throw std::invalid_argument("SolvePivoted: bad sizes");
  for (Eigen::Index c = 0; c < n; ++c) {
    Eigen::Index p = c;
    for (Eigen::Index i = c + 1; i < n; ++i) {
      if (std::abs(Value(a(i, c))) > std::abs(Value(a(p, c)))) p = i;
    }
    if (Value(a(p, c)) == 0.0) throw std::runtime_error("SolvePivoted: singular matrix");
    if (p != c) {
      a.row(p).swap(a.row(c));
      b.row(p).swap(b.row(c));
    }
    for (Eigen::Index i = c + 1; i < n; ++i) {
      const T f = a(i, c) / a(c, c);
      for (Eigen::Index j = c; j < n; ++j) a(i, j) -= f * a(c, j);
      for (Eigen::Index j = 0; j < b.cols(); ++j) b(i, j) -= f * b(c, j);
    }
  }
  for (Eigen::Index c = n - 1; c >= 0; --c) {
    for (Eigen::Index j = 0; j < b.cols(); ++j) {
      T acc = b(c, j);
      for (Eigen::Index k = c + 1; k < n; ++k) acc -= a(c, k) * b(k, j);
      b(c, j) = acc / a(c, c);
    }
  }
  return b;
}

// ---- Chain kinematics --------------------------------------------------------------------------

inline std::size_t Idx(int i) { return static_cast<std::size_t>(i); }
inline Eigen::Index Ix(std::size_t i) { return static_cast<Eigen::Index>(i); }

// Where the kinds of shape variables start in q: joints at 3, then steering, then rotors.
struct ShapeLayout {
  int joints, steering, rotors;  // offsets into q
  explicit ShapeLayout(const Chain& chain)
      : joints(3), steering(3 + static_cast<int>(chain.links.size()) - 1), rotors(steering + chain.num_steering) {}
};

// Centre position and heading of a link (or contact point and rolling heading of a wheel).
template <typename T>
struct LinkFrame {
  T x, y, phi;
};

// Frames of all links at q = (x, y, theta, r), head to tail.
template <typename T>
std::vector<LinkFrame<T>> LinkFrames(const Chain& chain, const VecX<T>& q) {
  using std::cos;
  using std::sin;
  const int n = static_cast<int>(chain.links.size());
  const int b = chain.body_link;
  if (q.size() != 3 + NumShapes(chain)) throw std::invalid_argument("q must have size 3 + s");
  std::vector<LinkFrame<T>> f(Idx(n));
  const auto len = [&chain](int j) { return chain.links[Idx(j)].length; };
  const auto sgn = [&chain](int j) { return static_cast<double>(chain.joint_signs[Idx(j)]); };
  // Headings: r_j = sign_j (phi_j - phi_{j+1}).
  f[Idx(b)].phi = q(2);
  for (int j = b + 1; j < n; ++j) f[Idx(j)].phi = f[Idx(j - 1)].phi - sgn(j - 1) * q(3 + j - 1);
  for (int j = b - 1; j >= 0; --j) f[Idx(j)].phi = f[Idx(j + 1)].phi + sgn(j) * q(3 + j);
  std::vector<T> c(Idx(n)), s(Idx(n));
  for (int j = 0; j < n; ++j) {
    c[Idx(j)] = cos(f[Idx(j)].phi);
    s[Idx(j)] = sin(f[Idx(j)].phi);
  }
  // Body link centre: origin = centre_b + d u_b.
  const double d = chain.body_position;
  f[Idx(b)].x = q(0) - d * c[Idx(b)];
  f[Idx(b)].y = q(1) - d * s[Idx(b)];
  // Towards the tail: centre_j = centre_{j-1} - l_{j-1}/2 u_{j-1} - l_j/2 u_j.
  for (int j = b + 1; j < n; ++j) {
    const double hp = 0.5 * len(j - 1), hj = 0.5 * len(j);
    f[Idx(j)].x = f[Idx(j - 1)].x - hp * c[Idx(j - 1)] - hj * c[Idx(j)];
    f[Idx(j)].y = f[Idx(j - 1)].y - hp * s[Idx(j - 1)] - hj * s[Idx(j)];
  }
  // Towards the head: centre_j = centre_{j+1} + l_{j+1}/2 u_{j+1} + l_j/2 u_j.
  for (int j = b - 1; j >= 0; --j) {
    const double hn = 0.5 * len(j + 1), hj = 0.5 * len(j);
    f[Idx(j)].x = f[Idx(j + 1)].x + hn * c[Idx(j + 1)] + hj * c[Idx(j)];
    f[Idx(j)].y = f[Idx(j + 1)].y + hn * s[Idx(j + 1)] + hj * s[Idx(j)];
  }
  return f;
}

// World contact points and rolling headings psi of the wheels, link order: (x, y, psi) per wheel.
template <typename T>
std::vector<LinkFrame<T>> WheelContacts(const Chain& chain, const VecX<T>& q) {
  using std::cos;
  using std::sin;
  const std::vector<LinkFrame<T>> f = LinkFrames(chain, q);
  const ShapeLayout at(chain);
  std::vector<LinkFrame<T>> w;
  for (std::size_t j = 0; j < chain.links.size(); ++j) {
    const T cj = cos(f[j].phi), sj = sin(f[j].phi);
    for (const Wheel& wheel : chain.links[j].wheels) {
      const double a = wheel.position, l = wheel.lateral;
      T psi = f[j].phi + wheel.axle_angle;
      for (std::size_t k = 0; k < wheel.steering.size(); ++k) {
        psi = psi + static_cast<double>(wheel.steering[k]) * q(at.steering + static_cast<int>(k));
      }
      w.push_back({f[j].x + a * cj - l * sj, f[j].y + a * sj + l * cj, psi});
    }
  }
  return w;
}

// Contact points stacked as (x_0, y_0, x_1, y_1, ...), size 2k.
template <typename T>
VecX<T> ContactVector(const Chain& chain, const VecX<T>& q) {
  const std::vector<LinkFrame<T>> w = WheelContacts(chain, q);
  VecX<T> out(Ix(2 * w.size()));
  for (std::size_t i = 0; i < w.size(); ++i) {
    out(Ix(2 * i)) = w[i].x;
    out(Ix(2 * i + 1)) = w[i].y;
  }
  return out;
}

// omega(q), k x (3+s): row w = (sin psi_w, -cos psi_w) d(contact_w)/dq, Jacobian by AD.
template <typename T>
MatX<T> ConstraintMatrixT(const Chain& chain, const VecX<T>& q) {
  using std::cos;
  using std::sin;
  const auto contact = [&chain](const auto& qq) { return ContactVector(chain, qq); };
  const std::vector<LinkFrame<T>> w = WheelContacts(chain, q);
  MatX<T> omega(Ix(w.size()), q.size());
  if (w.empty()) return omega;
  const MatX<T> jac = JacobianAD(contact, q);
  for (std::size_t i = 0; i < w.size(); ++i) {
    const Eigen::Index r = Ix(i);
    const T sp = sin(w[i].phi), cp = cos(w[i].phi);
    for (Eigen::Index k = 0; k < q.size(); ++k) {
      omega(r, k) = sp * jac(2 * r, k) - cp * jac(2 * r + 1, k);
    }
  }
  return omega;
}

// sqrt(det(W W^T)) / prod |W rows| for the k x 3 group block W (1 for k = 0).
inline double RankRatioOf(const Eigen::MatrixXd& w) {
  if (w.rows() == 0) return 1.0;
  double bound = 1.0;
  for (Eigen::Index i = 0; i < w.rows(); ++i) bound *= w.row(i).norm();
  const double gram = (w * w.transpose()).determinant();
  return std::sqrt(std::max(gram, 0.0)) / bound;
}

// Throws std::runtime_error if the group block w is rank deficient (kSingularTolerance).
inline void CheckRank(const Eigen::MatrixXd& w) {
  const double ratio = RankRatioOf(w);
  if (!(ratio > kSingularTolerance)) {
    throw std::runtime_error("singular constraint configuration: rank ratio " + std::to_string(ratio));
  }
}

// q = (0, 0, 0, r) on the scalar of r.
template <typename T>
VecX<T> GroupIdentityQ(const VecX<T>& r) {
  VecX<T> q = VecX<T>::Zero(3 + r.size());
  q.tail(r.size()) = r;
  return q;
}

// E(r), 3 x m, in the body frame (reference.h): at q = (0, 0, 0, r) body and world frames agree.
template <typename T>
MatX<T> MomentumBasisT(const Chain& chain, const VecX<T>& r) {
  const VecX<T> q0 = GroupIdentityQ(r);
  const MatX<T> w = ConstraintMatrixT(chain, q0).leftCols(3);
  MatX<T> e = MatX<T>::Zero(3, 3 - w.rows());
  if (w.rows() == 2) {
    using std::cos;
    T divisor(chain.basis_scale);
    for (const CosineFactor& f : chain.basis_divisor) divisor *= cos(r(f.shape) + f.phase);
    e(0, 0) = (w(0, 1) * w(1, 2) - w(0, 2) * w(1, 1)) / divisor;
    e(1, 0) = (w(0, 2) * w(1, 0) - w(0, 0) * w(1, 2)) / divisor;
    e(2, 0) = (w(0, 0) * w(1, 1) - w(0, 1) * w(1, 0)) / divisor;
  } else if (w.rows() == 1) {
    using std::cos;
    using std::sin;
    const LinkFrame<T> c = WheelContacts(chain, q0)[0];
    e(0, 0) = cos(c.phi);
    e(1, 0) = sin(c.phi);
    e(0, 1) = c.y;
    e(1, 1) = -c.x;
    e(2, 1) = T(1);
  } else if (w.rows() == 0) {
    e = MatX<T>::Identity(3, 3);
  }
  return e;
}

// blkdiag(R(theta), 1) E(r): the momentum directions in world coordinates at q.
template <typename T>
MatX<T> WorldMomentumBasisT(const Chain& chain, const VecX<T>& q) {
  using std::cos;
  using std::sin;
  MatX<T> e = MomentumBasisT<T>(chain, q.tail(q.size() - 3));
  const T c = cos(q(2)), s = sin(q(2));
  for (Eigen::Index j = 0; j < e.cols(); ++j) {
    const T ex = e(0, j), ey = e(1, j);
    e(0, j) = c * ex - s * ey;
    e(1, j) = s * ex + c * ey;
  }
  return e;
}

// ---- Argument checks of the double-valued entry points ----------------------------------------

// q = (0, 0, theta, r), after validating the chain and the size of r.
inline Eigen::VectorXd ShapeToQ(const Chain& chain, const Eigen::VectorXd& r, double theta = 0) {
  ValidateChain(chain);
  if (r.size() != NumShapes(chain)) throw std::invalid_argument("r must have size s");
  Eigen::VectorXd q = Eigen::VectorXd::Zero(3 + r.size());
  q(2) = theta;
  q.tail(r.size()) = r;
  return q;
}

inline void CheckQ(const Chain& chain, const Eigen::VectorXd& q) {
  ValidateChain(chain);
  if (q.size() != 3 + NumShapes(chain)) throw std::invalid_argument("q must have size 3 + s");
}

// ---- Inertia -----------------------------------------------------------------------------------

// The coordinates the kinetic energy is a weighted sum of squared rates of: per link
// (com_x, com_y, phi), then every wheel's rolling heading psi, then every rotor's heading.
template <typename T>
VecX<T> InertialCoordinates(const Chain& chain, const VecX<T>& q) {
  using std::cos;
  using std::sin;
  const std::vector<LinkFrame<T>> f = LinkFrames(chain, q);
  const std::vector<LinkFrame<T>> w = WheelContacts(chain, q);
  const ShapeLayout at(chain);
  VecX<T> out(Ix(3 * f.size() + w.size() + chain.rotors.size()));
  Eigen::Index i = 0;
  for (std::size_t j = 0; j < f.size(); ++j) {
    const double c = chain.links[j].com;
    out(i++) = f[j].x + c * cos(f[j].phi);
    out(i++) = f[j].y + c * sin(f[j].phi);
    out(i++) = f[j].phi;
  }
  for (const LinkFrame<T>& wheel : w) out(i++) = wheel.phi;
  for (std::size_t k = 0; k < chain.rotors.size(); ++k) {
    out(i++) = f[Idx(chain.rotors[k].link)].phi + q(at.rotors + static_cast<int>(k));
  }
  return out;
}

// The weights of InertialCoordinates: m, m, J per link, the wheels' and rotors' inertias.
inline std::vector<double> InertialWeights(const Chain& chain) {
  std::vector<double> w;
  for (const Link& link : chain.links) w.insert(w.end(), {link.mass, link.mass, link.inertia});
  for (const Link& link : chain.links) {
    for (const Wheel& wheel : link.wheels) w.push_back(wheel.inertia);
  }
  for (const Rotor& rotor : chain.rotors) w.push_back(rotor.inertia);
  return w;
}

// Full mass matrix: M = sum_i w_i J_i^T J_i, J_i the gradient of inertial coordinate i.
template <typename T>
MatX<T> FullMassMatrixT(const Chain& chain, const VecX<T>& q) {
  const auto coords = [&chain](const auto& qq) { return InertialCoordinates(chain, qq); };
  const MatX<T> jac = JacobianAD(coords, q);
  const std::vector<double> weights = InertialWeights(chain);
  const Eigen::Index n = q.size();
  MatX<T> m = MatX<T>::Zero(n, n);
  for (std::size_t i = 0; i < weights.size(); ++i) {
    if (weights[i] == 0.0) continue;
    for (Eigen::Index a = 0; a < n; ++a) {
      for (Eigen::Index b = 0; b < n; ++b) m(a, b) += weights[i] * (jac(Ix(i), a) * jac(Ix(i), b));
    }
  }
  return m;
}

// M(q) = P^T Mb P, P = blkdiag(R(theta)^T, 1, I_s).
template <typename T>
MatX<T> BodyMassMatrixT(const Eigen::MatrixXd& mb, const VecX<T>& q) {
  using std::cos;
  using std::sin;
  const Eigen::Index n = q.size();
  if (mb.rows() != n || mb.cols() != n) throw std::invalid_argument("Mb must be (3+s)x(3+s)");
  MatX<T> p = MatX<T>::Identity(n, n);
  const T c = cos(q(2)), s = sin(q(2));
  p(0, 0) = c;
  p(0, 1) = s;
  p(1, 0) = -s;
  p(1, 1) = c;
  const MatX<T> mbt = mb.cast<T>();
  return MatX<T>(p.transpose() * mbt * p);
}

// p = E_world(q)^T (M(q) qdot)_{0..2} (= E^T mu, mu the body-frame group momentum).
template <typename T>
VecX<T> MomentumT(const Chain& chain, const VecX<T>& q, const VecX<T>& qdot) {
  const MatX<T> e = WorldMomentumBasisT(chain, q);
  if (e.cols() == 0) return VecX<T>(0);
  const VecX<T> pg = (FullMassMatrixT(chain, q) * qdot).head(3);
  return VecX<T>(e.transpose() * pg);
}

// ---- Reconstruction ----------------------------------------------------------------------------

// [W | G] (3 x (s + m)) with qdot_group = W rdot + G p: the k world constraint rows
// omega_g qdot_g = -omega_r rdot and the m momentum rows E_w^T (M qdot)_g = p, solved for qdot_g.
// Throws std::runtime_error where the wheel rows lose rank.
template <typename T>
MatX<T> ReconstructionT(const Chain& chain, const VecX<T>& q) {
  const Eigen::Index s = q.size() - 3;
  const MatX<T> omega = ConstraintMatrixT(chain, q);
  const Eigen::Index k = omega.rows(), m = 3 - k;
  CheckRank(ValuesOf(omega.leftCols(3)));
  MatX<T> a(3, 3);
  MatX<T> rhs = MatX<T>::Zero(3, s + m);
  a.topRows(k) = omega.leftCols(3);
  rhs.topLeftCorner(k, s) = -omega.rightCols(s);
  if (m > 0) {
    const MatX<T> e = WorldMomentumBasisT(chain, q);
    const MatX<T> et_m = e.transpose() * FullMassMatrixT(chain, q).topRows(3);
    a.bottomRows(m) = et_m.leftCols(3);
    rhs.bottomLeftCorner(m, s) = -et_m.rightCols(s);
    rhs.bottomRightCorner(m, m) = MatX<T>::Identity(m, m);
  }
  return SolvePivoted<T>(a, rhs);
}

// W(q), 3 x s: the p = 0 part of the reconstruction.
template <typename T>
MatX<T> WorldVelocityMatrixT(const Chain& chain, const VecX<T>& q) {
  return ReconstructionT(chain, q).leftCols(q.size() - 3);
}

// X_i(q) = (W(q) e_i, e_i).
template <typename T>
VecX<T> VectorFieldT(const Chain& chain, const VecX<T>& q, int i) {
  const Eigen::Index s = q.size() - 3;
  if (i < 0 || i >= s) throw std::out_of_range("shape index out of range");
  const MatX<T> w = WorldVelocityMatrixT(chain, q);
  VecX<T> x = VecX<T>::Zero(q.size());
  x.head(3) = w.col(i);
  x(3 + i) = T(1);
  return x;
}

// A vector field as a generic callable (runs on any scalar).
inline auto Field(const Chain& chain, int i) {
  return [&chain, i](const auto& q) { return VectorFieldT(chain, q, i); };
}

// The bracket [f, g] = (Dg) f - (Df) g of two generic vector fields, as a generic vector field.
// Nesting brackets nests duals automatically.
template <typename F, typename G>
auto BracketOf(F f, G g) {
  return [f, g](const auto& q) {
    using T = ScalarOf<decltype(q)>;
    const VecX<T> fq = f(q);
    const VecX<T> gq = g(q);
    const VecX<T> dg_f = DirectionalDerivative(g, q, fq);
    const VecX<T> df_g = DirectionalDerivative(f, q, gq);
    return VecX<T>(dg_f - df_g);
  };
}

}  // namespace locogen::reference::internal

#endif  // LOCOGEN_TESTS_REFERENCE_REFERENCE_INL_H_
