#include "locogen/model/derived_model.h"

#include <algorithm>
#include <map>
#include <set>
#include <sstream>

#include "locogen/dynamics/dynamics.h"
#include "locogen/ir/text.h"
#include "locogen/runtime/model.h"

namespace locogen::gen {
namespace {

using GiNaC::ex;

// IR of theta + sum_j c_j r_j + axle angle.
ir::Expr HeadingIR(Context& ctx, const std::vector<int>& heading_of, const ex& axle, bool theta) {
  ir::Graph& g = ctx.graph();
  std::vector<ir::Expr> terms;
  if (theta) terms.push_back(g.Var(ctx.ThetaVar()));
  for (std::size_t j = 0; j < heading_of.size(); ++j) {
    if (heading_of[j] != 0) {
      terms.push_back(g.Mul(g.Int(heading_of[j]), g.Var(ctx.ShapeVar(static_cast<int>(j)))));
    }
  }
  if (!axle.is_zero()) terms.push_back(ctx.ParamExprToIR(axle));
  return g.Add(std::move(terms));
}

std::vector<Factor> Guard(const std::vector<Factor>& denominator) {
  std::vector<Factor> guard;
  for (const Factor& f : denominator) {
    if (!f.positive) guard.push_back(f);
  }
  return guard;
}

// Human-readable zero set of one determinant factor.
SingularCondition DescribeFactor(DerivedModel& m, const Factor& f) {
  ir::Graph& g = m.graph();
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
        const VarInfo& v = m.ctx->vars()[static_cast<std::size_t>(g.node(rest).var)];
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
    c.text = lhs + (sine ? " = 0" : " = pi") + " (mod 2 pi)";
    c.latex = lhs_tex + (sine ? " \\equiv 0" : " \\equiv \\pi") + " \\pmod{2\\pi}";
  } else {
    const Context& ctx = *m.ctx;
    c.text = ir::TextOf(g, f.expr, [&ctx](int v) { return ctx.vars()[static_cast<std::size_t>(v)].name; }) +
             " = 0";
    c.latex = "";
  }
  return c;
}

// Ring entries -> common-denominator IR and the guard of the quantity.
// prod_j sum_i |cols[j][i]|: bounds |det[cols]| and every term of its cofactor expansion.
ir::Expr ColumnNormBound(ir::Graph& g, const std::vector<std::vector<ir::Expr>>& cols) {
  std::vector<ir::Expr> norms;
  for (const std::vector<ir::Expr>& c : cols) {
    std::vector<ir::Expr> terms;
    for (ir::Expr e : c) terms.push_back(g.Call(ir::Op::kAbs, e));
    norms.push_back(g.Add(std::move(terms)));
  }
  return g.Mul(std::move(norms));
}

struct RationalMatrix {
  std::vector<ir::Expr> entries;
  std::vector<Factor> guard;
};

// Every stage returns normalised ring elements, so no second normal() is needed; the same element
// (e.g. a height function in several quantities) is converted once per derivation.
using HalfAngleCache = std::map<GiNaC::ex, Factored, GiNaC::ex_is_less>;

RationalMatrix ToRational(Context& ctx, HalfAngleCache& cache, const std::vector<GiNaC::ex>& ring) {
  std::vector<Factored> values;
  for (const GiNaC::ex& e : ring) {
    auto it = cache.find(e);
    if (it == cache.end()) it = cache.emplace(e, ToHalfAngle(ctx, e, /*normalized=*/true)).first;
    values.push_back(it->second);
  }
  CommonDenominator cd = OverCommonDenominator(ctx.graph(), values);
  return {std::move(cd.entries), Guard(cd.denominator)};
}

Quantity Make(const char* name, const char* function, const char* description, const char* symbol,
              int rows, int cols, std::uint32_t inputs, RationalMatrix m) {
  Quantity q;
  q.name = name;
  q.function = function;
  q.description = description;
  q.symbol = symbol;
  q.rows = rows;
  q.cols = cols;
  q.inputs = inputs;
  q.entries = std::move(m.entries);
  q.guard = std::move(m.guard);
  return q;
}

// Above this many terms in the expanded determinant of three vectors (estimated from their
// numerators), determinants are not formed symbolically: the expansion would dominate generation
// time; the determinant of the kernels' IR is formed instead.
constexpr double kSymbolicDeterminantBudget = 20000;

// Brackets are derived in closed form (GiNaC, exact and factored) when every numerator of K has
// at most this many terms; beyond it, on K's IR.
constexpr std::size_t kClosedFormBracketTerms = 6;
constexpr int kClosedFormMaxShape = 3;
constexpr std::size_t kClosedFormKTerms = 12;
constexpr std::size_t kClosedFormDetTerms = 24;

std::size_t LargestPolynomialFactor(const ir::Graph& g, const Factored& f) {
  std::size_t most = 0;
  for (const Factor& x : f.factors) {
    const ir::Node& n = g.node(x.expr);
    if (!x.trig_atom && n.op == ir::Op::kAdd) most = std::max(most, n.args.size());
  }
  return most;
}

std::size_t Terms(const GiNaC::ex& e) {
  const GiNaC::ex n = GiNaC::numer(e);
  return GiNaC::is_a<GiNaC::add>(n) ? n.nops() : 1;
}

std::size_t MaxNumeratorTerms(const std::vector<GiNaC::ex>& ring) {
  std::size_t most = 0;
  for (const GiNaC::ex& e : ring) most = std::max(most, Terms(e));
  return most;
}

double ExpansionSize(const std::vector<RingVec3>& cols) {
  double total = 0;
  const int perm[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for (const auto& p : perm) {
    double prod = 1;
    for (int c = 0; c < 3; ++c) {
      prod *= static_cast<double>(Terms(cols[static_cast<std::size_t>(c)][static_cast<std::size_t>(p[c])]));
    }
    total += prod;
  }
  return total;
}

void AddGuard(std::vector<Factor>* guard, const Factor& f) {
  for (const Factor& g : *guard) {
    if (g.expr == f.expr) return;
  }
  guard->push_back(f);
}

// World frame: blkdiag(R(theta), 1) applied to the body 3-vectors in the columns of `body`
// (3 x cols, row-major).
std::vector<ir::Expr> RotateToWorld(Context& ctx, const std::vector<ir::Expr>& body, int cols) {
  ir::Graph& g = ctx.graph();
  const ir::Expr c = g.Cos(g.Var(ctx.ThetaVar())), sn = g.Sin(g.Var(ctx.ThetaVar()));
  auto at = [&](int i, int j) { return body[static_cast<std::size_t>(i * cols + j)]; };
  std::vector<ir::Expr> out;
  for (int j = 0; j < cols; ++j) out.push_back(g.Sub(g.Mul(c, at(0, j)), g.Mul(sn, at(1, j))));
  for (int j = 0; j < cols; ++j) out.push_back(g.Add(g.Mul(sn, at(0, j)), g.Mul(c, at(1, j))));
  for (int j = 0; j < cols; ++j) out.push_back(at(2, j));
  return out;
}


// K = -adj(Og) Or / det(Og) built on the IR of the constraint entries and the factored
// determinant; the guard is the determinant's configuration-dependent factors.
RationalMatrix StructuredK(DerivedModel& m, HalfAngleCache& cache) {
  Context& ctx = *m.ctx;
  ir::Graph& g = ctx.graph();
  const int s = ctx.shape_dim();
  const auto& rows = m.constraints.body_rows;
  std::vector<std::vector<ir::Expr>> w(3);
  for (std::size_t i = 0; i < 3; ++i) {
    w[i] = ToRational(ctx, cache, rows[i]).entries;  // polynomial entries: no denominators
  }
  auto og = [&](int i, int j) { return w[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)]; };
  const ir::Expr inv_det = g.Pow(m.determinant_expr, -1);
  RationalMatrix k;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < s; ++j) {
      std::vector<ir::Expr> sum;
      for (int mm = 0; mm < 3; ++mm) {
        // adj(Og)(i, mm) = cofactor(mm, i)
        const int r0 = (mm + 1) % 3, r1 = (mm + 2) % 3, c0 = (i + 1) % 3, c1 = (i + 2) % 3;
        const ir::Expr cof = g.Sub(g.Mul(og(r0, c0), og(r1, c1)), g.Mul(og(r0, c1), og(r1, c0)));
        sum.push_back(g.Mul(cof, og(mm, 3 + j)));
      }
      k.entries.push_back(g.Mul({g.Int(-1), g.Add(std::move(sum)), inv_det}));
    }
  }
  for (const Factor& f : m.determinant.factors) {
    if (!f.positive) k.guard.push_back(f);
  }
  return k;
}

