#include "locogen/runtime/gait.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

namespace locogen::runtime {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// Shortest decimal that reads back as v.
std::string FormatNumber(double v) {
  char buf[64];
  const auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, v);
  if (ec != std::errc()) return "nan";
  return std::string(buf, ptr);
}

}  // namespace

std::string GaitUndefinedAt(const Gait& gait, double t, const std::vector<std::string>& names) {
  const auto n = static_cast<std::size_t>(std::max(gait.shape_dim(), 0));
  std::vector<double> r(n), rdot(n);
  gait.Evaluate(t, r.data(), rdot.data(), nullptr);
  const auto name = [&names](std::size_t j) { return j < names.size() ? names[j] : "r" + std::to_string(j + 1); };
  for (std::size_t j = 0; j < n; ++j) {
    if (!std::isfinite(r[j])) return "the gait is not finite at t = " + FormatNumber(t) + " (" + name(j) + ")";
  }
  for (std::size_t j = 0; j < n; ++j) {
    if (!std::isfinite(rdot[j])) {
      return "the gait's derivative is undefined at t = " + FormatNumber(t) + " (d" + name(j) + "/dt; " + name(j) +
             " is not differentiable there)";
    }
  }
  return "";
}

double GaitClosureGap(const Gait& gait) {
  const auto n = static_cast<std::size_t>(std::max(gait.shape_dim(), 0));
  std::vector<double> start(n), end(n);
  gait.Evaluate(0, start.data(), nullptr, nullptr);
  gait.Evaluate(kGaitPeriod, end.data(), nullptr, nullptr);
  double gap = 0;
  for (std::size_t j = 0; j < n; ++j) {
    const double d = std::fabs(end[j] - start[j]);
    if (!std::isfinite(d)) return kNaN;
    gap = std::max(gap, d);
  }
  return gap;
}

PerVariableGait::PerVariableGait(std::vector<std::string> names, std::size_t definitions, const char* kind,
                                 const char* what)
    : names_(std::move(names)) {
  if (definitions != names_.size()) {
    throw std::invalid_argument(std::string(kind) + ": " + std::to_string(definitions) + " " + what + " for " +
                                std::to_string(names_.size()) + " names");
  }
}

// ---- ExpressionGait -----------------------------------------------------------------------------

ExpressionGait::ExpressionGait(std::vector<Expression> per_variable, std::vector<std::string> names)
    : PerVariableGait(std::move(names), per_variable.size(), "ExpressionGait", "expressions"),
      expressions_(std::move(per_variable)) {}

ExpressionGait ExpressionGait::Parse(std::string_view text, const std::vector<std::string>& shape_names) {
  return ExpressionGait(ParseAssignments(text, shape_names, {"t"}), shape_names);
}

void ExpressionGait::Evaluate(double t, double* r, double* rdot, double* rddot) const noexcept {
  const std::size_t n = expressions_.size();
  if (rdot == nullptr && rddot == nullptr) {
    for (std::size_t j = 0; j < n; ++j) {
      const Expression& e = expressions_[j];
      if (e.num_variables() <= 1) {
        r[j] = e.Eval(&t);
      } else {
        e.EvalWithDerivatives(t, &r[j], nullptr, nullptr);  // other variables are 0
      }
    }
    return;
  }
  for (std::size_t j = 0; j < n; ++j) {
    expressions_[j].EvalWithDerivatives(t, &r[j], rdot != nullptr ? &rdot[j] : nullptr,
                                        rddot != nullptr ? &rddot[j] : nullptr);
  }
}

std::string ExpressionGait::Describe() const {
  std::string out;
  for (std::size_t j = 0; j < names().size(); ++j) {
    if (j > 0) out += "; ";
    out += names()[j] + " = " + expressions_[j].text();
  }
  return out;
}

// ---- FourierGait --------------------------------------------------------------------------------

FourierGait::FourierGait(std::vector<Series> series, std::vector<std::string> names)
    : PerVariableGait(std::move(names), series.size(), "FourierGait", "series"), series_(std::move(series)) {
  for (std::size_t j = 0; j < series_.size(); ++j) {
    const Series& s = series_[j];
    const auto finite = [](double v) { return std::isfinite(v); };
    if (!std::isfinite(s.a0) || !std::all_of(s.cos.begin(), s.cos.end(), finite) ||
        !std::all_of(s.sin.begin(), s.sin.end(), finite)) {
      throw std::invalid_argument("FourierGait: a coefficient of '" + this->names()[j] + "' is not finite");
    }
  }
}

void FourierGait::Evaluate(double t, double* r, double* rdot, double* rddot) const noexcept {
  const double c1 = std::cos(t), s1 = std::sin(t);
  for (std::size_t j = 0; j < series_.size(); ++j) {
    const Series& s = series_[j];
    const std::size_t harmonics = std::max(s.cos.size(), s.sin.size());
    double v = s.a0, d = 0, dd = 0;
    double ck = c1, sk = s1;  // cos(k t), sin(k t) by the angle-addition recurrence
    for (std::size_t k = 1; k <= harmonics; ++k) {
      const double a = k <= s.cos.size() ? s.cos[k - 1] : 0.0;
      const double b = k <= s.sin.size() ? s.sin[k - 1] : 0.0;
      const auto kd = static_cast<double>(k);
      v += a * ck + b * sk;
      d += kd * (b * ck - a * sk);
      dd -= kd * kd * (a * ck + b * sk);
      const double next_c = ck * c1 - sk * s1;
      sk = sk * c1 + ck * s1;
      ck = next_c;
    }
    // Finite or NaN (the Gait contract), also if huge coefficients overflow.
    r[j] = std::isfinite(v) ? v : kNaN;
    if (rdot != nullptr) rdot[j] = std::isfinite(d) ? d : kNaN;
    if (rddot != nullptr) rddot[j] = std::isfinite(dd) ? dd : kNaN;
  }
}

std::string FourierGait::Describe() const {
  std::string out;
  for (std::size_t j = 0; j < series_.size(); ++j) {
    const Series& s = series_[j];
    if (j > 0) out += "; ";
    out += names()[j] + " =";
    bool first = true;
    auto term = [&](double coefficient, const std::string& factor) {
      if (coefficient == 0) return;
      const bool negative = coefficient < 0;
      const std::string magnitude = FormatNumber(std::fabs(coefficient));
      if (first) {
        out += negative ? " -" : " ";
      } else {
        out += negative ? " - " : " + ";
      }
      out += factor.empty() ? magnitude : magnitude + "*" + factor;
      first = false;
    };
    term(s.a0, "");
    const std::size_t harmonics = std::max(s.cos.size(), s.sin.size());
    for (std::size_t k = 1; k <= harmonics; ++k) {
      const std::string arg = k == 1 ? "t" : std::to_string(k) + "*t";
      if (k <= s.cos.size()) term(s.cos[k - 1], "cos(" + arg + ")");
      if (k <= s.sin.size()) term(s.sin[k - 1], "sin(" + arg + ")");
    }
    if (first) out += " 0";
  }
  return out;
}

}  // namespace locogen::runtime
