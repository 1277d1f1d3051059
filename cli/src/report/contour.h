// The zero set of a function sampled on a grid (the singular set of the shape-plane plots): its
// zero contour by marching squares, with every edge crossing refined on the function itself, and
// the zeros where it touches 0 without changing sign (which no contour finds: a two-wheel
// system's |E|^2 at a rank drop).
#pragma once

#include <array>
#include <functional>
#include <optional>
#include <vector>

namespace locogen::cli::report {

struct Segment {
  double x0, y0, x1, y1;
};

/// A function of the plane; nullopt where it cannot be evaluated.
using PlaneFunction = std::function<std::optional<double>(double, double)>;

/// Marching squares for the zero level of v (v[j * nx + i] at (xs[i], ys[j]); NaN = unknown: cells
/// touching an unknown node are skipped). Edge crossings are refined on f (Illinois method), so
/// every endpoint lies on f = 0 up to rounding, not just on the linear interpolant; a saddle cell
/// is resolved by f at its centre.
std::vector<Segment> ZeroContour(const std::vector<double>& xs, const std::vector<double>& ys,
                                 const std::vector<double>& v, const PlaneFunction& f);

/// The zeros of f where it does not change sign: each local minimum of |v| on the grid (at most
/// 16, the smallest first) refined by golden sections along x and y on f itself, kept where |f|
/// there is at most 1e-9 of the largest |v| (a double zero's |f| falls with the square of the
/// distance: the refined point is within about 1e-8 of a cell of it).
std::vector<std::array<double, 2>> TouchingZeros(const std::vector<double>& xs, const std::vector<double>& ys,
                                                 const std::vector<double>& v, const PlaneFunction& f);

}  // namespace locogen::cli::report
