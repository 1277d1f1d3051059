#include "locogen/dynamics/dynamics.h"

#include <stdexcept>

#include "locogen/dynamics/ldl.h"
#include "locogen/symbolic/algebra.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace locogen::gen {
namespace {

using Vec = std::vector<ir::Expr>;

// The dynamics on the IR of K, Gamma and M. v = (xi, rdot) is the reduced velocity; its p = 0 part
// v0 = S rdot, S = [K; I], and xi = K rdot + Gamma p. The kernels never form Mt for anything but the
// mass matrix itself: its entries grow like 1/det^2 next to the singular set and lose digits in
// cancellation there, so energies, momenta and torques use its factors S and M.
class Builder {
 public:
  Builder(const Plan& plan, Context& ctx, const LagrangianIR& lagrangian, const ConstraintsIR& constraints,
          const ConnectionIR& connection, const BracketsIR& brackets)
      : ctx_(ctx),
        g_(ctx.graph()),
        s_(static_cast<std::size_t>(plan.shape_dim)),
        m_(static_cast<std::size_t>(plan.momentum_dim)),
        n_(static_cast<std::size_t>(plan.velocity.size())),
        velocity_(plan.velocity),
        M_(lagrangian.M),
        W_(constraints.W),
        K_(connection.K.entries),
        Gamma_(connection.Gamma.entries),
        E_(constraints.momentum_basis),
        brackets_(brackets),
        guard_(brackets.guard) {
    for (const Factor& f : connection.Gamma.guard) AddGuard(&guard_, f);
    all_guard_ = guard_;
    for (const Factor& f : lagrangian.guard) AddGuard(&all_guard_, f);
    for (std::size_t j = 0; j < s_; ++j) {
      rdot_.push_back(g_.Var(ctx.ShapeVelocityVar(static_cast<int>(j))));
      rddot_.push_back(g_.Var(ctx.ShapeAccelerationVar(static_cast<int>(j))));
      tau_.push_back(g_.Var(ctx.TorqueVar(static_cast<int>(j))));
    }
    for (std::size_t i = 0; i < m_; ++i) p_.push_back(g_.Var(ctx.MomentumVar(static_cast<int>(i))));
    // Body velocity xi0 = K rdot, xi = xi0 + xi_p with xi_p = Gamma p.
    xi0_ = Times(K_, s_, rdot_);
    xi_p_ = Times(Gamma_, m_, p_);
    xi_ = xi0_;
    if (m_ > 0) {
      for (std::size_t a = 0; a < 3; ++a) xi_[a] = g_.Add(xi0_[a], xi_p_[a]);
    }
    v0_ = xi0_;
    v0_.insert(v0_.end(), rdot_.begin(), rdot_.end());
    v_ = xi_;
    v_.insert(v_.end(), rdot_.begin(), rdot_.end());
    Mv0_ = MTimes(v0_);
    Mv_ = m_ > 0 ? MTimes(v_) : Mv0_;
    mu0_.assign(Mv0_.begin(), Mv0_.begin() + VelocityPartition::kGroup);
    mu_.assign(Mv_.begin(), Mv_.begin() + VelocityPartition::kGroup);
  }

  const std::vector<Factor>& guard() const { return guard_; }
  const std::vector<Factor>& all_guard() const { return all_guard_; }

  // Mt = S^T M S.
  Vec MassMatrix() {
    ir::Matrix Mt(s_, Vec(s_));
    for (std::size_t i = 0; i < s_; ++i) {
      for (std::size_t j = i; j < s_; ++j) {
        Vec terms;
        for (std::size_t a = 0; a < n_; ++a) {
          for (std::size_t b = 0; b < n_; ++b) terms.push_back(g_.Mul({S(a, i), M_[a][b], S(b, j)}));
        }
        Mt[i][j] = Mt[j][i] = g_.Add(std::move(terms));
      }
    }
    return Flat(Mt);
  }

