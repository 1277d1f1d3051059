// The kernel IR: a hash-consed expression DAG with a canonical, content-defined operand order.
//
// Every emitted formula (C++, LaTeX, in-process evaluation) is an ir::Expr. GiNaC is used to
// derive and simplify; its results are converted into this IR through locogen's own canonical
// polynomials, so nothing printed depends on GiNaC's term order (which varies from run to run).
//
// Invariants maintained by the smart constructors:
// - structurally equal expressions are the same node (hash-consing), so sharing is CSE;
// - Add and Mul operands are flattened and sorted by Graph::Compare, a total order defined by
//   content only (never by pointers or creation order);
// - constants are exact rationals and are folded; x*x^2 becomes x^3; c1*T + c2*T becomes (c1+c2)*T;
// - sin/cos of a negated argument are normalised (sin(-u) = -sin(u), cos(-u) = cos(u)).
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <string>
#include <unordered_map>
#include <vector>

#include <ginac/ginac.h>

namespace locogen::gen::ir {

using Expr = std::int32_t;                      ///< index of a node in its Graph
using Matrix = std::vector<std::vector<Expr>>;  ///< rows of IR entries

enum class Op : std::uint8_t {
  kConst,  ///< exact rational `value`
  kPi,     ///< the constant pi
  kVar,    ///< kernel input `var`
  kSin,
  kCos,
  kTan,
  kExp,
  kLog,
  kAbs,
  kPow,   ///< args[0] ^ value (rational exponent; integers are the common case)
  kMul,   ///< product of args (sorted; at most one constant, first)
  kAdd,   ///< sum of args (sorted; at most one constant, first)
  kSign,  ///< sign(x) in {-1, 0, 1}: the derivative of |x| (appended: the other values are stable)
};

struct Node {
  Op op = Op::kConst;
  int var = -1;              ///< kVar
  GiNaC::numeric value = 0;  ///< kConst value, kPow exponent
  std::vector<Expr> args;
  std::uint64_t hash = 0;  ///< content hash (deterministic)
  int depth = 0;
};

/// Owns the nodes. Not thread-safe; one Graph per derivation.
class Graph {
 public:
  Graph();
  /// A copy with the same nodes (every Expr of `other` means the same here) that interns new
  /// nodes on its own: the printers' scratch space, so that they can take the model as const.
  Graph(const Graph& other);
  Graph& operator=(const Graph&) = delete;

  const Node& node(Expr e) const { return nodes_[static_cast<std::size_t>(e)]; }
  std::size_t size() const { return nodes_.size(); }

  Expr Const(const GiNaC::numeric& v);
  Expr Int(long v) { return Const(GiNaC::numeric(v)); }
  Expr Var(int index);
  Expr Pi();
  Expr Add(std::vector<Expr> terms);
  Expr Add(Expr a, Expr b) { return Add(std::vector<Expr>{a, b}); }
  Expr Sub(Expr a, Expr b) { return Add(a, Neg(b)); }
  Expr Mul(std::vector<Expr> factors);
  Expr Mul(Expr a, Expr b) { return Mul(std::vector<Expr>{a, b}); }
  Expr Neg(Expr a) { return Mul(Int(-1), a); }
  Expr Pow(Expr base, const GiNaC::numeric& exponent);
  Expr Pow(Expr base, long exponent) { return Pow(base, GiNaC::numeric(exponent)); }
  Expr Div(Expr a, Expr b) { return Mul(a, Pow(b, -1)); }
  Expr Call(Op fn, Expr arg);  ///< kSin .. kAbs, kSign (square roots are kPow with exponent 1/2)
  Expr Sin(Expr a) { return Call(Op::kSin, a); }
  Expr Cos(Expr a) { return Call(Op::kCos, a); }

  bool IsConst(Expr e) const { return node(e).op == Op::kConst; }
  bool IsZero(Expr e) const { return IsConst(e) && node(e).value.is_zero(); }
  bool IsOne(Expr e) const { return IsConst(e) && node(e).value == 1; }

  /// Sign of the leading coefficient in canonical order (+1 for non-numeric leaders).
  int LeadSign(Expr e) const;
  /// -e, distributed over sums.
  Expr Negate(Expr e);

  /// The total canonical order: <0, 0, >0. Defined by content only.
  int Compare(Expr a, Expr b) const;

  /// Splits e into (rational coefficient, rest) with e = coefficient * rest.
  std::pair<GiNaC::numeric, Expr> SplitCoefficient(Expr e);

  /// The nodes reachable from `roots` (themselves included), each once, in depth-first order;
  /// the walk stops as soon as it has found more than `limit`.
  std::vector<Expr> Reachable(const std::vector<Expr>& roots, std::size_t limit = SIZE_MAX) const;

  /// Variables appearing in e (sorted, unique).
  std::vector<int> Variables(Expr e) const;

  /// e with variable `var` replaced by `by` (rebuilt through the smart constructors).
  Expr Substitute(Expr e, int var, Expr by);

  /// d e / d var, by the chain rule on the DAG (memoised per call, so shared subexpressions are
  /// differentiated once and the result stays a DAG). d|x| = sign(x) dx (sign(0) = 0: the
  /// one-sided derivatives' mean), d sign(x) = 0.
  Expr Diff(Expr e, int var);

 private:
  Expr Intern(Node n);
  /// The interned node (op, args, var, value), as it is: no canonicalisation.
  Expr Make(Op op, std::vector<Expr> args, int var = -1, const GiNaC::numeric& value = 0);
  /// `args` with the operands of every `op` node among them spliced in (one level).
  std::vector<Expr> Flatten(Op op, const std::vector<Expr>& args) const;
  int CompareBase(Expr a, Expr b) const;
  int CompareTerms(Expr a, Expr b) const;
  void Factors(Expr e, std::vector<Expr>* out) const;

  struct KeyHash {
    std::size_t operator()(const Node* n) const { return static_cast<std::size_t>(n->hash); }
  };
  struct KeyEq {
    bool operator()(const Node* a, const Node* b) const;
  };

  std::deque<Node> nodes_;                                              // stable addresses: table_ keys point into it
  std::unordered_map<int, std::unordered_map<Expr, Expr>> diff_cache_;  // var -> (e -> de/dvar)
  std::unordered_map<const Node*, Expr, KeyHash, KeyEq> table_;
};

}  // namespace locogen::gen::ir
