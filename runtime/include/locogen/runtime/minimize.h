// One-dimensional minimisation by golden sections: the refinement step shared by the zero-set
// searches (the generator's singular-set description, the report's zeros of the determinant
// without a sign change, the mixed-system integrator's watch for rank drops along a gait path).
#pragma once

#include <cmath>

namespace locogen::runtime {

/// The argument in [a, b] where g is smallest, for g unimodal there: `iterations` golden sections
/// shrink the bracket by 0.618 each (40: 1e-8 of it, 80: to rounding).
template <class F>
double GoldenSectionMinimum(F&& g, double a, double b, int iterations) {
  const double r = (std::sqrt(5.0) - 1) / 2;
  double u = b - r * (b - a), w = a + r * (b - a);
  double gu = g(u), gw = g(w);
  for (int it = 0; it < iterations; ++it) {
    if (gu < gw) {
      b = w;
      w = u;
      gw = gu;
      u = b - r * (b - a);
      gu = g(u);
    } else {
      a = u;
      u = w;
      gu = gw;
      w = a + r * (b - a);
      gw = g(w);
    }
  }
  return gu < gw ? u : w;
}

}  // namespace locogen::runtime
