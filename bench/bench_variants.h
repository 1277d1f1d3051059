// Declarations shared by the benchmark translation units. Every variant lives in its own
// translation unit and is called out of line, like the generated kernels (which are compiled
// into the model library): no variant is inlined into the benchmark loop.
//   numeric_baselines.cpp  EigenInverse / EigenLU: what a user writes without locogen
//   floor.cpp              the trigonometric floor of each kernel
//   naive_kernels.cpp      GiNaC's C printer on the unsimplified expressions (locogen_naive_gen)
//   evalf_baseline.cpp     GiNaC evalf of the same expressions (links the generator)
//   mixed_bench.cpp        the systems with momentum against the tests' reference implementation
#pragma once

#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "three_link_snake/three_link_snake_kernels.h"

namespace locogen::bench {

namespace snake = locogen::models::three_link_snake;
using Params = snake::Params<double>;
using Kernels = snake::Kernels<double>;
using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;
using Mat32 = Eigen::Matrix<double, 3, 2>;
using Mat22 = Eigen::Matrix<double, 2, 2>;
using Row3 = Eigen::Matrix<double, 1, 3>;
using Vec5 = Eigen::Matrix<double, 5, 1>;

/// One input point of the pool: shape, heading, rates, torques and parameters.
struct Sample {
  Vec2 r, rdot, rddot, tau;
  double theta = 0;
  Params params{};
  std::array<double, snake::Dims::kParams> p{};  ///< the same parameters as an array (Naive, Evalf)
};

/// The pool (1024 samples away from the singular set), built once.
const std::vector<Sample>& Pool();
inline constexpr std::size_t kPoolSize = 1024;  // power of two: the index wraps with a mask

// ---- numeric baselines (numeric_baselines.cpp) -------------------------------------------------
/// How the 3x3 (or KKT) systems are solved: Eigen's fixed-size closed-form inverse(), or
/// partialPivLu().solve().
enum class Solve { kInverse, kLU };

template <Solve S>
double NumConstraintDeterminant(const Vec2& r, const Params& p) noexcept;
template <Solve S>
void NumLocalConnection(const Vec2& r, const Params& p, Mat32& out) noexcept;
template <Solve S>
void NumHeightFunction(const Vec2& r, const Params& p, Row3& out) noexcept;
template <Solve S>
void NumLieBracket(const Vec2& r, double theta, const Params& p, Vec5& out) noexcept;
template <Solve S>
double NumLarcDeterminant(const Vec2& r, const Params& p) noexcept;
template <Solve S>
void NumMassMatrix(const Vec2& r, const Params& p, Mat22& out) noexcept;
template <Solve S>
void NumForwardDynamics(const Vec2& r, const Vec2& rdot, const Vec2& tau, const Params& p, Vec2& out) noexcept;
template <Solve S>
void NumInverseDynamics(const Vec2& r, const Vec2& rdot, const Vec2& rddot, const Params& p, Vec2& out) noexcept;

/// The baseline of the kernel `name` (the generated function's name, e.g. "ForwardDynamics") at
/// sample `s`, row-major; empty if the kernel has none.
std::vector<double> NumericKernel(const std::string& name, Solve solve, const Sample& s);

/// The entries of a matrix, row by row.
template <typename M>
std::vector<double> RowMajor(const M& m) {
  std::vector<double> v;
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    for (Eigen::Index j = 0; j < m.cols(); ++j) v.push_back(m(i, j));
  }
  return v;
}

// ---- floor (floor.cpp) ---------------------------------------------------------------------------
/// BM_Floor/<n>: the n sin/cos calls of the kernels with n trig calls, on the same arguments
/// (half angles of r and theta), written to out[0..n). FloorArguments(n) describes them.
template <int N>
void FloorN(const Vec2& r, double theta, double* out) noexcept;
const char* FloorArguments(int n);

// ---- naive (naive_kernels.cpp): out-of-line wrappers around the header locogen_naive_gen writes
void NaiveConstraintDeterminant(const double* r, const double* p, double* out) noexcept;
void NaiveLocalConnection(const double* r, const double* p, double* out) noexcept;
void NaiveHeightFunction(const double* r, const double* p, double* out) noexcept;
void NaiveLieBracket(const double* r, double theta, const double* p, double* out) noexcept;
void NaiveLarcDeterminant(const double* r, const double* p, double* out) noexcept;
void NaiveMassMatrix(const double* r, const double* p, double* out) noexcept;
void NaiveForwardDynamics(const double* r, const double* rdot, const double* tau, const double* p,
                          double* out) noexcept;
void NaiveInverseDynamics(const double* r, const double* rdot, const double* rddot, const double* p,
                          double* out) noexcept;

// ---- systems with momentum (mixed_bench.cpp) -------------------------------------------------
/// Registers BM_Mixed/<model>/<quantity>/{Generated,Reference} after checking that both agree.
void RegisterMixed();

// ---- evalf (evalf_baseline.cpp) ----------------------------------------------------------------
/// Index of a naive quantity by function name ("LocalConnection", ...); derives the model on
/// first use. Aborts if the name is unknown.
int EvalfQuantity(const std::string& function);
/// Number of output values of quantity q.
int EvalfSize(int q);
/// Substitutes the sample's numbers into quantity q's expressions and calls evalf().
void Evalf(int q, const Sample& s, double* out);

}  // namespace locogen::bench
