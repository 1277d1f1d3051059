// Gait design: the coefficient vector and its gaits, the model's quantities, and the objective by
// the RKMK4 reconstruction with forward sensitivities (gait_optimization.h).
//
// The discrete map differentiated here is exactly SimulateKinematic's step (simulate.h): with
// xi(t) = K(r(t)) rdot(t) and h = 2 pi / steps,
//   k1 = xi(t),  k2 = D(h/2 k1, xi(t + h/2)),  k3 = D(h/2 k2, xi(t + h/2)),  k4 = D(h k3, xi(t + h)),
//   Omega = h/6 (k1 + 2 k2 + 2 k3 + k4),  g <- g Exp(Omega),
// D(u, v) = v + [u, v]/2 + [u, [u, v]]/12 (dexp^{-1} truncated as RKMK4 needs). Tangents dX/dx
// (3 x n) are carried through every line: dxi = dK/dr_i rdot phi^T + K_i dphi^T per shape variable,
// dD = D_v dv + D_u du, dExp = J_Exp(Omega) dOmega, and the composition's two Jacobians.
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include <Eigen/Dense>

#include "gait_optimization_internal.h"
#include "locogen/runtime/se2.h"

namespace locogen::runtime {
namespace {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Mat3X = Eigen::Matrix<double, 3, Eigen::Dynamic>;

// ad_u: [u, v] = ad_u v (se2::Bracket as a matrix).
Mat3 Ad(const Vec3& u) {
  Mat3 m;
  m << 0, -u(2), u(1), u(2), 0, -u(0), 0, 0, 0;
  return m;
}

// D(u, v) as RKMK4 evaluates it, with its partial derivatives.
Vec3 DexpInv(const Vec3& u, const Vec3& v, Mat3* d_du, Mat3* d_dv) {
  const Vec3 uv = se2::Bracket(u, v);
  if (d_du != nullptr) {
    const Mat3 au = Ad(u), av = Ad(v);
    *d_dv = Mat3::Identity() + 0.5 * au + au * au / 12.0;
    *d_du = -0.5 * av - (Ad(uv) + au * av) / 12.0;
  }
  return v + 0.5 * uv + se2::Bracket(u, uv) / 12.0;
}

// 1 / k!, k = 0 .. 21 (ExpJacobian's series).
constexpr std::array<double, 22> kInverseFactorial = [] {
  std::array<double, 22> f{};
  double factorial = 1;
  for (std::size_t k = 0; k < f.size(); ++k) {
    if (k > 0) factorial *= static_cast<double>(k);
    f[k] = 1 / factorial;
  }
  return f;
}();

// d Exp / d xi of se2::Exp. With a(w) = sin(w)/w, b(w) = (1 - cos w)/w, Exp = (a x - b y, b x + a y, w);
// a' and b' by their Taylor series below |w| = 1/2 (where the closed forms cancel), to k = 10.
Mat3 ExpJacobian(const Vec3& xi) {
  const double w = xi(2);
  double a, b, da, db;
  if (std::abs(w) < 0.5) {
    a = 1;
    b = 0;
    da = 0;
    db = 0;
    double q = 1;  // w^(2k-2)
    for (int k = 1; k <= 10; ++k) {
      const double sgn = k % 2 == 0 ? 1.0 : -1.0;  // (-1)^k
      const double i2k = kInverseFactorial[static_cast<std::size_t>(2 * k)];
      const double i2k1 = kInverseFactorial[static_cast<std::size_t>(2 * k + 1)];
      a += sgn * q * w * w * i2k1;        // (-1)^k w^(2k) / (2k+1)!
      da += sgn * 2 * k * q * w * i2k1;   // (-1)^k 2k w^(2k-1) / (2k+1)!
      b -= sgn * q * w * i2k;             // (-1)^(k+1) w^(2k-1) / (2k)!
      db -= sgn * (2 * k - 1) * q * i2k;  // (-1)^(k+1) (2k-1) w^(2k-2) / (2k)!
      q *= w * w;
    }
  } else {
    const double c = std::cos(w), s = std::sin(w);
    a = s / w;
    b = (1 - c) / w;
    da = (w * c - s) / (w * w);
    db = (w * s - (1 - c)) / (w * w);
  }
  Mat3 j;
  j << a, -b, da * xi(0) - db * xi(1), b, a, db * xi(0) + da * xi(1), 0, 0, 1;
  return j;
}

}  // namespace

// ---- the model and the coefficient vector ----------------------------------------------------------

GaitDesignModel GaitDesignFromSource(const QuantitySource& source, bool thread_safe) {
  GaitDesignModel m;
  m.shape_dim = source.shape_dim;
  m.body_velocity_matrix = source.find("body-velocity-matrix");
  m.body_velocity_matrix_jacobian = source.find("body-velocity-matrix-jacobian");
  m.mass_matrix = source.find("mass-matrix");
  m.mass_matrix_jacobian = source.find("mass-matrix-jacobian");
  m.normalized_determinant = source.find("normalized-determinant");
  m.normalized_determinant_gradient = source.find("normalized-determinant-gradient");
  m.thread_safe = thread_safe;
  return m;
}

std::string MissingQuantity(const GaitDesignModel& m, const GaitProblem& p) {
  if (!m.body_velocity_matrix) return "body-velocity-matrix";
  if (!m.body_velocity_matrix_jacobian) return "body-velocity-matrix-jacobian";
  if (!m.normalized_determinant) return "normalized-determinant";
  if (!m.normalized_determinant_gradient) return "normalized-determinant-gradient";
  if (p.metric == GaitMetric::kMass && !m.mass_matrix) return "mass-matrix";
  if (p.metric == GaitMetric::kMass && !m.mass_matrix_jacobian) return "mass-matrix-jacobian";
  return "";
}

int GaitCoefficientCount(int shape_dim, int order) { return shape_dim * (2 * order + 1); }

std::vector<double> GaitCoefficients(const FourierGait& gait, int order) {
  const int n_series = 2 * order + 1;
  std::vector<double> x(static_cast<std::size_t>(GaitCoefficientCount(gait.shape_dim(), order)), 0.0);
  for (int i = 0; i < gait.shape_dim(); ++i) {
    const FourierGait::Series& s = gait.series()[static_cast<std::size_t>(i)];
    double* xi = x.data() + static_cast<std::ptrdiff_t>(i) * n_series;
    xi[0] = s.a0;
    for (int k = 1; k <= order; ++k) {
      const auto u = static_cast<std::size_t>(k - 1);
      if (u < s.cos.size()) xi[k] = s.cos[u];
      if (u < s.sin.size()) xi[order + k] = s.sin[u];
    }
  }
  return x;
}

FourierGait GaitFromCoefficients(const std::vector<double>& x, int order, const std::vector<std::string>& names) {
  const int n_series = 2 * order + 1;
  if (x.size() != static_cast<std::size_t>(GaitCoefficientCount(static_cast<int>(names.size()), order))) {
    throw std::invalid_argument("GaitFromCoefficients: wrong number of coefficients");
  }
  std::vector<FourierGait::Series> series(names.size());
  for (std::size_t i = 0; i < names.size(); ++i) {
    const double* xi = x.data() + static_cast<std::ptrdiff_t>(i) * n_series;
    series[i].a0 = xi[0];
    series[i].cos.assign(xi + 1, xi + 1 + order);
    series[i].sin.assign(xi + 1 + order, xi + 1 + 2 * order);
  }
  return FourierGait(std::move(series), names);
}

std::vector<double> ProjectGait(const Gait& gait, int order, int samples) {
  const int s = gait.shape_dim(), n_series = 2 * order + 1;
  std::vector<double> x(static_cast<std::size_t>(GaitCoefficientCount(s, order)), 0.0), r(static_cast<std::size_t>(s)),
      phi(static_cast<std::size_t>(n_series)), dphi(phi.size());
  for (int j = 0; j < samples; ++j) {
    const double t = kGaitPeriod * j / samples;
    gait.Evaluate(t, r.data(), nullptr, nullptr);
    detail::FourierBasis(t, order, phi.data(), dphi.data(), nullptr);
    for (int i = 0; i < s; ++i) {
      double* xi = x.data() + static_cast<std::ptrdiff_t>(i) * n_series;
      const double v = r[static_cast<std::size_t>(i)];
      xi[0] += v / samples;
      for (int m = 1; m < n_series; ++m) xi[m] += 2 * v * phi[static_cast<std::size_t>(m)] / samples;
    }
  }
  return x;
}

// ---- the evaluator -------------------------------------------------------------------------------------

struct GaitEvaluator::Impl {
  Impl(const GaitDesignModel& m, const GaitProblem& p)
      : model(m), problem(p), s(m.shape_dim), n_series(2 * p.order + 1), n(GaitCoefficientCount(s, p.order)) {
    const auto sz = [](int k) { return static_cast<std::size_t>(k); };
    phi.resize(sz(n_series));
    dphi.resize(sz(n_series));
    r.resize(sz(s));
    rdot.resize(sz(s));
    K.resize(sz(3 * s));
    dK.resize(sz(3 * s * s));
    M.resize(sz(s * s));
    dM.resize(sz(s * s * s));
    for (Node* node : {&n0, &nm, &ne}) {
      node->X.resize(3, n);
      node->dw.resize(n);
    }
    for (Mat3X* m3 : {&K2, &K3, &K4, &W, &G, &tmp}) m3->resize(3, n);
    dL.resize(n);
  }

