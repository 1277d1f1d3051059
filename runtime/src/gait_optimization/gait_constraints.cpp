// Gait design: the path constraints (gait_optimization.h, GaitConstraints). Each constraint is the
// extremum of a function of t over one interval of a uniform partition of the period.
//
// Shape bounds: r_i is a trigonometric polynomial of order N (at most 2N extrema a period, against
// 16 (N + 1) intervals): the larger end value of sign * r_i, or the interior maximum where its time
// derivative turns from positive to negative between the ends, located by safeguarded secant steps.
//
// The normalised determinant f is only piecewise smooth: a factor with several terms is
// |sum| / sum |terms|, identically 1 where its terms share their sign (zero gradient there) and
// with kinks where one changes sign. Its derivative at the interval's ends says nothing about a dip
// between two flat stretches, so every interval is sampled at kDetSubsamples + 1 points, segments
// between samples where f is steep or the signed constraint determinant det changes fast are
// bisected (up to kMaxRefinements times), and the interval's minimum is the smallest of: the
// samples; every local minimum between two samples where the time derivative turns from negative
// to non-negative; and every zero of det between two samples of opposite sign (a crossing of the
// singular set, however narrow: f = 0 there). Each constraint is continuous in the coefficients
// wherever the sampling resolves the dips, with the gradient of f at the minimum (Danskin).
#include <algorithm>
#include <cmath>
#include <limits>

#include "gait_optimization_internal.h"

namespace locogen::runtime {
namespace {

// Intervals of the partitions, per GaitProblem::order N.
int BoundIntervals(int order) { return 16 * (order + 1); }
int DetIntervals(int order) { return 48 * (order + 1); }

// Samples of the normalised determinant per interval of the partition (kDetSubsamples + 1 with the
// ends; the ends are shared with the neighbours).
constexpr int kDetSubsamples = 8;
// Bisections of a sample segment where f is steep or det changes fast (IntervalMin): down to
// 1 / 2^10 of the sample spacing.
constexpr int kMaxRefinements = 10;

// Where h turns from negative to non-negative in [a, b], given h(a) = ha < 0 <= h(b) = hb:
// Illinois steps (regula falsi that halves the weight of an end kept twice), bisection where a
// step would leave the bracket; stops at a zero, a bracket of 1e-14 or 100 steps.
template <typename Function>
double Transition(const Function& h, double a, double b, double ha, double hb) {
  int side = 0;
  for (int it = 0; it < 100 && b - a > 1e-14; ++it) {
    double m = (a * hb - b * ha) / (hb - ha);
    if (!(m > a && m < b)) m = 0.5 * (a + b);
    const double hm = h(m);
    if (hm == 0) return m;
    if (hm > 0) {
      b = m;
      hb = hm;
      if (side == -1) ha *= 0.5;
      side = -1;
    } else {
      a = m;
      ha = hm;
      if (side == 1) hb *= 0.5;
      side = 1;
    }
  }
  return 0.5 * (a + b);
}

}  // namespace

struct GaitConstraints::Impl {
  Impl(const GaitDesignModel& m, const GaitProblem& p, double margin_in)
      : model(m),
        problem(p),
        margin(margin_in),
        s(m.shape_dim),
        n_series(2 * p.order + 1),
        n(GaitCoefficientCount(s, p.order)),
        nb(BoundIntervals(p.order)),
        nd(DetIntervals(p.order)) {
    phi.resize(static_cast<std::size_t>(n_series));
    dphi.resize(phi.size());
    r.resize(static_cast<std::size_t>(s));
    rdot.resize(r.size());
    grad.resize(r.size());
    samples.resize(kDetSubsamples + 1);
  }

  int size() const { return 2 * s * nb + nd; }

  // r and rdot at t (and the basis in phi, dphi).
  void Shape(double t) {
    detail::FourierBasis(t, problem.order, phi.data(), dphi.data(), nullptr);
    detail::ShapeAt(x, s, n_series, phi.data(), dphi.data(), r.data(), rdot.data());
  }

  // The normalised determinant along the path at one time.
  struct Sample {
    double t = 0;
    double f = 0;    // normalized-determinant
    double df = 0;   // its time derivative, grad f . rdot
    double det = 0;  // the signed constraint determinant (the kernel reports it)
  };

  // The sample at t; its gradient is left in `grad` and the basis at t in phi. False if the kernels
  // fail or a value is not finite.
  bool Det(double t, Sample* out) {
    Shape(t);
    out->t = t;
    if (detail::CallAt(model.normalized_determinant, r.data(), &out->f, &out->det) != Status::kOk ||
        detail::CallAt(model.normalized_determinant_gradient, r.data(), grad.data()) != Status::kOk) {
      return false;
    }
    out->df = 0;
    for (int i = 0; i < s; ++i) out->df += grad[static_cast<std::size_t>(i)] * rdot[static_cast<std::size_t>(i)];
    return std::isfinite(out->f) && std::isfinite(out->df) && std::isfinite(out->det);
  }

