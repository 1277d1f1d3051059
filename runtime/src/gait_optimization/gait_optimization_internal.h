// What the gait-design sources (gait_*.cpp) share: the Fourier basis of the coefficient layout
// (gait_optimization.h) and a type-erased call of one quantity.
#pragma once

#include <cmath>
#include <cstddef>
#include <vector>

#include "locogen/runtime/gait_optimization.h"

namespace locogen::runtime::detail {

/// The basis of one shape variable's series at t: phi = (1, cos t .. cos Nt, sin t .. sin Nt), its
/// first and (if not null) second time derivatives; 2N + 1 values each. cos kt and sin kt by the
/// angle-addition recurrence, as FourierGait::Evaluate.
inline void FourierBasis(double t, int order, double* phi, double* dphi, double* ddphi) noexcept {
  const double c1 = std::cos(t), s1 = std::sin(t);
  double ck = c1, sk = s1;
  phi[0] = 1;
  dphi[0] = 0;
  if (ddphi != nullptr) ddphi[0] = 0;
  for (int k = 1; k <= order; ++k) {
    const double kd = k;
    phi[k] = ck;
    phi[order + k] = sk;
    dphi[k] = -kd * sk;
    dphi[order + k] = kd * ck;
    if (ddphi != nullptr) {
      ddphi[k] = -kd * kd * ck;
      ddphi[order + k] = -kd * kd * sk;
    }
    const double next_c = ck * c1 - sk * s1;
    sk = sk * c1 + ck * s1;
    ck = next_c;
  }
}

/// sum_m x[m] phi[m] over one series (2N + 1 entries).
inline double Dot(const double* x, const double* phi, int n) noexcept {
  double v = 0;
  for (int m = 0; m < n; ++m) v += x[m] * phi[m];
  return v;
}

/// Evaluates a bound quantity at shape r (no other inputs); det may be null.
inline Status CallAt(const BoundQuantity& q, const double* r, double* out, double* det = nullptr) {
  EvalArgs a;
  a.shape = r;
  double unused = 0;
  return q(a, out, det != nullptr ? det : &unused);
}

/// r(t) and rdot(t) of every shape variable from the coefficient vector x (s series of n_series
/// coefficients), with the basis in phi / dphi (n_series values each, already evaluated at t).
inline void ShapeAt(const double* x, int s, int n_series, const double* phi, const double* dphi, double* r,
                    double* rdot) noexcept {
  for (int i = 0; i < s; ++i) {
    const double* xi = x + static_cast<std::ptrdiff_t>(i) * n_series;
    r[i] = Dot(xi, phi, n_series);
    if (rdot != nullptr) rdot[i] = Dot(xi, dphi, n_series);
  }
}

}  // namespace locogen::runtime::detail
