#include "locogen/inertia/inertia.h"

#include <array>
#include <random>

#include <Eigen/LU>

#include "locogen/eval/evaluator.h"
#include "locogen/symbolic/algebra.h"

#include <algorithm>

#include <string>

namespace locogen::gen {

using GiNaC::ex;

namespace {

[[noreturn]] void ThrowSingular(const Context& ctx, unsigned best, std::size_t n, bool user_supplied,
                                const std::vector<bool>& zero_column);

// The forward dynamics solve M y = f (the range-space method, see dynamics.h), so M must be
// invertible somewhere. A matrix singular at every configuration (masses and inertias on too few
// links, an all-zero user matrix) is detected exactly: its rank at two rational points of the
// ring (every ring variable a distinct positive rational) is below 3 + s at both.
void CheckInvertible(const Context& ctx, const std::vector<std::vector<ex>>& M, bool user_supplied) {
  const std::size_t n = M.size();
  unsigned best = 0;
  bool evaluated = false;
  for (int sample = 0; sample < 2; ++sample) {
    GiNaC::exmap at;
    long k = 0;
    for (const RingVar& v : ctx.ring()) {
      ++k;
      at[v.symbol] = sample == 0 ? GiNaC::numeric(2 * k + 1, 3 * k + 4) : GiNaC::numeric(5 * k + 3, 2 * k + 7);
    }
    GiNaC::matrix values(static_cast<unsigned>(n), static_cast<unsigned>(n));
    bool ok = true;
    for (std::size_t i = 0; i < n && ok; ++i) {
      for (std::size_t j = 0; j < n && ok; ++j) {
        try {
          const ex v = GiNaC::normal(M[i][j].subs(at));
          ok = GiNaC::is_a<GiNaC::numeric>(v);
          if (ok) values(static_cast<unsigned>(i), static_cast<unsigned>(j)) = v;
        } catch (const std::exception&) {
          ok = false;  // a pole at this point
        }
      }
    }
    if (!ok) continue;
    evaluated = true;
    best = std::max(best, values.rank());
  }
  if (!evaluated || best == n) return;
  std::vector<bool> zero(n, true);  // a velocity no kinetic energy depends on
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < n; ++j) zero[j] = zero[j] && GiNaC::normal(M[i][j]).is_zero();
  }
  ThrowSingular(ctx, best, n, user_supplied, zero);
}