// ---- dynamics helpers ----------------------------------------------------------------------

using IrMatrix = std::vector<std::vector<ir::Expr>>;

// Unrolled LDL^T factorisation of a symmetric IR matrix (no square roots, so an indefinite
// matrix never produces NaN); its pivots D_j join `guard`. One factorisation serves any number
// of right-hand sides.
struct Ldl {
  IrMatrix L;
  std::vector<ir::Expr> D, Dinv;

  Ldl(ir::Graph& g, const IrMatrix& A, std::vector<Factor>* guard) {
    const std::size_t n = A.size();
    L.assign(n, std::vector<ir::Expr>(n, g.Int(0)));
    D.resize(n);
    Dinv.resize(n);
    for (std::size_t j = 0; j < n; ++j) {
      std::vector<ir::Expr> d{A[j][j]};
      for (std::size_t k = 0; k < j; ++k) d.push_back(g.Neg(g.Mul({L[j][k], L[j][k], D[k]})));
      D[j] = g.Add(std::move(d));
      Dinv[j] = g.Pow(D[j], -1);
      guard->push_back({D[j], 1, false, false});
      for (std::size_t i = j + 1; i < n; ++i) {
        std::vector<ir::Expr> t{A[i][j]};
        for (std::size_t k = 0; k < j; ++k) t.push_back(g.Neg(g.Mul({L[i][k], L[j][k], D[k]})));
        L[i][j] = g.Mul(g.Add(std::move(t)), Dinv[j]);
      }
    }
  }

  // A^{-1} b
  std::vector<ir::Expr> Solve(ir::Graph& g, const std::vector<ir::Expr>& b) const {
    const std::size_t n = b.size();
    std::vector<ir::Expr> y(n), x(n);
    for (std::size_t i = 0; i < n; ++i) {  // L y = b
      std::vector<ir::Expr> t{b[i]};
      for (std::size_t k = 0; k < i; ++k) t.push_back(g.Neg(g.Mul(L[i][k], y[k])));
      y[i] = g.Add(std::move(t));
    }
    for (std::size_t ii = n; ii-- > 0;) {  // D L^T x = y
      std::vector<ir::Expr> t{g.Mul(y[ii], Dinv[ii])};
      for (std::size_t k = ii + 1; k < n; ++k) t.push_back(g.Neg(g.Mul(L[k][ii], x[k])));
      x[ii] = g.Add(std::move(t));
    }
    return x;
  }
};

// Mass matrix, Coriolis and nonholonomic terms, forward and inverse dynamics, energy (see
// dynamics.h for the equations). Built on the IR of K and of the height functions.
// Link poses on the IR for large models: headings as sums of angles (one sine/cosine call per
// link), centres by the chain recursion, so sizes grow linearly with the chain.
struct IrPose {
  ir::Expr x, y, heading, c, s;
};

std::vector<IrPose> StructuredPoses(DerivedModel& m) {
  Context& ctx = *m.ctx;
  ir::Graph& g = ctx.graph();
  const ModelSpec& spec = *m.spec;
  const int n = static_cast<int>(spec.links.size()), b = spec.body.link_index;
  std::vector<IrPose> p(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    IrPose& q = p[static_cast<std::size_t>(i)];
    q.heading = HeadingIR(ctx, m.kinematics.links[static_cast<std::size_t>(i)].heading_of, 0, false);
    q.c = g.Cos(q.heading);
    q.s = g.Sin(q.heading);
  }
  auto len = [&](int i) { return ctx.ParamExprToIR(spec.links[static_cast<std::size_t>(i)].length.value); };
  auto half = [&](ir::Expr e) { return g.Mul(g.Const(GiNaC::numeric(1, 2)), e); };
  p[static_cast<std::size_t>(b)].x = g.Neg(ctx.ParamExprToIR(spec.body.position.value));
  p[static_cast<std::size_t>(b)].y = g.Int(0);
  for (int i = b - 1; i >= 0; --i) {  // towards the head: c_i = c_{i+1} + l_{i+1}/2 u_{i+1} + l_i/2 u_i
    const IrPose& q = p[static_cast<std::size_t>(i + 1)];
    IrPose& r = p[static_cast<std::size_t>(i)];
    r.x = g.Add({q.x, g.Mul(half(len(i + 1)), q.c), g.Mul(half(len(i)), r.c)});
    r.y = g.Add({q.y, g.Mul(half(len(i + 1)), q.s), g.Mul(half(len(i)), r.s)});
  }
  for (int i = b + 1; i < n; ++i) {  // towards the tail
    const IrPose& q = p[static_cast<std::size_t>(i - 1)];
    IrPose& r = p[static_cast<std::size_t>(i)];
    r.x = g.Sub(q.x, g.Add(g.Mul(half(len(i - 1)), q.c), g.Mul(half(len(i)), r.c)));
    r.y = g.Sub(q.y, g.Add(g.Mul(half(len(i - 1)), q.s), g.Mul(half(len(i)), r.s)));
  }
  return p;
}

