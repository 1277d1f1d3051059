// The expression language of expression.h, its evaluator: the postfix program the parser
// (expression.cpp) compiles runs once with doubles (Eval) or with second-order dual numbers
// (EvalWithDerivatives: value, first and second derivative in t).
#include <cmath>
#include <cstdint>
#include <limits>

#include "expression_ops.h"
#include "locogen/runtime/expression.h"

namespace locogen::runtime {

namespace {

using namespace expression_ops;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// ---- evaluation ---------------------------------------------------------------------------------

/// Second-order forward-mode dual number: value, first and second derivative.
struct Dual {
  double v, d, dd;  // no default initializers: the evaluation stack stays uninitialized
};

inline double Neg(double a) { return -a; }
inline double Add(double a, double b) { return a + b; }
inline double Sub(double a, double b) { return a - b; }
inline double Mul(double a, double b) { return a * b; }
inline double Div(double a, double b) { return a / b; }
inline double Pow(double a, double b) { return std::pow(a, b); }
inline double Sin(double a) { return std::sin(a); }
inline double Cos(double a) { return std::cos(a); }
inline double Tan(double a) { return std::tan(a); }
inline double Exp(double a) { return std::exp(a); }
inline double Sqrt(double a) { return std::sqrt(a); }
inline double Abs(double a) { return std::fabs(a); }

inline Dual Neg(const Dual& a) { return {-a.v, -a.d, -a.dd}; }
inline Dual Add(const Dual& a, const Dual& b) { return {a.v + b.v, a.d + b.d, a.dd + b.dd}; }
inline Dual Sub(const Dual& a, const Dual& b) { return {a.v - b.v, a.d - b.d, a.dd - b.dd}; }
inline Dual Mul(const Dual& a, const Dual& b) {
  return {a.v * b.v, a.d * b.v + a.v * b.d, a.dd * b.v + 2 * a.d * b.d + a.v * b.dd};
}
inline Dual Div(const Dual& a, const Dual& b) {
  // q = a / b  =>  a = q b,  a' = q' b + q b',  a'' = q'' b + 2 q' b' + q b''.
  const double q = a.v / b.v;
  const double qd = (a.d - q * b.d) / b.v;
  const double qdd = (a.dd - 2 * qd * b.d - q * b.dd) / b.v;
  return {q, qd, qdd};
}

/// f(u) given f, f' and f'' at u.v. A derivative term whose inner factor is exactly zero is zero
/// even if the outer derivative is infinite (sqrt(c) with a constant c = 0 has derivative 0).
inline Dual Chain(const Dual& u, double f, double f1, double f2) {
  const double d = u.d == 0 ? 0.0 : f1 * u.d;
  const double dd = (u.d == 0 ? 0.0 : f2 * u.d * u.d) + (u.dd == 0 ? 0.0 : f1 * u.dd);
  return {f, d, dd};
}

inline Dual Sin(const Dual& u) {
  const double s = std::sin(u.v), c = std::cos(u.v);
  return Chain(u, s, c, -s);
}
inline Dual Cos(const Dual& u) {
  const double s = std::sin(u.v), c = std::cos(u.v);
  return Chain(u, c, -s, -c);
}
inline Dual Tan(const Dual& u) {
  const double t = std::tan(u.v);
  const double sec2 = 1 + t * t;
  return Chain(u, t, sec2, 2 * t * sec2);
}
inline Dual Exp(const Dual& u) {
  const double e = std::exp(u.v);
  return Chain(u, e, e, e);
}
inline Dual Sqrt(const Dual& u) {
  const double r = std::sqrt(u.v);
  const double f1 = 0.5 / r;
  return Chain(u, r, f1, -0.5 * f1 / u.v);
}
inline Dual Abs(const Dual& u) {
  if (u.v > 0) return Chain(u, u.v, 1, 0);
  if (u.v < 0) return Chain(u, -u.v, -1, 0);
  if (u.v == 0 && u.d == 0) return {0, 0, std::fabs(u.dd)};  // |c t^2 / 2| near the zero
  return {std::fabs(u.v), kNaN, kNaN};                       // a kink, or NaN input
}
inline Dual Pow(const Dual& a, const Dual& b) {
  const double z = std::pow(a.v, b.v);
  if (b.d == 0 && b.dd == 0) {  // constant exponent n: (u^n)' = n u^(n-1)
    const double n = b.v;
    const double f1 = n == 0 ? 0.0 : n * std::pow(a.v, n - 1);
    const double f2 = (n == 0 || n == 1) ? 0.0 : n * (n - 1) * std::pow(a.v, n - 2);
    return Chain(a, z, f1, f2);
  }
  if (a.v > 0) {  // a^b = exp(b log a)
    const Dual w = Mul(b, Chain(a, std::log(a.v), 1 / a.v, -1 / (a.v * a.v)));
    return {z, z * w.d, z * (w.dd + w.d * w.d)};
  }
  if (a.v == 0 && a.d == 0 && a.dd == 0 && b.v > 0) return {0, 0, 0};  // 0^b, b > 0
  return {z, kNaN, kNaN};  // variable exponent of a non-positive base: not differentiable
}

template <typename T>
T MakeConst(double v) {
  if constexpr (std::is_same_v<T, double>) {
    return v;
  } else {
    return T{v, 0, 0};
  }
}

/// `op` of the operands `below` and `top` (the reversed ops take them the other way round).
template <typename T>
T Binary(Op op, const T& below, const T& top) noexcept {
  switch (op) {
    case kAdd: return Add(below, top);
    case kSub: return Sub(below, top);
    case kRSub: return Sub(top, below);
    case kMul: return Mul(below, top);
    case kDiv: return Div(below, top);
    case kRDiv: return Div(top, below);
    case kPow: return Pow(below, top);
    case kRPow: return Pow(top, below);
    default: return below;
  }
}

/// The function `op` of `u`.
template <typename T>
T Unary(Op op, const T& u) noexcept {
  switch (op) {
    case kNeg: return Neg(u);
    case kSin: return Sin(u);
    case kCos: return Cos(u);
    case kTan: return Tan(u);
    case kExp: return Exp(u);
    case kSqrt: return Sqrt(u);
    case kAbs: return Abs(u);
    default: return u;
  }
}

constexpr bool IsBinary(Op op) { return op >= kAdd && op <= kRPow; }

/// Runs the program; `var` maps a variable index to its value.
template <typename T, typename VarFn>
T Run(const std::vector<Expression::Instr>& code, VarFn var) noexcept {
  T st[Expression::kMaxStack];
  int sp = 0;
  for (const Expression::Instr& in : code) {
    const Op op = static_cast<Op>(in.op);
    if (op == kConst) {
      st[sp++] = MakeConst<T>(in.value);
    } else if (op == kVar) {
      st[sp++] = var(in.index);
    } else if (IsBinary(op)) {
      --sp;
      st[sp - 1] = Binary(op, st[sp - 1], st[sp]);
    } else {
      st[sp - 1] = Unary(op, st[sp - 1]);
    }
  }
  return st[0];
}

inline double Finite(double v) { return std::isfinite(v) ? v : kNaN; }

}  // namespace

double Expression::Eval(const double* vars) const noexcept {
  return Finite(Run<double>(code_, [vars](std::int32_t i) { return vars[i]; }));
}

void Expression::EvalWithDerivatives(double t, double* value, double* d1, double* d2) const noexcept {
  const Dual r = Run<Dual>(code_, [t](std::int32_t i) { return i == 0 ? Dual{t, 1, 0} : Dual{0, 0, 0}; });
  const bool ok = std::isfinite(r.v);  // no derivatives of an undefined value
  if (value != nullptr) *value = ok ? r.v : kNaN;
  if (d1 != nullptr) *d1 = ok ? Finite(r.d) : kNaN;
  if (d2 != nullptr) *d2 = ok ? Finite(r.dd) : kNaN;
}

}  // namespace locogen::runtime