  // The paper's eq. (21): m - A^T I A (A = -K): M_rr - K^T M_xixi K.
  Vec PaperEq21() {
    Vec out;
    for (std::size_t i = 0; i < s_; ++i) {
      for (std::size_t j = 0; j < s_; ++j) {
        Vec t{M_[VelocityPartition::ShapeIndex(i)][VelocityPartition::ShapeIndex(j)]};
        for (std::size_t a = 0; a < 3; ++a) {
          for (std::size_t b = 0; b < 3; ++b) t.push_back(g_.Neg(g_.Mul({K(a, i), M_[a][b], K(b, j)})));
        }
        out.push_back(g_.Add(std::move(t)));
      }
    }
    return out;
  }

  // 1/2 v^T M v.
  ir::Expr Energy(const Vec& v, const Vec& Mv) {
    Vec t;
    for (std::size_t a = 0; a < n_; ++a) t.push_back(g_.Mul({g_.Const(GiNaC::numeric(1, 2)), v[a], Mv[a]}));
    return g_.Add(std::move(t));
  }
  ir::Expr KineticEnergy() { return Energy(v_, Mv_); }

  // C_i = sum_k d_k pi_i rdot_k - d_i T0 with pi = S^T M v0 = Mt rdot and T0 = 1/2 v0^T M v0
  // (= the Christoffel form sum_jk (d_k Mt_ij - 1/2 d_i Mt_jk) rdot_j rdot_k).
  const Vec& Coriolis() {
    if (!C_.empty()) return C_;
    const ir::Expr energy = Energy(v0_, Mv0_);
    const Vec momentum = STransposeTimes(Mv0_);
    for (std::size_t i = 0; i < s_; ++i) {
      Vec terms{g_.Neg(g_.Diff(energy, ShapeVar(i)))};
      for (std::size_t k = 0; k < s_; ++k) terms.push_back(g_.Mul(g_.Diff(momentum[i], ShapeVar(k)), rdot_[k]));
      C_.push_back(g_.Add(std::move(terms)));
    }
    return C_;
  }

  // N_k = sum_j rdot_j <mu0, H_kj> (the curvature term of the p = 0 motion), plus for systems with
  // momentum the terms linear and quadratic in p (docs/mixed-systems.md):
  //   - <Kdot_k, mu_p> - <K_k, ad*_xi0 mu_p + ad*_xip mu0 + ad*_xip mu_p>
  //   - v0^T d_k M (xi_p, 0) - 1/2 xi_p^T d_k M_xixi xi_p,      mu_p = M_xixi xi_p.
  const Vec& Nonholonomic() {
    if (!N_.empty()) return N_;
    Vec mu_p;
    if (m_ > 0) {
      for (std::size_t a = 0; a < 3; ++a) {
        Vec t;
        for (std::size_t b = 0; b < 3; ++b) t.push_back(g_.Mul(M_[a][b], xi_p_[b]));
        mu_p.push_back(g_.Add(std::move(t)));
      }
    }
    for (std::size_t k = 0; k < s_; ++k) {
      Vec terms;
      for (std::size_t j = 0; j < s_; ++j) {
        if (j == k) continue;
        for (int a = 0; a < 3; ++a) {
          terms.push_back(g_.Mul({rdot_[j], mu0_[static_cast<std::size_t>(a)],
                                  brackets_.Height(g_, static_cast<int>(k), static_cast<int>(j), a)}));
        }
      }
      if (m_ > 0) {
        const Vec kk{K(0, k), K(1, k), K(2, k)};
        for (std::size_t a = 0; a < 3; ++a) {
          for (std::size_t l = 0; l < s_; ++l) {
            terms.push_back(g_.Neg(g_.Mul({g_.Diff(K(a, k), ShapeVar(l)), rdot_[l], mu_p[a]})));
          }
        }
        for (const auto& [xi, mu] : {std::pair{xi0_, mu_p}, std::pair{xi_p_, mu0_}, std::pair{xi_p_, mu_p}}) {
          const Vec ad = CoAdjoint(xi, mu);
          for (std::size_t a = 0; a < 3; ++a) terms.push_back(g_.Neg(g_.Mul(kk[a], ad[a])));
        }
        for (std::size_t a = 0; a < n_; ++a) {
          for (std::size_t b = 0; b < 3; ++b) {
            const ir::Expr dm = g_.Diff(M_[a][b], ShapeVar(k));
            terms.push_back(g_.Neg(g_.Mul({v0_[a], dm, xi_p_[b]})));
            if (a < 3) terms.push_back(g_.Mul({g_.Const(GiNaC::numeric(-1, 2)), xi_p_[a], dm, xi_p_[b]}));
          }
        }
      }
      N_.push_back(g_.Add(std::move(terms)));
    }
    return N_;
  }