// M = sum_i m_i E_i^T E_i + J_i e_i e_i^T (see dynamics.h) on the IR of the structured poses.
IrMatrix StructuredLagrangian(DerivedModel& m, const std::vector<IrPose>& poses) {
  Context& ctx = *m.ctx;
  ir::Graph& g = ctx.graph();
  const int s = ctx.shape_dim();
  const std::size_t n = static_cast<std::size_t>(3 + s);
  IrMatrix M(n, std::vector<ir::Expr>(n, g.Int(0)));
  std::vector<std::vector<std::vector<ir::Expr>>> terms(n, std::vector<std::vector<ir::Expr>>(n));
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const Link& link = m.spec->links[i];
    const ir::Expr mass = ctx.ParamExprToIR(link.mass.value), inertia = ctx.ParamExprToIR(link.inertia.value);
    if (g.IsZero(mass) && g.IsZero(inertia)) continue;
    const ir::Expr com = ctx.ParamExprToIR(link.com.value);
    const ir::Expr px = g.Add(poses[i].x, g.Mul(com, poses[i].c)), py = g.Add(poses[i].y, g.Mul(com, poses[i].s));
    std::vector<ir::Expr> ex_row(n, g.Int(0)), ey_row(n, g.Int(0)), w_row(n, g.Int(0));
    ex_row[0] = g.Int(1);
    ey_row[1] = g.Int(1);
    ex_row[2] = g.Neg(py);
    ey_row[2] = px;
    w_row[2] = g.Int(1);
    for (int j = 0; j < s; ++j) {
      ex_row[static_cast<std::size_t>(3 + j)] = g.Diff(px, ctx.ShapeVar(j));
      ey_row[static_cast<std::size_t>(3 + j)] = g.Diff(py, ctx.ShapeVar(j));
      w_row[static_cast<std::size_t>(3 + j)] = g.Int(m.kinematics.links[i].heading_of[static_cast<std::size_t>(j)]);
    }
    for (std::size_t a = 0; a < n; ++a) {
      for (std::size_t c = a; c < n; ++c) {
        terms[a][c].push_back(g.Mul(mass, g.Add(g.Mul(ex_row[a], ex_row[c]), g.Mul(ey_row[a], ey_row[c]))));
        terms[a][c].push_back(g.Mul({inertia, w_row[a], w_row[c]}));
      }
    }
  }
  for (std::size_t a = 0; a < n; ++a) {
    for (std::size_t c = a; c < n; ++c) M[a][c] = M[c][a] = g.Add(std::move(terms[a][c]));
  }
  return M;
}