  // What the objective needs at one node t: xi = K rdot, the cost integrand w = sqrt(rdot^T G rdot)
  // and (with gradients) their derivatives.
  struct Node {
    Vec3 xi;
    double w = 0;
    Mat3X X;
    Eigen::VectorXd dw;
  };

  // Evaluates node t; false where a kernel is singular or a value is not finite.
  bool At(double t, bool grad, Node* node) {
    const auto u = [](int k) { return static_cast<std::size_t>(k); };
    detail::FourierBasis(t, problem.order, phi.data(), dphi.data(), nullptr);
    detail::ShapeAt(x, s, n_series, phi.data(), dphi.data(), r.data(), rdot.data());
    if (detail::CallAt(model.body_velocity_matrix, r.data(), K.data()) != Status::kOk) return false;
    node->xi.setZero();
    for (int a = 0; a < 3; ++a) {
      for (int j = 0; j < s; ++j) node->xi(a) += K[u(a * s + j)] * rdot[u(j)];
    }
    if (!node->xi.allFinite()) return false;
    const bool mass = problem.metric == GaitMetric::kMass;
    if (mass && detail::CallAt(model.mass_matrix, r.data(), M.data()) != Status::kOk) return false;
    double q = 0;
    for (int a = 0; a < s; ++a) {
      if (!mass) {
        q += rdot[u(a)] * rdot[u(a)];
        continue;
      }
      for (int b = 0; b < s; ++b) q += rdot[u(a)] * M[u(a * s + b)] * rdot[u(b)];
    }
    node->w = std::sqrt(std::max(q, 0.0));
    if (!std::isfinite(node->w)) return false;
    if (!grad) return true;
    if (detail::CallAt(model.body_velocity_matrix_jacobian, r.data(), dK.data()) != Status::kOk) return false;
    if (mass && detail::CallAt(model.mass_matrix_jacobian, r.data(), dM.data()) != Status::kOk) return false;
    const Eigen::Map<const Eigen::RowVectorXd> phi_row(phi.data(), n_series), dphi_row(dphi.data(), n_series);
    for (int i = 0; i < s; ++i) {
      Vec3 v = Vec3::Zero();  // dK/dr_i rdot
      for (int a = 0; a < 3; ++a) {
        for (int j = 0; j < s; ++j) v(a) += dK[u((3 * i + a) * s + j)] * rdot[u(j)];
      }
      const Vec3 ki(K[u(i)], K[u(s + i)], K[u(2 * s + i)]);
      node->X.middleCols(i * n_series, n_series).noalias() = v * phi_row + ki * dphi_row;
      // dq = (rdot^T dG/dr_i rdot) phi + 2 (G rdot)_i dphi; dw = dq / (2 w) (0 where rdot = 0).
      double dq_r = 0, g_rdot = rdot[u(i)];
      if (mass) {
        g_rdot = 0;
        for (int a = 0; a < s; ++a) {
          g_rdot += M[u(i * s + a)] * rdot[u(a)];
          for (int b = 0; b < s; ++b) dq_r += rdot[u(a)] * dM[u((s * i + a) * s + b)] * rdot[u(b)];
        }
      }
      auto dw = node->dw.segment(i * n_series, n_series);
      if (node->w > 0) {
        dw = (dq_r * phi_row.transpose() + 2 * g_rdot * dphi_row.transpose()) / (2 * node->w);
      } else {
        dw.setZero();
      }
    }
    return node->X.allFinite() && node->dw.allFinite();
  }