  // Range-space solve of the unreduced body-frame equations (docs/dynamics.md):
  //   M vdot = f + W^T lambda,  W vdot = -Wdot v,  f = -Mdot v + [ad*_xi mu; dl/dr + tau],
  // with M and S = W M^{-1} W^T, which stay well conditioned at the singular set (Mt does not: its
  // entries grow like 1/det^2 there and its small eigenvalue loses digits in cancellation).
  RationalMatrix ForwardDynamics() {
    std::vector<ir::Matrix> dM(s_), dW(s_);
    for (std::size_t k = 0; k < s_; ++k) {
      dM[k].assign(n_, Vec(n_));
      for (std::size_t a = 0; a < n_; ++a) {
        for (std::size_t b = a; b < n_; ++b) dM[k][a][b] = dM[k][b][a] = g_.Diff(M_[a][b], ShapeVar(k));
      }
      for (const auto& row : W_) {
        Vec d;
        for (const ir::Expr& e : row) d.push_back(g_.Diff(e, ShapeVar(k)));
        dW[k].push_back(std::move(d));
      }
    }
    const Vec ad = CoAdjoint(xi_, mu_);
    Vec f(n_);
    for (std::size_t a = 0; a < n_; ++a) {
      Vec t;
      for (std::size_t k = 0; k < s_; ++k) {
        for (std::size_t b = 0; b < n_; ++b) t.push_back(g_.Neg(g_.Mul({dM[k][a][b], rdot_[k], v_[b]})));
      }
      if (a < 3) t.push_back(ad[a]);
      if (a >= 3) {
        t.push_back(tau_[a - 3]);
        for (std::size_t b = 0; b < n_; ++b) {
          for (std::size_t c = 0; c < n_; ++c) {
            t.push_back(g_.Mul({g_.Const(GiNaC::numeric(1, 2)), v_[b], dM[a - 3][b][c], v_[c]}));
          }
        }
      }
      f[a] = g_.Add(std::move(t));
    }
    std::vector<Factor> guard = all_guard_;
    const Ldl m_ldl(g_, M_, &guard);
    const Vec y = m_ldl.Solve(g_, f);  // M^{-1} f
    const std::size_t k_rows = W_.size();
    ir::Matrix Z(k_rows);  // Z[i] = M^{-1} W_i^T
    for (std::size_t i = 0; i < k_rows; ++i) Z[i] = m_ldl.Solve(g_, W_[i]);
    ir::Matrix S(k_rows, Vec(k_rows));
    Vec rhs(k_rows);
    for (std::size_t i = 0; i < k_rows; ++i) {
      for (std::size_t j = i; j < k_rows; ++j) {
        Vec t;
        for (std::size_t a = 0; a < n_; ++a) t.push_back(g_.Mul(W_[i][a], Z[j][a]));
        S[i][j] = S[j][i] = g_.Add(std::move(t));
      }
      Vec t;
      for (std::size_t a = 0; a < n_; ++a) {
        t.push_back(g_.Neg(g_.Mul(W_[i][a], y[a])));
        for (std::size_t k = 0; k < s_; ++k) t.push_back(g_.Neg(g_.Mul({dW[k][i][a], rdot_[k], v_[a]})));
      }
      rhs[i] = g_.Add(std::move(t));
    }
    const Vec lambda = Ldl(g_, S, &guard).Solve(g_, rhs);
    Vec acc(s_);
    for (std::size_t j = 0; j < s_; ++j) {
      Vec t{y[VelocityPartition::ShapeIndex(j)]};
      for (std::size_t i = 0; i < k_rows; ++i) t.push_back(g_.Mul(Z[i][VelocityPartition::ShapeIndex(j)], lambda[i]));
      acc[j] = g_.Add(std::move(t));
    }
    return {acc, guard};
  }