void AddDynamics(DerivedModel& m, const IrMatrix& M, const std::vector<Factor>& lagrangian_guard,
                 bool user_supplied, const IrMatrix& W, const std::vector<ir::Expr>& K,
                 const std::vector<std::vector<ir::Expr>>& height, const std::vector<Factor>& guard) {
  Context& ctx = *m.ctx;
  ir::Graph& g = ctx.graph();
  const int s = ctx.shape_dim();
  const std::size_t n = static_cast<std::size_t>(3 + s), us = static_cast<std::size_t>(s);
  std::vector<Factor> all_guard = guard;
  for (const Factor& f : lagrangian_guard) AddGuard(&all_guard, f);
  // A = [K; I]: v = A rdot.
  auto A = [&](std::size_t a, std::size_t j) -> ir::Expr {
    if (a < 3) return K[a * us + j];
    return g.Int(a - 3 == j ? 1 : 0);
  };
  IrMatrix Mt(us, std::vector<ir::Expr>(us));
  for (std::size_t i = 0; i < us; ++i) {
    for (std::size_t j = i; j < us; ++j) {
      std::vector<ir::Expr> terms;
      for (std::size_t a = 0; a < n; ++a) {
        for (std::size_t b = 0; b < n; ++b) terms.push_back(g.Mul({A(a, i), M[a][b], A(b, j)}));
      }
      Mt[i][j] = Mt[j][i] = g.Add(std::move(terms));
    }
  }
  std::vector<ir::Expr> rdot(us), rddot(us), tau(us);
  for (int j = 0; j < s; ++j) {
    rdot[static_cast<std::size_t>(j)] = g.Var(ctx.ShapeVelocityVar(j));
    rddot[static_cast<std::size_t>(j)] = g.Var(ctx.ShapeAccelerationVar(j));
    tau[static_cast<std::size_t>(j)] = g.Var(ctx.TorqueVar(j));
  }
  // Body velocity xi = K rdot and momentum mu = M_xixi xi + M_xir rdot.
  std::vector<ir::Expr> xi(3);
  for (std::size_t a = 0; a < 3; ++a) {
    std::vector<ir::Expr> t;
    for (std::size_t j = 0; j < us; ++j) t.push_back(g.Mul(K[a * us + j], rdot[j]));
    xi[a] = g.Add(std::move(t));
  }
  // M (A x) for a shape-space vector x, and A^T y: products with the factors of Mt = A^T M A, so
  // that the kinetic energy, the momentum and the torques never form Mt (whose entries grow like
  // 1/det^2 next to the singular set and lose digits in cancellation there).
  auto M_times = [&](const std::vector<ir::Expr>& w) {
    std::vector<ir::Expr> out(n);
    for (std::size_t a = 0; a < n; ++a) {
      std::vector<ir::Expr> t;
      for (std::size_t b = 0; b < n; ++b) t.push_back(g.Mul(M[a][b], w[b]));
      out[a] = g.Add(std::move(t));
    }
    return out;
  };
  auto A_transpose_times = [&](const std::vector<ir::Expr>& y) {
    std::vector<ir::Expr> out(us);
    for (std::size_t i = 0; i < us; ++i) {
      std::vector<ir::Expr> t;
      for (std::size_t a = 0; a < n; ++a) t.push_back(g.Mul(A(a, i), y[a]));
      out[i] = g.Add(std::move(t));
    }
    return out;
  };
  std::vector<ir::Expr> w = xi;  // v = (xi, rdot)
  w.insert(w.end(), rdot.begin(), rdot.end());
  const std::vector<ir::Expr> Mw = M_times(w);
  const std::vector<ir::Expr> mu(Mw.begin(), Mw.begin() + 3);
  const std::vector<ir::Expr> momentum = A_transpose_times(Mw);  // p = Mt rdot
  ir::Expr energy;                                                // T = 1/2 v^T M v
  {
    std::vector<ir::Expr> t;
    for (std::size_t a = 0; a < n; ++a) t.push_back(g.Mul({g.Const(GiNaC::numeric(1, 2)), w[a], Mw[a]}));
    energy = g.Add(std::move(t));
  }
  // C_i = sum_k d_k p_i rdot_k - d_i T  (= sum_jk (d_k Mt_ij - 1/2 d_i Mt_jk) rdot_j rdot_k)
  std::vector<ir::Expr> C(us);
  for (std::size_t i = 0; i < us; ++i) {
    std::vector<ir::Expr> terms{g.Neg(g.Diff(energy, ctx.ShapeVar(static_cast<int>(i))))};
    for (std::size_t k = 0; k < us; ++k) {
      terms.push_back(g.Mul(g.Diff(momentum[i], ctx.ShapeVar(static_cast<int>(k))), rdot[k]));
    }
    C[i] = g.Add(std::move(terms));
  }
  // N_k = sum_j rdot_j <mu, H_kj>, H_kj = height[pair(k, j)] for k < j, -height[pair(j, k)] else
  auto pair_index = [s](int i, int j) {  // i < j, lexicographic
    int idx = 0;
    for (int a = 0; a < i; ++a) idx += s - 1 - a;
    return idx + (j - i - 1);
  };
  std::vector<ir::Expr> N(us);
  for (int kk = 0; kk < s; ++kk) {
    std::vector<ir::Expr> terms;
    for (int j = 0; j < s; ++j) {
      if (j == kk) continue;
      const int sign = kk < j ? 1 : -1;
      const std::vector<ir::Expr>& h = height[static_cast<std::size_t>(pair_index(std::min(kk, j), std::max(kk, j)))];
      for (std::size_t a = 0; a < 3; ++a) {
        terms.push_back(g.Mul({g.Int(sign), rdot[static_cast<std::size_t>(j)], mu[a], h[a]}));
      }
    }
    N[static_cast<std::size_t>(kk)] = g.Add(std::move(terms));
  }
  auto flat = [&](const IrMatrix& X) {
    std::vector<ir::Expr> out;
    for (const auto& row : X) out.insert(out.end(), row.begin(), row.end());
    return out;
  };
  const std::uint32_t v = runtime::kInputShapeVelocity;
  m.quantities.push_back(Make("lagrangian-matrix", "LagrangianMatrix",
                              user_supplied ? "user-supplied reduced Lagrangian matrix M(r): l = 1/2 v^T M v, v = (xi, rdot)"
                                                : "reduced Lagrangian matrix M(r) from the links: l = 1/2 v^T M v, v = (xi, rdot)",
                              "M(r)", static_cast<int>(n), static_cast<int>(n), 0, {flat(M), lagrangian_guard}));
  m.quantities.push_back(Make("mass-matrix", "MassMatrix",
                              "constrained reduced mass matrix Mt(r) = [K; I]^T M [K; I]: l_c = 1/2 rdot^T Mt rdot",
                              "\\tilde M(r)", s, s, 0, {flat(Mt), all_guard}));
  m.quantities.back().definition = "[K; I]^T M(r) [K; I]";
  {
    IrMatrix P(us, std::vector<ir::Expr>(us));  // the paper's eq. (21): m - A^T I A, A = -K
    for (std::size_t i = 0; i < us; ++i) {
      for (std::size_t j = 0; j < us; ++j) {
        std::vector<ir::Expr> t{M[3 + i][3 + j]};
        for (std::size_t a = 0; a < 3; ++a) {
          for (std::size_t b = 0; b < 3; ++b) t.push_back(g.Neg(g.Mul({K[a * us + i], M[a][b], K[b * us + j]})));
        }
        P[i][j] = g.Add(std::move(t));
      }
    }
    m.quantities.push_back(Make("paper-eq21-mass-matrix", "PaperEq21MassMatrix",
                                "the paper's eq. (21) M = m - A^T I A (m shape block, I locked inertia, A = -K): for comparison only, not the mass matrix of this system",
                                "M_{(21)}(r)", s, s, 0, {flat(P), all_guard}));
    m.quantities.back().definition = "M_{rr} - K^T M_{\\xi\\xi} K";
  }
  m.quantities.push_back(Make("coriolis", "Coriolis",
                              "Coriolis and centripetal terms C(r, rdot) from the Christoffel symbols of Mt",
                              "C(r, \\dot r)", s, 1, v, {C, all_guard}));
  m.quantities.back().definition = "\\sum_{jk} \\tfrac12 (\\partial_k \\tilde M_{ij} + \\partial_j \\tilde M_{ik} - \\partial_i \\tilde M_{jk}) \\dot r_j \\dot r_k";
  m.quantities.push_back(Make("nonholonomic-term", "NonholonomicTerm",
                              "nonholonomic term N(r, rdot): the momentum dl/dxi paired with the curvature, N_k = sum_j rdot_j <mu, H_kj>; does no work",
                              "N(r, \\dot r)", s, 1, v, {N, all_guard}));
  m.quantities.back().definition = "\\sum_j \\dot r_j \\langle \\partial l / \\partial \\xi, H_{kj} \\rangle";
  {
    // Range-space solve of the unreduced body-frame equations (dynamics.h):
    //   M vdot = f + W^T lambda,  W vdot = -Wdot v,  f = -Mdot v + [ad*_xi mu; dl/dr + tau],
    // with M and S = W M^{-1} W^T, which stay well conditioned at the singular set (Mt does not:
    // its entries grow like 1/det^2 there and its small eigenvalue loses digits in cancellation).
    std::vector<IrMatrix> dM(us), dW(us);
    for (std::size_t k = 0; k < us; ++k) {
      const auto rk = ctx.ShapeVar(static_cast<int>(k));
      dM[k].assign(n, std::vector<ir::Expr>(n));
      for (std::size_t a = 0; a < n; ++a) {
        for (std::size_t b = a; b < n; ++b) dM[k][a][b] = dM[k][b][a] = g.Diff(M[a][b], rk);
      }
      for (const auto& row : W) {
        std::vector<ir::Expr> d;
        for (const ir::Expr& e : row) d.push_back(g.Diff(e, rk));
        dW[k].push_back(std::move(d));
      }
    }
    std::vector<ir::Expr> f(n);
    for (std::size_t a = 0; a < n; ++a) {
      std::vector<ir::Expr> t;
      for (std::size_t k = 0; k < us; ++k) {
        for (std::size_t b = 0; b < n; ++b) t.push_back(g.Neg(g.Mul({dM[k][a][b], rdot[k], w[b]})));
      }
      if (a == 0) t.push_back(g.Mul(xi[2], mu[1]));  // ad*_xi mu = (omega mu_y, -omega mu_x, mu_x v_y - mu_y v_x)
      if (a == 1) t.push_back(g.Neg(g.Mul(xi[2], mu[0])));
      if (a == 2) t.push_back(g.Sub(g.Mul(mu[0], xi[1]), g.Mul(mu[1], xi[0])));
      if (a >= 3) {
        t.push_back(tau[a - 3]);
        for (std::size_t b = 0; b < n; ++b) {
          for (std::size_t c = 0; c < n; ++c) {
            t.push_back(g.Mul({g.Const(GiNaC::numeric(1, 2)), w[b], dM[a - 3][b][c], w[c]}));
          }
        }
      }
      f[a] = g.Add(std::move(t));
    }
    std::vector<Factor> fd_guard = all_guard;
    const Ldl m_ldl(g, M, &fd_guard);
    const std::vector<ir::Expr> y = m_ldl.Solve(g, f);  // M^{-1} f
    const std::size_t k_rows = W.size();
    IrMatrix Z(k_rows);  // Z[i] = M^{-1} W_i^T
    for (std::size_t i = 0; i < k_rows; ++i) Z[i] = m_ldl.Solve(g, W[i]);
    IrMatrix S(k_rows, std::vector<ir::Expr>(k_rows));
    std::vector<ir::Expr> rhs(k_rows);
    for (std::size_t i = 0; i < k_rows; ++i) {
      for (std::size_t j = i; j < k_rows; ++j) {
        std::vector<ir::Expr> t;
        for (std::size_t a = 0; a < n; ++a) t.push_back(g.Mul(W[i][a], Z[j][a]));
        S[i][j] = S[j][i] = g.Add(std::move(t));
      }
      std::vector<ir::Expr> t;
      for (std::size_t a = 0; a < n; ++a) {
        t.push_back(g.Neg(g.Mul(W[i][a], y[a])));
        for (std::size_t k = 0; k < us; ++k) t.push_back(g.Neg(g.Mul({dW[k][i][a], rdot[k], w[a]})));
      }
      rhs[i] = g.Add(std::move(t));
    }
    const std::vector<ir::Expr> lambda = Ldl(g, S, &fd_guard).Solve(g, rhs);
    std::vector<ir::Expr> acc(us);
    for (std::size_t j = 0; j < us; ++j) {
      std::vector<ir::Expr> t{y[3 + j]};
      for (std::size_t i = 0; i < k_rows; ++i) t.push_back(g.Mul(Z[i][3 + j], lambda[i]));
      acc[j] = g.Add(std::move(t));
    }
    m.quantities.push_back(Make("forward-dynamics", "ForwardDynamics",
                                "shape acceleration rddot = Mt^{-1} (tau - C - N), evaluated by the range-space solve of the body-frame multiplier equations",
                                "\\ddot r", s, 1, v | runtime::kInputTorque, {acc, fd_guard}));
    m.quantities.back().definition = "\\tilde M^{-1} (\\tau - C - N)";
  }
  {
    std::vector<ir::Expr> acc_v(n);                    // A rddot
    for (std::size_t b = 0; b < n; ++b) {
      std::vector<ir::Expr> t;
      for (std::size_t j = 0; j < us; ++j) t.push_back(g.Mul(A(b, j), rddot[j]));
      acc_v[b] = g.Add(std::move(t));
    }
    const std::vector<ir::Expr> inertial = A_transpose_times(M_times(acc_v));  // Mt rddot
    std::vector<ir::Expr> tq(us);
    for (std::size_t i = 0; i < us; ++i) tq[i] = g.Add({inertial[i], C[i], N[i]});
    m.quantities.push_back(Make("inverse-dynamics", "InverseDynamics",
                                "joint torques tau = Mt rddot + C + N (computed-torque control)",
                                "\\tau", s, 1, v | runtime::kInputShapeAcceleration, {tq, all_guard}));
    m.quantities.back().definition = "\\tilde M \\ddot r + C + N";
  }
  {
    m.quantities.push_back(Make("kinetic-energy", "KineticEnergy",
                                "kinetic energy of the constrained motion l_c = 1/2 rdot^T Mt rdot (evaluated as 1/2 v^T M v, v = (K rdot, rdot))",
                                "T(r, \\dot r)", 1, 1, v, {{energy}, all_guard}));
  }
  m.quantities.push_back(Make("body-velocity", "BodyVelocity", "body velocity xi = K(r) rdot",
                              "\\xi", 3, 1, v, {xi, guard}));
  {
    std::vector<ir::Expr> acc(3);
    for (std::size_t a = 0; a < 3; ++a) {
      std::vector<ir::Expr> t;
      for (std::size_t j = 0; j < us; ++j) {
        t.push_back(g.Mul(K[a * us + j], rddot[j]));
        for (std::size_t k2 = 0; k2 < us; ++k2) {
          t.push_back(g.Mul({g.Diff(K[a * us + j], ctx.ShapeVar(static_cast<int>(k2))), rdot[k2], rdot[j]}));
        }
      }
      acc[a] = g.Add(std::move(t));
    }
    m.quantities.push_back(Make("body-acceleration", "BodyAcceleration",
                                "body acceleration xidot = K rddot + (dK/dt) rdot",
                                "\\dot\\xi", 3, 1, v | runtime::kInputShapeAcceleration, {acc, guard}));
  }
  for (std::size_t i = 0; i < m.quantities.size(); ++i) {
    if (m.quantities[i].name == "lagrangian-matrix") {
      for (std::size_t j = i + 1; j < m.quantities.size(); ++j) m.quantities[j].closed_form = false;
    }
  }
}
}  // namespace