// The same test for M on the IR (no exact phase): its rank at two random shapes at the default
// parameters, evaluated in 40 digits, with a relative threshold far below any physical inertia
// ratio and far above the rounding.
void CheckInvertibleIR(Context& ctx, const ir::Matrix& M) {
  const std::size_t n = M.size();
  std::vector<ir::Expr> roots;
  for (const auto& row : M) roots.insert(roots.end(), row.begin(), row.end());
  std::mt19937 rng(20261217);
  long best = 0;
  std::vector<bool> zero(n, true);
  for (int sample = 0; sample < 2; ++sample) {
    const std::vector<double> vars = ctx.SampleVars(rng);
    const std::vector<GiNaC::numeric> x = EvaluateIRExact(ctx.graph(), roots, vars, 40);
    Eigen::MatrixXd values(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
    for (std::size_t i = 0; i < n * n; ++i) {
      values(static_cast<Eigen::Index>(i / n), static_cast<Eigen::Index>(i % n)) = x[i].to_double();
      zero[i % n] = zero[i % n] && x[i].is_zero();
    }
    Eigen::FullPivLU<Eigen::MatrixXd> lu(values);
    lu.setThreshold(1e-12);
    best = std::max(best, static_cast<long>(lu.rank()));
  }
  if (best < static_cast<long>(n)) ThrowSingular(ctx, static_cast<unsigned>(best), n, false, zero);
}

[[noreturn]] void ThrowSingular(const Context& ctx, unsigned best, std::size_t n, bool user_supplied,
                                const std::vector<bool>& zero_column) {
  const ModelSpec& spec = ctx.spec();
  const std::string rank = "rank " + std::to_string(best) + " of " + std::to_string(n);
  if (user_supplied) {
    throw SpecError(spec.lagrangian->loc,
                    "the lagrangian matrix is singular at every configuration (" + rank +
                        "); the dynamics need it invertible (a positive definite kinetic energy)");
  }
  // A rotor or a steering variable that no kinetic energy depends on: more link masses cannot
  // help, its own part needs an inertia.
  for (std::size_t j = 0; j < spec.shape.size() && VelocityPartition::ShapeIndex(j) < n; ++j) {
    if (!zero_column[VelocityPartition::ShapeIndex(j)]) continue;
    const ShapeVariable& v = spec.shape[j];
    if (v.kind == ShapeKind::kRotor) {
      const Rotor& r = spec.rotors[static_cast<std::size_t>(v.index)];
      throw SpecError(r.loc, "the rotor '" + r.name + "' has no inertia, so no kinetic energy depends on its angle " +
                                 v.name + " and the reduced Lagrangian matrix M is singular (" + rank +
                                 "); the dynamics need M invertible: give the rotor an inertia");
    }
    if (v.kind == ShapeKind::kSteering) {
      const Steering& st = spec.steering[static_cast<std::size_t>(v.index)];
      throw SpecError(st.loc, "the steering variable '" + st.name +
                                  "' turns only wheels without inertia, so no kinetic energy depends on it and the "
                                  "reduced Lagrangian matrix M is singular (" +
                                  rank + "); the dynamics need M invertible: give the wheels it steers an inertia");
    }
  }
  throw SpecError(spec.links_loc,
                  "the link masses and inertias give a reduced Lagrangian matrix M that is "
                  "singular at every configuration (" +
                      rank +
                      "); the dynamics need M invertible: give more links a mass and an inertia "
                      "(every link with both suffices), or none for a kinematic model");
}

// The kinetic energy's matrix over V = (xi, rdot), written once for both algebras:
// M = sum over links i of m_i E_i^T E_i + J_i e_i e_i^T, E_i (2 x n) the velocity of link i's
// centre of mass p_i over V (xi part [I, J p_i], rdot part d p_i / d r), e_i (1 x n) its angular
// velocity (1 for theta, the heading's coefficients for rdot), plus J e e^T of every wheel
// assembly and rotor (pure rotations about vertical axes). `pose(i)` is link i's {x, y, cos, sin}
// of its heading in the algebra; `parts` the spinning parts. Each entry of the upper triangle is
// the sum of its terms (M[b][a] = M[a][b]); empty if no part has a mass or an inertia. The ring
// normalises the centre of mass before differentiating it (its boundary, A::Boundary).
template <class A, class PoseFn>
std::vector<std::vector<typename A::T>> LinkLagrangian(const A& a, const Context& ctx, const Kinematics& kin,
                                                       const std::vector<SpinningPart>& parts, PoseFn pose) {
  using T = typename A::T;
  const ModelSpec& spec = ctx.spec();
  const int s = ctx.shape_dim();
  const std::size_t n = static_cast<std::size_t>(VelocityPartition::SizeOf(s));
  std::vector<std::vector<std::vector<T>>> terms(n, std::vector<std::vector<T>>(n));
  bool any = false;
  const auto rotation_row = [&](const std::vector<int>& heading_of) {
    std::vector<T> w(n, a.Zero());
    w[2] = a.Int(1);
    for (int j = 0; j < s; ++j)
      w[VelocityPartition::ShapeIndex(static_cast<std::size_t>(j))] = a.Int(heading_of[static_cast<std::size_t>(j)]);
    return w;
  };
  for (std::size_t i = 0; i < kin.links.size(); ++i) {
    const Link& link = spec.links[i];
    const T mass = a.Param(link.mass.value), inertia = a.Param(link.inertia.value);
    if (a.IsZero(mass) && a.IsZero(inertia)) continue;
    any = true;
    const T com = a.Param(link.com.value);
    const auto [x, y, c, sn] = pose(i);
    const T px = a.Boundary(a.Add(x, a.Mul(com, c))), py = a.Boundary(a.Add(y, a.Mul(com, sn)));
    std::vector<T> ex_row(n, a.Zero()), ey_row(n, a.Zero());
    ex_row[0] = a.Int(1);
    ey_row[1] = a.Int(1);
    ex_row[2] = a.Neg(py);  // J p = (-p_y, p_x)
    ey_row[2] = px;
    for (int j = 0; j < s; ++j) {
      ex_row[VelocityPartition::ShapeIndex(static_cast<std::size_t>(j))] = a.DiffShape(px, j);
      ey_row[VelocityPartition::ShapeIndex(static_cast<std::size_t>(j))] = a.DiffShape(py, j);
    }
    const std::vector<T> w_row = rotation_row(kin.links[i].heading_of);
    for (std::size_t r = 0; r < n; ++r) {
      for (std::size_t q = r; q < n; ++q) {
        terms[r][q].push_back(a.Mul(mass, a.Add(a.Mul(ex_row[r], ex_row[q]), a.Mul(ey_row[r], ey_row[q]))));
        terms[r][q].push_back(a.Product({inertia, w_row[r], w_row[q]}));
      }
    }
  }
  for (const SpinningPart& part : parts) {
    const T inertia = a.Param(part.inertia);
    if (a.IsZero(inertia)) continue;
    any = true;
    const std::vector<T> w_row = rotation_row(part.heading_of);
    for (std::size_t r = 0; r < n; ++r) {
      for (std::size_t q = r; q < n; ++q) terms[r][q].push_back(a.Product({inertia, w_row[r], w_row[q]}));
    }
  }
  if (!any) return {};
  std::vector<std::vector<T>> M(n, std::vector<T>(n, a.Zero()));
  for (std::size_t r = 0; r < n; ++r) {
    for (std::size_t q = r; q < n; ++q) M[r][q] = M[q][r] = a.Sum(std::move(terms[r][q]));
  }
  return M;
}

}  // namespace