  GaitEvaluation Evaluate(const double* coefficients, bool grad) {
    x = coefficients;
    GaitEvaluation out;
    const int steps = problem.steps;
    const double h = kGaitPeriod / steps;
    Vec3 g = Vec3::Zero();
    double L = 0;
    if (grad) {
      G.setZero();
      dL.setZero();
    }
    if (!At(0, grad, &n0)) return out;
    Mat3 du, dv;
    for (int k = 0; k < steps; ++k) {
      const double t = static_cast<double>(k) * h;
      if (!At(t + 0.5 * h, grad, &nm) || !At(t + h, grad, &ne)) return out;
      // Trapezoidal rule on the periodic nodes t_j = j h / 2, j = 0 .. 2 steps - 1.
      L += 0.5 * h * (n0.w + nm.w);
      if (grad) dL += 0.5 * h * (n0.dw + nm.dw);
      const Vec3 k1 = n0.xi;
      const Vec3 k2 = DexpInv(0.5 * h * k1, nm.xi, grad ? &du : nullptr, &dv);
      const Mat3X& K1 = n0.X;
      if (grad) {
        K2.noalias() = dv * nm.X;
        K2.noalias() += (0.5 * h) * du * K1;
      }
      const Vec3 k3 = DexpInv(0.5 * h * k2, nm.xi, grad ? &du : nullptr, &dv);
      if (grad) {
        K3.noalias() = dv * nm.X;
        K3.noalias() += (0.5 * h) * du * K2;
      }
      const Vec3 k4 = DexpInv(h * k3, ne.xi, grad ? &du : nullptr, &dv);
      if (grad) {
        K4.noalias() = dv * ne.X;
        K4.noalias() += h * du * K3;
      }
      const Vec3 omega = h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
      const Vec3 e = se2::Exp<double>(omega);
      if (grad) {
        W = (h / 6) * (K1 + 2 * K2 + 2 * K3 + K4);
        const double c = std::cos(g(2)), sn = std::sin(g(2));
        Mat3 d1, d2;
        d1 << 1, 0, -sn * e(0) - c * e(1), 0, 1, c * e(0) - sn * e(1), 0, 0, 1;
        d2 << c, -sn, 0, sn, c, 0, 0, 0, 1;
        tmp.noalias() = (d2 * ExpJacobian(omega)) * W;
        tmp.noalias() += d1 * G;
        G.swap(tmp);
      }
      g = se2::Compose<double>(g, e);
      std::swap(n0, ne);
    }
    if (!g.allFinite() || !std::isfinite(L)) return out;
    out.displacement = g;
    out.cost = L;
    const int d = problem.direction;
    const double component = problem.sign * g(d);
    const bool efficiency = problem.objective == GaitObjective::kEfficiency;
    if (efficiency && !(L > 0)) return out;  // a gait that does not move the shape
    out.objective = efficiency ? component / L : component;
    if (grad) {
      out.d_displacement = G;
      out.d_cost = dL;
      const Eigen::VectorXd d_component = problem.sign * G.row(d).transpose();
      out.d_objective = efficiency ? Eigen::VectorXd((d_component * L - component * dL) / (L * L)) : d_component;
      if (!out.d_objective.allFinite()) return out;
    }
    out.ok = std::isfinite(out.objective);
    return out;
  }

  const GaitDesignModel model;  // a copy: callers may pass a temporary
  GaitProblem problem;
  int s, n_series, n;
  const double* x = nullptr;
  std::vector<double> phi, dphi, r, rdot, K, dK, M, dM;
  Node n0, nm, ne;
  Mat3X K2, K3, K4, W, G, tmp;
  Eigen::VectorXd dL;
};

GaitEvaluator::GaitEvaluator(const GaitDesignModel& model, const GaitProblem& problem)
    : impl_(new Impl(model, problem)) {}

GaitEvaluator::~GaitEvaluator() { delete impl_; }

int GaitEvaluator::num_coefficients() const noexcept { return impl_->n; }

GaitEvaluation GaitEvaluator::Evaluate(const double* x, bool gradients) { return impl_->Evaluate(x, gradients); }

}  // namespace locogen::runtime
