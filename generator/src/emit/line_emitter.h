// The straight-line printer behind every kernel: one pass over an IR DAG that gives every node
// with more than one use (and every transcendental call and division) a `const Scalar tN`
// temporary, numbered in emission (post-)order, which follows the IR's canonical operand order.
// Internal to the C++ emitter (straight_line.cpp, kernel_body.cpp).
#pragma once

#include <functional>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <unordered_map>
#include <vector>

#include "locogen/emit/straight_line.h"
#include "locogen/ir/expr.h"

namespace locogen::gen {

struct Printed {
  std::string text;
  int prec;  // 0: sum or unary minus, 1: product, 2: primary
};

class LineEmitter {
 public:
  LineEmitter(ir::Graph& g, const std::function<std::string(int)>& var_name, const std::string& prefix)
      : g_(g), var_name_(var_name), prefix_(prefix) {}

  void CountUses(const std::vector<ir::Expr>& roots) {
    for (ir::Expr r : roots) ++uses_[r];
    for (ir::Expr e : g_.Reachable(roots)) {
      for (ir::Expr c : g_.node(e).args) ++uses_[c];
    }
  }

  void Force(ir::Expr e) { forced_.insert(e); }

  std::string Root(ir::Expr e) { return Get(e).text; }

  StraightLine Finish(std::vector<std::string> roots) { return {std::move(lines_), std::move(roots), ops_}; }

  /// The lines emitted since the last call.
  std::vector<std::string> TakeLines() {
    std::vector<std::string> out(lines_.begin() + static_cast<std::ptrdiff_t>(taken_), lines_.end());
    taken_ = lines_.size();
    return out;
  }

  const OpCounts& ops() const { return ops_; }

 private:
  bool NeedsTemp(ir::Expr e) {
    const ir::Node& n = g_.node(e);
    if (n.op == ir::Op::kConst || n.op == ir::Op::kVar || n.op == ir::Op::kPi) return false;
    if (forced_.count(e) || uses_[e] > 1) return true;
    switch (n.op) {
      case ir::Op::kSin:
      case ir::Op::kCos:
      case ir::Op::kTan:
      case ir::Op::kExp:
      case ir::Op::kLog: return true;
      case ir::Op::kPow: return n.value < 0 || !n.value.is_integer();
      default: return false;
    }
  }

  Printed Get(ir::Expr e) {
    auto it = names_.find(e);
    if (it != names_.end()) return {it->second, 2};
    if (!NeedsTemp(e)) return Inline(e, false);
    return {Define(e, Inline(e, false).text), 2};
  }

  std::string Define(const std::string& text) {
    const std::string name = prefix_ + std::to_string(next_++);
    lines_.push_back("const Scalar " + name + " = " + text + ";");
    return name;
  }

  std::string Define(ir::Expr e, const std::string& text) {
    const std::string name = Define(text);
    names_[e] = name;
    return name;
  }

  static std::string Paren(const Printed& p, int min_prec) { return p.prec < min_prec ? "(" + p.text + ")" : p.text; }

  // base^k for an integer k >= 1, where b is base's primary expression string. Powers from 4 up
  // square a shared base^(k/2) (an IR node, so x^2 and x^4 share x^2).
  std::string Power(ir::Expr base, const std::string& b, long k) {
    if (k == 1) return b;
    if (k <= 3) {
      std::string s = b;
      for (long i = 1; i < k; ++i) s += " * " + b;
      ops_.mul += static_cast<int>(k - 1);
      return s;
    }
    const ir::Expr half_node = g_.Pow(base, k / 2);
    auto it = names_.find(half_node);
    const std::string half = it != names_.end() ? it->second : Define(half_node, Power(base, b, k / 2));
    ops_.mul += 1;
    std::string s = half + " * " + half;
    if (k % 2 == 1) {
      s += " * " + b;
      ops_.mul += 1;
    }
    return s;
  }

