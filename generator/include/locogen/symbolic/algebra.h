// The two algebras the derivation computes in, behind one small interface, so that a formula is
// written once, as a template over the algebra, and instantiated for both (CasADi's generic
// matrix for SX and MX, Drake's default scalars, Pinocchio's algorithms over double, AD and
// symbolic scalars do the same):
//   - RingAlgebra: the exact ring (GiNaC::ex). Its operations do not normalise: a stage applies
//     GiNaC::normal() at its own boundary (where it stores or compares a result), explicitly.
//   - IrAlgebra: the kernel IR (ir::Expr on a graph): hash-consed DAGs, never expanded; its
//     results are the nodes the kernels are emitted from, so a formula's operation order here
//     is the order of the generated code (generated/ stays byte-identical across a rewrite only
//     if the order is kept).
// The formulas written against it follow (the se(2) bracket, the cross product, the 3 x 3
// determinant, the Pfaffian row of a rolling wheel); inertia.cpp writes the Lagrangian matrix's
// sum over the links against it.
#pragma once

#include <array>
#include <vector>

#include <ginac/ginac.h>

#include "locogen/ir/expr.h"
#include "locogen/symbolic/context.h"

namespace locogen::gen {

struct RingAlgebra {
  using T = GiNaC::ex;
  Context& ctx;
  T Zero() const { return 0; }
  T Int(long v) const { return v; }
  T Rational(long num, long den) const { return GiNaC::numeric(num, den); }
  bool IsZero(const T& e) const { return e.is_zero(); }
  /// A parameter expression of the spec (lengths, masses, ...).
  T Param(const GiNaC::ex& e) const { return ctx.ToRing(e); }
  /// Where a stage stores a ring result: normalised (GiNaC::normal), the ring's canonical form.
  T Boundary(const T& e) const { return GiNaC::normal(e); }
  T Add(const T& a, const T& b) const { return a + b; }
  T Sum(const std::vector<T>& xs) const {
    T s = 0;
    for (const T& x : xs) s += x;
    return s;
  }
  T Sub(const T& a, const T& b) const { return a - b; }
  T Mul(const T& a, const T& b) const { return a * b; }
  T Product(const std::vector<T>& xs) const {
    T p = 1;
    for (const T& x : xs) p *= x;
    return p;
  }
  T Neg(const T& a) const { return -a; }
  /// d e / d r_j.
  T DiffShape(const T& e, int j) const { return ctx.DiffShape(e, j); }
};

struct IrAlgebra {
  using T = ir::Expr;
  ir::Graph& g;
  Context& ctx;
  T Zero() const { return g.Int(0); }
  T Int(long v) const { return g.Int(v); }
  T Rational(long num, long den) const { return g.Const(GiNaC::numeric(num, den)); }
  bool IsZero(T e) const { return g.IsZero(e); }
  T Param(const GiNaC::ex& e) const { return ctx.ParamExprToIR(e); }
  T Boundary(T e) const { return e; }  // the IR is never expanded or normalised
  T Add(T a, T b) const { return g.Add(a, b); }
  T Sum(std::vector<T> xs) const { return g.Add(std::move(xs)); }
  T Sub(T a, T b) const { return g.Sub(a, b); }
  T Mul(T a, T b) const { return g.Mul(a, b); }
  T Product(std::vector<T> xs) const { return g.Mul(std::move(xs)); }
  T Neg(T a) const { return g.Neg(a); }
  T DiffShape(T e, int j) const { return g.Diff(e, ctx.ShapeVar(j)); }
};

// ---- formulas, each written once ----------------------------------------------------------
// V is any container of 3 (or more) values constructible from a braced list: std::array or
// std::vector.

/// The se(2) bracket of body twists u = (u_x, u_y, u_theta), v:
/// [u, v] = (-u_theta v_y + v_theta u_y, u_theta v_x - v_theta u_x, 0).
template <class A, class V>
V Se2Bracket(const A& a, const V& u, const V& v) {
  return V{a.Sub(a.Mul(v[2], u[1]), a.Mul(u[2], v[1])), a.Sub(a.Mul(u[2], v[0]), a.Mul(v[2], u[0])), a.Zero()};
}

/// The cross product u x v of 3-vectors.
template <class A, class V>
V Cross(const A& a, const V& u, const V& v) {
  return V{a.Sub(a.Mul(u[1], v[2]), a.Mul(u[2], v[1])), a.Sub(a.Mul(u[2], v[0]), a.Mul(u[0], v[2])),
           a.Sub(a.Mul(u[0], v[1]), a.Mul(u[1], v[0]))};
}

/// det[c0, c1, c2] of three 3-vectors (as columns or, the same, as rows), by cofactors along the
/// first entries.
template <class A, class V>
typename A::T Det3(const A& a, const V& c0, const V& c1, const V& c2) {
  const auto minor = [&](const auto& p, const auto& q, const auto& r, const auto& t) {
    return a.Sub(a.Mul(p, q), a.Mul(r, t));
  };
  return a.Sum({a.Mul(c0[0], minor(c1[1], c2[2], c2[1], c1[2])), a.Neg(a.Mul(c1[0], minor(c0[1], c2[2], c2[1], c0[2]))),
                a.Mul(c2[0], minor(c0[1], c1[2], c1[1], c0[2]))});
}

/// The Pfaffian row of a wheel rolling without side slip, over V = (xi, rdot) in the body frame:
/// n = (n_x, n_y) its axle direction (normal to the rolling direction), (x, y) its contact point
/// in the body frame (functions of the shape). The row is n . (contact point velocity) = 0:
/// [n_x, n_y, -n_x y + n_y x, n . d(x, y)/dr_j for each shape variable j].
template <class A>
std::vector<typename A::T> WheelRow(const A& a, int shape_dim, const typename A::T& nx, const typename A::T& ny,
                                    const typename A::T& x, const typename A::T& y) {
  std::vector<typename A::T> row{nx, ny, a.Add(a.Neg(a.Mul(nx, y)), a.Mul(ny, x))};
  for (int j = 0; j < shape_dim; ++j) row.push_back(a.Add(a.Mul(nx, a.DiffShape(x, j)), a.Mul(ny, a.DiffShape(y, j))));
  return row;
}

}  // namespace locogen::gen
