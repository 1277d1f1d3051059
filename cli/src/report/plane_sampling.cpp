#include "report/plane_sampling.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace locogen::cli::report {
namespace {

/// Gait samples per period for the gait plots and overlays, and the cap over a whole run.
constexpr int kGaitSamplesPerPeriod = 400;
constexpr int kMaxGaitSamples = 40001;
/// Samples of one period for the gait's mean shape (the slice for s > 2).
constexpr int kMeanSamples = 512;

}  // namespace

bool AllFinite(const std::vector<double>& v) {
  return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
}

Sampler::Sampler(ModelHandle& model, std::vector<double> params, std::vector<double> base)
    : model_(model), params_(std::move(params)), base_(std::move(base)) {
  for (const QuantityDesc& q : model_.quantities()) names_.push_back(q.name);
}

bool Sampler::Has(const std::string& quantity) const {
  return std::find(names_.begin(), names_.end(), quantity) != names_.end();
}

std::optional<std::vector<double>> Sampler::Shape(const std::string& quantity, const std::vector<double>& r,
                                                  double* det) {
  runtime::EvalInputs in;
  in.shape = r;
  in.params = params_;
  const runtime::EvalResult res = model_.Evaluate(quantity, in);
  if (det) *det = res.determinant;
  if (res.status != runtime::Status::kOk || !AllFinite(res.values)) return std::nullopt;
  return res.values;
}

std::optional<std::vector<double>> Sampler::Plane(const std::string& quantity, double r1, double r2) {
  std::vector<double> r = base_;
  r[0] = r1;
  r[1] = r2;
  return Shape(quantity, r);
}

std::optional<double> Sampler::Determinant(double r1, double r2) {
  std::vector<double> r = base_;
  r[0] = r1;
  r[1] = r2;
  if (Has(kDeterminant)) {
    const auto v = Shape(kDeterminant, r);
    if (v && !v->empty()) return (*v)[0];
    return std::nullopt;
  }
  double det = NAN;
  Shape(kConnection, r, &det);
  if (std::isfinite(det)) return det;
  return std::nullopt;
}

PlaneData ComputePlane(Sampler& sampler, const Grid& grid, const std::string& suffix, int s) {
  PlaneData d;
  d.suffix = suffix;
  d.grid = grid;
  d.has_connection = sampler.Has(kConnection);
  d.has_height = sampler.Has(kHeight);
  d.has_gamma = sampler.Has(kMomentumConnection);
  for (int j = 0; j < grid.n; ++j) {
    for (int i = 0; i < grid.n; ++i) {
      const double x = grid.X(i), y = grid.Y(j);
      if (d.has_connection) {
        const auto a = sampler.Plane(kConnection, x, y);
        if (!a) {
          ++d.singular_points;
        } else {
          for (int row = 0; row < 3; ++row) {
            const double a0 = (*a)[static_cast<std::size_t>(row * s)];
            const double a1 = (*a)[static_cast<std::size_t>(row * s + 1)];
            if (std::hypot(a0, a1) > 0) d.connection[row].push_back({x, y, a0, a1});
          }
        }
      }
      if (d.has_height) {
        if (const auto h = sampler.Plane(kHeight, x, y)) {
          d.height.push_back({x, y, (*h)[0], (*h)[1], (*h)[2]});
        } else if (!d.has_connection) {
          ++d.singular_points;
        }
      }
      if (d.has_gamma) {
        const auto gamma = sampler.Plane(kMomentumConnection, x, y);
        d.has_gamma = !gamma || gamma->size() == 3;  // one momentum component only
        if (gamma && d.has_gamma) d.gamma.push_back({x, y, (*gamma)[0], (*gamma)[1], (*gamma)[2]});
      }
    }
  }
  // The determinant on a grid offset from the plot grid by fractions of a cell in each direction
  // (so no node lies exactly on the symmetric singular lines r1 = r2, r = +-pi) and extending past
  // the plot rectangle (so singular lines on its border are found too).
  const int m = grid.n + 1;
  for (int i = 0; i < m; ++i) d.det_x.push_back(grid.rect.x0 + (i - 0.37) * grid.Hx());
  for (int j = 0; j < m; ++j) d.det_y.push_back(grid.rect.y0 + (j - 0.61) * grid.Hy());
  for (int j = 0; j < m; ++j) {
    for (int i = 0; i < m; ++i) {
      const auto v = sampler.Determinant(d.det_x[static_cast<std::size_t>(i)], d.det_y[static_cast<std::size_t>(j)]);
      d.det.push_back(v ? *v : NAN);
      if (v) d.has_det = true;
    }
  }
  if (!d.has_gamma) d.gamma.clear();
  if (d.has_det) {
    const PlaneFunction det = [&sampler](double x, double y) { return sampler.Determinant(x, y); };
    d.contour = ZeroContour(d.det_x, d.det_y, d.det, det);
    d.touching = TouchingZeros(d.det_x, d.det_y, d.det, det);
  }
  return d;
}

GaitData SampleGait(const runtime::Gait& gait, int periods) {
  GaitData g;
  const int s = gait.shape_dim();
  g.run_time = periods * runtime::kGaitPeriod;
  const int n = std::min(kGaitSamplesPerPeriod * periods + 1, kMaxGaitSamples);
  std::vector<double> r(static_cast<std::size_t>(s));
  for (int k = 0; k < n; ++k) {
    const double t = g.run_time * k / (n - 1);
    gait.Evaluate(t, r.data(), nullptr, nullptr);
    if (!AllFinite(r)) continue;
    g.t.push_back(t);
    g.r.push_back(r);
  }
  g.mean.assign(static_cast<std::size_t>(s), 0.0);
  int count = 0;
  for (int k = 0; k < kMeanSamples; ++k) {
    gait.Evaluate(runtime::kGaitPeriod * k / kMeanSamples, r.data(), nullptr, nullptr);
    if (!AllFinite(r)) continue;
    for (int j = 0; j < s; ++j) g.mean[static_cast<std::size_t>(j)] += r[static_cast<std::size_t>(j)];
    ++count;
  }
  for (double& v : g.mean) v = count ? v / count : 0.0;
  return g;
}

std::optional<Rect> ZoomRect(const GaitData& g) {
  if (g.r.empty()) return std::nullopt;
  double x0 = g.r[0][0], x1 = x0, y0 = g.r[0][1], y1 = y0;
  for (const auto& r : g.r) {
    x0 = std::min(x0, r[0]);
    x1 = std::max(x1, r[0]);
    y0 = std::min(y0, r[1]);
    y1 = std::max(y1, r[1]);
  }
  const double big = std::max(x1 - x0, y1 - y0);
  const double ex = std::max({x1 - x0, 0.4 * big, 0.2});
  const double ey = std::max({y1 - y0, 0.4 * big, 0.2});
  const double cx = 0.5 * (x0 + x1), cy = 0.5 * (y0 + y1);
  return Rect{cx - 0.8 * ex, cx + 0.8 * ex, cy - 0.8 * ey, cy + 0.8 * ey};
}

}  // namespace locogen::cli::report
