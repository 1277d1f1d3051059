#include "report/contour.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <functional>
#include <numbers>
#include <utility>

#include "locogen/runtime/minimize.h"

namespace locogen::cli::report {
namespace {

using Point = std::array<double, 2>;

/// The zero of f on the segment a -> b, where fa and fb differ in sign (fa > 0 != fb > 0), by
/// the Illinois method on f itself.
Point EdgeZero(const PlaneFunction& f, Point a, double fa, Point b, double fb, double scale) {
  double lo = 0, hi = 1, flo = fa, fhi = fb;
  int side = 0;
  double s = flo / (flo - fhi);
  for (int it = 0; it < 30; ++it) {
    s = (lo * fhi - hi * flo) / (fhi - flo);
    if (!(s > lo && s < hi)) s = 0.5 * (lo + hi);
    const auto fs = f(a[0] + s * (b[0] - a[0]), a[1] + s * (b[1] - a[1]));
    if (!fs) break;
    if (std::abs(*fs) <= 1e-15 * scale || hi - lo < 1e-15) break;
    if ((*fs > 0) == (fhi > 0)) {
      hi = s;
      fhi = *fs;
      if (side == -1) flo *= 0.5;
      side = -1;
    } else {
      lo = s;
      flo = *fs;
      if (side == 1) fhi *= 0.5;
      side = 1;
    }
  }
  return {a[0] + s * (b[0] - a[0]), a[1] + s * (b[1] - a[1])};
}

}  // namespace

std::vector<Segment> ZeroContour(const std::vector<double>& xs, const std::vector<double>& ys,
                                 const std::vector<double>& v, const PlaneFunction& f) {
  const int nx = static_cast<int>(xs.size()), ny = static_cast<int>(ys.size());
  double scale = 0;
  for (double x : v) {
    if (std::isfinite(x)) scale = std::max(scale, std::abs(x));
  }
  auto at = [&](int i, int j) { return v[static_cast<std::size_t>(j * nx + i)]; };
  // Crossings cached per edge: horizontal edge (i,j)-(i+1,j), vertical edge (i,j)-(i,j+1).
  std::vector<std::optional<Point>> horizontal(static_cast<std::size_t>(nx * ny));
  std::vector<std::optional<Point>> vertical(static_cast<std::size_t>(nx * ny));
  auto crossing = [&](int i0, int j0, int i1, int j1) {
    auto& cache = (j0 == j1 ? horizontal : vertical)[static_cast<std::size_t>(j0 * nx + i0)];
    if (!cache) {
      cache = EdgeZero(f, {xs[static_cast<std::size_t>(i0)], ys[static_cast<std::size_t>(j0)]}, at(i0, j0),
                       {xs[static_cast<std::size_t>(i1)], ys[static_cast<std::size_t>(j1)]}, at(i1, j1), scale);
    }
    return *cache;
  };
  std::vector<Segment> out;
  for (int j = 0; j + 1 < ny; ++j) {
    for (int i = 0; i + 1 < nx; ++i) {
      const double v00 = at(i, j), v10 = at(i + 1, j), v11 = at(i + 1, j + 1), v01 = at(i, j + 1);
      if (!std::isfinite(v00) || !std::isfinite(v10) || !std::isfinite(v11) || !std::isfinite(v01)) {
        continue;
      }
      const bool p00 = v00 > 0, p10 = v10 > 0, p11 = v11 > 0, p01 = v01 > 0;
      // Edges: 0 bottom (00-10), 1 right (10-11), 2 top (01-11), 3 left (00-01).
      std::optional<Point> e[4];
      if (p00 != p10) e[0] = crossing(i, j, i + 1, j);
      if (p10 != p11) e[1] = crossing(i + 1, j, i + 1, j + 1);
      if (p01 != p11) e[2] = crossing(i, j + 1, i + 1, j + 1);
      if (p00 != p01) e[3] = crossing(i, j, i, j + 1);
      auto add = [&](int a, int b) { out.push_back({(*e[a])[0], (*e[a])[1], (*e[b])[0], (*e[b])[1]}); };
      const int count = (e[0] ? 1 : 0) + (e[1] ? 1 : 0) + (e[2] ? 1 : 0) + (e[3] ? 1 : 0);
      if (count == 2) {
        int a = -1, b = -1;
        for (int k = 0; k < 4; ++k) {
          if (e[k]) (a < 0 ? a : b) = k;
        }
        add(a, b);
      } else if (count == 4) {  // saddle: decide by the value at the centre
        const double cx = 0.5 * (xs[static_cast<std::size_t>(i)] + xs[static_cast<std::size_t>(i + 1)]);
        const double cy = 0.5 * (ys[static_cast<std::size_t>(j)] + ys[static_cast<std::size_t>(j + 1)]);
        const auto fc = f(cx, cy);
        const double centre = fc ? *fc : 0.25 * (v00 + v10 + v11 + v01);
        if ((centre > 0) == p00) {
          add(0, 1);
          add(2, 3);
        } else {
          add(0, 3);
          add(1, 2);
        }
      }
    }
  }
  return out;
}

std::vector<std::array<double, 2>> TouchingZeros(const std::vector<double>& xs, const std::vector<double>& ys,
                                                 const std::vector<double>& v, const PlaneFunction& f) {
  const int nx = static_cast<int>(xs.size()), ny = static_cast<int>(ys.size());
  const auto at = [&](int i, int j) { return v[static_cast<std::size_t>(j * nx + i)]; };
  double scale = 0;
  for (double x : v) {
    if (std::isfinite(x)) scale = std::max(scale, std::abs(x));
  }
  std::vector<std::pair<double, std::array<int, 2>>> minima;
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const double c = std::abs(at(i, j));
      if (!std::isfinite(c)) continue;
      bool local = true;
      for (const auto& [di, dj] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
        const int a = i + di, b = j + dj;
        if (a < 0 || b < 0 || a >= nx || b >= ny) continue;
        const double n = std::abs(at(a, b));
        local = local && !(std::isfinite(n) && n < c);
      }
      if (local) minima.push_back({c, {i, j}});
    }
  }
  std::sort(minima.begin(), minima.end());
  if (minima.size() > 16) minima.resize(16);
  const auto absf = [&](double x, double y) {
    const auto fv = f(x, y);
    return fv ? std::abs(*fv) : INFINITY;
  };
  std::vector<std::array<double, 2>> out;
  for (const auto& [value, ij] : minima) {
    Point p{xs[static_cast<std::size_t>(ij[0])], ys[static_cast<std::size_t>(ij[1])]};
    const double hx = nx > 1 ? std::abs(xs[1] - xs[0]) : 1, hy = ny > 1 ? std::abs(ys[1] - ys[0]) : 1;
    for (int round = 0; round < 30; ++round) {
      const double shrink = std::ldexp(1.0, -round);
      const double x = p[0], y = p[1];
      p[0] = runtime::GoldenSectionMinimum([&](double t) { return absf(t, y); }, x - hx * shrink, x + hx * shrink, 40);
      p[1] =
          runtime::GoldenSectionMinimum([&](double t) { return absf(p[0], t); }, y - hy * shrink, y + hy * shrink, 40);
    }
    if (absf(p[0], p[1]) > 1e-9 * scale) continue;
    // Not on the zero contour: one sign, clear of zero, at 8 points a quarter cell away (off the
    // axes and diagonals, along which contour lines through p may run).
    bool one_sign = true;
    int sign = 0;
    for (int k = 0; k < 8 && one_sign; ++k) {
      const double a = (k + 0.5) * std::numbers::pi / 4;
      const auto fq = f(p[0] + hx / 4 * std::cos(a), p[1] + hy / 4 * std::sin(a));
      const int sq = !fq || std::abs(*fq) <= 1e-9 * scale ? 0 : (*fq > 0 ? 1 : -1);
      one_sign = sq != 0 && (sign == 0 || sq == sign);
      sign = sq;
    }
    if (!one_sign) continue;
    bool fresh = true;
    for (const Point& q : out) fresh = fresh && std::hypot(q[0] - p[0], q[1] - p[1]) > 1e-6 * (hx + hy);
    if (fresh) out.push_back(p);
  }
  return out;
}

}  // namespace locogen::cli::report