  // tau = S^T M (S rddot) + C + N.
  Vec InverseDynamics() {
    Vec acc_v(n_);  // S rddot
    for (std::size_t b = 0; b < n_; ++b) {
      Vec t;
      for (std::size_t j = 0; j < s_; ++j) t.push_back(g_.Mul(S(b, j), rddot_[j]));
      acc_v[b] = g_.Add(std::move(t));
    }
    const Vec inertial = STransposeTimes(MTimes(acc_v));  // Mt rddot
    const Vec& C = Coriolis();
    const Vec& N = Nonholonomic();
    Vec tq(s_);
    for (std::size_t i = 0; i < s_; ++i) tq[i] = g_.Add({inertial[i], C[i], N[i]});
    return tq;
  }

  const Vec& BodyVelocity() const { return xi_; }

  // pdot_i = <mu, [xi, e_i] + sum_a d_a e_i rdot_a>.
  const Vec& MomentumEquation() {
    if (!pdot_.empty() || m_ == 0) return pdot_;
    for (std::size_t i = 0; i < m_; ++i) {
      Vec e{E_[i], E_[m_ + i], E_[2 * m_ + i]};
      Vec u = Se2Bracket(IrAlgebra{g_, ctx_}, xi_, e);
      for (std::size_t a = 0; a < 3; ++a) {
        Vec t{u[a]};
        for (std::size_t l = 0; l < s_; ++l) t.push_back(g_.Mul(g_.Diff(e[a], ShapeVar(l)), rdot_[l]));
        u[a] = g_.Add(std::move(t));
      }
      Vec t;
      for (std::size_t a = 0; a < 3; ++a) t.push_back(g_.Mul(mu_[a], u[a]));
      pdot_.push_back(g_.Add(std::move(t)));
    }
    return pdot_;
  }

  // xidot = K rddot + Kdot rdot (+ Gammadot p + Gamma pdot).
  Vec BodyAcceleration() {
    const Vec& pdot = MomentumEquation();
    Vec acc(3);
    for (std::size_t a = 0; a < 3; ++a) {
      Vec t;
      for (std::size_t j = 0; j < s_; ++j) {
        t.push_back(g_.Mul(K(a, j), rddot_[j]));
        for (std::size_t k = 0; k < s_; ++k) t.push_back(g_.Mul({g_.Diff(K(a, j), ShapeVar(k)), rdot_[k], rdot_[j]}));
      }
      for (std::size_t i = 0; i < m_; ++i) {
        const ir::Expr gamma = Gamma_[a * m_ + i];
        t.push_back(g_.Mul(gamma, pdot[i]));
        for (std::size_t k = 0; k < s_; ++k) t.push_back(g_.Mul({g_.Diff(gamma, ShapeVar(k)), rdot_[k], p_[i]}));
      }
      acc[a] = g_.Add(std::move(t));
    }
    return acc;
  }

 private:
  int ShapeVar(std::size_t j) const { return ctx_.ShapeVar(static_cast<int>(j)); }
  ir::Expr K(std::size_t a, std::size_t j) const { return K_[a * s_ + j]; }
  // S = dV/du over the partition (V_dep = K u, V_in = u; today S = [K; I]): v0 = S rdot.
  ir::Expr S(std::size_t a, std::size_t j) {
    const int component = static_cast<int>(a);
    for (std::size_t i = 0; i < velocity_.dependent.size(); ++i) {
      if (velocity_.dependent[i] == component) return K(i, j);
    }
    for (std::size_t u = 0; u < velocity_.inputs.size(); ++u) {
      if (velocity_.inputs[u] == component) return g_.Int(u == j ? 1 : 0);
    }
    throw std::logic_error("dynamics: velocity component " + std::to_string(a) + " is neither input nor dependent");
  }

