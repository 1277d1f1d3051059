// Out-of-line wrappers around the header `locogen_naive_gen` writes (GiNaC's C printer on the
// unsimplified expressions, build/bench/naive_three_link_snake.h): the calls from the benchmark
// loop cost what a call of a generated kernel costs.
#include "bench_variants.h"
#include "naive_three_link_snake.h"

namespace locogen::bench {

namespace naive = locogen::naive::three_link_snake;

void NaiveConstraintDeterminant(const double* r, const double* p, double* out) noexcept {
  naive::ConstraintDeterminant(r, p, out);
}
void NaiveLocalConnection(const double* r, const double* p, double* out) noexcept { naive::LocalConnection(r, p, out); }
void NaiveHeightFunction(const double* r, const double* p, double* out) noexcept { naive::HeightFunction(r, p, out); }
void NaiveLieBracket(const double* r, double theta, const double* p, double* out) noexcept {
  naive::LieBracket(r, theta, p, out);
}
void NaiveLarcDeterminant(const double* r, const double* p, double* out) noexcept { naive::LarcDeterminant(r, p, out); }
void NaiveMassMatrix(const double* r, const double* p, double* out) noexcept { naive::MassMatrix(r, p, out); }
void NaiveForwardDynamics(const double* r, const double* rdot, const double* tau, const double* p,
                          double* out) noexcept {
  naive::ForwardDynamics(r, rdot, tau, p, out);
}
void NaiveInverseDynamics(const double* r, const double* rdot, const double* rddot, const double* p,
                          double* out) noexcept {
  naive::InverseDynamics(r, rdot, rddot, p, out);
}

}  // namespace locogen::bench
