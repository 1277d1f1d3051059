#include "kernel_body.h"

#include <cctype>

#include "line_emitter.h"
#include "locogen/runtime/model.h"

namespace locogen::gen {
namespace {

using ir::Expr;
using ir::Op;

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
    {runtime::kInputMomentum, "const Momentum& momentum", "momentum"},
};

std::string Indent(const std::vector<std::string>& lines, const std::string& pad) {
  std::string s;
  for (const std::string& l : lines) s += pad + l + "\n";
  return s;
}

}  // namespace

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

namespace {

std::string OutputRef(const Quantity& q, int i) {
  if (IsScalar(q)) return "out";
  const int r = i / q.cols, c = i % q.cols;
  if (q.cols == 1) return "out(" + std::to_string(r) + ")";
  if (q.rows == 1) return "out(" + std::to_string(c) + ")";
  return "out(" + std::to_string(r) + ", " + std::to_string(c) + ")";
}

std::string VarName(const Context& ctx, int v) {
  const VarInfo& info = ctx.vars()[static_cast<std::size_t>(v)];
  switch (info.kind) {
    case VarKind::kShape: return "r(" + std::to_string(info.index) + ")";
    case VarKind::kTheta: return "theta";
    case VarKind::kParam: return "p." + info.name;
    case VarKind::kShapeVelocity: return "rdot(" + std::to_string(info.index) + ")";
    case VarKind::kShapeAcceleration: return "rddot(" + std::to_string(info.index) + ")";
    case VarKind::kTorque: return "tau(" + std::to_string(info.index) + ")";
    case VarKind::kMomentum: return "momentum(" + std::to_string(info.index) + ")";
  }
  return "?";
}

}  // namespace

// Kernels that take shape velocities re-evaluate themselves in the next wider floating-point type
// (runtime::WiderScalar) where the normalised constraint determinant prod |f| / scale(f) over its
// configuration-dependent factors is below this: there the body velocity is O(|rdot| / det), the
// velocity terms are O(1/det^2) and cancel against the constraint forces, and the rounding error
// of the double form grows like 1/det. The same kernels also do so after their double evaluation
// where the result cancels: max_i |out_i| below kEntryCancellationBelow times the largest sum of
// the absolute values of an output's top-level terms. Determinants formed on the IR (cofactor
// expansions) do so where |det| is below kCancellationBelow times the product of their columns'
// 1-norms (docs/accuracy.md, "Wider evaluation").
const char* const kWiderBelow = "0.01";

namespace {

constexpr const char* kEntryCancellationBelow = "0.01";
constexpr const char* kCancellationBelow = "0.001";

// `using std::f;` for the functions besides abs, cos and sin that the kernel calls (so that their
// float overloads are found for float arguments).
std::string MathUsings(const ir::Graph& g, const std::vector<Expr>& roots) {
  bool sqrt = false, pow = false, exp = false, log = false, tan = false;
  for (Expr e : g.Reachable(roots)) {
    const ir::Node& n = g.node(e);
    if (n.op == Op::kPow && !n.value.is_integer()) {
      const bool square_root = n.value == GiNaC::numeric(1, 2) || n.value == GiNaC::numeric(-1, 2);
      sqrt = sqrt || square_root;
      pow = pow || !square_root;
    }
    exp = exp || n.op == Op::kExp;
    log = log || n.op == Op::kLog;
    tan = tan || n.op == Op::kTan;
  }
  std::string out;
  if (exp) out += "  using std::exp;\n";
  if (log) out += "  using std::log;\n";
  if (pow) out += "  using std::pow;\n";
  if (sqrt) out += "  using std::sqrt;\n";
  if (tan) out += "  using std::tan;\n";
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

}  // namespace

KernelBody EmitKernel(const DerivedModel& m, ir::Graph& g, const Quantity& q) {
  const Context& ctx = *m.ctx;
  const std::function<std::string(int)> var_name = [&ctx](int v) { return VarName(ctx, v); };
  const std::vector<Expr>& scales = q.guard_scales;
  const std::vector<Factor>& wider = q.wider;
  const std::vector<Expr>& wider_scales = q.wider_scales;
  std::vector<Expr> roots;
  for (const Factor& f : q.guard) roots.push_back(f.expr);
  roots.insert(roots.end(), scales.begin(), scales.end());
  for (const Factor& f : wider) roots.push_back(f.expr);
  roots.insert(roots.end(), wider_scales.begin(), wider_scales.end());
  const bool cancels = q.cancellation_bound >= 0 && q.divides() && IsScalar(q);
  if (cancels) roots.push_back(q.cancellation_bound);
  const std::vector<Expr>& entry_bounds = q.entry_bounds;
  roots.insert(roots.end(), entry_bounds.begin(), entry_bounds.end());
  if (q.divides()) roots.push_back(m.determinant_expr);
  roots.insert(roots.end(), q.entries.begin(), q.entries.end());

  std::set<VarKind> used;
  for (Expr r : roots) {
    for (int v : g.Variables(r)) used.insert(ctx.vars()[static_cast<std::size_t>(v)].kind);
  }
  std::string code = "  using std::abs;\n  using std::cos;\n  using std::sin;\n";
  code += MathUsings(g, roots);
  if (!used.count(VarKind::kShape)) code += "  static_cast<void>(r);\n";
  for (const InputDecl& in : kInputs) {
    const VarKind kind = in.flag == runtime::kInputTheta               ? VarKind::kTheta
                         : in.flag == runtime::kInputShapeVelocity     ? VarKind::kShapeVelocity
                         : in.flag == runtime::kInputShapeAcceleration ? VarKind::kShapeAcceleration
                         : in.flag == runtime::kInputTorque            ? VarKind::kTorque
                                                                       : VarKind::kMomentum;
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

}  // namespace locogen::gen