  // The rows x cols matrix with entries entry(r, j) times x, row by row.
  template <typename Entry>
  Vec Product(std::size_t rows, std::size_t cols, Entry entry, const Vec& x) {
    Vec out(rows);
    for (std::size_t r = 0; r < rows; ++r) {
      Vec t;
      for (std::size_t j = 0; j < cols; ++j) t.push_back(g_.Mul(entry(r, j), x[j]));
      out[r] = g_.Add(std::move(t));
    }
    return out;
  }
  // A (3 x cols, row-major) times x.
  Vec Times(const Vec& a, std::size_t cols, const Vec& x) {
    return Product(
        3, cols, [&](std::size_t r, std::size_t j) { return a[r * cols + j]; }, x);
  }
  Vec MTimes(const Vec& w) {
    return Product(
        n_, n_, [&](std::size_t a, std::size_t b) { return M_[a][b]; }, w);
  }
  Vec STransposeTimes(const Vec& y) {
    return Product(
        s_, n_, [&](std::size_t i, std::size_t a) { return S(a, i); }, y);
  }
  // ad*_xi mu = (omega mu_y, -omega mu_x, mu_x v_y - mu_y v_x), xi = (v_x, v_y, omega).
  Vec CoAdjoint(const Vec& xi, const Vec& mu) {
    return {g_.Mul(xi[2], mu[1]), g_.Neg(g_.Mul(xi[2], mu[0])), g_.Sub(g_.Mul(mu[0], xi[1]), g_.Mul(mu[1], xi[0]))};
  }
  static Vec Flat(const ir::Matrix& X) {
    Vec out;
    for (const auto& row : X) out.insert(out.end(), row.begin(), row.end());
    return out;
  }

  Context& ctx_;
  ir::Graph& g_;
  std::size_t s_, m_, n_;
  const VelocityPartition& velocity_;
  const ir::Matrix& M_;
  const ir::Matrix& W_;
  const Vec& K_;
  const Vec& Gamma_;
  const Vec& E_;
  const BracketsIR& brackets_;
  std::vector<Factor> guard_, all_guard_;
  Vec rdot_, rddot_, tau_, p_;
  Vec xi0_, xi_p_, xi_, v0_, v_, Mv0_, Mv_, mu0_, mu_;
  Vec C_, N_, pdot_;
};

}  // namespace

std::vector<Quantity> DynamicsQuantities(const Plan& plan, Context& ctx, const LagrangianIR& lagrangian,
                                         const ConstraintsIR& constraints, const ConnectionIR& connection,
                                         const BracketsIR& brackets) {
  std::vector<Quantity> out;
  if (lagrangian.M.empty()) return out;
  const int s = plan.shape_dim;
  const bool mixed = !plan.kinematic();  // quantities that take the momentum
  Builder b(plan, ctx, lagrangian, constraints, connection, brackets);
  if (s > 0) {
    const std::vector<ir::Expr> mt = b.MassMatrix();
    out.push_back(MakeQuantity(QuantityId::kMassMatrix, s, s, {mt, b.all_guard()}));
    std::vector<ir::Expr> dmt;  // row s i + a, column b: d Mt_ab / d r_i
    for (int i = 0; i < s; ++i) {
      for (ir::Expr e : mt) dmt.push_back(ctx.graph().Diff(e, ctx.ShapeVar(i)));
    }
    out.push_back(MakeQuantity(QuantityId::kMassMatrixJacobian, s * s, s, {dmt, b.all_guard()}));
    if (!mixed) out.push_back(MakeQuantity(QuantityId::kPaperEq21MassMatrix, s, s, {b.PaperEq21(), b.all_guard()}));
    out.push_back(MakeQuantity(QuantityId::kCoriolis, s, 1, {b.Coriolis(), b.all_guard()}));
    out.push_back(MakeQuantity(QuantityId::kNonholonomicTerm, s, 1, {b.Nonholonomic(), b.all_guard()}, mixed, mixed));
    out.push_back(MakeQuantity(QuantityId::kForwardDynamics, s, 1, b.ForwardDynamics(), mixed, mixed));
    out.push_back(MakeQuantity(QuantityId::kInverseDynamics, s, 1, {b.InverseDynamics(), b.all_guard()}, mixed, mixed));
  }
  out.push_back(MakeQuantity(QuantityId::kKineticEnergy, 1, 1, {{b.KineticEnergy()}, b.all_guard()}, mixed, mixed));
  out.push_back(MakeQuantity(QuantityId::kBodyVelocity, 3, 1, {b.BodyVelocity(), b.guard()}, mixed, mixed));
  // With momentum the body acceleration needs pdot, hence M.
  out.push_back(MakeQuantity(QuantityId::kBodyAcceleration, 3, 1,
                             {b.BodyAcceleration(), mixed ? b.all_guard() : b.guard()}, mixed, mixed));
  if (mixed) {
    out.push_back(
        MakeQuantity(QuantityId::kMomentumEquation, plan.momentum_dim, 1, {b.MomentumEquation(), b.all_guard()}));
  }
  for (Quantity& q : out) q.closed_form = false;  // built on the IR of K and M
  return out;
}

