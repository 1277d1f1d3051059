// The zero set of a constraint-determinant factor at the default parameters (zero_set.h).
#include "zero_set.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <numbers>

#include "locogen/runtime/minimize.h"

namespace locogen::gen {
namespace {

using ir::Expr;
using ir::Op;

constexpr std::size_t kMaxSamples = 65536;
constexpr int kMaxRoots = 16;
constexpr int kCandidates = 8;         // local minima of |f| refined
constexpr double kTouchesZero = 1e-9;  // a refined |f| below this fraction of max |f| is a zero

// The factor as a straight-line program over doubles.
class Tape {
 public:
  Tape(const ir::Graph& g, Expr root) {
    std::map<Expr, int> slot;
    const std::function<int(Expr)> visit = [&](Expr e) -> int {
      if (auto it = slot.find(e); it != slot.end()) return it->second;
      const ir::Node& n = g.node(e);
      Step s{n.op, n.var, n.value.to_double(), {}};
      for (Expr a : n.args) s.args.push_back(visit(a));
      steps_.push_back(std::move(s));
      return slot[e] = static_cast<int>(steps_.size()) - 1;
    };
    visit(root);
    values_.resize(steps_.size());
  }

  // NaN for an operation it does not evaluate.
  double operator()(const std::vector<double>& vars) {
    for (std::size_t i = 0; i < steps_.size(); ++i) {
      const Step& s = steps_[i];
      const auto arg = [&](std::size_t k) { return values_[static_cast<std::size_t>(s.args[k])]; };
      double v = 0;
      switch (s.op) {
        case Op::kConst: v = s.value; break;
        case Op::kPi: v = std::numbers::pi; break;
        case Op::kVar: v = vars[static_cast<std::size_t>(s.var)]; break;
        case Op::kSin: v = std::sin(arg(0)); break;
        case Op::kCos: v = std::cos(arg(0)); break;
        case Op::kTan: v = std::tan(arg(0)); break;
        case Op::kExp: v = std::exp(arg(0)); break;
        case Op::kLog: v = std::log(arg(0)); break;
        case Op::kAbs: v = std::abs(arg(0)); break;
        case Op::kSign: v = arg(0) > 0 ? 1 : (arg(0) < 0 ? -1 : 0); break;
        case Op::kPow: v = std::pow(arg(0), s.value); break;
        case Op::kMul:
          v = 1;
          for (std::size_t k = 0; k < s.args.size(); ++k) v *= arg(k);
          break;
        case Op::kAdd:
          for (std::size_t k = 0; k < s.args.size(); ++k) v += arg(k);
          break;
        default: return std::nan("");
      }
      values_[i] = v;
    }
    return values_.back();
  }

