#include "ir_form.h"

#include <algorithm>
#include <set>

namespace locogen::gen::latex {

using GiNaC::numeric;
using ir::Expr;
using ir::Op;

VarNames VarNames::Of(const Context& ctx) {
  VarNames n;
  for (std::size_t v = 0; v < ctx.vars().size(); ++v) {
    n.tex.push_back(ctx.vars()[v].latex);
    n.twin.push_back("v" + std::to_string(v));
  }
  return n;
}

void IrForms::Name(Expr e, FormPtr atom) {
  named_[e] = std::move(atom);  // forms already built for e's ancestors keep e expanded
  memo_.erase(e);
  size_.erase(e);
}

FormPtr IrForms::Of(Expr e) {
  if (auto it = named_.find(e); it != named_.end()) return it->second;
  if (auto it = memo_.find(e); it != memo_.end()) return it->second;
  FormPtr f = Build(e);
  memo_[e] = f;
  return f;
}

double IrForms::PrintedSize(Expr e) {
  if (named_.count(e)) return 1;
  if (auto it = size_.find(e); it != size_.end()) return it->second;
  double s = 1;
  for (Expr a : g_.node(e).args) s += PrintedSize(a);
  size_[e] = s;
  return s;
}

FormPtr IrForms::TrigArg(Expr arg) {
  auto [c, rest] = g_.SplitCoefficient(arg);
  if (c == numeric(1, 2)) return Fraction(Of(rest), Number(2));
  return Of(arg);
}

void IrForms::Collect(Expr e, long k, numeric* c, std::vector<std::pair<Expr, long>>* num,
                      std::vector<std::pair<Expr, long>>* den) {
  const ir::Node& n = g_.node(e);
  if (named_.count(e)) {
    (k > 0 ? num : den)->push_back({e, k > 0 ? k : -k});
  } else if (n.op == Op::kConst) {
    *c *= GiNaC::pow(n.value, numeric(k));
  } else if (n.op == Op::kMul) {
    for (Expr a : n.args) Collect(a, k, c, num, den);
  } else if (n.op == Op::kPow && n.value.is_integer()) {
    Collect(n.args[0], k * n.value.to_long(), c, num, den);
  } else if (k > 0) {
    num->push_back({e, k});
  } else {
    den->push_back({e, -k});
  }
}

FormPtr IrForms::Build(Expr e) {
  const ir::Node& n = g_.node(e);
  switch (n.op) {
    case Op::kConst: return Number(n.value);
    case Op::kPi: return Atom("\\pi", "Pi");
    case Op::kVar: return Var(n.var);
    case Op::kSin: return Call("\\sin", "sin", TrigArg(n.args[0]));
    case Op::kCos: return Call("\\cos", "cos", TrigArg(n.args[0]));
    case Op::kTan: return Call("\\tan", "tan", TrigArg(n.args[0]));
    case Op::kExp: return Call("e", "exp", Of(n.args[0]));
    case Op::kLog: return Call("\\log", "log", Of(n.args[0]));
    case Op::kAbs: return Call("|", "abs", Of(n.args[0]));
    case Op::kSign: return Call("\\operatorname{sgn}", "csgn", Of(n.args[0]));
    case Op::kAdd: {
      std::vector<FormPtr> terms;
      for (Expr a : n.args) terms.push_back(Of(a));
      return Sum(std::move(terms));
    }
    case Op::kPow:
      if (!n.value.is_integer()) {
        if (n.value.is_negative()) return Fraction(Number(1), Power(Of(n.args[0]), -n.value));
        return Power(Of(n.args[0]), n.value);
      }
      [[fallthrough]];
    case Op::kMul: {
      std::vector<std::pair<Expr, long>> num, den;
      numeric c = 1;
      Collect(e, 1, &c, &num, &den);
      // Identical factors cancel (display only: the kernel divides by its common denominator).
      std::map<Expr, long> net;
      std::vector<Expr> order;
      for (auto& [x, k] : num) {
        if (!net.count(x)) order.push_back(x);
        net[x] += k;
      }
      for (auto& [x, k] : den) {
        if (!net.count(x)) order.push_back(x);
        net[x] -= k;
      }
      std::vector<FormPtr> top{Number(c.numer())}, bottom{Number(c.denom())};
      for (Expr x : order) {
        if (net[x] > 0) top.push_back(Power(Of(x), net[x]));
        if (net[x] < 0) bottom.push_back(Power(Of(x), -net[x]));
      }
      return Fraction(Product(std::move(top)), Product(std::move(bottom)));
    }
  }
  return Number(0);
}

Program MakeProgram(IrForms& forms, const std::vector<Expr>& roots, const std::string& prefix,
                    const std::string& twin_prefix, int first, double max_size) {
  ir::Graph& g = forms.graph();
  std::unordered_map<Expr, int> uses;
  std::vector<Expr> post;  // post-order, children first
  std::set<Expr> seen;
  std::vector<std::pair<Expr, std::size_t>> stack;
  for (Expr r : roots) {
    ++uses[r];
    if (!seen.insert(r).second) continue;
    stack.push_back({r, 0});
    while (!stack.empty()) {
      auto& [e, i] = stack.back();
      const ir::Node& n = g.node(e);
      if (i < n.args.size()) {
        const Expr c = n.args[i++];
        ++uses[c];
        if (seen.insert(c).second) stack.push_back({c, 0});
      } else {
        post.push_back(e);
        stack.pop_back();
      }
    }
  }
  const std::function<bool(Expr)> tiny = [&](Expr e) {
    const ir::Node& n = g.node(e);
    if (n.op == Op::kConst || n.op == Op::kVar || n.op == Op::kPi) return true;
    if ((n.op == Op::kSin || n.op == Op::kCos) && forms.PrintedSize(e) <= 6) return true;
    if (n.op == Op::kPow && n.value.is_integer() && tiny(n.args[0])) return true;
    // a coefficient times a tiny node, e.g. -x
    if (n.op == Op::kMul && n.args.size() == 2 && g.IsConst(n.args[0]) && forms.PrintedSize(n.args[1]) <= 6)
      return true;
    return false;
  };
  Program p;
  int k = first;
  std::set<Expr> root_set(roots.begin(), roots.end());
  for (Expr e : post) {
    if (tiny(e)) continue;
    const bool shared = uses[e] > 1 && !root_set.count(e);
    if (!shared && forms.PrintedSize(e) <= max_size) continue;
    if (root_set.count(e) && !shared && uses[e] <= 1) continue;
    const FormPtr value = forms.Of(e);
    const FormPtr name = Atom(prefix + "_{" + std::to_string(k) + "}", twin_prefix + std::to_string(k));
    ++k;
    p.lines.push_back({name, value});
    forms.Name(e, name);
  }
  for (Expr r : roots) {
    // A root that was named (it is also used inside another root) prints as its temporary.
    p.roots.push_back(forms.Of(r));
  }
  return p;
}

}  // namespace locogen::gen::latex
