#include "locogen/brackets/brackets.h"

#include <set>
#include <string>

#include "locogen/kinematics/kinematics.h"
#include "locogen/symbolic/algebra.h"

namespace locogen::gen {
namespace {

using GiNaC::ex;

RingVec3 Derivative(const Context& ctx, const RingVec3& v, int j) {
  return {ctx.DiffShape(v[0], j), ctx.DiffShape(v[1], j), ctx.DiffShape(v[2], j)};
}

RingVec3 Combine(const RingVec3& a, const RingVec3& b, int sign) {
  return {GiNaC::normal(a[0] + sign * b[0]), GiNaC::normal(a[1] + sign * b[1]), GiNaC::normal(a[2] + sign * b[2])};
}

RingVec3 Column(const Connection& conn, int j) {
  const std::vector<ex> c = conn.Column(j);
  return {c[0], c[1], c[2]};
}

/// The brackets of the fields X_j with body parts column(j), on either representation: `diff(v, j)`
/// is d v / d r_j, `combine(a, b, sign)` a + sign b and `bracket(u, v)` the se(2) bracket. Fills
/// `out`'s pairs, exterior, bracket_term, height and (depth 2) second.
template <class Out, class ColumnFn, class DiffFn, class CombineFn, class BracketFn>
void BracketsOf(int s, int depth, ColumnFn column, DiffFn diff, CombineFn combine, BracketFn bracket, Out& out) {
  out.depth = depth;
  for (int i = 0; i < s; ++i) {
    for (int j = i + 1; j < s; ++j) {
      const auto e = combine(diff(column(j), i), diff(column(i), j), -1);
      const auto q = bracket(column(i), column(j));
      out.pairs.push_back({i, j});
      out.exterior.push_back(e);
      out.bracket_term.push_back(q);
      out.height.push_back(combine(e, q, +1));
    }
  }
  if (depth >= 2) {
    // [X_k, Z] for Z = (R B, 0): d_k B + [K_k, B].
    for (int k = 0; k < s; ++k) {
      for (const auto& h : out.height) out.second.push_back(combine(diff(h, k), bracket(column(k), h), +1));
    }
  }
}

}  // namespace

Brackets ComputeBrackets(Context& ctx, const Connection& conn, int depth) {
  Brackets b;
  // The ring's boundary: every bracket normalised.
  const auto bracket = [&ctx](const RingVec3& u, const RingVec3& v) {
    const RingVec3 x = Se2Bracket(RingAlgebra{ctx}, u, v);
    return RingVec3{GiNaC::normal(x[0]), GiNaC::normal(x[1]), GiNaC::normal(x[2])};
  };
  BracketsOf(
      ctx.shape_dim(), depth, [&](int j) { return Column(conn, j); },
      [&](const RingVec3& v, int j) { return Derivative(ctx, v, j); }, Combine, bracket, b);
  return b;
}

BracketsIR ComputeBracketsIR(Context& ctx, const std::vector<ir::Expr>& k, int depth) {
  ir::Graph& g = ctx.graph();
  const int s = ctx.shape_dim();
  auto column = [&](int j) {
    return ir::Vec3{k[static_cast<std::size_t>(j)], k[static_cast<std::size_t>(s + j)],
                    k[static_cast<std::size_t>(2 * s + j)]};
  };
  auto diff = [&](const ir::Vec3& v, int j) {
    const int var = ctx.ShapeVar(j);
    return ir::Vec3{g.Diff(v[0], var), g.Diff(v[1], var), g.Diff(v[2], var)};
  };
  auto add = [&](const ir::Vec3& a, const ir::Vec3& b, int sign) {
    return ir::Vec3{g.Add(a[0], g.Mul(g.Int(sign), b[0])), g.Add(a[1], g.Mul(g.Int(sign), b[1])),
                    g.Add(a[2], g.Mul(g.Int(sign), b[2]))};
  };
  auto bracket = [&](const ir::Vec3& u, const ir::Vec3& v) { return Se2Bracket(IrAlgebra{g, ctx}, u, v); };
  BracketsIR b;
  BracketsOf(s, depth, column, diff, add, bracket, b);
  return b;
}

ir::Expr BracketsIR::Height(ir::Graph& g, int k, int j, int a) const {
  for (std::size_t p = 0; p < pairs.size(); ++p) {
    if (pairs[p] == std::make_pair(k, j)) return height[p][static_cast<std::size_t>(a)];
    if (pairs[p] == std::make_pair(j, k)) return g.Neg(height[p][static_cast<std::size_t>(a)]);
  }
  return g.Int(0);
}

namespace {

// Above this many terms in the expanded determinant of three vectors (estimated from their
// numerators), determinants are not formed symbolically: the expansion would dominate generation
// time; the determinant of the kernels' IR is formed instead.
constexpr double kSymbolicDeterminantBudget = 20000;

double ExpansionSize(const std::vector<RingVec3>& cols) {
  auto terms = [](const ex& e) {
    const ex n = GiNaC::numer(e);
    return static_cast<double>(GiNaC::is_a<GiNaC::add>(n) ? n.nops() : 1);
  };
  double total = 0;
  const int perm[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for (const auto& p : perm) {
    double prod = 1;
    for (int c = 0; c < 3; ++c) prod *= terms(cols[static_cast<std::size_t>(c)][static_cast<std::size_t>(p[c])]);
    total += prod;
  }
  return total;
}

}  // namespace

BracketsIR BracketsOnIR(const Plan& plan, HalfAngleForms& forms, const Connection& conn, const ConnectionIR& k) {
  Context& ctx = forms.ctx();
  ir::Graph& g = ctx.graph();
  const int s = plan.shape_dim;
  BracketsIR b;
  b.guard = k.K.guard;  // of everything derived from K
  if (!plan.has_brackets()) return b;
  // Closed forms (exact rational functions, factored) when K is small, as for the paper's snake;
  // otherwise brackets are differentiated on K's IR: same quantities, compact code.
  const bool closed_form = plan.brackets_closed_form;
  if (closed_form) {
    b.ring = ComputeBrackets(ctx, conn, plan.bracket_depth);
    b.pairs = b.ring.pairs;
    b.depth = b.ring.depth;
    auto convert = [&](const std::vector<RingVec3>& vs, std::vector<ir::Vec3>* out) {
      for (const RingVec3& v : vs) {
        const RationalMatrix r = forms.Matrix({v[0], v[1], v[2]});
        out->push_back({r.entries[0], r.entries[1], r.entries[2]});
        for (const Factor& f : r.guard) AddGuard(&b.guard, f);
      }
    };
    convert(b.ring.height, &b.height);
    convert(b.ring.exterior, &b.exterior);
    convert(b.ring.bracket_term, &b.bracket_term);
    convert(b.ring.second, &b.second);
  } else {
    BracketsIR bir = ComputeBracketsIR(ctx, k.K.entries, plan.bracket_depth);
    b.pairs = std::move(bir.pairs);
    b.depth = bir.depth;
    b.exterior = std::move(bir.exterior);
    b.bracket_term = std::move(bir.bracket_term);
    b.height = std::move(bir.height);
    b.second = std::move(bir.second);
  }
  const int pairs = static_cast<int>(b.pairs.size());
  auto flatten = [](const std::vector<ir::Vec3>& vs) {
    std::vector<ir::Expr> out;
    for (const ir::Vec3& v : vs) out.insert(out.end(), v.begin(), v.end());
    return out;
  };
  // Quantities over several vectors: a common denominator in closed form, the IR as it is else.
  auto rows = [&](const std::vector<RingVec3>& ring_rows, const std::vector<ir::Vec3>& ir_rows) {
    if (!closed_form) return RationalMatrix{flatten(ir_rows), b.guard};
    std::vector<ex> flat;
    for (const RingVec3& v : ring_rows) flat.insert(flat.end(), v.begin(), v.end());
    return forms.Matrix(flat);
  };
  std::vector<Quantity>& out = b.quantities;
  std::set<QuantityId> formed_on_ir;  // determinants formed on the IR despite closed forms
  if (plan.has_larc()) {
    const RationalMatrix h12 = rows({closed_form ? b.ring.height[0] : RingVec3{}}, {b.height[0]});
    RationalMatrix lie{RotateToWorld(ctx, h12.entries, 1), h12.guard};
    for (int j = 0; j < s; ++j) lie.entries.push_back(g.Int(0));  // no shape part
    out.push_back(MakeQuantity(QuantityId::kLieBracket, plan.velocity.size(), 1, lie));
  }
  out.push_back(MakeQuantity(QuantityId::kHeightFunction, pairs, 3, rows(b.ring.height, b.height)));
  out.push_back(MakeQuantity(QuantityId::kHeightFunctionExteriorDerivative, pairs, 3, rows(b.ring.exterior, b.exterior)));
  out.push_back(MakeQuantity(QuantityId::kHeightFunctionBracketTerm, pairs, 3, rows(b.ring.bracket_term, b.bracket_term)));
  if (!plan.has_larc()) {
    for (Quantity& q : out) q.closed_form = closed_form;
    return b;
  }
  if (plan.has_planar_larc()) {
    auto det = [&](QuantityId name, const std::vector<RingVec3>& ring_cols, const std::vector<ir::Vec3>& ir_cols) {
      Quantity q;
      if (closed_form && ExpansionSize(ring_cols) <= kSymbolicDeterminantBudget) {
        q = MakeQuantity(
            name, 1, 1,
            forms.Matrix({GiNaC::normal(Det3(RingAlgebra{ctx}, ring_cols[0], ring_cols[1], ring_cols[2]))}));
      } else {
        formed_on_ir.insert(name);
        q = MakeQuantity(name, 1, 1, {{Det3(IrAlgebra{g, ctx}, ir_cols[0], ir_cols[1], ir_cols[2])}, b.guard});
        q.cancellation_bound = ColumnNormBound(g, {{ir_cols[0].begin(), ir_cols[0].end()},
                                                   {ir_cols[1].begin(), ir_cols[1].end()},
                                                   {ir_cols[2].begin(), ir_cols[2].end()}});
      }
      out.push_back(std::move(q));
    };
    const std::vector<ex> k1 = closed_form ? conn.Column(0) : std::vector<ex>(3),
                          k2 = closed_form ? conn.Column(1) : std::vector<ex>(3);
    det(QuantityId::kLarcDeterminant,
        closed_form ? std::vector<RingVec3>{b.ring.height[0], b.ring.second[0], b.ring.second[1]}
                    : std::vector<RingVec3>{},
        {b.height[0], b.second[0], b.second[1]});
    det(QuantityId::kFiberControllabilityDeterminant,
        closed_form ? std::vector<RingVec3>{{k1[0], k1[1], k1[2]}, {k2[0], k2[1], k2[2]}, b.ring.height[0]}
                    : std::vector<RingVec3>{},
        {k.Column(0), k.Column(1), b.height[0]});
  }
  // Rank test for any number of shape variables: body group parts of all brackets as columns.
  std::vector<ir::Vec3> cols = b.height;
  cols.insert(cols.end(), b.second.begin(), b.second.end());
  RationalMatrix larc;
  if (closed_form) {
    std::vector<RingVec3> ring_cols = b.ring.height;
    ring_cols.insert(ring_cols.end(), b.ring.second.begin(), b.ring.second.end());
    std::vector<ex> flat;
    for (int i = 0; i < 3; ++i) {
      for (const RingVec3& c : ring_cols) flat.push_back(c[static_cast<std::size_t>(i)]);
    }
    larc = forms.Matrix(flat);
  } else {
    for (int i = 0; i < 3; ++i) {
      for (const ir::Vec3& c : cols) larc.entries.push_back(c[static_cast<std::size_t>(i)]);
    }
    larc.guard = b.guard;
  }
  out.push_back(MakeQuantity(QuantityId::kLarcMatrix, 3, static_cast<int>(cols.size()), larc));
  for (Quantity& q : out) q.closed_form = closed_form && !formed_on_ir.count(q.id);
  Quantity sv = MakeQuantity(QuantityId::kLarcSingularValues, 3, 1, {{}, out.back().guard});
  sv.closed_form = false;  // a numeric SVD of the kernel matrix
  out.push_back(std::move(sv));
  return b;
}

}  // namespace locogen::gen