const Quantity* DerivedModel::Find(const std::string& name) const {
  for (const Quantity& q : quantities) {
    if (q.name == name) return &q;
  }
  return nullptr;
}

DerivedModel Derive(ModelSpec spec_in, const DeriveOptions& options) {
  DerivedModel m;
  m.spec = std::make_unique<ModelSpec>(std::move(spec_in));
  m.ctx = std::make_unique<Context>(*m.spec);
  Context& ctx = *m.ctx;
  ir::Graph& g = ctx.graph();
  const int s = ctx.shape_dim();
  using GiNaC::ex;
  HalfAngleCache cache;

  m.kinematics = ComputeKinematics(ctx);
  m.constraints = ComputeConstraints(ctx, m.kinematics);
  m.connection = ComputeConnection(ctx, m.constraints);
  // Depth 2 is needed whenever the first brackets alone are fewer than the 3 group directions.
  const int pairs_count = s * (s - 1) / 2;
  int depth = options.bracket_depth > 0 ? options.bracket_depth : (s == 2 ? 2 : 1);
  if (pairs_count > 0 && pairs_count < 3) depth = std::max(depth, 2);

  m.determinant = ToHalfAngle(ctx, m.constraints.determinant, /*normalized=*/true);
  // A determinant with a large irreducible factor (long chains, symbolic offsets) is evaluated as
  // the cofactor expansion of its small entries instead: the expanded factor would dominate
  // every kernel that divides by it.
  const bool det_closed_form = LargestPolynomialFactor(g, m.determinant) <= kClosedFormDetTerms;
  if (det_closed_form) {
    m.determinant_expr = ToIR(g, m.determinant);
  } else {
    std::vector<std::vector<ir::Expr>> w;
    for (std::size_t i = 0; i < 3; ++i) w.push_back(ToRational(ctx, cache, m.constraints.body_rows[i]).entries);
    m.determinant_expr = Det3IR(g, {w[0][0], w[1][0], w[2][0]}, {w[0][1], w[1][1], w[2][1]}, {w[0][2], w[1][2], w[2][2]});
    Factored structured;
    structured.coefficient = 1;
    structured.factors.push_back({m.determinant_expr, 1, false, false});
    m.determinant = structured;
  }
  for (const Factor& f : m.determinant.factors) {
    if (!f.positive) m.singular_set.push_back(DescribeFactor(m, f));
  }

  // ---- kinematics -------------------------------------------------------------------------
  {
    Quantity q;
    q.name = "constraint-matrix";
    q.function = "ConstraintMatrix";
    q.description = "Pfaffian constraint matrix omega(q), one no-slip row per wheel: omega(q) qdot = 0";
    q.symbol = "\\omega(q)";
    q.rows = static_cast<int>(m.constraints.body_rows.size());
    q.cols = 3 + s;
    q.inputs = runtime::kInputTheta;
    for (std::size_t i = 0; i < m.constraints.body_rows.size(); ++i) {
      // x/y columns: sines and cosines of the wheel headings, computed directly.
      const ir::Expr heading =
          HeadingIR(ctx, m.constraints.heading_of[i], m.constraints.axle_angle[i], true);
      q.entries.push_back(g.Sin(heading));
      q.entries.push_back(g.Neg(g.Cos(heading)));
      for (int j = 2; j < 3 + s; ++j) {
        q.entries.push_back(
            ToIR(g, ToHalfAngle(ctx, m.constraints.body_rows[i][static_cast<std::size_t>(j)])));
      }
    }
    m.quantities.push_back(std::move(q));
  }

  std::vector<ex> k_ring;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < s; ++j) k_ring.push_back(m.connection.K[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)]);
  }
  // K in closed form (exact, factored, accurate next to the singular set) when its numerators
  // are small; otherwise as -adj(Og) Or / det on the IR of the (small) constraint entries, whose
  // size grows polynomially with the chain instead of exponentially.
  const bool k_closed_form = det_closed_form && MaxNumeratorTerms(k_ring) <= kClosedFormKTerms;
  const RationalMatrix k = k_closed_form ? ToRational(ctx, cache, k_ring) : StructuredK(m, cache);
  m.quantities.push_back(Make("body-velocity-matrix", "BodyVelocityMatrix",
                              "K(r) of the reconstruction equation in the body frame: xi = K(r) rdot",
                              "K(r)", 3, s, 0, k));
  m.quantities.back().closed_form = k_closed_form;
  m.quantities.back().definition = "-\\mathrm{adj}(\\omega_g)\\, \\omega_r / \\det \\omega_g";
  m.quantities.push_back(Make(
      "world-velocity-matrix", "WorldVelocityMatrix",
      "reconstruction equation in the world frame: gdot = blkdiag(R(theta), 1) K(r) rdot",
      "W(\\theta, r)", 3, s, runtime::kInputTheta, {RotateToWorld(ctx, k.entries, s), k.guard}));
  m.quantities.back().closed_form = k_closed_form;
  {
    RationalMatrix a{{}, k.guard};
    for (ir::Expr e : k.entries) a.entries.push_back(g.Neg(e));
    m.quantities.push_back(Make("local-connection", "LocalConnection",
                                "local connection A(r) = -K(r): xi = -A(r) rdot (Ostrowski, Hatton-Choset sign)",
                                "\\mathbb{A}(r)", 3, s, 0, a));
    m.quantities.back().closed_form = k_closed_form;
  }
  {
    Quantity q;
    q.name = "constraint-determinant";
    q.function = "ConstraintDeterminant";
    q.description = "det of the SE(2) block of the body-frame constraint matrix; zero exactly on singular configurations";
    q.symbol = "\\det \\omega_{g}(r)";
    q.entries = {m.determinant_expr};
    m.quantities.push_back(std::move(q));
  }

  // ---- brackets, controllability, curvature -------------------------------------------------
  // Closed forms (exact rational functions, factored) when K is small, as for the paper's snake;
  // otherwise brackets are differentiated on K's IR (see BracketsIR): same quantities, compact code.
  const int pairs = s * (s - 1) / 2;
  std::vector<std::vector<ir::Expr>> height, exterior, bracket_term, second;  // IR 3-vectors
  std::vector<Factor> guard = k.guard;  // of everything derived from K
  if (pairs > 0) {
    auto flatten = [](const std::vector<std::vector<ir::Expr>>& vs) {
      std::vector<ir::Expr> out;
      for (const auto& v : vs) out.insert(out.end(), v.begin(), v.end());
      return out;
    };
    auto column = [&](int j) {
      return std::vector<ir::Expr>{k.entries[static_cast<std::size_t>(j)], k.entries[static_cast<std::size_t>(s + j)],
                                   k.entries[static_cast<std::size_t>(2 * s + j)]};
    };
    const bool closed_form =
        k_closed_form && s <= kClosedFormMaxShape && MaxNumeratorTerms(k_ring) <= kClosedFormBracketTerms;
    const std::size_t first_bracket_quantity = m.quantities.size();
    std::set<std::string> formed_on_ir;  // determinants formed on the IR despite closed forms
    if (closed_form) {
      m.brackets = ComputeBrackets(ctx, m.connection, depth);
      auto convert = [&](const std::vector<RingVec3>& vs, std::vector<std::vector<ir::Expr>>* out) {
        for (const RingVec3& v : vs) {
          const RationalMatrix r = ToRational(ctx, cache, {v[0], v[1], v[2]});
          out->push_back(r.entries);
          for (const Factor& f : r.guard) AddGuard(&guard, f);
        }
      };
      convert(m.brackets.height, &height);
      convert(m.brackets.exterior, &exterior);
      convert(m.brackets.bracket_term, &bracket_term);
      convert(m.brackets.second, &second);
    } else {
      const BracketsIR bir = ComputeBracketsIR(ctx, k.entries, depth);
      for (const IrVec3& v : bir.height) height.push_back({v[0], v[1], v[2]});
      for (const IrVec3& v : bir.exterior) exterior.push_back({v[0], v[1], v[2]});
      for (const IrVec3& v : bir.bracket_term) bracket_term.push_back({v[0], v[1], v[2]});
      for (const IrVec3& v : bir.second) second.push_back({v[0], v[1], v[2]});
    }
    // Quantities over several vectors: a common denominator in closed form, the IR as it is else.
    auto rows = [&](const std::vector<RingVec3>& ring_rows, const std::vector<std::vector<ir::Expr>>& ir_rows) {
      if (!closed_form) return RationalMatrix{flatten(ir_rows), guard};
      std::vector<ex> flat;
      for (const RingVec3& v : ring_rows) flat.insert(flat.end(), v.begin(), v.end());
      return ToRational(ctx, cache, flat);
    };
    {
      const RationalMatrix h12 = rows({m.brackets.height.empty() ? RingVec3{} : m.brackets.height[0]},
                                      {height[0]});
      RationalMatrix lie{RotateToWorld(ctx, h12.entries, 1), h12.guard};
      for (int j = 0; j < s; ++j) lie.entries.push_back(g.Int(0));
      m.quantities.push_back(Make("lie-bracket", "LieBracket",
                                  "[X1, X2] on Q = SE(2) x shape, world coordinates (x, y, theta, r); [X,Y] = (DY)X - (DX)Y",
                                  "[X_1, X_2](q)", 3 + s, 1, runtime::kInputTheta, lie));
      m.quantities.back().definition =
          "\\begin{bmatrix} R(\\theta) & 0 \\\\ 0 & 1 \\end{bmatrix} H_{12}(r) \\text{ and } 0 \\in \\mathbb{R}^{s}";
    }
    m.quantities.push_back(Make("height-function", "HeightFunction",
                                "height functions H_ij = dK(i,j) + [K_i, K_j], one row [H_x, H_y, H_theta] per pair i < j (body frame): a small CCW loop of area S displaces the body by H S",
                                "H(r)", pairs, 3, 0, rows(m.brackets.height, height)));
    m.quantities.back().definition = "\\partial_i K_j - \\partial_j K_i + [K_i, K_j]";
    m.quantities.push_back(Make("height-function-exterior-derivative", "HeightFunctionExteriorDerivative",
                                "exterior derivative part dK(i,j) = d_i K_j - d_j K_i of the height functions, one row per pair",
                                "dK(r)", pairs, 3, 0, rows(m.brackets.exterior, exterior)));
    m.quantities.back().definition = "\\partial_i K_j - \\partial_j K_i";
    m.quantities.push_back(Make("height-function-bracket-term", "HeightFunctionBracketTerm",
                                "se(2) bracket part [K_i, K_j] of the height functions, one row per pair",
                                "[K_i, K_j](r)", pairs, 3, 0, rows(m.brackets.bracket_term, bracket_term)));
    m.quantities.back().definition = "[K_i, K_j]";
    if (s == 2) {
      const RingVec3 k1{k_ring[0], k_ring[2], k_ring[4]}, k2{k_ring[1], k_ring[3], k_ring[5]};
      auto det = [&](const char* name, const std::vector<RingVec3>& ring_cols,
                     const std::vector<std::vector<ir::Expr>>& ir_cols) {
        if (closed_form && ExpansionSize(ring_cols) <= kSymbolicDeterminantBudget) {
          return ToRational(ctx, cache, {Det3Columns(ring_cols[0], ring_cols[1], ring_cols[2])});
        }
        formed_on_ir.insert(name);
        auto v3 = [](const std::vector<ir::Expr>& v) { return IrVec3{v[0], v[1], v[2]}; };
        return RationalMatrix{{Det3IR(g, v3(ir_cols[0]), v3(ir_cols[1]), v3(ir_cols[2]))}, guard};
      };
      m.quantities.push_back(Make("larc-determinant", "LarcDeterminant",
                                  "det[X1, X2, [X1,X2], [X1,[X1,X2]], [X2,[X1,X2]]] on Q (5x5, theta-independent)",
                                  "\\det \\mathcal{L}(r)", 1, 1, 0,
                                  det("larc-determinant",
                                      closed_form ? std::vector<RingVec3>{m.brackets.height[0], m.brackets.second[0], m.brackets.second[1]}
                                                  : std::vector<RingVec3>{},
                                      {height[0], second[0], second[1]})));
      m.quantities.back().definition = "\\det[H_{12},\\ \\partial_1 H_{12} + [K_1, H_{12}],\\ \\partial_2 H_{12} + [K_2, H_{12}]]";
      if (formed_on_ir.count("larc-determinant")) {
        m.quantities.back().cancellation_bound = ColumnNormBound(g, {height[0], second[0], second[1]});
      }
      m.quantities.push_back(Make("fiber-controllability-determinant", "FiberControllabilityDeterminant",
                                  "det of the group parts of X1, X2, [X1,X2] (the paper's eq. (14))",
                                  "\\det[h_1, h_2, h_3]", 1, 1, 0,
                                  det("fiber-controllability-determinant",
                                      closed_form ? std::vector<RingVec3>{k1, k2, m.brackets.height[0]} : std::vector<RingVec3>{},
                                      {column(0), column(1), height[0]})));
      m.quantities.back().definition = "\\det[K_1, K_2, H_{12}]";
      if (formed_on_ir.count("fiber-controllability-determinant")) {
        m.quantities.back().cancellation_bound = ColumnNormBound(g, {column(0), column(1), height[0]});
      }
    }
    // Rank test for any number of shape variables: body group parts of all brackets as columns.
    std::vector<std::vector<ir::Expr>> cols = height;
    cols.insert(cols.end(), second.begin(), second.end());
    RationalMatrix larc;
    if (closed_form) {
      std::vector<RingVec3> ring_cols = m.brackets.height;
      ring_cols.insert(ring_cols.end(), m.brackets.second.begin(), m.brackets.second.end());
      std::vector<ex> flat;
      for (int i = 0; i < 3; ++i) {
        for (const RingVec3& c : ring_cols) flat.push_back(c[static_cast<std::size_t>(i)]);
      }
      larc = ToRational(ctx, cache, flat);
    } else {
      for (int i = 0; i < 3; ++i) {
        for (const auto& c : cols) larc.entries.push_back(c[static_cast<std::size_t>(i)]);
      }
      larc.guard = guard;
    }
    const int ncols = static_cast<int>(cols.size());
    m.quantities.push_back(Make("larc-matrix", "LarcMatrix",
                                "body-frame group parts of the Lie brackets up to the bracket depth (columns: [X_i,X_j], then [X_k,[X_i,X_j]]); the fields span TQ iff it has rank 3",
                                "\\mathcal{B}(r)", 3, ncols, 0, larc));
    m.quantities.back().definition =
        "[H_{ij}\\ (i<j),\\ \\partial_k H_{ij} + [K_k, H_{ij}]]";
    for (std::size_t i = first_bracket_quantity; i < m.quantities.size(); ++i) {
      m.quantities[i].closed_form = closed_form && !formed_on_ir.count(m.quantities[i].name);
    }
    Quantity sv;
    sv.name = "larc-singular-values";
    sv.description = "singular values (descending) of larc-matrix: the Lie algebra rank condition holds iff the smallest is nonzero";
    sv.symbol = "\\sigma(\\mathcal{B}(r))";
    sv.rows = 3;
    sv.cols = 1;
    sv.derived_from = "larc-matrix";
    sv.postprocess = "singular-values";
    sv.guard = m.Find("larc-matrix")->guard;
    sv.closed_form = false;  // a numeric SVD of the kernel matrix
    m.quantities.push_back(std::move(sv));
  }

  // ---- reduced base dynamics ----------------------------------------------------------------
  const Lagrangian lag = ComputeLagrangian(ctx, m.kinematics);
  const bool structured = !k_closed_form;  // large model: kinematics and M on the IR
  const std::vector<IrPose> poses = structured ? StructuredPoses(m) : std::vector<IrPose>{};
  if (!lag.empty()) {
    const std::size_t n = static_cast<std::size_t>(3 + s);
    IrMatrix M(n, std::vector<ir::Expr>(n));
    std::vector<Factor> lagrangian_guard;
    if (structured && !lag.user_supplied) {
      M = StructuredLagrangian(m, poses);
    } else {
      for (std::size_t a = 0; a < n; ++a) {
        const RationalMatrix row = ToRational(ctx, cache, lag.M[a]);
        for (std::size_t b = 0; b < n; ++b) M[a][b] = row.entries[b];
        for (const Factor& f : row.guard) AddGuard(&lagrangian_guard, f);
      }
    }
    // Body-frame Pfaffian matrix (theta = 0): x/y columns from the wheel headings directly.
    IrMatrix W;
    for (std::size_t i = 0; i < m.constraints.body_rows.size(); ++i) {
      const ir::Expr heading = HeadingIR(ctx, m.constraints.heading_of[i], m.constraints.axle_angle[i], false);
      std::vector<ir::Expr> row{g.Sin(heading), g.Neg(g.Cos(heading))};
      for (std::size_t j = 2; j < n; ++j) row.push_back(ToIR(g, ToHalfAngle(ctx, m.constraints.body_rows[i][j])));
      W.push_back(std::move(row));
    }
    AddDynamics(m, M, lagrangian_guard, lag.user_supplied, W, k.entries, height, guard);
  }

  // ---- geometry for simulation and drawing -----------------------------------------------
  {
    const int n = static_cast<int>(m.kinematics.links.size());
    std::vector<ir::Expr> entries;
    std::vector<Factor> pose_guard;
    std::vector<ir::Expr> cx(static_cast<std::size_t>(n)), cy(static_cast<std::size_t>(n));
    if (structured) {
      for (int i = 0; i < n; ++i) {
        cx[static_cast<std::size_t>(i)] = poses[static_cast<std::size_t>(i)].x;
        cy[static_cast<std::size_t>(i)] = poses[static_cast<std::size_t>(i)].y;
      }
    } else {
      std::vector<ex> ring;
      for (const LinkPose& l : m.kinematics.links) {
        ring.push_back(l.centre.x);
        ring.push_back(l.centre.y);
      }
      const RationalMatrix xy = ToRational(ctx, cache, ring);
      for (int i = 0; i < n; ++i) {
        cx[static_cast<std::size_t>(i)] = xy.entries[static_cast<std::size_t>(2 * i)];
        cy[static_cast<std::size_t>(i)] = xy.entries[static_cast<std::size_t>(2 * i + 1)];
      }
      pose_guard = xy.guard;
    }
    for (int i = 0; i < n; ++i) {
      entries.push_back(cx[static_cast<std::size_t>(i)]);
      entries.push_back(cy[static_cast<std::size_t>(i)]);
      entries.push_back(HeadingIR(ctx, m.kinematics.links[static_cast<std::size_t>(i)].heading_of, 0, false));
      entries.push_back(ctx.ParamExprToIR(m.spec->links[static_cast<std::size_t>(i)].length.value));
    }
    m.quantities.push_back(Make("link-poses", "LinkPoses",
                                "pose (x, y, heading) and length of every link, centre in the body frame, head to tail",
                                "P(r)", n, 4, 0, {entries, pose_guard}));
    m.quantities.back().closed_form = !structured;
    // Centre of mass; equal weights on the link centres when the spec gives no masses.
    if (!structured) {
      ex total = 0, comx = 0, comy = 0;
      for (int i = 0; i < n; ++i) {
        const LinkPose& l = m.kinematics.links[static_cast<std::size_t>(i)];
        const Link& spec_link = m.spec->links[static_cast<std::size_t>(i)];
        const ex mass = ctx.ToRing(spec_link.mass.value);
        const ex com = ctx.ToRing(spec_link.com.value);
        total += mass;
        comx += mass * (l.centre.x + com * l.heading.c);
        comy += mass * (l.centre.y + com * l.heading.s);
      }
      if (GiNaC::normal(total).is_zero()) {
        total = 0;
        comx = comy = 0;
        for (const LinkPose& l : m.kinematics.links) {
          total += 1;
          comx += l.centre.x;
          comy += l.centre.y;
        }
      }
      m.quantities.push_back(Make("center-of-mass", "CenterOfMass",
                                  "centre of mass of the links (link centres if no masses are given), body frame",
                                  "c(r)", 2, 1, 0,
                                  ToRational(ctx, cache, {GiNaC::normal(comx / total), GiNaC::normal(comy / total)})));
    } else {
      std::vector<ir::Expr> total, sx, sy;
      for (int i = 0; i < n; ++i) {
        const Link& link = m.spec->links[static_cast<std::size_t>(i)];
        const IrPose& q = poses[static_cast<std::size_t>(i)];
        const ir::Expr mass = ctx.ParamExprToIR(link.mass.value), com = ctx.ParamExprToIR(link.com.value);
        total.push_back(mass);
        sx.push_back(g.Mul(mass, g.Add(q.x, g.Mul(com, q.c))));
        sy.push_back(g.Mul(mass, g.Add(q.y, g.Mul(com, q.s))));
      }
      ir::Expr mass_sum = g.Add(total);
      if (g.IsZero(mass_sum)) {  // no masses: the centroid of the link centres
        mass_sum = g.Int(n);
        sx.assign(cx.begin(), cx.end());
        sy.assign(cy.begin(), cy.end());
      }
      const ir::Expr inv = g.Pow(mass_sum, -1);
      RationalMatrix c{{g.Mul(g.Add(sx), inv), g.Mul(g.Add(sy), inv)}, {}};
      if (!g.IsConst(mass_sum)) c.guard.push_back({mass_sum, 1, false, false});
      m.quantities.push_back(Make("center-of-mass", "CenterOfMass",
                                  "centre of mass of the links (link centres if no masses are given), body frame",
                                  "c(r)", 2, 1, 0, c));
      m.quantities.back().closed_form = false;
    }
  }
  return m;
}

}  // namespace locogen::gen
