// Forward-mode automatic differentiation: a nestable dual number.
//
// Dual<T> represents v + d * eps with eps^2 = 0, where T is either double or another Dual (so
// Dual<Dual<double>> carries second derivatives, and so on). A function evaluated on a Dual
// whose tangent part is a direction w returns f(x) in `v` and the exact directional derivative
// Df(x) w in `d`.
//
// Conventions:
// - All arithmetic operators are hidden friends (non-template functions found by ADL), so plain
//   numbers and lower-level duals convert implicitly to Dual<T> in mixed expressions.
// - Comparisons compare primal values only (Eigen needs them internally). Code that branches
//   (pivoting) does so on the primal value, e.g. Value(x), so that on duals it computes the exact
//   derivative of the function actually evaluated.
// - An Eigen::NumTraits specialisation is provided so Eigen matrices of duals can be used for
//   storage and basic arithmetic; linear solves on duals must use an explicit algorithm (see
//   reference-inl.h), not Eigen decompositions.
#ifndef LOCOGEN_TESTS_REFERENCE_DUAL_H_
#define LOCOGEN_TESTS_REFERENCE_DUAL_H_

#include <Eigen/Core>
#include <cmath>
#include <ostream>
#include <type_traits>

namespace locogen::reference {

template <typename T>
class Dual {
 public:
  using Base = T;  // the scalar one nesting level down

  Dual() : v(0), d(0) {}
  // Implicit: a constant (zero tangent).
  Dual(const T& value) : v(value), d(0) {}  // NOLINT(google-explicit-constructor)
  template <typename S>
  requires(std::is_arithmetic_v<S> && !std::is_same_v<S, T>) Dual(S value)
      : v(value), d(0) {}  // NOLINT(google-explicit-constructor)
  Dual(const T& value, const T& tangent) : v(value), d(tangent) {}

  T v;  // primal value
  T d;  // tangent (directional derivative)

  Dual& operator+=(const Dual& o) {
    v += o.v;
    d += o.d;
    return *this;
  }
  Dual& operator-=(const Dual& o) {
    v -= o.v;
    d -= o.d;
    return *this;
  }
  Dual& operator*=(const Dual& o) {
    d = d * o.v + v * o.d;
    v *= o.v;
    return *this;
  }
  Dual& operator/=(const Dual& o) {
    *this = *this / o;
    return *this;
  }

  friend Dual operator+(const Dual& a) { return a; }
  friend Dual operator-(const Dual& a) { return Dual(-a.v, -a.d); }
  friend Dual operator+(const Dual& a, const Dual& b) { return Dual(a.v + b.v, a.d + b.d); }
  friend Dual operator-(const Dual& a, const Dual& b) { return Dual(a.v - b.v, a.d - b.d); }
  friend Dual operator*(const Dual& a, const Dual& b) {
    return Dual(a.v * b.v, a.d * b.v + a.v * b.d);
  }
  friend Dual operator/(const Dual& a, const Dual& b) {
    const T q = a.v / b.v;
    return Dual(q, (a.d - q * b.d) / b.v);
  }

  friend bool operator==(const Dual& a, const Dual& b) { return a.v == b.v; }
  friend bool operator!=(const Dual& a, const Dual& b) { return a.v != b.v; }
  friend bool operator<(const Dual& a, const Dual& b) { return a.v < b.v; }
  friend bool operator>(const Dual& a, const Dual& b) { return a.v > b.v; }
  friend bool operator<=(const Dual& a, const Dual& b) { return a.v <= b.v; }
  friend bool operator>=(const Dual& a, const Dual& b) { return a.v >= b.v; }

  friend Dual sin(const Dual& a) {
    using std::cos;
    using std::sin;
    return Dual(sin(a.v), a.d * cos(a.v));
  }
  friend Dual cos(const Dual& a) {
    using std::cos;
    using std::sin;
    return Dual(cos(a.v), -(a.d * sin(a.v)));
  }
  friend Dual sqrt(const Dual& a) {
    using std::sqrt;
    const T s = sqrt(a.v);
    return Dual(s, a.d / (s + s));
  }
  friend Dual exp(const Dual& a) {
    using std::exp;
    const T e = exp(a.v);
    return Dual(e, a.d * e);
  }
  friend Dual log(const Dual& a) {
    using std::log;
    return Dual(log(a.v), a.d / a.v);
  }

  friend std::ostream& operator<<(std::ostream& os, const Dual& a) {
    return os << "(" << a.v << " + " << a.d << " eps)";
  }
};

// The primal double value at the bottom of any nesting.
inline double Value(double x) { return x; }
template <typename T>
double Value(const Dual<T>& x) {
  return Value(x.v);
}

// The scalar type of a matrix/vector expression.
template <typename M>
using ScalarOf = typename std::decay_t<M>::Scalar;

}  // namespace locogen::reference

namespace Eigen {

template <typename T>
struct NumTraits<locogen::reference::Dual<T>> : GenericNumTraits<locogen::reference::Dual<T>> {
  using Real = locogen::reference::Dual<T>;
  using NonInteger = Real;
  using Nested = Real;
  using Literal = Real;
  enum {
    IsComplex = 0,
    IsInteger = 0,
    IsSigned = 1,
    RequireInitialization = 1,
    ReadCost = 2 * NumTraits<T>::ReadCost,
    AddCost = 2 * NumTraits<T>::AddCost,
    MulCost = 3 * NumTraits<T>::MulCost + NumTraits<T>::AddCost
  };
  static inline Real epsilon() { return Real(NumTraits<T>::epsilon()); }
  static inline Real dummy_precision() { return Real(NumTraits<T>::dummy_precision()); }
  static inline int digits10() { return NumTraits<T>::digits10(); }
};

// Mixed Dual<T> (op) double expressions in Eigen.
template <typename T, typename BinaryOp>
struct ScalarBinaryOpTraits<locogen::reference::Dual<T>, double, BinaryOp> {
  using ReturnType = locogen::reference::Dual<T>;
};
template <typename T, typename BinaryOp>
struct ScalarBinaryOpTraits<double, locogen::reference::Dual<T>, BinaryOp> {
  using ReturnType = locogen::reference::Dual<T>;
};

}  // namespace Eigen

#endif  // LOCOGEN_TESTS_REFERENCE_DUAL_H_
