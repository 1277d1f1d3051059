// The floor of a kernel: only the sin/cos calls it cannot avoid, on the same arguments, plus a
// sink (the values are stored to `out`; the benchmark applies DoNotOptimize to it). BM_Floor/<n>
// evaluates exactly the trigonometric calls of the generated kernels whose header comment says
// "n trig" (d = (alpha1 - alpha2)/2, s = (alpha1 + alpha2)/2, h_j = alpha_j/2); g++ merges a sin
// and a cos of the same argument into one sincos call here just as in the kernels.
#include <cmath>

#include "bench_variants.h"

namespace locogen::bench {

const char* FloorArguments(int n) {
  switch (n) {
    case 2: return "sin d, cos h1";
    case 3: return "sin d, cos h1, cos h2";
    case 4: return "sin d, cos h1, cos h2, sin s";
    case 5: return "sin d, cos h1, cos h2, sin h1, sin h2";
    case 6: return "sin d, cos h1, cos h2, sin s, sin theta, cos theta";
    case 7: return "sin d, cos h1, cos h2, sin h1, sin h2, cos d, sin s";
    case 8: return "sin d, cos h1, cos h2, sin h1, sin h2, cos d, sin s, cos s";
    default: return "";
  }
}

template <int N>
void FloorN(const Vec2& r, double theta, double* out) noexcept {
  using std::cos;
  using std::sin;
  const double d = 0.5 * (r(0) - r(1)), h1 = 0.5 * r(0), h2 = 0.5 * r(1);
  out[0] = sin(d);
  out[1] = cos(h1);
  if constexpr (N >= 3) out[2] = cos(h2);
  if constexpr (N == 4) out[3] = sin(0.5 * (r(0) + r(1)));
  if constexpr (N == 5 || N >= 7) {
    out[3] = sin(h1);
    out[4] = sin(h2);
  }
  if constexpr (N == 6) {
    out[3] = sin(0.5 * (r(0) + r(1)));
    out[4] = sin(theta);
    out[5] = cos(theta);
  }
  if constexpr (N >= 7) {
    out[5] = cos(d);
    out[6] = sin(0.5 * (r(0) + r(1)));
  }
  if constexpr (N >= 8) out[7] = cos(0.5 * (r(0) + r(1)));
  (void)theta;
}

template void FloorN<2>(const Vec2&, double, double*) noexcept;
template void FloorN<3>(const Vec2&, double, double*) noexcept;
template void FloorN<4>(const Vec2&, double, double*) noexcept;
template void FloorN<5>(const Vec2&, double, double*) noexcept;
template void FloorN<6>(const Vec2&, double, double*) noexcept;
template void FloorN<7>(const Vec2&, double, double*) noexcept;
template void FloorN<8>(const Vec2&, double, double*) noexcept;

}  // namespace locogen::bench