std::vector<SpinningPart> SpinningParts(const Context& ctx, const Kinematics& kin) {
  const ModelSpec& spec = ctx.spec();
  std::vector<SpinningPart> out;
  for (const WheelGeometry& w : kin.wheels) {
    out.push_back({spec.links[static_cast<std::size_t>(w.link)].wheels[static_cast<std::size_t>(w.index)].inertia.value,
                   w.heading_of});
  }
  for (std::size_t r = 0; r < kin.rotors.size(); ++r) {
    out.push_back({spec.rotors[r].inertia.value, kin.rotors[r].heading_of});
  }
  return out;
}

Lagrangian ComputeLagrangian(Context& ctx, const Kinematics& kin) {
  const ModelSpec& spec = ctx.spec();
  const std::size_t n = static_cast<std::size_t>(VelocityPartition::SizeOf(spec.shape_dim()));
  Lagrangian l;
  if (spec.lagrangian) {
    l.user_supplied = true;
    l.M.assign(n, std::vector<ex>(n));
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t j = 0; j < n; ++j) {
        const SpecExpr& e = spec.lagrangian->matrix[i][j];
        l.M[i][j] = GiNaC::normal(ctx.ShapeExprToRing(e.value, e.loc));
      }
    }
    CheckInvertible(ctx, l.M, /*user_supplied=*/true);
    return l;
  }
  std::vector<std::vector<ex>> M =
      LinkLagrangian(RingAlgebra{ctx}, ctx, kin, SpinningParts(ctx, kin), [&kin](std::size_t i) {
        const LinkPose& p = kin.links[i];
        return std::array<ex, 4>{p.centre.x, p.centre.y, p.heading.c, p.heading.s};
      });
  if (M.empty()) return l;
  for (auto& row : M) {
    for (ex& e : row) e = GiNaC::normal(e);
  }
  CheckInvertible(ctx, M, /*user_supplied=*/false);
  l.M = std::move(M);
  l.from_links = true;
  return l;
}

Lagrangian LagrangianStructure(const Context& ctx, const Kinematics& kin) {
  Lagrangian l;
  for (const Link& link : ctx.spec().links) {
    l.from_links = l.from_links || !link.mass.value.is_zero() || !link.inertia.value.is_zero();
  }
  for (const SpinningPart& part : SpinningParts(ctx, kin)) l.from_links = l.from_links || !part.inertia.is_zero();
  return l;
}

namespace {

// The same on the IR of the link poses (no exact phase).
ir::Matrix LagrangianFromPoses(Context& ctx, const Kinematics& kin, const std::vector<IrPose>& poses) {
  return LinkLagrangian(IrAlgebra{ctx.graph(), ctx}, ctx, kin, SpinningParts(ctx, kin), [&poses](std::size_t i) {
    const IrPose& p = poses[i];
    return std::array<ir::Expr, 4>{p.x, p.y, p.c, p.s};
  });
}

}  // namespace

LagrangianIR LagrangianOnIR(const Plan& plan, HalfAngleForms& forms, const Lagrangian& lag, const Kinematics& kin,
                            const std::vector<IrPose>& poses) {
  LagrangianIR out;
  if (lag.empty()) return out;
  const std::size_t n = static_cast<std::size_t>(plan.velocity.size());
  const bool structured = !plan.connection_closed_form && !lag.user_supplied;
  if (structured) {
    out.M = LagrangianFromPoses(forms.ctx(), kin, poses);
    if (lag.M.empty()) CheckInvertibleIR(forms.ctx(), out.M);
  } else {
    out.M.assign(n, std::vector<ir::Expr>(n));
    for (std::size_t a = 0; a < n; ++a) {
      const RationalMatrix row = forms.Matrix(lag.M[a]);
      for (std::size_t b = 0; b < n; ++b) out.M[a][b] = row.entries[b];
      for (const Factor& f : row.guard) AddGuard(&out.guard, f);
    }
  }
  std::vector<ir::Expr> flat;
  for (const auto& row : out.M) flat.insert(flat.end(), row.begin(), row.end());
  out.quantities.push_back(MakeQuantity(QuantityId::kLagrangianMatrix, static_cast<int>(n), static_cast<int>(n),
                                        {flat, out.guard}, /*variant=*/lag.user_supplied));
  out.quantities.back().closed_form = !structured;
  return out;
}

}  // namespace locogen::gen
