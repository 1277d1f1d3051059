// The floor of a kernel: only the sin/cos values it cannot avoid - the sines and cosines of its
// input angles - on the same arguments, plus a sink (the values are stored to `out`; the benchmark
// applies DoNotOptimize to it). The generated kernels take every sine and cosine they need from
// those of the half angles h_j = alpha_j / 2 (runtime::SinOfSum / CosOfSum for sin((a1 -+ a2)/2),
// sin(a_j), ...), so BM_Floor/<n> evaluates exactly the n sin/cos of the kernels whose header
// comment says "n trig": 4 = sin and cos of h1 and h2, 6 = those and sin, cos of theta. g++
// merges a sin and a cos of the same argument into one sincos call here just as in the kernels.
#include <cmath>

#include "bench_variants.h"

namespace locogen::bench {

const char* FloorArguments(int n) {
  switch (n) {
    case 4: return "sin h1, cos h1, sin h2, cos h2";
    case 6: return "sin h1, cos h1, sin h2, cos h2, sin theta, cos theta";
    default: return "";
  }
}

template <int N>
void FloorN(const Vec2& r, double theta, double* out) noexcept {
  using std::cos;
  using std::sin;
  const double h1 = 0.5 * r(0), h2 = 0.5 * r(1);
  out[0] = sin(h1);
  out[1] = cos(h1);
  out[2] = sin(h2);
  out[3] = cos(h2);
  if constexpr (N >= 6) {
    out[4] = sin(theta);
    out[5] = cos(theta);
  }
  (void)theta;
}

template void FloorN<4>(const Vec2&, double, double*) noexcept;
template void FloorN<6>(const Vec2&, double, double*) noexcept;

}  // namespace locogen::bench
