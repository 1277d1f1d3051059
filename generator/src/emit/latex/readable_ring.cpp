// IR to the exact ring of the readable forms (readable_internal.h): every shape-dependent node as
// a rational function in t_j = tan(r_j / 2) times powers of cos(r_j / 2), sines and cosines of
// linear combinations of the angles by the half-angle addition formulas; shape-free nodes as
// polynomials in the variables and opaque atoms.
#include <algorithm>
#include <cstdlib>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "readable_internal.h"

namespace locogen::gen::latex {

using GiNaC::ex;
using GiNaC::numeric;
using ir::Expr;
using ir::Op;
using readable_internal::RV;

bool ReadableForms::Impl::ShapeDep(Expr e) {
  if (auto it = shape_dep.find(e); it != shape_dep.end()) return it->second;
  const ir::Node& n = g.node(e);
  bool d = n.op == Op::kVar && angle_of_var[static_cast<std::size_t>(n.var)] >= 0;
  for (Expr a : n.args) d = d || ShapeDep(a);
  shape_dep[e] = d;
  return d;
}

ex ReadableForms::Impl::Opaque(Expr e) {
  if (auto it = opaque.find(e); it != opaque.end()) return it->second;
  const ex sym = GiNaC::realsymbol("o" + std::to_string(opaque.size()));
  opaque[e] = sym;
  syms.push_back({sym, plain.Of(e)});
  const ir::Node& n = g.node(e);
  if (n.op == Op::kSin || n.op == Op::kCos) {
    auto& sc = trig_pairs[n.args[0]];
    (n.op == Op::kSin ? sc.first : sc.second) = sym;
  }
  return sym;
}

// A shape-free node: a polynomial in the variables and opaque atoms.
ex ReadableForms::Impl::ShapeFree(Expr e) {
  const ir::Node& n = g.node(e);
  switch (n.op) {
    case Op::kConst: return n.value;
    case Op::kVar: return var_sym[static_cast<std::size_t>(n.var)];
    case Op::kAdd: {
      ex sum = 0;
      for (Expr a : n.args) sum += ShapeFree(a);
      return sum;
    }
    case Op::kMul: {
      ex prod = 1;
      for (Expr a : n.args) prod *= ShapeFree(a);
      return prod;
    }
    case Op::kPow:
      if (n.value.is_integer()) return GiNaC::pow(ShapeFree(n.args[0]), n.value);
      return Opaque(e);
    default: return Opaque(e);
  }
}

bool ReadableForms::Impl::Linear(Expr e, const numeric& scale, std::map<int, numeric>* coef, std::vector<Expr>* rest) {
  if (!ShapeDep(e)) {
    rest->push_back(scale == 1 ? e : g.Mul(g.Const(scale), e));
    return true;
  }
  const ir::Node& n = g.node(e);
  switch (n.op) {
    case Op::kVar: (*coef)[angle_of_var[static_cast<std::size_t>(n.var)]] += scale; return true;
    case Op::kAdd:
      for (Expr a : n.args) {
        if (!Linear(a, scale, coef, rest)) return false;
      }
      return true;
    case Op::kMul:
      if (n.args.size() == 2 && g.IsConst(n.args[0]))
        return Linear(n.args[1], scale * g.node(n.args[0]).value, coef, rest);
      return false;
    default: return false;
  }
}

std::optional<RV> ReadableForms::Impl::Trig(Op op, Expr arg) {
  std::map<int, numeric> coef;
  std::vector<Expr> rest;
  if (!Linear(arg, 1, &coef, &rest)) return std::nullopt;
  std::vector<int> c(static_cast<std::size_t>(s), 0);
  ex re = 1, im = 0;  // e^{i A} / prod c^|n| for A = sum n_j r_j / 2
  for (const auto& [j, q] : coef) {
    const numeric n2 = 2 * q;
    if (!n2.is_integer()) return std::nullopt;
    const long n = n2.to_long();
    const int sigma = n < 0 ? -1 : 1;
    for (long i = 0; i < std::abs(n); ++i) {
      const ex tj = t[static_cast<std::size_t>(j)];
      const ex nre = re - sigma * tj * im;
      im = im + sigma * tj * re;
      re = nre;
    }
    c[static_cast<std::size_t>(j)] = static_cast<int>(std::abs(n));
  }
  re = re.expand();
  im = im.expand();
  if (rest.empty()) return RV{op == Op::kCos ? re : im, c};
  bool whole = true;  // full angles plus a rest (theta, a parameter angle): one opaque atom
  for (int x : c) whole = whole && x % 2 == 0;
  if (whole) return RV{Opaque(g.Call(op, arg)), std::vector<int>(static_cast<std::size_t>(s), 0)};
  const Expr r = g.Add(rest);
  const ex cr = ShapeFree(g.Cos(r)), sr = ShapeFree(g.Sin(r));
  if (op == Op::kCos) return RV{(re * cr - im * sr).expand(), c};
  return RV{(im * cr + re * sr).expand(), c};
}

ex ReadableForms::Impl::HalfTangentPower(int j, int k) {  // (1 + t_j^2)^k = cos(r_j/2)^(-2k)
  return GiNaC::pow(1 + GiNaC::pow(t[static_cast<std::size_t>(j)], 2), k);
}

std::optional<RV> ReadableForms::Impl::Convert(Expr e) {
  if (auto it = memo.find(e); it != memo.end()) return it->second;
  std::optional<RV> out = Build(e);
  memo[e] = out;
  return out;
}

std::optional<RV> ReadableForms::Impl::Build(Expr e) {
  const std::vector<int> zero(static_cast<std::size_t>(s), 0);
  if (!ShapeDep(e)) return RV{ShapeFree(e), zero};
  const ir::Node& n = g.node(e);
  switch (n.op) {
    case Op::kSin:
    case Op::kCos: return Trig(n.op, n.args[0]);
    case Op::kAdd: {
      std::vector<RV> ts;
      for (Expr a : n.args) {
        std::optional<RV> x = Convert(a);
        if (!x) return std::nullopt;
        ts.push_back(*x);
      }
      std::vector<int> low = ts[0].c;
      for (const RV& x : ts) {
        for (int j = 0; j < s; ++j) {
          const auto J = static_cast<std::size_t>(j);
          if ((x.c[J] - ts[0].c[J]) % 2 != 0) return std::nullopt;  // mixed half-angle parity
          low[J] = std::min(low[J], x.c[J]);
        }
      }
      ex sum = 0;
      for (const RV& x : ts) {
        ex term = x.r;
        for (int j = 0; j < s; ++j) {
          const int d = x.c[static_cast<std::size_t>(j)] - low[static_cast<std::size_t>(j)];
          if (d) term = term / HalfTangentPower(j, d / 2);
        }
        sum += term;
      }
      return RV{Normal(sum), low};
    }
    case Op::kMul: {
      ex prod = 1;
      std::vector<int> c = zero;
      for (Expr a : n.args) {
        std::optional<RV> x = Convert(a);
        if (!x) return std::nullopt;
        prod *= x->r;
        for (int j = 0; j < s; ++j) c[static_cast<std::size_t>(j)] += x->c[static_cast<std::size_t>(j)];
      }
      return RV{Normal(prod), c};
    }
    case Op::kPow: {
      if (!n.value.is_integer()) return std::nullopt;
      std::optional<RV> x = Convert(n.args[0]);
      if (!x) return std::nullopt;
      const long k = n.value.to_long();
      std::vector<int> c = x->c;
      for (int& v : c) v = static_cast<int>(v * k);
      return RV{Normal(GiNaC::pow(x->r, k)), c};
    }
    default: return std::nullopt;
  }
}

bool ReadableForms::Impl::HasAngle(const ex& p) const {
  for (const ex& x : t) {
    if (p.has(x)) return true;
  }
  return false;
}

std::vector<int> ReadableForms::Impl::Degrees(const ex& p) const {
  std::vector<int> d;
  for (const ex& x : t) d.push_back(p.degree(x));
  return d;
}

}  // namespace locogen::gen::latex