  Printed Inline(ir::Expr e, bool negate) {
    const ir::Node& n = g_.node(e);
    switch (n.op) {
      case ir::Op::kConst: return {CppLiteral(negate ? GiNaC::numeric(-n.value) : n.value), 2};
      case ir::Op::kPi: return {"Scalar(3.141592653589793238462643383279502884L)", 2};
      case ir::Op::kVar: return {var_name_(n.var), 2};
      case ir::Op::kSin:
      case ir::Op::kCos:
      case ir::Op::kTan:
      case ir::Op::kExp:
      case ir::Op::kLog:
      case ir::Op::kAbs: {
        static const std::map<ir::Op, const char*> kNames = {{ir::Op::kSin, "sin"}, {ir::Op::kCos, "cos"},
                                                             {ir::Op::kTan, "tan"}, {ir::Op::kExp, "exp"},
                                                             {ir::Op::kLog, "log"}, {ir::Op::kAbs, "abs"}};
        if (n.op == ir::Op::kSin || n.op == ir::Op::kCos) {
          if (std::optional<Printed> shared = FromHalfAngles(n.op, n.args[0])) return *shared;
        }
        const Printed arg = Get(n.args[0]);
        if (n.op == ir::Op::kSin || n.op == ir::Op::kCos || n.op == ir::Op::kTan) {
          ++ops_.trig;
        } else {
          ++ops_.other;
        }
        return {std::string(kNames.at(n.op)) + "(" + arg.text + ")", 2};
      }
      case ir::Op::kSign: {
        ++ops_.other;
        return {"runtime::Sign(" + Get(n.args[0]).text + ")", 2};
      }
      case ir::Op::kPow: {
        const GiNaC::numeric& k = n.value;
        const ir::Expr base = n.args[0];
        // A repeated base is computed once.
        const bool hoist = k.is_integer() && GiNaC::abs(k) >= 2 && !names_.count(base) &&
                           g_.node(base).op != ir::Op::kVar && !NeedsTemp(base);
        const std::string b = hoist ? Define(base, Get(base).text) : Paren(Get(base), 2);
        if (k.is_integer()) {
          if (k > 0) return {Power(base, b, k.to_long()), 1};
          ++ops_.div;
          const std::string den = Power(base, b, -k.to_long());
          return {"Scalar(1) / " + (-k > 1 ? "(" + den + ")" : den), 1};
        }
        ++ops_.other;
        if (k == GiNaC::numeric(1, 2)) return {"sqrt(" + Get(n.args[0]).text + ")", 2};
        if (k == GiNaC::numeric(-1, 2)) {
          ++ops_.div;
          return {"Scalar(1) / sqrt(" + Get(n.args[0]).text + ")", 1};
        }
        return {"pow(" + Get(n.args[0]).text + ", " + CppLiteral(k) + ")", 2};
      }
      case ir::Op::kMul: {
        GiNaC::numeric c = 1;
        std::vector<std::string> parts;
        for (ir::Expr a : n.args) {
          if (g_.IsConst(a)) {
            c = g_.node(a).value;
          } else {
            parts.push_back(Paren(Get(a), 1));
          }
        }
        if (negate) c = -c;
        std::string s;
        for (std::size_t i = 0; i < parts.size(); ++i) s += (i ? " * " : "") + parts[i];
        ops_.mul += static_cast<int>(parts.size()) - 1;
        if (c == 1) return {s, parts.size() == 1 ? 2 : 1};
        if (c == -1) {
          ++ops_.add;
          return {"-" + s, 0};
        }
        ++ops_.mul;
        return {CppLiteral(c) + " * " + s, 1};
      }
      case ir::Op::kAdd: {
        std::string s;
        bool first = true;
        for (ir::Expr a : n.args) {
          const bool named = names_.count(a) || NeedsTemp(a);
          const bool negative = !named && g_.LeadSign(a) < 0 && g_.node(a).op != ir::Op::kAdd;
          const Printed p = negative ? Inline(a, true) : Get(a);
          const std::string text = Paren(p, 1);
          if (first) {
            s = negative ? "-" + text : text;
            if (negative) ++ops_.add;
          } else {
            s += (negative ? " - " : " + ") + text;
            ++ops_.add;
          }
          first = false;
        }
        return {s, 0};
      }
    }
    return {"", 2};
  }

