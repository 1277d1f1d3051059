#include "locogen/model/derived_model.h"

#include <sstream>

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
    c.text = "a polynomial factor in sin/cos of half angles vanishes (see the LaTeX)";
    c.latex = "";
  }
  return c;
}

}  // namespace

const Quantity* DerivedModel::Find(const std::string& name) const {
  for (const Quantity& q : quantities) {
    if (q.name == name) return &q;
  }
  return nullptr;
}

DerivedModel Derive(ModelSpec spec_in) {
  DerivedModel m;
  m.spec = std::make_unique<ModelSpec>(std::move(spec_in));
  m.ctx = std::make_unique<Context>(*m.spec);
  Context& ctx = *m.ctx;
  ir::Graph& g = ctx.graph();
  const int s = ctx.shape_dim();

  m.kinematics = ComputeKinematics(ctx);
  m.constraints = ComputeConstraints(ctx, m.kinematics);
  m.connection = ComputeConnection(ctx, m.constraints);

  m.determinant = ToHalfAngle(ctx, m.constraints.determinant);
  m.determinant_expr = ToIR(g, m.determinant);
  for (const Factor& f : m.determinant.factors) {
    if (!f.positive) m.singular_set.push_back(DescribeFactor(m, f));
  }

  // constraint-matrix: world frame, x/y columns as sines and cosines of the wheel headings.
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

  // body-velocity-matrix K, local-connection A = -K, world-velocity-matrix blkdiag(R, 1) K.
  std::vector<Factored> k_values;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < s; ++j) {
      k_values.push_back(ToHalfAngle(ctx, m.connection.K[static_cast<std::size_t>(i)]
                                                        [static_cast<std::size_t>(j)]));
    }
  }
  const CommonDenominator k = OverCommonDenominator(g, k_values);
  const std::vector<Factor> k_guard = Guard(k.denominator);
  auto k_entry = [&](int i, int j) { return k.entries[static_cast<std::size_t>(i * s + j)]; };
  {
    Quantity q;
    q.name = "body-velocity-matrix";
    q.function = "BodyVelocityMatrix";
    q.description = "K(r) of the reconstruction equation in the body frame: xi = K(r) rdot";
    q.symbol = "K(r)";
    q.rows = 3;
    q.cols = s;
    q.entries = k.entries;
    q.guard = k_guard;
    m.quantities.push_back(std::move(q));
  }
  {
    Quantity q;
    q.name = "world-velocity-matrix";
    q.function = "WorldVelocityMatrix";
    q.description = "reconstruction equation in the world frame: gdot = blkdiag(R(theta), 1) K(r) rdot";
    q.symbol = "\\begin{bmatrix} R(\\theta) & 0 \\\\ 0 & 1 \\end{bmatrix} K(r)";
    q.rows = 3;
    q.cols = s;
    q.inputs = runtime::kInputTheta;
    const ir::Expr c = g.Cos(g.Var(ctx.ThetaVar())), sn = g.Sin(g.Var(ctx.ThetaVar()));
    for (int j = 0; j < s; ++j) q.entries.push_back(g.Sub(g.Mul(c, k_entry(0, j)), g.Mul(sn, k_entry(1, j))));
    for (int j = 0; j < s; ++j) q.entries.push_back(g.Add(g.Mul(sn, k_entry(0, j)), g.Mul(c, k_entry(1, j))));
    for (int j = 0; j < s; ++j) q.entries.push_back(k_entry(2, j));
    q.guard = k_guard;
    m.quantities.push_back(std::move(q));
  }
  {
    Quantity q;
    q.name = "local-connection";
    q.function = "LocalConnection";
    q.description = "local connection A(r) = -K(r): xi = -A(r) rdot (Ostrowski, Hatton-Choset sign)";
    q.symbol = "\\mathbb{A}(r)";
    q.rows = 3;
    q.cols = s;
    for (ir::Expr e : k.entries) q.entries.push_back(g.Neg(e));
    q.guard = k_guard;
    m.quantities.push_back(std::move(q));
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
  return m;
}

}  // namespace locogen::gen
