#include "locogen/ir/expr.h"

#include <algorithm>
#include <map>
#include <sstream>
#include <stdexcept>

namespace locogen::gen::ir {
namespace {

std::uint64_t Mix(std::uint64_t h, std::uint64_t v) {
  // splitmix64-style combination: deterministic, content-defined.
  h ^= v + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
  h ^= h >> 31;
  h *= 0xbf58476d1ce4e5b9ULL;
  return h ^ (h >> 29);
}

std::uint64_t HashNumeric(const GiNaC::numeric& v) {
  std::ostringstream os;
  os << v;
  std::uint64_t h = 1469598103934665603ULL;
  for (char c : os.str()) h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ULL;
  return h;
}

int Rank(Op op) {
  switch (op) {
    case Op::kConst: return 0;
    case Op::kPi: return 1;
    case Op::kVar: return 2;
    case Op::kSin: return 3;
    case Op::kCos: return 4;
    case Op::kTan: return 5;
    case Op::kExp: return 6;
    case Op::kLog: return 7;
    case Op::kSign: return 8;
    case Op::kAbs: return 9;
    case Op::kMul: return 10;
    case Op::kAdd: return 11;
    case Op::kPow: return 12;
  }
  return 13;
}

int Sign(int c) { return (c > 0) - (c < 0); }

int CompareNumeric(const GiNaC::numeric& a, const GiNaC::numeric& b) { return a < b ? -1 : (b < a ? 1 : 0); }

}  // namespace

Graph::Graph() {
  Int(0);
  Int(1);
}

Graph::Graph(const Graph& other) : nodes_(other.nodes_), diff_cache_(other.diff_cache_) {
  for (std::size_t i = 0; i < nodes_.size(); ++i) table_.emplace(&nodes_[i], static_cast<Expr>(i));
}

bool Graph::KeyEq::operator()(const Node* a, const Node* b) const {
  return a->op == b->op && a->var == b->var && a->args == b->args &&
         (a->op != Op::kConst && a->op != Op::kPow ? true : a->value == b->value);
}

Expr Graph::Intern(Node n) {
  std::uint64_t h = Mix(0, static_cast<std::uint64_t>(n.op));
  h = Mix(h, static_cast<std::uint64_t>(n.var + 1));
  if (n.op == Op::kConst || n.op == Op::kPow) h = Mix(h, HashNumeric(n.value));
  int depth = 0;
  for (Expr a : n.args) {
    h = Mix(h, node(a).hash);
    depth = std::max(depth, node(a).depth + 1);
  }
  n.hash = h;
  n.depth = depth;
  auto it = table_.find(&n);
  if (it != table_.end()) return it->second;
  nodes_.push_back(std::move(n));
  const Expr id = static_cast<Expr>(nodes_.size() - 1);
  table_.emplace(&nodes_.back(), id);
  return id;
}

Expr Graph::Make(Op op, std::vector<Expr> args, int var, const GiNaC::numeric& value) {
  Node n;
  n.op = op;
  n.var = var;
  n.value = value;
  n.args = std::move(args);
  return Intern(std::move(n));
}

std::vector<Expr> Graph::Flatten(Op op, const std::vector<Expr>& args) const {
  std::vector<Expr> flat;
  for (Expr a : args) {
    const Node& n = node(a);
    if (n.op == op) {
      flat.insert(flat.end(), n.args.begin(), n.args.end());
    } else {
      flat.push_back(a);
    }
  }
  return flat;
}

Expr Graph::Const(const GiNaC::numeric& v) {
  if (!v.is_rational()) throw std::logic_error("ir::Graph::Const: not a rational number");
  return Make(Op::kConst, {}, -1, v);
}

Expr Graph::Var(int index) { return Make(Op::kVar, {}, index); }

Expr Graph::Pi() { return Make(Op::kPi, {}); }

std::pair<GiNaC::numeric, Expr> Graph::SplitCoefficient(Expr e) {
  const Node& n = node(e);
  if (n.op == Op::kConst) return {n.value, Int(1)};
  if (n.op == Op::kMul && node(n.args[0]).op == Op::kConst) {
    GiNaC::numeric c = node(n.args[0]).value;
    if (n.args.size() == 2) return {c, n.args[1]};
    // The remaining factors are already canonical: intern them directly.
    return {c, Make(Op::kMul, std::vector<Expr>(n.args.begin() + 1, n.args.end()))};
  }
  return {1, e};
}

Expr Graph::Add(std::vector<Expr> terms) {
  const std::vector<Expr> flat = Flatten(Op::kAdd, terms);
  GiNaC::numeric constant = 0;
  std::map<Expr, GiNaC::numeric> grouped;
  for (Expr t : flat) {
    auto [c, rest] = SplitCoefficient(t);
    if (IsOne(rest)) {
      constant += c;
    } else {
      grouped[rest] += c;
    }
  }
  std::vector<Expr> out;
  for (const auto& [rest, c] : grouped) {
    if (c.is_zero()) continue;
    out.push_back(c == 1 ? rest : Mul(Const(c), rest));
  }
  std::sort(out.begin(), out.end(), [this](Expr a, Expr b) { return CompareTerms(a, b) < 0; });
  if (!constant.is_zero()) out.insert(out.begin(), Const(constant));
  if (out.empty()) return Int(0);
  if (out.size() == 1) return out[0];
  return Make(Op::kAdd, std::move(out));
}

Expr Graph::Mul(std::vector<Expr> factors) {
  const std::vector<Expr> flat = Flatten(Op::kMul, factors);
  GiNaC::numeric coefficient = 1;
  std::map<Expr, GiNaC::numeric> powers;
  for (Expr f : flat) {
    const Node& n = node(f);
    if (n.op == Op::kConst) {
      coefficient *= n.value;
    } else if (n.op == Op::kPow) {
      powers[n.args[0]] += n.value;
    } else {
      powers[f] += 1;
    }
  }
  if (coefficient.is_zero()) return Int(0);
  // Sum factors have a positive leading term; their sign moves into the coefficient.
  std::map<Expr, GiNaC::numeric> normalised;
  for (const auto& [base, e] : powers) {
    if (node(base).op == Op::kAdd && e.is_integer() && LeadSign(base) < 0) {
      normalised[Negate(base)] += e;
      if (e.is_odd()) coefficient = -coefficient;
    } else {
      normalised[base] += e;
    }
  }
  std::vector<Expr> out;
  for (const auto& [base, e] : normalised) {
    const Expr p = Pow(base, e);
    if (IsConst(p)) {
      coefficient *= node(p).value;
    } else if (!IsOne(p)) {
      out.push_back(p);
    }
  }
  std::sort(out.begin(), out.end(), [this](Expr a, Expr b) { return Compare(a, b) < 0; });
  if (out.empty()) return Const(coefficient);
  if (coefficient == 1 && out.size() == 1) return out[0];
  if (coefficient != 1) out.insert(out.begin(), Const(coefficient));
  return Make(Op::kMul, std::move(out));
}

Expr Graph::Pow(Expr base, const GiNaC::numeric& exponent) {
  if (!exponent.is_rational()) throw std::logic_error("ir::Graph::Pow: irrational exponent");
  if (exponent.is_zero()) return Int(1);
  if (exponent == 1) return base;
  const Node& b = node(base);
  if (b.op == Op::kConst && exponent.is_integer()) {
    if (b.value.is_zero() && exponent < 0) throw std::domain_error("ir::Graph::Pow: 0^-k");
    return Const(GiNaC::pow(b.value, exponent));
  }
  if (b.op == Op::kPow && exponent.is_integer()) {
    return Pow(b.args[0], b.value * exponent);
  }
  return Make(Op::kPow, {base}, -1, exponent);
}

int Graph::LeadSign(Expr e) const {
  const Node& n = node(e);
  switch (n.op) {
    case Op::kConst: return n.value < 0 ? -1 : (n.value.is_zero() ? 0 : 1);
    case Op::kMul: return IsConst(n.args[0]) && node(n.args[0]).value < 0 ? -1 : 1;
    case Op::kAdd: return LeadSign(IsConst(n.args[0]) ? n.args[1] : n.args[0]);
    default: return 1;
  }
}

Expr Graph::Negate(Expr e) {
  const Node& n = node(e);
  if (n.op == Op::kConst) return Const(-n.value);
  if (n.op == Op::kAdd) {
    std::vector<Expr> terms;
    for (Expr t : n.args) terms.push_back(Negate(t));
    return Add(std::move(terms));
  }
  return Mul(Int(-1), e);
}

Expr Graph::Call(Op fn, Expr arg) {
  if (fn == Op::kSin || fn == Op::kCos || fn == Op::kTan) {
    if (IsZero(arg)) return fn == Op::kCos ? Int(1) : Int(0);
    // Normalise the sign of the argument: sin(-u) = -sin(u), cos(-u) = cos(u).
    if (LeadSign(arg) < 0) {
      const Expr flipped = Call(fn, Negate(arg));
      return fn == Op::kCos ? flipped : Neg(flipped);
    }
  }
  if (fn == Op::kSign && IsConst(arg)) return Int(node(arg).value > 0 ? 1 : (node(arg).value < 0 ? -1 : 0));
  return Make(fn, {arg});
}

void Graph::Factors(Expr e, std::vector<Expr>* out) const {
  const Node& n = node(e);
  if (n.op == Op::kMul) {
    for (Expr a : n.args) {
      if (!IsConst(a)) out->push_back(a);
    }
  } else if (n.op != Op::kConst) {
    out->push_back(e);
  }
}

GiNaC::numeric CoefficientOf(const Graph& g, Expr e) {
  const Node& n = g.node(e);
  if (n.op == Op::kConst) return n.value;
  if (n.op == Op::kMul && g.IsConst(n.args[0])) return g.node(n.args[0]).value;
  return 1;
}

int Graph::CompareTerms(Expr a, Expr b) const {
  if (a == b) return 0;
  std::vector<Expr> fa, fb;
  Factors(a, &fa);
  Factors(b, &fb);
  for (std::size_t i = 0; i < std::min(fa.size(), fb.size()); ++i) {
    const int c = Compare(fa[i], fb[i]);
    if (c != 0) return c;
  }
  if (fa.size() != fb.size()) return fa.size() < fb.size() ? -1 : 1;
  return CompareNumeric(CoefficientOf(*this, a), CoefficientOf(*this, b));
}

int Graph::Compare(Expr a, Expr b) const {
  if (a == b) return 0;
  // Powers sort with their base: x, x^2, y, ...
  const Node& na = node(a);
  const Node& nb = node(b);
  const Expr ba = na.op == Op::kPow ? na.args[0] : a;
  const Expr bb = nb.op == Op::kPow ? nb.args[0] : b;
  if (ba != bb) return CompareBase(ba, bb);
  const GiNaC::numeric ea = na.op == Op::kPow ? na.value : GiNaC::numeric(1);
  const GiNaC::numeric eb = nb.op == Op::kPow ? nb.value : GiNaC::numeric(1);
  return CompareNumeric(ea, eb);
}

int Graph::CompareBase(Expr a, Expr b) const {
  if (a == b) return 0;
  const Node& na = node(a);
  const Node& nb = node(b);
  if (na.op != nb.op) return Rank(na.op) < Rank(nb.op) ? -1 : 1;
  switch (na.op) {
    case Op::kConst: return CompareNumeric(na.value, nb.value);
    case Op::kPi: return 0;
    case Op::kVar: return Sign(na.var - nb.var);
    case Op::kMul: return CompareTerms(a, b);
    case Op::kPow: {
      const int c = Compare(na.args[0], nb.args[0]);
      return c != 0 ? c : CompareNumeric(na.value, nb.value);
    }
    default: {  // calls and sums: lexicographic over operands, then arity
      for (std::size_t i = 0; i < std::min(na.args.size(), nb.args.size()); ++i) {
        const int c = na.op == Op::kAdd ? CompareTerms(na.args[i], nb.args[i]) : Compare(na.args[i], nb.args[i]);
        if (c != 0) return c;
      }
      return Sign(static_cast<int>(na.args.size()) - static_cast<int>(nb.args.size()));
    }
  }
}

std::vector<Expr> Graph::Reachable(const std::vector<Expr>& roots, std::size_t limit) const {
  std::vector<Expr> out;
  std::vector<char> seen(nodes_.size(), 0);
  std::vector<Expr> stack(roots.begin(), roots.end());
  while (!stack.empty() && out.size() <= limit) {
    const Expr x = stack.back();
    stack.pop_back();
    if (seen[static_cast<std::size_t>(x)]) continue;
    seen[static_cast<std::size_t>(x)] = 1;
    out.push_back(x);
    for (Expr c : node(x).args) stack.push_back(c);
  }
  return out;
}

std::vector<int> Graph::Variables(Expr e) const {
  std::vector<int> vars;
  for (Expr x : Reachable({e})) {
    if (node(x).op == Op::kVar) vars.push_back(node(x).var);
  }
  std::sort(vars.begin(), vars.end());
  vars.erase(std::unique(vars.begin(), vars.end()), vars.end());
  return vars;
}

Expr Graph::Substitute(Expr e, int var, Expr by) {
  std::map<Expr, Expr> memo;
  auto rec = [&](auto&& self, Expr x) -> Expr {
    auto it = memo.find(x);
    if (it != memo.end()) return it->second;
    const Node n = node(x);  // copy: interning may grow the deque
    Expr r = x;
    if (n.op == Op::kVar) {
      r = n.var == var ? by : x;
    } else if (!n.args.empty()) {
      std::vector<Expr> args;
      for (Expr c : n.args) args.push_back(self(self, c));
      switch (n.op) {
        case Op::kAdd: r = Add(std::move(args)); break;
        case Op::kMul: r = Mul(std::move(args)); break;
        case Op::kPow: r = Pow(args[0], n.value); break;
        default: r = Call(n.op, args[0]); break;
      }
    }
    memo[x] = r;
    return r;
  };
  return rec(rec, e);
}

Expr Graph::Diff(Expr root, int var) {
  // Memoised across calls: derivatives of shared subexpressions (e.g. the entries of K inside
  // every entry of the mass matrix) are formed once per variable.
  std::unordered_map<Expr, Expr>& memo = diff_cache_[var];
  auto rec = [&](auto&& self, Expr x) -> Expr {
    auto it = memo.find(x);
    if (it != memo.end()) return it->second;
    const Node n = node(x);  // copy: interning may grow the deque
    Expr d = Int(0);
    switch (n.op) {
      case Op::kConst:
      case Op::kPi: break;
      case Op::kVar: d = n.var == var ? Int(1) : Int(0); break;
      case Op::kAdd: {
        std::vector<Expr> terms;
        for (Expr a : n.args) terms.push_back(self(self, a));
        d = Add(std::move(terms));
        break;
      }
      case Op::kMul: {
        std::vector<Expr> terms;
        for (std::size_t i = 0; i < n.args.size(); ++i) {
          const Expr di = self(self, n.args[i]);
          if (IsZero(di)) continue;
          std::vector<Expr> f{di};
          for (std::size_t k = 0; k < n.args.size(); ++k) {
            if (k != i) f.push_back(n.args[k]);
          }
          terms.push_back(Mul(std::move(f)));
        }
        d = Add(std::move(terms));
        break;
      }
      case Op::kPow: {
        const Expr du = self(self, n.args[0]);
        if (!IsZero(du)) d = Mul({Const(n.value), Pow(n.args[0], n.value - 1), du});
        break;
      }
      default: {
        const Expr u = n.args[0];
        const Expr du = self(self, u);
        if (IsZero(du)) break;
        switch (n.op) {
          case Op::kSin: d = Mul(Cos(u), du); break;
          case Op::kCos: d = Neg(Mul(Sin(u), du)); break;
          case Op::kTan: d = Mul(Add(Int(1), Pow(x, 2)), du); break;
          case Op::kExp: d = Mul(x, du); break;
          case Op::kLog: d = Mul(Pow(u, -1), du); break;
          case Op::kAbs: d = Mul(Call(Op::kSign, u), du); break;
          default: break;
        }
      }
    }
    memo[x] = d;
    return d;
  };
  return rec(rec, root);
}

}  // namespace locogen::gen::ir