  // Adds scale * e to coef if e is a linear form in the inputs without a constant term.
  bool Linear(ir::Expr e, const GiNaC::numeric& scale, std::map<int, GiNaC::numeric>* coef) {
    const ir::Node& n = g_.node(e);
    switch (n.op) {
      case ir::Op::kVar: (*coef)[n.var] += scale; return true;
      case ir::Op::kAdd:
        for (ir::Expr a : n.args) {
          if (!Linear(a, scale, coef)) return false;
        }
        return true;
      case ir::Op::kMul: {
        GiNaC::numeric c = scale;
        std::optional<ir::Expr> rest;
        for (ir::Expr a : n.args) {
          if (g_.IsConst(a)) {
            c *= g_.node(a).value;
          } else if (rest) {
            return false;
          } else {
            rest = a;
          }
        }
        return rest && Linear(*rest, c, coef);
      }
      default: return false;
    }
  }

  // sin(u) or cos(u) for u = (+-x +- y)/2 or u = +-x, x and y kernel inputs: from the sines
  // and cosines of x/2 and y/2, which the kernel needs anyway or gets from the same sincos call
  // (runtime::SinOfSum / CosOfSum, accurate next to the zeros of the result), instead of another
  // libm call. Any other argument: nullopt.
  std::optional<Printed> FromHalfAngles(ir::Op op, ir::Expr u) {
    std::map<int, GiNaC::numeric> coef;
    if (!Linear(u, 1, &coef)) return std::nullopt;
    for (const auto& [var, c] : coef) {
      if (var_name_(var).rfind("r(", 0) != 0) return std::nullopt;  // shape variables only
    }
    const GiNaC::numeric half(1, 2);
    struct Part {
      std::string s, c;  // sin and cos of the half angle (unsigned)
      bool negative;     // the angle is -x/2
    };
    std::vector<Part> parts;
    auto half_angle = [&](int var, bool negative) {
      const ir::Expr angle = g_.Mul(g_.Const(half), g_.Var(var));
      parts.push_back({Get(g_.Sin(angle)).text, Get(g_.Cos(angle)).text, negative});
    };
    if (coef.size() == 2 && GiNaC::abs(coef.begin()->second) == half &&
        GiNaC::abs(std::next(coef.begin())->second) == half) {
      for (const auto& [var, c] : coef) half_angle(var, c < 0);
    } else if (coef.size() == 1 && GiNaC::abs(coef.begin()->second) == 1) {
      half_angle(coef.begin()->first, coef.begin()->second < 0);
      parts.push_back(parts.back());  // u = a + a
    } else {
      return std::nullopt;
    }
    const Part& a = parts[0];
    const Part& b = parts[1];
    auto term = [](bool negative, const std::string& x, const std::string& y) {
      return (negative ? "-" : "") + x + " * " + y;
    };
    // sin(a + b) = sin a cos b + cos a sin b,  cos(a + b) = cos a cos b - sin a sin b
    const std::string p = op == ir::Op::kSin ? term(a.negative, a.s, b.c) : term(false, a.c, b.c);
    const std::string q = op == ir::Op::kSin ? term(b.negative, a.c, b.s) : term(a.negative == b.negative, a.s, b.s);
    ops_.mul += 11;  // the two products and the degree-13 Taylor polynomial in Horner form
    ops_.add += op == ir::Op::kSin ? 8 : 9;
    return Printed{std::string(op == ir::Op::kSin ? "runtime::SinOfSum(" : "runtime::CosOfSum(") + Get(u).text + ", " +
                       p + ", " + q + ")",
                   2};
  }

  ir::Graph& g_;
  const std::function<std::string(int)>& var_name_;
  std::string prefix_;
  std::unordered_map<ir::Expr, int> uses_;
  std::unordered_map<ir::Expr, std::string> names_;
  std::set<ir::Expr> forced_;
  std::vector<std::string> lines_;
  OpCounts ops_;
  int next_ = 0;
  std::size_t taken_ = 0;
};

}  // namespace locogen::gen