 private:
  struct Step {
    Op op;
    int var;
    double value;
    std::vector<int> args;
  };
  std::vector<Step> steps_;
  std::vector<double> values_;
};

std::string Num(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", std::abs(x) < 5e-15 ? 0.0 : x);
  return buf;
}

}  // namespace

ZeroSet SampleZeroSet(const Context& ctx, const ir::Graph& g, Expr factor) {
  ZeroSet z;
  for (int v : g.Variables(factor)) {
    const VarInfo& info = ctx.vars()[static_cast<std::size_t>(v)];
    if (info.kind == VarKind::kShape) {
      z.shape.push_back(info.index);
    } else if (info.kind != VarKind::kParam) {
      return z;  // depends on more than the configuration
    }
  }
  Tape tape(g, factor);
  std::vector<double> vars(ctx.vars().size(), 0.0);
  for (std::size_t v = 0; v < vars.size(); ++v) {
    const VarInfo& info = ctx.vars()[v];
    if (info.kind == VarKind::kParam)
      vars[v] = ctx.spec().parameters[static_cast<std::size_t>(info.index)].default_value;
  }
  const std::size_t d = z.shape.size();
  const auto f = [&](const std::vector<double>& x) {
    for (std::size_t j = 0; j < d; ++j) vars[static_cast<std::size_t>(ctx.ShapeVar(z.shape[j]))] = x[j];
    return tape(vars);
  };
  const double pi = std::numbers::pi;
  int n = d <= 1 ? 4096 : static_cast<int>(std::floor(std::pow(double(kMaxSamples), 1.0 / double(d)) + 1e-9));
  n = std::max(n, 4);
  std::size_t total = 1;
  for (std::size_t j = 0; j < d; ++j) total *= static_cast<std::size_t>(n);
  z.per_dim = d ? n : 0;
  z.samples = total;
  const auto point = [&](std::size_t idx) {
    std::vector<double> x(d);
    for (std::size_t j = 0; j < d; ++j) {
      x[j] = -pi + 2 * pi * double(idx % static_cast<std::size_t>(n)) / n;
      idx /= static_cast<std::size_t>(n);
    }
    return x;
  };
  std::vector<double> values(total);
  for (std::size_t i = 0; i < total; ++i) {
    values[i] = f(point(i));
    if (!std::isfinite(values[i])) return z;
    z.max_abs = std::max(z.max_abs, std::abs(values[i]));
  }
  z.evaluated = true;
  z.min_abs = z.max_abs;
  if (z.max_abs == 0) {  // zero at every sample: identically zero at the defaults
    z.vanishes = true;
    z.min_abs = 0;
    z.at_zero = z.at_min = point(0);
    return z;
  }
  const auto neighbour = [&](std::size_t idx, std::size_t j, int step) {
    std::size_t stride = 1;
    for (std::size_t k = 0; k < j; ++k) stride *= static_cast<std::size_t>(n);
    const std::size_t coord = (idx / stride) % static_cast<std::size_t>(n);
    const std::size_t next = (coord + static_cast<std::size_t>(n + step)) % static_cast<std::size_t>(n);
    return idx - coord * stride + next * stride;
  };
  const auto add_root = [&](double r) {
    for (double x : z.roots) {
      if (std::abs(x - r) < 1e-7) return;
    }
    if (static_cast<int>(z.roots.size()) >= kMaxRoots) {
      z.roots_truncated = true;
      return;
    }
    z.roots.push_back(r);
  };
  // Sign changes between neighbours along each axis, bisected along the edge. A value within
  // rounding of zero (|f| <= 1e-9 of the largest) has no sign: the pair across it counts instead,
  // and the local minima below find the zero itself.
  const double tol = kTouchesZero * z.max_abs;
  const auto clear = [&](double v) { return std::abs(v) > tol; };
  for (std::size_t i = 0; i < total; ++i) {
    for (std::size_t j = 0; j < d; ++j) {
      if (!clear(values[i])) continue;
      std::size_t k = neighbour(i, j, 1);
      int cells = 1;
      if (!clear(values[k])) {
        k = neighbour(k, j, 1);
        cells = 2;
      }
      const double a = values[i], b = values[k];
      if (!clear(b) || !(a * b < 0)) continue;
      std::vector<double> x = point(i);
      double lo = x[j], hi = lo + cells * 2 * pi / n;
      for (int it = 0; it < 60; ++it) {
        const double mid = (lo + hi) / 2;
        x[j] = mid;
        ((f(x) < 0) == (a < 0) ? lo : hi) = mid;
      }
      x[j] = std::remainder((lo + hi) / 2, 2 * pi);
      z.changes_sign = true;
      if (!z.vanishes) z.at_zero = x;
      z.vanishes = true;
      z.min_abs = 0;
      z.at_min = x;
      if (d == 1) add_root(x[0]);
    }
  }
  // Local minima of |f| on the grid, refined by coordinate-wise golden sections: zeros of even
  // order (a double root does not change sign), and the smallest |f| where there is no zero.
  std::vector<std::pair<double, std::size_t>> minima;
  for (std::size_t i = 0; i < total; ++i) {
    bool local = true;
    for (std::size_t j = 0; j < d && local; ++j) {
      local = std::abs(values[i]) <= std::abs(values[neighbour(i, j, 1)]) &&
              std::abs(values[i]) <= std::abs(values[neighbour(i, j, -1)]);
    }
    if (local) minima.push_back({std::abs(values[i]), i});
  }
  std::sort(minima.begin(), minima.end());
  if (minima.size() > static_cast<std::size_t>(kCandidates)) minima.resize(kCandidates);
  for (const auto& [value, idx] : minima) {
    std::vector<double> x = point(idx);
    double h = 2 * pi / n;
    for (int round = 0; round < (d == 1 ? 1 : 30); ++round, h /= 2) {
      for (std::size_t j = 0; j < d; ++j) {
        const double c = x[j];
        x[j] = runtime::GoldenSectionMinimum(
            [&](double t) {
              std::vector<double> y = x;
              y[j] = t;
              return std::abs(f(y));
            },
            c - h, c + h, d == 1 ? 80 : 40);
      }
    }
    for (double& xj : x) xj = std::remainder(xj, 2 * pi);
    const double m = std::abs(f(x));
    if (m <= tol) {
      if (!z.vanishes) z.at_zero = x;
      z.vanishes = true;
      if (d == 1) add_root(x[0]);
      bool fresh = d > 1;
      for (const std::vector<double>& q : z.points) {
        double dist = 0;
        for (std::size_t j = 0; j < d; ++j) dist = std::max(dist, std::abs(std::remainder(q[j] - x[j], 2 * pi)));
        fresh = fresh && dist > 1e-6;
      }
      if (fresh) z.points.push_back(x);
      // Does it change sign next to this zero? Clear values a quarter cell away, along each axis
      // and off the diagonals of each pair of axes (where lines of zeros through x may run).
      const double r = 0.5 * pi / n;
      std::vector<std::vector<double>> ring;
      for (std::size_t j = 0; j < d; ++j) {
        for (double sgn : {-1.0, 1.0}) {
          ring.push_back(x);
          ring.back()[j] += sgn * r;
        }
        for (std::size_t k = j + 1; k < d; ++k) {
          for (int q = 0; q < 8; ++q) {
            const double a = (q + 0.5) * pi / 4;
            ring.push_back(x);
            ring.back()[j] += r * std::cos(a);
            ring.back()[k] += r * std::sin(a);
          }
        }
      }
      bool pos = false, neg = false;
      for (const std::vector<double>& y : ring) {
        const double v = f(y);
        pos = pos || v > tol;
        neg = neg || v < -tol;
      }
      z.changes_sign = z.changes_sign || (pos && neg);
    }
    if (m < z.min_abs || (z.at_min.empty() && !z.vanishes)) {
      z.min_abs = m;
      z.at_min = x;
    }
  }
  std::sort(z.roots.begin(), z.roots.end());
  return z;
}

std::string DescribeZeroSet(const Context& ctx, const ZeroSet& z, bool tex) {
  if (!z.evaluated) return "";
  const auto name = [&](int j) {
    const VarInfo& v = ctx.vars()[static_cast<std::size_t>(ctx.ShapeVar(j))];
    return tex ? v.latex : v.name;
  };
  const auto math = [&](const std::string& s) { return tex ? "$" + s + "$" : s; };
  const auto at = [&](const std::vector<double>& x) {
    std::string s;
    for (std::size_t j = 0; j < x.size(); ++j) s += (j ? ", " : "") + math(name(z.shape[j]) + " = " + Num(x[j]));
    return s;
  };
  const std::string abs_f = tex ? "$|f|$" : "|f|";
  if (z.shape.empty()) {
    return z.vanishes ? "at the default parameters it vanishes identically"
                      : "at the default parameters it has no zero (it does not depend on the shape; " + abs_f + " = " +
                            math(Num(z.max_abs)) + ")";
  }
  const std::string grid =
      z.shape.size() == 1
          ? std::to_string(z.samples) + " samples"
          : math(std::to_string(z.per_dim) + "^" + std::to_string(z.shape.size())) + " samples of the shape torus";
  if (!z.vanishes) {
    return "at the default parameters it has no zero (the smallest " + abs_f + " is " + math(Num(z.min_abs)) + ", at " +
           at(z.at_min) + "; the largest " + math(Num(z.max_abs)) + "; " + grid + ", refined)";
  }
  if (z.max_abs == 0) return "at the default parameters it vanishes identically";
  if (z.shape.size() == 1) {
    std::string s = "at the default parameters it vanishes at " + math(name(z.shape[0])) + " = ";
    for (std::size_t i = 0; i < z.roots.size(); ++i) s += (i ? ", " : "") + math(Num(z.roots[i]));
    if (z.roots_truncated) s += ", ...";
    return s + (tex ? " $\\pmod{2\\pi}$" : " (mod 2 pi)");
  }
  if (z.changes_sign) {
    return "at the default parameters it vanishes on curves of the shape torus (it changes sign), e.g. at " +
           at(z.at_zero);
  }
  std::string s = "at the default parameters it vanishes without changing sign, at ";
  for (std::size_t i = 0; i < z.points.size(); ++i) s += (i ? "; " : "") + at(z.points[i]);
  return s + " (the zeros at the local minima of " + abs_f + ": " + grid + ", refined)";
}

}  // namespace locogen::gen