namespace {

// The irreducible non-constant polynomial factors of e's numerator and denominator (appended once).
void CollectFactors(const GiNaC::ex& e, std::vector<GiNaC::ex>* out) {
  for (const GiNaC::ex& side : {GiNaC::numer(e), GiNaC::denom(e)}) {
    const GiNaC::ex f = GiNaC::factor(side);
    for (const GiNaC::ex& x : GiNaC::is_a<GiNaC::mul>(f) ? f : GiNaC::ex(GiNaC::lst{f})) {
      const GiNaC::ex base = GiNaC::is_a<GiNaC::power>(x) ? x.op(0) : x;
      if (GiNaC::is_a<GiNaC::numeric>(base)) continue;
      bool seen = false;
      for (const GiNaC::ex& y : *out) seen = seen || y.is_equal(base) || y.is_equal(-base);
      if (!seen) out->push_back(base);
    }
  }
}

// Orders the factors (and fixes their signs) by their value at a fixed point of the ring, not by
// GiNaC's term order, which changes between runs: the linear solve below (which of dependent
// coefficients stays free) and hence the printed kernel must not depend on it.
void SortFactors(Context& ctx, std::vector<GiNaC::ex>* factors) {
  GiNaC::exmap point;
  int k = 0;
  for (const RingVar& v : ctx.ring()) point[v.symbol] = GiNaC::numeric(1000 + 37 * k++, 1733);
  std::vector<std::pair<double, GiNaC::ex>> keyed;
  for (const GiNaC::ex& f : *factors) {
    const GiNaC::ex value = GiNaC::evalf(f.subs(point));
    double key = GiNaC::is_a<GiNaC::numeric>(value) ? GiNaC::ex_to<GiNaC::numeric>(value).to_double() : 0;
    keyed.emplace_back(std::abs(key), key < 0 ? -f : f);
  }
  std::stable_sort(keyed.begin(), keyed.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  factors->clear();
  for (auto& [key, f] : keyed) factors->push_back(f);
}

}  // namespace

std::vector<Quantity> ScaledMomentumQuantities(const Plan& plan, HalfAngleForms& forms, const Constraints& constraints,
                                               const Lagrangian& lagrangian, const Connection& connection) {
  using GiNaC::ex;
  std::vector<Quantity> out;
  if (plan.momentum_dim != 1 || lagrangian.empty() || plan.shape_dim == 0) return out;
  Context& ctx = forms.ctx();
  const std::size_t s = static_cast<std::size_t>(plan.shape_dim);
  const std::vector<ex>& e = constraints.momentum_basis[0];
  std::vector<ex> mg(3);  // M_xixi Gamma
  for (std::size_t a = 0; a < 3; ++a) {
    for (std::size_t b = 0; b < 3; ++b) mg[a] += lagrangian.M[a][b] * connection.Gamma[b][0];
  }
  std::vector<ex> sigma(s);
  for (std::size_t a = 0; a < s; ++a) {
    const std::vector<ex> k = connection.Column(static_cast<int>(a));
    // [K_a, e] = (-K_th e_y + e_th K_y, K_th e_x - e_th K_x, 0) + d_a e
    const ex u0 = -k[2] * e[1] + e[2] * k[1] + ctx.DiffShape(e[0], static_cast<int>(a));
    const ex u1 = k[2] * e[0] - e[2] * k[0] + ctx.DiffShape(e[1], static_cast<int>(a));
    const ex u2 = ctx.DiffShape(e[2], static_cast<int>(a));
    sigma[a] = GiNaC::normal(mg[0] * u0 + mg[1] * u1 + mg[2] * u2);
  }
  // Factoring large numerators dominates generation time (minutes for two_wheel_snake, whose
  // sigma_rp is not a logarithmic differential anyway): above this size the search is skipped.
  constexpr std::size_t kMaxSearchTerms = 60;
  for (const ex& x : sigma) {
    for (const ex& side : {GiNaC::expand(GiNaC::numer(x)), GiNaC::expand(GiNaC::denom(x))}) {
      if ((GiNaC::is_a<GiNaC::add>(side) ? side.nops() : 1) > kMaxSearchTerms) return out;
    }
  }
  std::vector<ex> factors;
  for (const ex& x : sigma) CollectFactors(x, &factors);
  for (const ex& x : ctx.HalfTangentFactors()) CollectFactors(x, &factors);
  SortFactors(ctx, &factors);
  // sigma_a - sum_k c_k d_a f_k / f_k = 0 identically: linear equations in the c_k.
  GiNaC::lst unknowns, equations;
  std::vector<GiNaC::symbol> c(factors.size());
  for (std::size_t k = 0; k < factors.size(); ++k) {
    c[k] = GiNaC::symbol("c" + std::to_string(k));
    unknowns.append(c[k]);
  }
  GiNaC::lst ring_symbols;
  for (const RingVar& v : ctx.ring()) ring_symbols.append(v.symbol);
  for (std::size_t a = 0; a < s; ++a) {
    ex residual = sigma[a];
    for (std::size_t k = 0; k < factors.size(); ++k) {
      residual -= c[k] * ctx.DiffShape(factors[k], static_cast<int>(a)) / factors[k];
    }
    ex numerator = GiNaC::expand(GiNaC::numer(GiNaC::normal(residual)));
    // Every coefficient of the numerator as a polynomial in the ring variables vanishes.
    std::vector<ex> pending{numerator};
    for (const ex& v : ring_symbols) {
      std::vector<ex> next;
      for (const ex& poly : pending) {
        for (int d = poly.ldegree(v); d <= poly.degree(v); ++d) {
          const ex coeff = poly.coeff(v, d);
          if (!coeff.is_zero()) next.push_back(coeff);
        }
      }
      pending = std::move(next);
    }
    for (const ex& eq : pending) equations.append(eq == 0);
  }
  ex solution;
  try {
    solution = GiNaC::lsolve(equations, unknowns);
  } catch (const std::exception&) {
    return out;  // inconsistent: no potential of this form
  }
  if (!GiNaC::is_a<GiNaC::lst>(solution) || solution.nops() != factors.size()) return out;
  // exp(-f) = |R|^(1/q), R = prod_k f_k^(-q c_k) with q the common denominator of the c_k: one
  // ring element, so that its half-angle form cancels what the factors share (1 + t^2 = 1/C^2).
  std::vector<GiNaC::numeric> exponents;
  GiNaC::numeric q = 1;
  for (std::size_t k = 0; k < factors.size(); ++k) {
    const ex ck = solution.op(k).rhs();
    // A coefficient left free by the solve multiplies a factor whose logarithmic derivative is 0.
    exponents.push_back(GiNaC::is_a<GiNaC::numeric>(ck) ? -GiNaC::ex_to<GiNaC::numeric>(ck) : 0);
    q = GiNaC::lcm(q, exponents.back().denom());
  }
  ex ring = 1;
  for (std::size_t k = 0; k < factors.size(); ++k) ring *= GiNaC::pow(factors[k], exponents[k] * q);
  ir::Graph& g = ctx.graph();
  const RationalMatrix r = forms.Matrix({GiNaC::normal(ring)});  // guarded by its denominator
  ir::Expr value = g.Call(ir::Op::kAbs, r.entries[0]);
  if (q != 1) value = g.Pow(value, GiNaC::numeric(1) / q);
  out.push_back(MakeQuantity(QuantityId::kScaledMomentumFactor, 1, 1, {{value}, r.guard}));
  out.back().closed_form = true;
  return out;
}

}  // namespace locogen::gen