  // The smallest f found in the segment between samples u and w (u.t < w.t) into *t_min, *f_min:
  // the zero of det if its sign differs at the ends; else, where f is steep for the segment (it
  // would change by more than half its smaller end value) or det changes by more than half its
  // smaller end magnitude (two close zeros of det, as next to a point where every term of a
  // factor vanishes, cancel in the signs), the two halves, down to kMaxRefinements bisections;
  // else the local minimum where the slope turns from negative to non-negative. False if a value
  // is not finite.
  bool Segment(const Sample& u, const Sample& w, int depth, double* t_min, double* f_min) {
    bool finite = true;
    Sample probe;
    const auto consider = [&](double t) {
      if (!finite || !Det(t, &probe)) return false;
      if (probe.f < *f_min) {
        *f_min = probe.f;
        *t_min = t;
      }
      return true;
    };
    if ((u.det < 0 && w.det > 0) || (u.det > 0 && w.det < 0)) {
      const double sign = u.det < 0 ? 1.0 : -1.0;
      const auto h = [&](double t) {
        finite = Det(t, &probe) && finite;
        return finite ? sign * probe.det : 0.0;
      };
      const double t = Transition(h, u.t, w.t, sign * u.det, sign * w.det);
      return consider(t);
    }
    const double steep = (w.t - u.t) * std::max(std::abs(u.df), std::abs(w.df));
    const double det_change = std::abs(w.det - u.det);
    if (depth < kMaxRefinements &&
        (steep > 0.5 * std::min(u.f, w.f) || det_change > 0.5 * std::min(std::abs(u.det), std::abs(w.det)))) {
      Sample mid;
      if (!Det(0.5 * (u.t + w.t), &mid)) return false;
      if (mid.f < *f_min) {
        *f_min = mid.f;
        *t_min = mid.t;
      }
      return Segment(u, mid, depth + 1, t_min, f_min) && Segment(mid, w, depth + 1, t_min, f_min);
    }
    if (u.df < 0 && w.df >= 0) {
      const auto slope = [&](double t) {
        finite = Det(t, &probe) && finite;
        return finite ? probe.df : 0.0;
      };
      const double t = Transition(slope, u.t, w.t, u.df, w.df);
      return consider(t);
    }
    return true;
  }

  // The minimum of f over the interval sampled by `samples` (see the file comment), and, if `row`
  // is not null, its gradient with respect to x (n values). False if a value is not finite.
  bool IntervalMin(double* fmin, double* row) {
    double t_min = samples[0].t, f_min = samples[0].f;
    for (int k = 0; k < kDetSubsamples; ++k) {
      const Sample& u = samples[static_cast<std::size_t>(k)];
      const Sample& w = samples[static_cast<std::size_t>(k + 1)];
      if (w.f < f_min) {
        f_min = w.f;
        t_min = w.t;
      }
      if (!Segment(u, w, 0, &t_min, &f_min)) return false;
    }
    Sample at;
    if (!Det(t_min, &at)) return false;
    *fmin = at.f;
    if (row != nullptr) {
      for (int i = 0; i < s; ++i) {
        for (int m = 0; m < n_series; ++m) {
          row[i * n_series + m] = grad[static_cast<std::size_t>(i)] * phi[static_cast<std::size_t>(m)];
        }
      }
    }
    return true;
  }

  // Calls visit(j, fmin, row) for the minimum of f over each of `intervals` intervals (row: its
  // gradient, if `jacobian_rows` is not null, at jacobian_rows + j n). False if a value is not
  // finite.
  template <typename Visit>
  bool DetMinima(int intervals, double* jacobian_rows, const Visit& visit) {
    Sample first;
    if (!Det(0, &first)) return false;
    samples.back() = first;
    for (int j = 0; j < intervals; ++j) {
      samples.front() = samples.back();
      for (int k = 1; k <= kDetSubsamples; ++k) {
        const int q = j * kDetSubsamples + k;  // sample index over the period
        Sample& u = samples[static_cast<std::size_t>(k)];
        if (q == intervals * kDetSubsamples) {  // periodic: the period ends where it began
          u = first;
          u.t = kGaitPeriod;
        } else if (!Det(kGaitPeriod * q / (intervals * kDetSubsamples), &u)) {
          return false;
        }
      }
      double fmin = 0;
      double* row = jacobian_rows != nullptr ? jacobian_rows + static_cast<std::ptrdiff_t>(j) * n : nullptr;
      if (!IntervalMin(&fmin, row)) return false;
      visit(j, fmin, row);
    }
    return true;
  }

