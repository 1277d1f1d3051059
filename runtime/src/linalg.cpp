#include "locogen/runtime/linalg.h"

#include <algorithm>
#include <cmath>

namespace locogen::runtime {
namespace {

constexpr int kMaxRows = 3;
constexpr int kMaxCols = 512;

}  // namespace

void SingularValues(const double* a, int rows, int cols, double* out) noexcept {
  if (rows > kMaxRows || cols > kMaxCols || rows <= 0 || cols <= 0) {
    for (int i = 0; i < rows; ++i) out[i] = std::nan("");
    return;
  }
  double r[kMaxRows][kMaxCols];
  for (int i = 0; i < rows; ++i) {
    for (int j = 0; j < cols; ++j) r[i][j] = a[i + rows * j];
  }
  // Rotate pairs of rows until they are mutually orthogonal; their norms are then the singular
  // values (A = U S V^T with the rows of S V^T orthogonal).
  for (int sweep = 0; sweep < 60; ++sweep) {
    bool rotated = false;
    for (int p = 0; p < rows; ++p) {
      for (int q = p + 1; q < rows; ++q) {
        double alpha = 0, beta = 0, gamma = 0;
        for (int j = 0; j < cols; ++j) {
          alpha += r[p][j] * r[p][j];
          beta += r[q][j] * r[q][j];
          gamma += r[p][j] * r[q][j];
        }
        if (gamma == 0 || std::abs(gamma) <= 1e-17 * std::sqrt(alpha * beta)) continue;
        rotated = true;
        const double zeta = (beta - alpha) / (2 * gamma);
        const double t = std::copysign(1.0, zeta) / (std::abs(zeta) + std::sqrt(1 + zeta * zeta));
        const double c = 1 / std::sqrt(1 + t * t), s = c * t;
        for (int j = 0; j < cols; ++j) {
          const double x = r[p][j], y = r[q][j];
          r[p][j] = c * x - s * y;
          r[q][j] = s * x + c * y;
        }
      }
    }
    if (!rotated) break;
  }
  for (int i = 0; i < rows; ++i) {
    double n = 0, scale = 0;
    for (int j = 0; j < cols; ++j) scale = std::max(scale, std::abs(r[i][j]));
    if (scale > 0) {
      for (int j = 0; j < cols; ++j) n += (r[i][j] / scale) * (r[i][j] / scale);
    }
    out[i] = scale * std::sqrt(n);
  }
  std::sort(out, out + rows, [](double x, double y) { return x > y; });
}

}  // namespace locogen::runtime
