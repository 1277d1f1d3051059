#include "locogen/emit/cpp_emitter.h"

#include <cctype>
#include <cstdio>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <unordered_map>

#include <ginac/version.h>

#include "locogen/runtime/model.h"
#include "locogen/runtime/version.h"

namespace locogen::gen {
namespace {

using GiNaC::numeric;
using ir::Expr;
using ir::Op;

bool IsDyadic(const numeric& v) {
  numeric d = v.denom();
  while (d > 1 && d.is_even()) d = d / 2;
  return d == 1 && GiNaC::abs(v.numer()) < numeric(1L << 52);
}

struct Printed {
  std::string text;
  int prec;  // 0: sum or unary minus, 1: product, 2: primary
};

class LineEmitter {
 public:
  LineEmitter(ir::Graph& g, const std::function<std::string(int)>& var_name,
              const std::string& prefix)
      : g_(g), var_name_(var_name), prefix_(prefix) {}

  void CountUses(const std::vector<Expr>& roots) {
    std::set<Expr> visited;
    std::vector<Expr> stack;
    for (Expr r : roots) {
      ++uses_[r];
      stack.push_back(r);
    }
    while (!stack.empty()) {
      const Expr e = stack.back();
      stack.pop_back();
      if (!visited.insert(e).second) continue;
      for (Expr c : g_.node(e).args) {
        ++uses_[c];
        stack.push_back(c);
      }
    }
  }

  void Force(Expr e) { forced_.insert(e); }

  std::string Root(Expr e) { return Get(e).text; }

  StraightLine Finish(std::vector<std::string> roots) {
    return {std::move(lines_), std::move(roots), ops_};
  }

  /// The lines emitted since the last call.
  std::vector<std::string> TakeLines() {
    std::vector<std::string> out(lines_.begin() + static_cast<std::ptrdiff_t>(taken_), lines_.end());
    taken_ = lines_.size();
    return out;
  }

  const OpCounts& ops() const { return ops_; }

 private:
  bool NeedsTemp(Expr e) {
    const ir::Node& n = g_.node(e);
    if (n.op == Op::kConst || n.op == Op::kVar || n.op == Op::kPi) return false;
    if (forced_.count(e) || uses_[e] > 1) return true;
    switch (n.op) {
      case Op::kSin: case Op::kCos: case Op::kTan: case Op::kExp: case Op::kLog:
        return true;
      case Op::kPow:
        return n.value < 0 || !n.value.is_integer();
      default:
        return false;
    }
  }

