#include "locogen/constraints/constraints.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <sstream>

#include "locogen/eval/evaluator.h"
#include "locogen/ir/matrix.h"
#include "locogen/ir/text.h"
#include "locogen/symbolic/algebra.h"
#include "zero_set.h"

namespace locogen::gen {
namespace {

using GiNaC::ex;

// The exact rational value of a finite double (GiNaC::numeric(double) is a CLN float, whose
// arithmetic throws on underflow for tiny defaults).
GiNaC::numeric ExactValue(double v) {
  if (v == 0) return 0;
  int exponent = 0;
  const double mantissa = std::frexp(v, &exponent);  // v = mantissa * 2^exponent, |m| in [0.5, 1)
  const auto digits = static_cast<long>(std::ldexp(mantissa, 53));
  return GiNaC::numeric(digits) * GiNaC::numeric(2).power(exponent - 53);
}

// The value of a ring element at the default parameters and a few fixed irrational-ish shapes,
// with the half-angle tangents substituted.
bool VanishesAtDefaults(const Context& ctx, const ex& e) {
  GiNaC::exmap defaults;
  for (int k = 0; k < static_cast<int>(ctx.spec().parameters.size()); ++k) {
    defaults[ctx.Param(k)] = ExactValue(ctx.spec().parameters[static_cast<std::size_t>(k)].default_value);
  }
  const ex at = GiNaC::normal(e.subs(defaults));
  return at.is_zero();
}

// A polynomial in the parameters that is nonzero for every admissible parameter value: all its
// terms have one sign and only positive parameters.
bool SignDefinite(const Context& ctx, const ex& e) {
  const ex x = GiNaC::expand(GiNaC::normal(e));
  if (x.is_zero() || !GiNaC::is_a<GiNaC::numeric>(GiNaC::denom(x))) return false;
  int sign = 0;
  for (const ex& term : GiNaC::is_a<GiNaC::add>(x) ? x : GiNaC::ex(GiNaC::lst{x})) {
    GiNaC::numeric c = 1;
    for (const ex& f : GiNaC::is_a<GiNaC::mul>(term) ? term : GiNaC::ex(GiNaC::lst{term})) {
      const ex base = GiNaC::is_a<GiNaC::power>(f) ? f.op(0) : f;
      if (GiNaC::is_a<GiNaC::numeric>(f)) {
        c *= GiNaC::ex_to<GiNaC::numeric>(f);
        continue;
      }
      const int r = ctx.RingIndex(base);
      if (r < 0 || ctx.ring()[static_cast<std::size_t>(r)].kind != RingVar::kParam ||
          !ctx.ring()[static_cast<std::size_t>(r)].positive) {
        return false;
      }
    }
    const int s = c > 0 ? 1 : -1;
    if (sign != 0 && s != sign) return false;
    sign = s;
  }
  return true;
}

// For two wheels, E = w1 x w2 = h E' with h the gcd of E's numerators (polynomials in the
// half-angle tangents). |E|^2 = h^2 Q / D^2 with Q = |E' D/D_i|^2 (D without real zeros) vanishes
// where h does and where E' = 0. The factors of Q are returned if Q vanishes nowhere on the circle,
// for every admissible parameter value: proved when E depends on one shape angle, by two
// components of E' whose resultant in its tangent t is sign-definite in positive parameters (no
// common finite root) and Q's leading coefficient in t (its value at the angle pi) likewise.
// Empty otherwise (its zero set is then listed in the singular set).
std::vector<ex> NonvanishingPart(const Context& ctx, const std::vector<ex>& e) {
  std::vector<ex> numerators;
  ex h = 0;
  for (const ex& x : e) {
    numerators.push_back(GiNaC::numer(x));
    h = h.is_zero() ? numerators.back() : GiNaC::gcd(h, numerators.back());
  }
  int angle = -1;
  for (int a = 0; a < ctx.num_angles(); ++a) {
    bool uses = false;
    for (const ex& x : e) uses = uses || x.has(ctx.angle(a).t);
    if (!uses) continue;
    if (angle >= 0) return {};  // more than one angle: not attempted
    angle = a;
  }
  if (angle < 0 || h.is_zero()) return {};
  const GiNaC::symbol& t = ctx.angle(angle).t;
  std::vector<ex> reduced;  // E'
  for (const ex& n : numerators) reduced.push_back(GiNaC::expand(GiNaC::normal(n / h)));
  bool finite = false;
  for (std::size_t i = 0; i < 3 && !finite; ++i) {
    for (std::size_t j = i + 1; j < 3 && !finite; ++j) {
      if (reduced[i].is_zero() || reduced[j].is_zero()) continue;
      finite = SignDefinite(ctx, GiNaC::resultant(reduced[i], reduced[j], t));
    }
  }
  const ex q = GiNaC::expand(
      GiNaC::normal(GiNaC::numer(GiNaC::normal(e[0] * e[0] + e[1] * e[1] + e[2] * e[2])) / GiNaC::pow(h, 2)));
  if (!finite || !SignDefinite(ctx, q.lcoeff(t))) return {};
  std::vector<ex> out;
  const ex factored = GiNaC::factor(q);
  for (const ex& f : GiNaC::is_a<GiNaC::mul>(factored) ? factored : GiNaC::ex(GiNaC::lst{factored})) {
    const ex base = GiNaC::is_a<GiNaC::power>(f) ? f.op(0) : f;
    if (!GiNaC::is_a<GiNaC::numeric>(base)) out.push_back(base);
  }
  return out;
}

// The multiplicity of the factor f in the polynomial x (x expanded, f irreducible).
int Multiplicity(const ex& x, const ex& f) {
  int k = 0;
  ex q;
  for (ex rest = x; GiNaC::divide(rest, f, q); rest = q) ++k;
  return k;
}

// The momentum basis of two wheel constraints: E = w1 x w2 with its removable common factor
// divided out. w1 x w2 spans ker omega_xi wherever the two rows are independent, but its
// components can share a factor in the shape (the snakeboard's -2 cos phi) whose zeros are not
// zeros of the line ker omega_xi, which extends smoothly through them; a basis with that factor
// makes Gamma = E (E^T M_xixi E)^{-1} and the momentum equation singular there, and a gait
// through them inaccurate. With E = P / D, D = prod_a (1 + t_a^2)^{n_a} (t_a = tan(r_a / 2)),
// each P_i a polynomial of degree <= 2 n_a in t_a, a common factor of E is a common factor h of
// the P_i together with a zero at r_a = pi of order z_a = 2 n_a - max_i deg_a P_i (P's zero at
// t_a = infinity). E' = (P / h) / prod_a (1 + t_a^2)^{b_a} is a trigonometric polynomial of the
// full angles when the degree removed in t_a, deg_a h + u_a (u_a <= z_a of the zeros at pi), is
// even: b_a = n_a - (deg_a h + u_a) / 2. Factors of h that would leave an odd degree are kept (their
// zeros stay zeros of E and of |E|^2, in the singular set). Shape-independent factors stay.
std::vector<ex> RemoveCommonFactor(const Context& ctx, const std::vector<ex>& e) {
  std::vector<ex> numer, denom;
  for (const ex& x : e) {
    const ex nd = GiNaC::numer_denom(GiNaC::normal(x));
    numer.push_back(GiNaC::expand(nd.op(0)));
    denom.push_back(nd.op(1));
  }
  ex d = 1;
  for (const ex& x : denom) d = GiNaC::lcm(d, x);
  std::vector<ex> p;
  ex h = 0;
  for (std::size_t i = 0; i < e.size(); ++i) {
    p.push_back(GiNaC::expand(GiNaC::normal(numer[i] * d / denom[i])));
    if (!p.back().is_zero()) h = h.is_zero() ? p.back() : GiNaC::gcd(h, p.back());
  }
  if (h.is_zero()) return e;
  // The shape-dependent irreducible factors of h, with multiplicity.
  std::vector<ex> factors;
  const ex factored = GiNaC::factor(h);
  for (const ex& f : GiNaC::is_a<GiNaC::mul>(factored) ? factored : GiNaC::ex(GiNaC::lst{factored})) {
    const bool power = GiNaC::is_a<GiNaC::power>(f);
    const ex base = power ? f.op(0) : f;
    bool shape = false;
    for (int a = 0; a < ctx.num_angles(); ++a) shape = shape || base.has(ctx.angle(a).t);
    if (!shape) continue;
    const long k = power ? GiNaC::ex_to<GiNaC::numeric>(f.op(1)).to_long() : 1;
    for (long j = 0; j < k; ++j) factors.push_back(GiNaC::expand(base));
  }
  const int n_angles = ctx.num_angles();
  std::vector<int> n(static_cast<std::size_t>(n_angles)), z(n.size());
  for (int a = 0; a < n_angles; ++a) {
    const GiNaC::symbol& t = ctx.angle(a).t;
    n[static_cast<std::size_t>(a)] = Multiplicity(GiNaC::expand(d), GiNaC::expand(1 + t * t));
    int deg = 0;
    for (const ex& x : p) deg = std::max(deg, x.degree(t));
    z[static_cast<std::size_t>(a)] = std::max(0, 2 * n[static_cast<std::size_t>(a)] - deg);
  }
  // Drop factors until every angle's removed degree can be made even with its zeros at pi.
  const auto degree_removed = [&](int a) {
    int deg = 0;
    for (const ex& f : factors) deg += f.degree(ctx.angle(a).t);
    return deg;
  };
  for (bool changed = true; changed;) {
    changed = false;
    for (int a = 0; a < n_angles && !changed; ++a) {
      if (degree_removed(a) % 2 == 0 || z[static_cast<std::size_t>(a)] > 0) continue;
      for (std::size_t i = 0; i < factors.size(); ++i) {
        if (factors[i].degree(ctx.angle(a).t) % 2 == 1) {
          factors.erase(factors.begin() + static_cast<std::ptrdiff_t>(i));
          changed = true;
          break;
        }
      }
    }
  }
  ex removed = 1;
  for (const ex& f : factors) removed *= f;
  ex scale = 1;
  bool reduced = !factors.empty();
  for (int a = 0; a < n_angles; ++a) {
    const std::size_t ua = static_cast<std::size_t>(a);
    const int deg = degree_removed(a);
    const int u = (deg + z[ua]) % 2 == 0 ? z[ua] : z[ua] - 1;  // zeros at pi removed
    reduced = reduced || u > 0;
    scale *= GiNaC::pow(1 + ctx.angle(a).t * ctx.angle(a).t, n[ua] - (deg + u) / 2);
  }
  if (!reduced) return e;
  std::vector<ex> out;
  for (const ex& x : p) out.push_back(GiNaC::normal(x / removed / scale));
  return out;
}

}  // namespace

Constraints ComputeConstraints(Context& ctx, const Kinematics& kin) {
  const ModelSpec& spec = ctx.spec();
  const int s = spec.shape_dim();

  Constraints c;
  for (const WheelGeometry& w : kin.wheels) {
    std::vector<ex> row = WheelRow(RingAlgebra{ctx}, s, w.rolling.s, -w.rolling.c, w.contact.x, w.contact.y);
    for (std::size_t j = 2; j < row.size(); ++j) row[j] = GiNaC::normal(row[j]);  // the ring's boundary
    c.body_rows.push_back(std::move(row));
    c.heading_of.push_back(w.heading_of);
    c.axle_angle.push_back(w.axle);
  }
  const std::size_t k = c.body_rows.size();
  auto row3 = [&](std::size_t i) { return std::vector<ex>{c.body_rows[i][0], c.body_rows[i][1], c.body_rows[i][2]}; };
  if (k == 3) {
    c.determinant = GiNaC::normal(Det3(RingAlgebra{ctx}, row3(0), row3(1), row3(2)));
  } else if (k == 2) {
    // E = w1 x w2 spans ker omega_xi (its removable common factor divided out, RemoveCommonFactor);
    // the rank condition is |E|^2 (for w1 x w2 itself: the Gram determinant of the rows).
    const std::vector<ex> a = row3(0), b = row3(1);
    std::vector<ex> w1xw2 = Cross(RingAlgebra{ctx}, a, b);
    for (ex& x : w1xw2) x = GiNaC::normal(x);
    const std::vector<ex> e = RemoveCommonFactor(ctx, w1xw2);
    c.momentum_basis.push_back(e);
    c.determinant = GiNaC::normal(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]);
    c.never_zero_factors = NonvanishingPart(ctx, e);
  } else if (k == 1) {
    // Roll along the wheel, and spin about its contact point w: (w_y, -w_x, 1).
    const WheelGeometry& w = kin.wheels[0];
    c.momentum_basis.push_back({w.rolling.c, w.rolling.s, 0});
    c.momentum_basis.push_back({w.contact.y, GiNaC::normal(-w.contact.x), 1});
    const std::vector<ex> a = row3(0);
    c.determinant = GiNaC::normal(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
  } else {
    c.momentum_basis = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    c.determinant = 1;
  }
  if (k < 2) return c;  // omega_xi has full rank everywhere
  // The factors of the rank condition are the expected denominators of everything derived from K.
  const ex factored = GiNaC::factor(GiNaC::numer(c.determinant));
  for (const ex& f : GiNaC::is_a<GiNaC::mul>(factored) ? factored : GiNaC::ex(GiNaC::lst{factored})) {
    const ex base = GiNaC::is_a<GiNaC::power>(f) ? f.op(0) : f;
    if (!GiNaC::is_a<GiNaC::numeric>(base)) c.determinant_factors.push_back(base);
  }
  const std::string what = k == 3 ? "the determinant of their SE(2) block" : "the cross product of their SE(2) rows";
  if (c.determinant.is_zero()) {
    throw SpecError(spec.links_loc,
                    "the " + std::to_string(k) + " wheel constraints are dependent at every configuration (" + what +
                        " is identically zero: e.g. all axles meet in one point or are parallel for every "
                        "shape), so the reconstruction equation does not exist anywhere");
  }
  if (VanishesAtDefaults(ctx, c.determinant)) {
    throw SpecError(spec.links_loc, "the " + std::to_string(k) +
                                        " wheel constraints are dependent at every configuration for the default "
                                        "parameter values (" +
                                        what + " vanishes identically there)");
  }
  return c;
}

namespace {

// Above this many nodes (the size of the expression printed as a tree) a factor is described in
// words instead of printed.
constexpr double kMaxDescribedNodes = 4000;
// A polynomial condition longer than this is named, not printed (locogen latex prints it).
constexpr std::size_t kMaxPrintedChars = 240;

// Human-readable zero set of one determinant factor.
SingularCondition DescribeFactor(const Context& ctx, ir::Graph& g, const Factor& f) {
  const ir::Node n = g.node(f.expr);
  SingularCondition c;
  c.factor = f.expr;
  auto linear = [&](ir::Expr arg, bool tex) {
    // arg = 1/2 * (sum of +-vars and parameter angles)
    std::ostringstream os;
    auto [half, sum] = g.SplitCoefficient(arg);
    std::vector<ir::Expr> terms;
    if (g.node(sum).op == ir::Op::kAdd) {
      terms = g.node(sum).args;
    } else {
      terms = {sum};
    }
    bool first = true;
    for (ir::Expr t : terms) {
      auto [k, rest] = g.SplitCoefficient(t);
      std::string name = "(parameter angle)";
      if (g.node(rest).op == ir::Op::kVar) {
        const VarInfo& v = ctx.vars()[static_cast<std::size_t>(g.node(rest).var)];
        name = tex ? v.latex : v.name;
      }
      if (k < 0) {
        os << (first ? "-" : " - ");
      } else if (!first) {
        os << " + ";
      }
      os << name;
      first = false;
    }
    return os.str();
  };
  if (f.trig_atom && (n.op == ir::Op::kSin || n.op == ir::Op::kCos)) {
    const std::string lhs = linear(n.args[0], false), lhs_tex = linear(n.args[0], true);
    const bool sine = n.op == ir::Op::kSin;
    if (g.SplitCoefficient(n.args[0]).first == GiNaC::numeric(1, 2)) {  // sin or cos of a half sum
      c.text = lhs + (sine ? " = 0" : " = pi") + " (mod 2 pi)";
      c.latex = lhs_tex + (sine ? " \\equiv 0" : " \\equiv \\pi") + " \\pmod{2\\pi}";
    } else {  // of a whole sum
      c.text = lhs + (sine ? " = 0" : " = pi/2") + " (mod pi)";
      c.latex = lhs_tex + (sine ? " \\equiv 0" : " \\equiv \\tfrac{\\pi}{2}") + " \\pmod{\\pi}";
    }
  } else {
    const double size = ir::TreeSize(g, f.expr);
    const ir::Node& top = g.node(f.expr);
    const std::size_t terms = top.op == ir::Op::kAdd ? top.args.size() : 1;
    const std::string poly = size > kMaxDescribedNodes ? "" : ir::TextOf(g, f.expr, [&ctx](int v) {
      return ctx.vars()[static_cast<std::size_t>(v)].name;
    });
    if (!poly.empty() && poly.size() <= kMaxPrintedChars) {
      c.text = poly + " = 0";
    } else {
      // Printed as a tree, a long factor (a structured cofactor expansion on the IR, or a
      // polynomial of many terms) says nothing to a reader.
      char text[200];
      std::snprintf(text, sizeof text,
                    "a polynomial factor of the constraint determinant = 0 (%zu terms, %.0f operations as a tree: "
                    "the kernel ConstraintDeterminant evaluates it)",
                    terms, size);
      c.text = text;
    }
    c.latex = "";
    const ZeroSet z = SampleZeroSet(ctx, g, f.expr);
    c.at_defaults = DescribeZeroSet(ctx, z, false);
    c.at_defaults_tex = DescribeZeroSet(ctx, z, true);
    if (!c.at_defaults.empty()) c.text += ": " + c.at_defaults;
  }
  return c;
}

// normalized-determinant (and its gradient), constraint-matrix and constraint-determinant from the
// world-frame rows `matrix` (k x dim V, row-major) and out->determinant.
void AddConstraintQuantities(const Plan& plan, Context& ctx, const std::vector<ir::Expr>& matrix,
                             ir::Expr rank_condition, std::size_t k, ConstraintsIR* out_ptr) {
  ir::Graph& g = ctx.graph();
  ConstraintsIR& out = *out_ptr;
  const std::size_t n = static_cast<std::size_t>(plan.velocity.size());
  {
    // prod |f| / scale(f) over the configuration-dependent factors; a factor whose terms all vanish
    // (scale 0) is zero itself: guarded by its scale, so the kernel reports it singular.
    std::vector<ir::Expr> parts;
    std::vector<Factor> guard;
    for (const Factor& f : out.determinant.factors) {
      if (f.positive) continue;
      const ir::Expr scale = GuardScale(g, f);
      parts.push_back(g.Call(ir::Op::kAbs, f.expr));
      if (!g.IsOne(scale)) {
        parts.push_back(g.Pow(scale, -1));
        guard.push_back({scale, 1, false, false});
      }
    }
    const ir::Expr value = g.Mul(std::move(parts));
    out.quantities.push_back(MakeQuantity(QuantityId::kNormalizedDeterminant, 1, 1, {{value}, guard}));
    if (plan.shape_dim > 0) {
      std::vector<ir::Expr> gradient;
      for (int j = 0; j < plan.shape_dim; ++j) gradient.push_back(g.Diff(value, ctx.ShapeVar(j)));
      out.quantities.push_back(MakeQuantity(QuantityId::kNormalizedDeterminantGradient, 1, plan.shape_dim, {gradient, guard}));
      out.quantities.back().closed_form = false;
    }
  }
  if (k > 0) {
    out.quantities.push_back(MakeQuantity(QuantityId::kConstraintMatrix, static_cast<int>(k), static_cast<int>(n), {matrix, {}}));
    if (rank_condition < 0) rank_condition = out.determinant_expr;
    out.quantities.push_back(MakeQuantity(QuantityId::kConstraintDeterminant, 1, 1, {{rank_condition}, {}}, /*variant=*/k < 3));
  }
}

}  // namespace

ConstraintsIR ConstraintsOnIR(const Plan& plan, HalfAngleForms& forms, const Constraints& c,
                              const Factored& determinant) {
  Context& ctx = forms.ctx();
  ir::Graph& g = ctx.graph();
  const std::size_t n = static_cast<std::size_t>(plan.velocity.size());
  ConstraintsIR out;
  for (const std::vector<ex>& row : c.body_rows) out.rows.push_back(forms.Matrix(row).entries);
  // A determinant with a large irreducible factor (long chains, symbolic offsets) is evaluated as
  // the cofactor expansion of its small entries instead: the expanded factor would dominate
  // every kernel that divides by it.
  const std::size_t k = c.body_rows.size();
  ir::Expr rank_condition = -1;  // the constraint-determinant quantity
  if (k < 2) {
    // omega_xi has full rank everywhere: nothing is singular, the kernels' determinant is 1.
    out.determinant.coefficient = 1;
    out.determinant_expr = g.Int(1);
    if (k == 1) rank_condition = ToIR(g, determinant);
  } else if (plan.determinant_closed_form) {
    out.determinant = determinant;
    out.determinant_expr = ToIR(g, determinant);
  } else {
    const ir::Matrix& w = out.rows;
    out.determinant_expr = Det3(IrAlgebra{g, ctx}, ir::Vec3{w[0][0], w[1][0], w[2][0]},
                                ir::Vec3{w[0][1], w[1][1], w[2][1]}, ir::Vec3{w[0][2], w[1][2], w[2][2]});
    out.determinant.coefficient = 1;
    out.determinant.factors.push_back({out.determinant_expr, 1, false, false});
  }
  // Factors proved nonzero everywhere (the part of |w1 x w2|^2 that is not a common factor).
  for (const ex& x : c.never_zero_factors) {
    for (const Factor& nz : forms.Convert(x).factors) {
      for (Factor& f : out.determinant.factors) f.positive = f.positive || f.expr == nz.expr;
    }
  }
  for (const Factor& f : out.determinant.factors) {
    if (!f.positive) out.singular_set.push_back(DescribeFactor(ctx, g, f));
  }

  // x/y columns: sines and cosines of the wheel headings, computed directly.
  std::vector<ir::Expr> matrix;
  for (std::size_t i = 0; i < c.body_rows.size(); ++i) {
    for (bool theta : {true, false}) {
      const ir::Expr heading = HeadingIR(ctx, c.heading_of[i], c.axle_angle[i], theta);
      std::vector<ir::Expr> row{g.Sin(heading), g.Neg(g.Cos(heading))};
      for (std::size_t j = 2; j < n; ++j) row.push_back(ToIR(g, forms.Convert(c.body_rows[i][j])));
      if (theta) {
        matrix.insert(matrix.end(), row.begin(), row.end());
      } else {
        out.W.push_back(std::move(row));
      }
    }
  }
  AddConstraintQuantities(plan, ctx, matrix, rank_condition, k, &out);
  if (!c.momentum_basis.empty()) {
    const std::size_t m = c.momentum_basis.size();
    std::vector<ex> entries;  // 3 x m, row-major
    for (std::size_t i = 0; i < 3; ++i) {
      for (std::size_t j = 0; j < m; ++j) entries.push_back(c.momentum_basis[j][i]);
    }
    for (ex& e : entries) e = GiNaC::normal(e);
    RationalMatrix basis = forms.Matrix(entries);
    out.momentum_basis = basis.entries;
    out.quantities.push_back(MakeQuantity(QuantityId::kMomentumBasis, 3, static_cast<int>(m), std::move(basis)));
  }
  return out;
}

ConstraintsIR ConstraintsFromIR(const Plan& plan, Context& ctx, const Kinematics& kin,
                                const std::vector<IrWheel>& wheels) {
  ir::Graph& g = ctx.graph();
  const int s = plan.shape_dim;
  ConstraintsIR out;
  std::vector<ir::Expr> matrix;
  for (std::size_t i = 0; i < wheels.size(); ++i) {
    const IrWheel& w = wheels[i];
    // [n_x, n_y, n . J w, n . dw/dr_j], n = (sin psi, -cos psi) (constraints.h)
    const ir::Expr nx = g.Sin(w.heading), ny = g.Neg(g.Cos(w.heading));
    std::vector<ir::Expr> row = WheelRow(IrAlgebra{g, ctx}, s, nx, ny, w.x, w.y);
    const ir::Expr world = HeadingIR(ctx, kin.wheels[i].heading_of, kin.wheels[i].axle, true);
    matrix.push_back(g.Sin(world));
    matrix.push_back(g.Neg(g.Cos(world)));
    matrix.insert(matrix.end(), row.begin() + 2, row.end());
    out.rows.push_back(row);
    out.W.push_back(std::move(row));
  }
  const ir::Matrix& w = out.rows;
  out.determinant_expr = Det3(IrAlgebra{g, ctx}, ir::Vec3{w[0][0], w[1][0], w[2][0]},
                              ir::Vec3{w[0][1], w[1][1], w[2][1]}, ir::Vec3{w[0][2], w[1][2], w[2][2]});
  out.determinant.coefficient = 1;
  out.determinant.factors.push_back({out.determinant_expr, 1, false, false});
  // Dependent everywhere: |det| negligible against the product of the rows' norms at every one of
  // a few random shapes (default parameters, 40 digits).
  std::vector<ir::Expr> norms{out.determinant_expr};
  for (std::size_t i = 0; i < 3; ++i) {
    std::vector<ir::Expr> squares;
    for (std::size_t j = 0; j < 3; ++j) squares.push_back(g.Pow(w[i][j], 2));
    norms.push_back(g.Add(std::move(squares)));
  }
  bool independent = false;
  std::mt19937 rng(20261217);
  for (int trial = 0; trial < 3 && !independent; ++trial) {
    const std::vector<double> vars = ctx.SampleVars(rng);
    const std::vector<GiNaC::numeric> x = EvaluateIRExact(g, norms, vars, 40);
    const GiNaC::numeric scale = GiNaC::sqrt(x[1] * x[2] * x[3]);
    independent = GiNaC::abs(x[0]) > GiNaC::numeric(1, 1000000) * GiNaC::pow(GiNaC::numeric(10), -24) * scale;
  }
  if (!independent) {
    throw SpecError(ctx.spec().links_loc,
                    "the 3 wheel constraints are dependent at every configuration for the default parameter values "
                    "(the determinant of their SE(2) block vanishes at random shapes)");
  }
  out.singular_set.push_back(DescribeFactor(ctx, g, out.determinant.factors[0]));
  AddConstraintQuantities(plan, ctx, matrix, -1, wheels.size(), &out);
  return out;
}

}  // namespace locogen::gen
