// Gaits: shape trajectories r(t) with their first and second time derivatives, given as
// expressions in t (ExpressionGait, e.g. from --gait 'alpha1 = 0.5*sin(t); alpha2 = 0.5*cos(t)')
// or as truncated Fourier series (FourierGait, e.g. from a gait file). One period is
// t in [0, 2 pi); evaluation is noexcept and allocation-free.
#pragma once

#include <cstddef>
#include <numbers>
#include <string>
#include <string_view>
#include <vector>

#include "locogen/runtime/expression.h"

namespace locogen::runtime {

/// The period of a periodic gait.
inline constexpr double kGaitPeriod = 2 * std::numbers::pi;

/// A shape trajectory r(t), defined for all t (periodic gaits repeat with period 2*pi).
class Gait {
 public:
  virtual ~Gait() = default;

  /// Number of shape variables.
  virtual int shape_dim() const noexcept = 0;

  /// r, rdot, rddot at time t (each array shape_dim long; rdot/rddot may be null). Values are
  /// finite or NaN (where an expression is undefined); the caller checks finiteness.
  virtual void Evaluate(double t, double* r, double* rdot, double* rddot) const noexcept = 0;

  /// A one-line description for reports, e.g. the assignment text.
  virtual std::string Describe() const = 0;
};

/// What makes the gait unusable at t, for messages: "" if r(t) and rdot(t) are finite, else
/// "the gait is not finite at t = T (NAME)" when a value is undefined, or "the gait's derivative
/// is undefined at t = T (dNAME/dt; NAME is not differentiable there)" when the value is finite
/// but its time derivative is not (e.g. abs(sin(t)) at t = 0). `names` names the shape variables
/// (r1, r2, ... where it is shorter). Allocates.
std::string GaitUndefinedAt(const Gait& gait, double t, const std::vector<std::string>& names);

/// max_j |r_j(2 pi) - r_j(0)|: 0 (up to rounding) for a closed gait; NaN if r is undefined there.
/// Allocates (a buffer of shape_dim values).
double GaitClosureGap(const Gait& gait);

/// A gait given by one definition per shape variable: the variables' names, in shape order.
class PerVariableGait : public Gait {
 public:
  int shape_dim() const noexcept override { return static_cast<int>(names_.size()); }
  const std::vector<std::string>& names() const noexcept { return names_; }

 protected:
  /// Throws std::invalid_argument ("<kind>: <definitions> <what> for <n> names") unless there is
  /// one definition per name.
  PerVariableGait(std::vector<std::string> names, std::size_t definitions, const char* kind, const char* what);

 private:
  std::vector<std::string> names_;
};

/// r_j(t) = expression_j(t). The expressions are evaluated at t as given (no reduction modulo
/// 2 pi): 2 pi-periodic expressions give a periodic gait; see GaitClosureGap.
class ExpressionGait : public PerVariableGait {
 public:
  /// One expression per shape variable, in the order of `names` (the sizes must agree, else
  /// std::invalid_argument). Variable 0 of each expression is t; further variables are taken as 0.
  ExpressionGait(std::vector<Expression> per_variable, std::vector<std::string> names);

  /// Parses "alpha1 = EXPR; alpha2 = EXPR" (see ParseAssignments, variable `t`). Every shape
  /// variable must be assigned exactly once. Throws ExpressionError with offsets into `text`.
  static ExpressionGait Parse(std::string_view text, const std::vector<std::string>& shape_names);

  void Evaluate(double t, double* r, double* rdot, double* rddot) const noexcept override;
  /// "alpha1 = EXPR; alpha2 = EXPR" with the expression texts as given.
  std::string Describe() const override;

  const std::vector<Expression>& expressions() const noexcept { return expressions_; }

 private:
  std::vector<Expression> expressions_;
};

/// r_j(t) = a0_j + sum_{k=1..} (a_jk cos(k t) + b_jk sin(k t)), with a_jk = cos[k-1] and
/// b_jk = sin[k-1] of series j.
class FourierGait : public PerVariableGait {
 public:
  struct Series {
    double a0 = 0;
    std::vector<double> cos;  ///< cos[k-1]: coefficient of cos(k t)
    std::vector<double> sin;  ///< sin[k-1]: coefficient of sin(k t)
  };

  /// One series per shape variable, in the order of `names`. Throws std::invalid_argument if the
  /// sizes disagree or a coefficient is not finite. The two lists of a series may differ in
  /// length (missing coefficients are 0).
  FourierGait(std::vector<Series> series, std::vector<std::string> names);

  void Evaluate(double t, double* r, double* rdot, double* rddot) const noexcept override;
  /// The series in the expression language, e.g. "alpha1 = 0.6*sin(t); alpha2 = 0.6*cos(t)"
  /// (shortest round-trip decimals, zero terms omitted): ExpressionGait::Parse of it gives the
  /// same gait up to rounding.
  std::string Describe() const override;

  const std::vector<Series>& series() const noexcept { return series_; }

 private:
  std::vector<Series> series_;
};

}  // namespace locogen::runtime