  Printed Get(Expr e) {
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

  std::string Define(Expr e, const std::string& text) {
    const std::string name = Define(text);
    names_[e] = name;
    return name;
  }

  static std::string Paren(const Printed& p, int min_prec) {
    return p.prec < min_prec ? "(" + p.text + ")" : p.text;
  }

  // base^k for an integer k >= 1, where b is base's primary expression string. Powers from 4 up
  // square a shared base^(k/2) (an IR node, so x^2 and x^4 share x^2).
  std::string Power(Expr base, const std::string& b, long k) {
    if (k == 1) return b;
    if (k <= 3) {
      std::string s = b;
      for (long i = 1; i < k; ++i) s += " * " + b;
      ops_.mul += static_cast<int>(k - 1);
      return s;
    }
    const Expr half_node = g_.Pow(base, k / 2);
    auto it = names_.find(half_node);
    const std::string half =
        it != names_.end() ? it->second : Define(half_node, Power(base, b, k / 2));
    ops_.mul += 1;
    std::string s = half + " * " + half;
    if (k % 2 == 1) {
      s += " * " + b;
      ops_.mul += 1;
    }
    return s;
  }

  Printed Inline(Expr e, bool negate) {
    const ir::Node& n = g_.node(e);
    switch (n.op) {
      case Op::kConst:
        return {CppLiteral(negate ? numeric(-n.value) : n.value), 2};
      case Op::kPi:
        return {"Scalar(3.141592653589793238462643383279502884L)", 2};
      case Op::kVar:
        return {var_name_(n.var), 2};
      case Op::kSin: case Op::kCos: case Op::kTan: case Op::kExp: case Op::kLog: case Op::kAbs: {
        static const std::map<Op, const char*> kNames = {
            {Op::kSin, "sin"}, {Op::kCos, "cos"}, {Op::kTan, "tan"},
            {Op::kExp, "exp"}, {Op::kLog, "log"}, {Op::kAbs, "abs"}};
        if (n.op == Op::kSin || n.op == Op::kCos) {
          if (std::optional<Printed> shared = FromHalfAngles(n.op, n.args[0])) return *shared;
        }
        const Printed arg = Get(n.args[0]);
        if (n.op == Op::kSin || n.op == Op::kCos || n.op == Op::kTan) {
          ++ops_.trig;
        } else {
          ++ops_.other;
        }
        return {std::string(kNames.at(n.op)) + "(" + arg.text + ")", 2};
      }
      case Op::kPow: {
        const numeric& k = n.value;
        const Expr base = n.args[0];
        // A repeated base is computed once.
        const bool hoist = k.is_integer() && GiNaC::abs(k) >= 2 && !names_.count(base) &&
                           g_.node(base).op != Op::kVar && !NeedsTemp(base);
        const std::string b = hoist ? Define(base, Get(base).text) : Paren(Get(base), 2);
        if (k.is_integer()) {
          if (k > 0) return {Power(base, b, k.to_long()), 1};
          ++ops_.div;
          const std::string den = Power(base, b, -k.to_long());
          return {"Scalar(1) / " + (-k > 1 ? "(" + den + ")" : den), 1};
        }
        ++ops_.other;
        if (k == numeric(1, 2)) return {"sqrt(" + Get(n.args[0]).text + ")", 2};
        if (k == numeric(-1, 2)) {
          ++ops_.div;
          return {"Scalar(1) / sqrt(" + Get(n.args[0]).text + ")", 1};
        }
        return {"pow(" + Get(n.args[0]).text + ", " + CppLiteral(k) + ")", 2};
      }
      case Op::kMul: {
        numeric c = 1;
        std::vector<std::string> parts;
        for (Expr a : n.args) {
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
      case Op::kAdd: {
        std::string s;
        bool first = true;
        for (Expr a : n.args) {
          const bool named = names_.count(a) || NeedsTemp(a);
          const bool negative = !named && g_.LeadSign(a) < 0 && g_.node(a).op != Op::kAdd;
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
  bool Linear(Expr e, const numeric& scale, std::map<int, numeric>* coef) {
    const ir::Node& n = g_.node(e);
    switch (n.op) {
      case Op::kVar:
        (*coef)[n.var] += scale;
        return true;
      case Op::kAdd:
        for (Expr a : n.args) {
          if (!Linear(a, scale, coef)) return false;
        }
        return true;
      case Op::kMul: {
        numeric c = scale;
        std::optional<Expr> rest;
        for (Expr a : n.args) {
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
      default:
        return false;
    }
  }

  // sin(u) or cos(u) for u = (+-x +- y)/2 or u = +-x, x and y kernel inputs: from the sines
  // and cosines of x/2 and y/2, which the kernel needs anyway or gets from the same sincos call
  // (runtime::SinOfSum / CosOfSum, accurate next to the zeros of the result), instead of another
  // libm call. Any other argument: nullopt.
  std::optional<Printed> FromHalfAngles(Op op, Expr u) {
    std::map<int, numeric> coef;
    if (!Linear(u, 1, &coef)) return std::nullopt;
    for (const auto& [var, c] : coef) {
      if (var_name_(var).rfind("r(", 0) != 0) return std::nullopt;  // shape variables only
    }
    const numeric half(1, 2);
    struct Part {
      std::string s, c;  // sin and cos of the half angle (unsigned)
      bool negative;     // the angle is -x/2
    };
    std::vector<Part> parts;
    auto half_angle = [&](int var, bool negative) {
      const Expr angle = g_.Mul(g_.Const(half), g_.Var(var));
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
    const std::string p = op == Op::kSin ? term(a.negative, a.s, b.c) : term(false, a.c, b.c);
    const std::string q = op == Op::kSin ? term(b.negative, a.c, b.s) : term(a.negative == b.negative, a.s, b.s);
    ops_.mul += 11;  // the two products and the degree-13 Taylor polynomial in Horner form
    ops_.add += op == Op::kSin ? 8 : 9;
    return Printed{std::string(op == Op::kSin ? "runtime::SinOfSum(" : "runtime::CosOfSum(") + Get(u).text +
                       ", " + p + ", " + q + ")",
                   2};
  }

  ir::Graph& g_;
  const std::function<std::string(int)>& var_name_;
  std::string prefix_;
  std::unordered_map<Expr, int> uses_;
  std::unordered_map<Expr, std::string> names_;
  std::set<Expr> forced_;
  std::vector<std::string> lines_;
  OpCounts ops_;
  int next_ = 0;
  std::size_t taken_ = 0;
};

std::string Indent(const std::vector<std::string>& lines, const std::string& pad) {
  std::string s;
  for (const std::string& l : lines) s += pad + l + "\n";
  return s;
}

std::string MatrixType(const Quantity& q, bool row_major) {
  std::string t = "Eigen::Matrix<Scalar, " + std::to_string(q.rows) + ", " + std::to_string(q.cols);
  if (row_major && q.rows > 1 && q.cols > 1) t += ", Eigen::RowMajor";
  return t + ">";
}

bool IsScalar(const Quantity& q) { return q.rows == 1 && q.cols == 1; }

std::string TypeName(const Quantity& q) { return q.function + "Type"; }

// "larc-singular-values" -> "LarcSingularValues"
std::string Camel(const std::string& name) {
  std::string out;
  bool up = true;
  for (char c : name) {
    if (c == '-') {
      up = true;
    } else {
      out += up ? static_cast<char>(std::toupper(static_cast<unsigned char>(c))) : c;
      up = false;
    }
  }
  return out;
}

struct InputDecl {
  std::uint32_t flag;
  const char* decl;
  const char* name;
};
const InputDecl kInputs[] = {
    {runtime::kInputTheta, "Scalar theta", "theta"},
    {runtime::kInputShapeVelocity, "const Shape& rdot", "rdot"},
    {runtime::kInputShapeAcceleration, "const Shape& rddot", "rddot"},
    {runtime::kInputTorque, "const Shape& tau", "tau"},
};

std::string Signature(const Quantity& q, bool declaration, const std::string& qualifier) {
  std::string ret = q.divides() ? "runtime::Status" : (IsScalar(q) ? "Scalar" : "void");
  std::string s = (declaration ? "static " : "") + ret + " " + qualifier + q.function + "(const Shape& r";
  for (const InputDecl& in : kInputs) {
    if (q.inputs & in.flag) s += std::string(", ") + in.decl;
  }
  s += ", const Params<Scalar>& p";
  if (!IsScalar(q)) {
    s += ", Eigen::Ref<" + TypeName(q) + "> out";
  } else if (q.divides()) {
    s += ", Scalar& out";
  }
  if (q.divides()) {
    s += declaration ? ",\n      Scalar* determinant = nullptr, Scalar tolerance = runtime::DefaultTolerance<Scalar>()"
                     : ",\n    Scalar* determinant, Scalar tolerance";
  }
  return s + ") noexcept";
}

std::string OutputRef(const Quantity& q, int i) {
  if (IsScalar(q)) return "out";
  const int r = i / q.cols, c = i % q.cols;
  if (q.cols == 1) return "out(" + std::to_string(r) + ")";
  if (q.rows == 1) return "out(" + std::to_string(c) + ")";
  return "out(" + std::to_string(r) + ", " + std::to_string(c) + ")";
}

struct KernelBody {
  std::string code;
  OpCounts ops;
};

std::string VarName(const Context& ctx, int v) {
  const VarInfo& info = ctx.vars()[static_cast<std::size_t>(v)];
  switch (info.kind) {
    case VarKind::kShape: return "r(" + std::to_string(info.index) + ")";
    case VarKind::kTheta: return "theta";
    case VarKind::kParam: return "p." + info.name;
    case VarKind::kShapeVelocity: return "rdot(" + std::to_string(info.index) + ")";
    case VarKind::kShapeAcceleration: return "rddot(" + std::to_string(info.index) + ")";
    case VarKind::kTorque: return "tau(" + std::to_string(info.index) + ")";
  }
  return "?";
}

// Kernels that take shape velocities re-evaluate themselves in the next wider floating-point type
// (runtime::WiderScalar) where the normalised constraint determinant prod |f| / scale(f) over its
// configuration-dependent factors is below this: there the body velocity is O(|rdot| / det), the
// velocity terms are O(1/det^2) and cancel against the constraint forces, and the rounding error
// of the double form grows like 1/det. The same kernels also do so after their double evaluation
// where the result cancels: max_i |out_i| below kEntryCancellationBelow times the largest sum of
// the absolute values of an output's top-level terms. Determinants formed on the IR (cofactor
// expansions) do so where |det| is below kCancellationBelow times the product of their columns'
// 1-norms (docs/accuracy.md, "Wider evaluation").
constexpr const char* kWiderBelow = "0.01";
constexpr const char* kEntryCancellationBelow = "0.01";
constexpr const char* kCancellationBelow = "0.001";

// The factors whose product decides the wider evaluation of `q`; empty if `q` has none.
std::vector<Factor> WiderFactors(const DerivedModel& m, const Quantity& q) {
  std::vector<Factor> out;
  if (!q.divides() || (q.inputs & runtime::kInputShapeVelocity) == 0) return out;
  for (const Factor& f : m.determinant.factors) {
    if (!f.positive) out.push_back(f);
  }
  return out;
}

// The call of the same kernel in the wider type, returning its result converted back.
std::string WiderCall(const Quantity& q) {
  std::string args = "r.template cast<Wide>()";
  for (const InputDecl& in : kInputs) {
    if (!(q.inputs & in.flag)) continue;
    args += in.flag == runtime::kInputTheta ? ", static_cast<Wide>(theta)"
                                            : std::string(", ") + in.name + ".template cast<Wide>()";
  }
  std::string code = "      using Wide = runtime::WiderScalar<Scalar>;\n";
  code += IsScalar(q) ? "      Wide wide = 0;\n" : "      typename Kernels<Wide>::" + TypeName(q) + " wide;\n";
  code += "      Wide wide_determinant = 0;\n";
  code += "      const runtime::Status status = Kernels<Wide>::" + q.function + "(" + args +
          ", p.template Cast<Wide>(), wide,\n          &wide_determinant, static_cast<Wide>(tolerance));\n";
  code += IsScalar(q) ? "      out = static_cast<Scalar>(wide);\n" : "      out = wide.template cast<Scalar>();\n";
  code += "      if (determinant != nullptr) *determinant = static_cast<Scalar>(wide_determinant);\n";
  return code + "      return status;\n";
}

// `if (condition)`, return the wider evaluation (where the scalar type has a wider one).
std::string WiderBranch(const Quantity& q, const std::string& comment, const std::string& condition) {
  return "  if constexpr (!std::is_void_v<runtime::WiderScalar<Scalar>>) {\n    // " + comment + "\n    if (" +
         condition + ") {\n" + WiderCall(q) + "    }\n  }\n";
}

KernelBody EmitKernel(DerivedModel& m, const Quantity& q) {
  ir::Graph& g = m.graph();
  const Context& ctx = *m.ctx;
  const std::function<std::string(int)> var_name = [&ctx](int v) { return VarName(ctx, v); };
  std::vector<Expr> scales;
  for (const Factor& f : q.guard) scales.push_back(GuardScale(g, f));
  const std::vector<Factor> wider = WiderFactors(m, q);
  std::vector<Expr> wider_scales;
  for (const Factor& f : wider) wider_scales.push_back(GuardScale(g, f));
  std::vector<Expr> roots;
  for (const Factor& f : q.guard) roots.push_back(f.expr);
  roots.insert(roots.end(), scales.begin(), scales.end());
  for (const Factor& f : wider) roots.push_back(f.expr);
  roots.insert(roots.end(), wider_scales.begin(), wider_scales.end());
  const bool cancels = q.cancellation_bound >= 0 && q.divides() && IsScalar(q);
  if (cancels) roots.push_back(q.cancellation_bound);
  std::vector<Expr> entry_bounds;
  if (!wider.empty()) {
    for (Expr e : q.entries) entry_bounds.push_back(GuardScale(g, Factor{e, 1, false, false}));
  }
  roots.insert(roots.end(), entry_bounds.begin(), entry_bounds.end());
  if (q.divides()) roots.push_back(m.determinant_expr);
  roots.insert(roots.end(), q.entries.begin(), q.entries.end());

  std::set<VarKind> used;
  for (Expr r : roots) {
    for (int v : g.Variables(r)) used.insert(ctx.vars()[static_cast<std::size_t>(v)].kind);
  }
  std::string code = "  using std::abs;\n  using std::cos;\n  using std::sin;\n";
  if (!used.count(VarKind::kShape)) code += "  static_cast<void>(r);\n";
  for (const InputDecl& in : kInputs) {
    const VarKind kind = in.flag == runtime::kInputTheta ? VarKind::kTheta
                         : in.flag == runtime::kInputShapeVelocity ? VarKind::kShapeVelocity
                         : in.flag == runtime::kInputShapeAcceleration ? VarKind::kShapeAcceleration
                                                                       : VarKind::kTorque;
    if ((q.inputs & in.flag) && !used.count(kind)) {
      code += std::string("  static_cast<void>(") + in.name + ");\n";
    }
  }
  if (!used.count(VarKind::kParam)) code += "  static_cast<void>(p);\n";

  LineEmitter em(g, var_name, "t");
  em.CountUses(roots);
  for (const Factor& f : q.guard) em.Force(f.expr);
  for (const Factor& f : wider) em.Force(f.expr);
  std::string det;
  if (q.divides()) {
    em.Force(m.determinant_expr);
    std::vector<std::string> tests;
    for (std::size_t i = 0; i < q.guard.size(); ++i) {
      const std::string f = em.Root(q.guard[i].expr);
      const bool unit = g.IsOne(scales[i]);
      const std::string scale = unit ? "" : " * (" + em.Root(scales[i]) + ")";
      tests.push_back("!(abs(" + f + ") > tolerance" + scale + ")");
    }
    std::string product, product_scale;
    for (std::size_t i = 0; i < wider.size(); ++i) {
      product += (i ? " * " : "") + em.Root(wider[i].expr);
      if (!g.IsOne(wider_scales[i])) product_scale += " * (" + em.Root(wider_scales[i]) + ")";
    }
    det = em.Root(m.determinant_expr);
    code += Indent(em.TakeLines(), "  ");
    code += "  if (";
    for (std::size_t i = 0; i < tests.size(); ++i) code += (i ? " ||\n      " : "") + tests[i];
    code += ") {\n    if (determinant != nullptr) *determinant = " + det + ";\n";
    code += IsScalar(q) ? "    out = Scalar(0);\n" : "    out.setZero();\n";
    code += "    return runtime::Status::kSingular;\n  }\n";
    if (!wider.empty()) {
      code += WiderBranch(q, "Next to the singular set: evaluated in the wider type (cancelling velocity terms).",
                          "abs(" + product + ") < Scalar(" + kWiderBelow + ")" + product_scale);
    }
  }
  std::vector<std::string> outs;
  if (cancels) em.Force(q.entries[0]);
  if (!entry_bounds.empty()) {
    for (Expr e : q.entries) em.Force(e);
  }
  for (Expr e : q.entries) outs.push_back(em.Root(e));
  std::vector<std::string> ebounds;
  for (Expr e : entry_bounds) ebounds.push_back(em.Root(e));
  const std::string bound = cancels ? em.Root(q.cancellation_bound) : "";
  code += Indent(em.TakeLines(), "  ");
  if (!entry_bounds.empty()) {
    std::string big = "Scalar(0)", val = "Scalar(0)";
    for (std::size_t i = 0; i < outs.size(); ++i) {
      val = "std::max(" + val + ", abs(" + outs[i] + "))";
      big = "std::max(" + big + ", abs(" + ebounds[i] + "))";
    }
    code += WiderBranch(q, "The result cancels against its terms: evaluated in the wider type.",
                        val + " < Scalar(" + kEntryCancellationBelow + ") * " + big);
  }
  if (cancels) {
    code += WiderBranch(q, "The expansion cancels next to the determinant's zeros: evaluated in the wider type.",
                        "abs(" + outs[0] + ") < Scalar(" + kCancellationBelow + ") * (" + bound + ")");
  }
  if (q.divides() || !IsScalar(q)) {
    for (std::size_t i = 0; i < outs.size(); ++i) {
      code += "  " + OutputRef(q, static_cast<int>(i)) + " = " + outs[i] + ";\n";
    }
  }
  if (q.divides()) {
    code += "  if (determinant != nullptr) *determinant = " + det + ";\n";
    code += "  return runtime::Status::kOk;\n";
  } else if (IsScalar(q)) {
    code += "  return " + outs[0] + ";\n";
  }
  return {code, em.ops()};
}

}  // namespace

std::string OpCounts::ToString() const {
  std::ostringstream os;
  os << add << " add, " << mul << " mul, " << div << " div, " << trig << " trig";
  if (other) os << ", " << other << " other";
  return os.str();
}

std::string CppLiteral(const numeric& v) {
  std::ostringstream os;
  if (v.is_integer()) {
    os << "Scalar(" << v << ")";
  } else if (IsDyadic(v)) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.17g", v.to_double());
    os << "Scalar(" << buf << ")";
  } else {
    os << "(Scalar(" << v.numer() << ") / Scalar(" << v.denom() << "))";
  }
  return os.str();
}

StraightLine EmitStraightLine(ir::Graph& g, const std::vector<Expr>& roots,
                              const std::function<std::string(int)>& var_name,
                              const std::vector<Expr>& force_temps, const std::string& temp_prefix) {
  LineEmitter em(g, var_name, temp_prefix);
  em.CountUses(roots);
  for (Expr e : force_temps) em.Force(e);
  std::vector<std::string> out;
  for (Expr r : roots) out.push_back(em.Root(r));
  return em.Finish(std::move(out));
}

}  // namespace locogen::gen

namespace locogen::gen {
namespace {

std::string CppString(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (c == '\n') {
      out += "\\n";
    } else {
      out += c;
    }
  }
  return out + "\"";
}

std::string Double(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  std::string s = buf;
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}

std::string Banner(const DerivedModel& m, const EmitOptions& o, const std::string& what) {
  std::ostringstream os;
  os << "// " << std::string(96, '-') << "\n"
     << "// GENERATED by locogen " << runtime::kVersion << " (GiNaC " << GINACLIB_MAJOR_VERSION << "."
     << GINACLIB_MINOR_VERSION << "." << GINACLIB_MICRO_VERSION << "). DO NOT EDIT.\n"
     << "// Model:       " << m.spec->name << (m.spec->description.empty() ? "" : ": " + m.spec->description)
     << "\n"
     << "// Contents:    " << what << "\n"
     << "// Spec:        " << o.spec_path << "\n"
     << "// Spec-SHA256: " << o.spec_sha256 << "\n"
     << "// Regenerate:  cmake --build build --target update_generated\n"
     << "// License:     MIT (generated kernels; see generated/LICENSE)\n"
     << "// " << std::string(96, '-') << "\n";
  return os.str();
}

const char* DomainName(ParamDomain d) {
  switch (d) {
    case ParamDomain::kPositive: return "runtime::ParamDomain::kPositive";
    case ParamDomain::kNonnegative: return "runtime::ParamDomain::kNonnegative";
    case ParamDomain::kReal: return "runtime::ParamDomain::kReal";
  }
  return "";
}

std::string EmitHeader(DerivedModel& m, const EmitOptions& o, const std::vector<KernelBody>& bodies) {
  const ModelSpec& spec = *m.spec;
  const int s = spec.shape_dim();
  std::ostringstream os;
  os << Banner(m, o, "kernel declarations");
  os << "#pragma once\n\n#include <Eigen/Core>\n\n#include <locogen/runtime/model.h>\n"
     << "#include <locogen/runtime/kernel_math.h>\n#include <locogen/runtime/status.h>\n#include <locogen/runtime/version.h>\n\n"
     << "static_assert(locogen::runtime::kAbiVersion == " << runtime::kAbiVersion
     << ", \"regenerate: these kernels target runtime ABI " << runtime::kAbiVersion << "\");\n\n"
     << "namespace locogen::models::" << spec.name << " {\n\n";
  os << "struct Dims {\n"
     << "  static constexpr int kShape = " << s << ";  // r = (";
  for (int j = 0; j < s; ++j) os << (j ? ", " : "") << spec.joints[static_cast<std::size_t>(j)].name;
  os << ")\n  static constexpr int kGroup = 3;  // g = (x, y, theta) in SE(2)\n"
     << "  static constexpr int kWheels = " << spec.num_wheels() << ";\n"
     << "  static constexpr int kParams = " << spec.parameters.size() << ";\n};\n\n";
  os << "/// Model parameters, passed at run time (the kernels keep them symbolic).\n"
     << "template <typename Scalar>\nstruct Params {\n";
  for (const Parameter& p : spec.parameters) {
    os << "  Scalar " << p.name << ";  ///< " << (p.unit.empty() ? "" : "[" + p.unit + "] ")
       << p.description << (p.description.empty() ? "" : " ") << "(default " << Double(p.default_value)
       << ")\n";
  }
  os << "\n  static constexpr Params Defaults() noexcept {\n    return Params{";
  for (std::size_t k = 0; k < spec.parameters.size(); ++k) {
    os << (k ? ", " : "") << "Scalar(" << Double(spec.parameters[k].default_value) << ")";
  }
  os << "};\n  }\n\n  /// The same values in another scalar type.\n  template <typename To>\n"
     << "  constexpr Params<To> Cast() const noexcept {\n    return Params<To>{";
  for (std::size_t k = 0; k < spec.parameters.size(); ++k) {
    os << (k ? ", " : "") << "static_cast<To>(" << spec.parameters[k].name << ")";
  }
  os << "};\n  }\n};\n\n";
  std::string singular_text;  // "; "-separated conditions, printed once when long
  for (const SingularCondition& c : m.singular_set) singular_text += " " + c.text + ";";
  constexpr std::size_t kInlineSingularSet = 160;
  if (singular_text.size() > kInlineSingularSet) {
    os << "/// Singular set (zeros of the factors of the constraint determinant):" << singular_text << "\n\n";
  }
  os << "/// The kernels. Stateless, allocation-free, noexcept; instantiated for double and float.\n"
     << "/// Shape r in the spec's joint order; theta is the body heading. Kernels that divide\n"
     << "/// return runtime::Status::kSingular (outputs zeroed, nothing divided) when a denominator\n"
     << "/// factor f has |f| <= tolerance * scale(f), and report the constraint determinant.\n"
     << "/// Kernels that take shape velocities evaluate in the next wider type (runtime::WiderScalar)\n"
     << "/// where prod |f| / scale(f) over the determinant's factors is below " << kWiderBelow
     << " or where their\n/// result cancels (docs/accuracy.md, \"Wider evaluation\").\n"
     << "template <typename Scalar>\nstruct Kernels {\n"
     << "  using Shape = Eigen::Matrix<Scalar, Dims::kShape, 1>;\n";
  for (const Quantity& q : m.quantities) {
    if (!IsScalar(q) && q.has_kernel()) os << "  using " << TypeName(q) << " = " << MatrixType(q, false) << ";\n";
  }
  for (std::size_t i = 0; i < m.quantities.size(); ++i) {
    const Quantity& q = m.quantities[i];
    if (!q.has_kernel()) continue;
    os << "\n  /// " << q.name << ": " << q.description << ".\n"
       << "  /// " << q.rows << " x " << q.cols << ". Ops after CSE: " << bodies[i].ops.ToString() << ".\n";
    if (q.divides()) {
      os << "  /// Singular where the constraint determinant vanishes";
      if (singular_text.size() <= kInlineSingularSet) {
        os << ":" << singular_text << "\n";
      } else {
        os << " (the singular set above).\n";
      }
    }
    os << "  " << Signature(q, true, "") << ";\n";
  }
  os << "};\n\nextern template struct Kernels<double>;\nextern template struct Kernels<float>;\n\n"
     << "/// This model's registry entry (double precision, type-erased), for tools and the CLI.\n"
     << "const runtime::ModelInfo& Info() noexcept;\n\n"
     << "}  // namespace locogen::models::" << spec.name << "\n";
  return os.str();
}

std::string EmitInl(DerivedModel& m, const EmitOptions& o, const std::vector<KernelBody>& bodies) {
  const ModelSpec& spec = *m.spec;
  std::ostringstream os;
  os << Banner(m, o, "kernel definitions (include to instantiate other scalar types)");
  os << "#pragma once\n\n#include <algorithm>\n#include <cmath>\n\n#include \"" << spec.name << "/" << spec.name
     << "_kernels.h\"\n\nnamespace locogen::models::" << spec.name << " {\n";
  for (std::size_t i = 0; i < m.quantities.size(); ++i) {
    const Quantity& q = m.quantities[i];
    if (!q.has_kernel()) continue;
    os << "\n// " << q.name << "\ntemplate <typename Scalar>\n"
       << Signature(q, false, "Kernels<Scalar>::") << " {\n"
       << bodies[i].code << "}\n";
  }
  os << "\n}  // namespace locogen::models::" << spec.name << "\n";
  return os.str();
}

std::string EmitSource(DerivedModel& m, const EmitOptions& o) {
  const ModelSpec& spec = *m.spec;
  ir::Graph& g = m.graph();
  Context& ctx = *m.ctx;
  std::ostringstream os;
  os << Banner(m, o, "explicit instantiations and the registry entry");
  os << "#include <cmath>\n\n#include <locogen/runtime/linalg.h>\n\n#include \"" << spec.name << "/" << spec.name << "_kernels-inl.h\"\n\n"
     << "namespace locogen::models::" << spec.name << " {\n\n"
     << "template struct Kernels<double>;\ntemplate struct Kernels<float>;\n\nnamespace {\n\n"
     << "using K = Kernels<double>;\n\n";
  os << "Params<double> ToParams(const double* v) noexcept {\n  Params<double> p{};\n";
  for (std::size_t k = 0; k < spec.parameters.size(); ++k) {
    os << "  p." << spec.parameters[k].name << " = v[" << k << "];\n";
  }
  if (spec.parameters.empty()) os << "  static_cast<void>(v);\n";
  os << "  return p;\n}\n";
  for (const Quantity& q : m.quantities) {
    if (!q.has_kernel()) {
      const Quantity& src = *m.Find(q.derived_from);
      os << "\nruntime::Status Eval" << Camel(q.name)
         << "(const runtime::EvalArgs& a, double* out, double* determinant) noexcept {\n"
         << "  K::" << TypeName(src) << " m;\n"
         << "  const runtime::Status status = K::" << src.function
         << "(Eigen::Map<const K::Shape>(a.shape), ToParams(a.params), m, determinant, a.tolerance);\n"
         << "  runtime::SingularValues(m.data(), " << src.rows << ", " << src.cols << ", out);\n"
         << "  return status;\n}\n";
      continue;
    }
    os << "\nruntime::Status Eval" << q.function
       << "(const runtime::EvalArgs& a, double* out, double* determinant) noexcept {\n";
    {
      std::string missing = "a.shape == nullptr || a.params == nullptr";
      if (spec.parameters.empty()) missing = "a.shape == nullptr";
      if (q.inputs & runtime::kInputShapeVelocity) missing += " || a.shape_velocity == nullptr";
      if (q.inputs & runtime::kInputShapeAcceleration) missing += " || a.shape_acceleration == nullptr";
      if (q.inputs & runtime::kInputTorque) missing += " || a.torque == nullptr";
      os << "  if (" << missing << ") return runtime::Status::kMissingInput;\n";
    }
    std::string args = "Eigen::Map<const K::Shape>(a.shape)";
    if (q.inputs & runtime::kInputTheta) args += ", a.theta";
    if (q.inputs & runtime::kInputShapeVelocity) args += ", Eigen::Map<const K::Shape>(a.shape_velocity)";
    if (q.inputs & runtime::kInputShapeAcceleration) args += ", Eigen::Map<const K::Shape>(a.shape_acceleration)";
    if (q.inputs & runtime::kInputTorque) args += ", Eigen::Map<const K::Shape>(a.torque)";
    args += ", ToParams(a.params)";
    const std::string map_type =
        q.cols == 1 ? "Eigen::Matrix<double, " + std::to_string(q.rows) + ", 1>"
                    : "Eigen::Matrix<double, " + std::to_string(q.rows) + ", " + std::to_string(q.cols) +
                          (q.rows > 1 ? ", Eigen::RowMajor>" : ">");
    if (IsScalar(q)) {
      if (q.divides()) {
        os << "  return K::" << q.function << "(" << args << ", out[0], determinant, a.tolerance);\n";
      } else {
        os << "  static_cast<void>(determinant);\n  out[0] = K::" << q.function << "(" << args << ");\n"
           << "  return runtime::Status::kOk;\n";
      }
    } else {
      os << "  K::" << TypeName(q) << " m;\n";
      if (q.divides()) {
        os << "  const runtime::Status status = K::" << q.function << "(" << args
           << ", m, determinant, a.tolerance);\n";
      } else {
        os << "  static_cast<void>(determinant);\n  K::" << q.function << "(" << args << ", m);\n";
      }
      os << "  Eigen::Map<" << map_type << "> dst(out);\n  dst = m;\n"
         << "  return " << (q.divides() ? "status" : "runtime::Status::kOk") << ";\n";
    }
    os << "}\n";
  }

  // Parameter checks: domains, then link lengths > 0, masses and inertias >= 0.
  os << "\nconst char* CheckParams(const double* v) noexcept {\n";
  for (std::size_t k = 0; k < spec.parameters.size(); ++k) {
    const Parameter& p = spec.parameters[k];
    os << "  if (!std::isfinite(v[" << k << "])) return " << CppString("parameter '" + p.name + "' must be finite") << ";\n";
    if (p.domain == ParamDomain::kPositive) {
      os << "  if (!(v[" << k << "] > 0)) return " << CppString("parameter '" + p.name + "' must be > 0") << ";\n";
    } else if (p.domain == ParamDomain::kNonnegative) {
      os << "  if (!(v[" << k << "] >= 0)) return " << CppString("parameter '" + p.name + "' must be >= 0") << ";\n";
    }
  }
  // Geometric checks on parameter expressions (constants were validated by the generator).
  std::vector<ir::Expr> roots;
  std::vector<std::string> messages, relations;
  std::set<std::pair<ir::Expr, std::string>> seen;
  auto check = [&](const GiNaC::ex& e, const std::string& relation, const std::string& message) {
    const ir::Expr x = ctx.ParamExprToIR(e);
    if (g.IsConst(x) || !seen.insert({x, relation}).second) return;
    roots.push_back(x);
    relations.push_back(relation);
    messages.push_back(message);
  };
  for (const Link& l : spec.links) {
    check(l.length.value, " > 0", "link '" + l.name + "': length must be > 0");
    check(l.mass.value, " >= 0", "link '" + l.name + "': mass must be >= 0");
    check(l.inertia.value, " >= 0", "link '" + l.name + "': inertia must be >= 0");
  }
  const StraightLine checks = EmitStraightLine(
      g, roots, [&ctx](int v) { return "p." + ctx.vars()[static_cast<std::size_t>(v)].name; }, {}, "c");
  bool uses_scalar = false;
  for (const std::string& t : checks.lines) uses_scalar = uses_scalar || t.find("Scalar") != std::string::npos;
  for (const std::string& t : checks.roots) uses_scalar = uses_scalar || t.find("Scalar") != std::string::npos;
  if (uses_scalar) os << "  using Scalar = double;\n";
  if (!roots.empty()) os << "  const Params<double> p = ToParams(v);\n";
  for (const std::string& l : checks.lines) os << "  " << l << "\n";
  for (std::size_t i = 0; i < roots.size(); ++i) {
    os << "  if (!(" << checks.roots[i] << relations[i] << ")) return " << CppString(messages[i]) << ";\n";
  }
  os << "  return nullptr;\n}\n\n";

  os << "constexpr const char* kShapeNames[] = {";
  for (std::size_t j = 0; j < spec.joints.size(); ++j) os << (j ? ", " : "") << CppString(spec.joints[j].name);
  os << "};\n\n";
  if (!spec.parameters.empty()) {
    os << "constexpr runtime::ParameterInfo kParameters[] = {\n";
    for (const Parameter& p : spec.parameters) {
      os << "    {" << CppString(p.name) << ", " << CppString(p.unit) << ", " << CppString(p.description)
         << ", " << Double(p.default_value) << ", " << DomainName(p.domain) << "},\n";
    }
    os << "};\n\n";
  }
  os << "constexpr const char* kSpecText = " << CppString(spec.source_text) << ";\n\n";
  os << "constexpr const char* kSingularSet[] = {";
  for (std::size_t i = 0; i < m.singular_set.size(); ++i) {
    os << (i ? ", " : "") << CppString(m.singular_set[i].text);
  }
  if (m.singular_set.empty()) os << "nullptr";
  os << "};\n\n";
  os << "constexpr runtime::QuantityInfo kQuantities[] = {\n";
  for (const Quantity& q : m.quantities) {
    std::string flags;
    if (q.inputs & runtime::kInputTheta) flags += " | runtime::kInputTheta";
    if (q.inputs & runtime::kInputShapeVelocity) flags += " | runtime::kInputShapeVelocity";
    if (q.inputs & runtime::kInputShapeAcceleration) flags += " | runtime::kInputShapeAcceleration";
    if (q.inputs & runtime::kInputTorque) flags += " | runtime::kInputTorque";
    flags = flags.empty() ? "0u" : flags.substr(3);
    os << "    {" << CppString(q.name) << ", " << CppString(q.description) << ", " << q.rows << ", "
       << q.cols << ", " << flags << ", " << (q.divides() ? "true" : "false") << ", &Eval"
       << (q.has_kernel() ? q.function : Camel(q.name)) << "},\n";
  }
  os << "};\n\n}  // namespace\n\n"
     << "const runtime::ModelInfo& Info() noexcept {\n"
     << "  static constexpr runtime::ModelInfo kInfo{" << CppString(spec.name) << ", "
     << CppString(spec.description) << ", " << spec.shape_dim() << ", kShapeNames, "
     << (spec.parameters.empty() ? "{}" : "kParameters") << ", kQuantities, &CheckParams, "
     << (m.singular_set.empty() ? "{}" : "kSingularSet") << ", kSpecText};\n"
     << "  return kInfo;\n}\n\n"
     << "}  // namespace locogen::models::" << spec.name << "\n";
  return os.str();
}

}  // namespace

std::vector<GeneratedFile> EmitCpp(DerivedModel& m, const EmitOptions& o) {
  std::vector<KernelBody> bodies;
  for (const Quantity& q : m.quantities) bodies.push_back(q.has_kernel() ? EmitKernel(m, q) : KernelBody{});
  const std::string base = m.spec->name + "_kernels";
  return {{base + ".h", EmitHeader(m, o, bodies)},
          {base + "-inl.h", EmitInl(m, o, bodies)},
          {base + ".cpp", EmitSource(m, o)}};
}

}  // namespace locogen::gen