  // The extremum of r_i over [a, b] (max if sign = 1, min if -1) as sign * r_i, with the basis at
  // the extremum left in phi.
  double ShapeExtremum(int i, double a, double b, double sign) {
    const auto value = [&](double t) {
      Shape(t);
      return sign * r[static_cast<std::size_t>(i)];
    };
    const auto descent = [&](double t) {  // minus the slope: turns from negative to positive at a maximum
      Shape(t);
      return -sign * rdot[static_cast<std::size_t>(i)];
    };
    const double da = descent(a), db = descent(b);
    double t = value(a) >= value(b) ? a : b;
    if (da < 0 && db >= 0) t = Transition(descent, a, b, da, db);
    return value(t);
  }

  bool Evaluate(const double* coefficients, double* c, double* jac) {
    x = coefficients;
    // Bounds: sign * r_i - B <= 0 on every interval.
    for (int i = 0; i < s; ++i) {
      for (int j = 0; j < nb; ++j) {
        const double a = kGaitPeriod * j / nb, b = kGaitPeriod * (j + 1) / nb;
        for (int side = 0; side < 2; ++side) {
          const double sign = side == 0 ? 1.0 : -1.0;
          const int row = 2 * (i * nb + j) + side;
          c[row] = ShapeExtremum(i, a, b, sign) - problem.bound + margin;
          if (jac != nullptr) {
            double* g = jac + static_cast<std::ptrdiff_t>(row) * n;
            std::fill(g, g + n, 0.0);
            g += static_cast<std::ptrdiff_t>(i) * n_series;
            for (int m = 0; m < n_series; ++m) g[m] = sign * phi[static_cast<std::size_t>(m)];
          }
        }
      }
    }
    // The determinant: d_min - min f <= 0 on every interval.
    const int first = 2 * s * nb;
    double* rows = jac != nullptr ? jac + static_cast<std::ptrdiff_t>(first) * n : nullptr;
    const bool ok = DetMinima(nd, rows, [&](int j, double fmin, double* row) {
      c[first + j] = problem.min_det - fmin + margin;
      if (row != nullptr) {
        for (int m = 0; m < n; ++m) row[m] = -row[m];
      }
    });
    if (ok) return true;
    std::fill(c, c + size(), 1.0);
    if (jac != nullptr) std::fill(jac, jac + static_cast<std::ptrdiff_t>(size()) * n, 0.0);
    return false;
  }

  double MinDet(const double* coefficients, int intervals) {
    x = coefficients;
    double lowest = std::numeric_limits<double>::infinity();
    if (!DetMinima(intervals, nullptr, [&](int, double fmin, double*) { lowest = std::min(lowest, fmin); })) {
      return std::numeric_limits<double>::quiet_NaN();
    }
    return lowest;
  }

  double MaxAbs(const double* coefficients) {
    x = coefficients;
    double largest = 0;
    const int intervals = 4 * nb;
    for (int i = 0; i < s; ++i) {
      for (int j = 0; j < intervals; ++j) {
        const double a = kGaitPeriod * j / intervals, b = kGaitPeriod * (j + 1) / intervals;
        largest = std::max({largest, ShapeExtremum(i, a, b, 1.0), ShapeExtremum(i, a, b, -1.0)});
      }
    }
    return largest;
  }

  const GaitDesignModel model;  // a copy: callers may pass a temporary
  GaitProblem problem;
  double margin;
  int s, n_series, n, nb, nd;
  const double* x = nullptr;
  std::vector<double> phi, dphi, r, rdot, grad;
  std::vector<Sample> samples;  // one interval's, ends included
};

GaitConstraints::GaitConstraints(const GaitDesignModel& model, const GaitProblem& problem, double margin)
    : impl_(new Impl(model, problem, margin)) {}

GaitConstraints::~GaitConstraints() { delete impl_; }

int GaitConstraints::size() const noexcept { return impl_->size(); }
int GaitConstraints::bound_intervals() const noexcept { return impl_->nb; }
int GaitConstraints::det_intervals() const noexcept { return impl_->nd; }

bool GaitConstraints::Evaluate(const double* x, double* c, double* jacobian) { return impl_->Evaluate(x, c, jacobian); }

double GaitConstraints::MinNormalizedDeterminant(const double* x, int intervals) { return impl_->MinDet(x, intervals); }

double GaitConstraints::MaxAbsShape(const double* x) { return impl_->MaxAbs(x); }

}  // namespace locogen::runtime
