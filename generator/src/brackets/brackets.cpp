#include "locogen/brackets/brackets.h"

namespace locogen::gen {
namespace {

using GiNaC::ex;

RingVec3 Derivative(const Context& ctx, const RingVec3& v, int j) {
  return {ctx.DiffShape(v[0], j), ctx.DiffShape(v[1], j), ctx.DiffShape(v[2], j)};
}

RingVec3 Combine(const RingVec3& a, const RingVec3& b, int sign) {
  return {GiNaC::normal(a[0] + sign * b[0]), GiNaC::normal(a[1] + sign * b[1]),
          GiNaC::normal(a[2] + sign * b[2])};
}

RingVec3 Column(const Connection& conn, int j) {
  const std::vector<ex> c = conn.Column(j);
  return {c[0], c[1], c[2]};
}

}  // namespace

RingVec3 Se2Bracket(const RingVec3& u, const RingVec3& v) {
  return {GiNaC::normal(-u[2] * v[1] + v[2] * u[1]), GiNaC::normal(u[2] * v[0] - v[2] * u[0]), 0};
}

GiNaC::ex Det3Columns(const RingVec3& a, const RingVec3& b, const RingVec3& c) {
  return GiNaC::normal(a[0] * (b[1] * c[2] - c[1] * b[2]) - b[0] * (a[1] * c[2] - c[1] * a[2]) +
                       c[0] * (a[1] * b[2] - b[1] * a[2]));
}

Brackets ComputeBrackets(Context& ctx, const Connection& conn, int depth) {
  const int s = ctx.shape_dim();
  Brackets b;
  b.depth = depth;
  for (int i = 0; i < s; ++i) {
    for (int j = i + 1; j < s; ++j) {
      const RingVec3 ki = Column(conn, i), kj = Column(conn, j);
      const RingVec3 e = Combine(Derivative(ctx, kj, i), Derivative(ctx, ki, j), -1);
      const RingVec3 q = Se2Bracket(ki, kj);
      b.pairs.push_back({i, j});
      b.exterior.push_back(e);
      b.bracket_term.push_back(q);
      b.height.push_back(Combine(e, q, +1));
    }
  }
  if (depth >= 2) {
    // [X_k, Z] for Z = (R B, 0): d_k B + [K_k, B].
    for (int k = 0; k < s; ++k) {
      for (const RingVec3& h : b.height) {
        b.second.push_back(Combine(Derivative(ctx, h, k), Se2Bracket(Column(conn, k), h), +1));
      }
    }
  }
  return b;
}

IrVec3 Se2BracketIR(ir::Graph& g, const IrVec3& u, const IrVec3& v) {
  return {g.Sub(g.Mul(v[2], u[1]), g.Mul(u[2], v[1])), g.Sub(g.Mul(u[2], v[0]), g.Mul(v[2], u[0])),
          g.Int(0)};
}

ir::Expr Det3IR(ir::Graph& g, const IrVec3& a, const IrVec3& b, const IrVec3& c) {
  auto minor = [&](ir::Expr p, ir::Expr q, ir::Expr r, ir::Expr t) {
    return g.Sub(g.Mul(p, q), g.Mul(r, t));
  };
  return g.Add({g.Mul(a[0], minor(b[1], c[2], c[1], b[2])), g.Neg(g.Mul(b[0], minor(a[1], c[2], c[1], a[2]))),
                g.Mul(c[0], minor(a[1], b[2], b[1], a[2]))});
}

BracketsIR ComputeBracketsIR(Context& ctx, const std::vector<ir::Expr>& k, int depth) {
  ir::Graph& g = ctx.graph();
  const int s = ctx.shape_dim();
  auto column = [&](int j) {
    return IrVec3{k[static_cast<std::size_t>(j)], k[static_cast<std::size_t>(s + j)],
                  k[static_cast<std::size_t>(2 * s + j)]};
  };
  auto diff = [&](const IrVec3& v, int j) {
    const int var = ctx.ShapeVar(j);
    return IrVec3{g.Diff(v[0], var), g.Diff(v[1], var), g.Diff(v[2], var)};
  };
  auto add = [&](const IrVec3& a, const IrVec3& b, int sign) {
    return IrVec3{g.Add(a[0], g.Mul(g.Int(sign), b[0])), g.Add(a[1], g.Mul(g.Int(sign), b[1])),
                  g.Add(a[2], g.Mul(g.Int(sign), b[2]))};
  };
  BracketsIR b;
  b.depth = depth;
  for (int i = 0; i < s; ++i) {
    for (int j = i + 1; j < s; ++j) {
      const IrVec3 e = add(diff(column(j), i), diff(column(i), j), -1);
      const IrVec3 q = Se2BracketIR(g, column(i), column(j));
      b.pairs.push_back({i, j});
      b.exterior.push_back(e);
      b.bracket_term.push_back(q);
      b.height.push_back(add(e, q, +1));
    }
  }
  if (depth >= 2) {
    for (int kk = 0; kk < s; ++kk) {
      for (const IrVec3& h : b.height) {
        b.second.push_back(add(diff(h, kk), Se2BracketIR(g, column(kk), h), +1));
      }
    }
  }
  return b;
}

}  // namespace locogen::gen
