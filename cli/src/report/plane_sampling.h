// What the report samples: quantities on the (r1, r2) plane (a slice through a base shape when
// there are more than two shape variables), the constraint determinant on a grid offset from the
// plot grid with its zero contour, and the gait (its samples, mean shape and zoom box).
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "locogen/runtime/gait.h"
#include "model_handle.h"
#include "report/contour.h"

namespace locogen::cli::report {

constexpr const char* kConnection = "local-connection";
constexpr const char* kHeight = "height-function";
constexpr const char* kDeterminant = "constraint-determinant";
constexpr const char* kLinkPoses = "link-poses";
constexpr const char* kWheelContactPoints = "wheel-contact-points";
constexpr const char* kMomentumConnection = "momentum-connection";

bool AllFinite(const std::vector<double>& v);

/// Evaluates quantities on the (r1, r2) slice through `base` (the other shape variables fixed).
class Sampler {
 public:
  Sampler(ModelHandle& model, std::vector<double> params, std::vector<double> base);

  bool Has(const std::string& quantity) const;

  /// The values, or nullopt on a singular configuration (or non-finite values).
  std::optional<std::vector<double>> Shape(const std::string& quantity, const std::vector<double>& r,
                                           double* det = nullptr);

  std::optional<std::vector<double>> Plane(const std::string& quantity, double r1, double r2);

  /// The constraint determinant on the slice (nullopt if it cannot be evaluated).
  std::optional<double> Determinant(double r1, double r2);

 private:
  ModelHandle& model_;
  std::vector<double> params_;
  std::vector<double> base_;
  std::vector<std::string> names_;
};

struct Rect {
  double x0, x1, y0, y1;
  double Width() const { return x1 - x0; }
  double Height() const { return y1 - y0; }
};

/// An n x n grid of nodes over a rectangle, including its corners.
struct Grid {
  Rect rect;
  int n;
  double X(int i) const { return rect.x0 + rect.Width() * i / (n - 1); }
  double Y(int j) const { return rect.y0 + rect.Height() * j / (n - 1); }
  double Hx() const { return rect.Width() / (n - 1); }
  double Hy() const { return rect.Height() / (n - 1); }
};

struct PlaneData {
  std::string suffix;  ///< "" (full plane) or "_zoom"
  Grid grid;
  int singular_points = 0;                           ///< grid nodes without a local connection
  std::vector<std::array<double, 4>> connection[3];  ///< r1, r2, A(row,0), A(row,1); |A| > 0
  bool has_connection = false;
  std::vector<std::array<double, 5>> height;  ///< r1, r2, H of the first pair
  bool has_height = false;
  std::vector<std::array<double, 5>> gamma;  ///< r1, r2, Gamma (one momentum component)
  bool has_gamma = false;
  std::vector<double> det_x, det_y, det;  ///< offset grid (det NaN where unknown; not written)
  std::vector<Segment> contour;
  std::vector<std::array<double, 2>> touching;  ///< zeros of det where it does not change sign
  bool has_det = false;
};

/// Samples the local connection, the height function and (for one momentum component) the
/// momentum connection on `grid`, and the determinant on a grid
/// offset from it by 0.37 and 0.61 of a cell (one node more per axis) with its zero contour. `s` is
/// the number of shape variables.
PlaneData ComputePlane(Sampler& sampler, const Grid& grid, const std::string& suffix, int s);

struct GaitData {
  std::vector<double> t;
  std::vector<std::vector<double>> r;  ///< finite samples only
  std::vector<double> mean;            ///< mean shape over one period
  double run_time = 0;
};

/// The gait over `periods` periods (400 samples per period, at most 40001) and its mean shape.
GaitData SampleGait(const runtime::Gait& gait, int periods);

/// The gait's bounding box in the (r1, r2) plane, padded by 30% of its extent on every side (each
/// extent at least 0.2 and at least 40% of the other, so the box is never degenerate).
std::optional<Rect> ZoomRect(const GaitData& g);

}  // namespace locogen::cli::report
