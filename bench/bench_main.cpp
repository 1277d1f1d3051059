// locogen_bench: the generated kernels of the paper's 3-link snake against what a user would
// write without locogen, side by side (see bench/README.md):
//   BM_<Kernel>/Generated     the generated kernel (Kernels<double>, compiled into the model library)
//   BM_<Kernel>/EigenInverse  numeric: constraint matrix + Eigen fixed-size inverse() (AD for brackets,
//                             range-space Lagrange-multiplier solve for the dynamics)
//   BM_<Kernel>/EigenLU       numeric: the same with partialPivLu() (8x8 KKT solve for the dynamics)
//   BM_<Kernel>/Naive         GiNaC's C printer on the unsimplified expressions (locogen_naive_gen)
//   BM_<Kernel>/Evalf         GiNaC subs() + evalf() of the same expressions (interpretive)
//   BM_Floor/<n>              only the n sin/cos values a kernel with n trig cannot avoid, plus a sink
//   BM_SimulateKinematic/...  RKMK4 steps per second (runtime::SimulateKinematic via the registry)
//   BM_HeightFunctionGrid/... 512 x 512 height-function grid, single thread and OpenMP
//   BM_Mixed/<model>/...      systems with momentum: kernels against the tests' reference (mixed_bench.cpp)
// Inputs cycle through a pool of 1024 random shapes, rates and parameters. Every variant is
// checked against the generated kernel on the pool before anything is timed (abort on mismatch).
// After the run a table of ns/eval and ratios to the generated kernel is printed to stderr, so
// stdout stays valid JSON with --benchmark_format=json.
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <map>
#include <memory>
#include <numbers>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>
#ifdef _OPENMP
#include <omp.h>
#endif

#include "bench_variants.h"
#include "locogen/runtime/gait.h"
#include "locogen/runtime/simulate.h"
#include "ratio_reporter.h"

namespace locogen::bench {

// ---- the input pool ------------------------------------------------------------------------------

const std::vector<Sample>& Pool() {
  static const std::vector<Sample> pool = [] {
    std::vector<Sample> out;
    std::mt19937_64 rng(20160711);
    std::uniform_real_distribution<double> angle(-std::numbers::pi, std::numbers::pi), unit(-1.0, 1.0), scale(0.7, 1.3);
    const Params d = Params::Defaults();
    while (out.size() < kPoolSize) {
      const double a1 = angle(rng), a2 = angle(rng);
      if (std::abs(std::sin(0.5 * (a1 - a2))) <= 0.05 || std::abs(std::cos(0.5 * a1)) <= 0.05 ||
          std::abs(std::cos(0.5 * a2)) <= 0.05) {
        continue;
      }
      Sample s;
      s.r << a1, a2;
      s.theta = angle(rng);
      s.rdot << unit(rng), unit(rng);
      s.rddot << unit(rng), unit(rng);
      s.tau << 1e-3 * unit(rng), 1e-3 * unit(rng);
      s.params = Params{d.L * scale(rng),  d.m1 * scale(rng), d.m2 * scale(rng), d.m3 * scale(rng),
                        d.J1 * scale(rng), d.J2 * scale(rng), d.J3 * scale(rng)};
      s.p = {s.params.L, s.params.m1, s.params.m2, s.params.m3, s.params.J1, s.params.J2, s.params.J3};
      out.push_back(s);
    }
    return out;
  }();
  return pool;
}

namespace {

// ---- the kernels and their variants ---------------------------------------------------------------

using Eval = std::function<std::vector<double>(const Sample&)>;

struct KernelInfo {
  std::string name;       // BM_<name>/...
  int floor;              // trig calls of the generated kernel ("Ops after CSE" in the header)
  Eval generated, naive;  // the numeric variants: NumericKernel(name, ...)
};

// Filled by RegisterKernel, in registration order.
std::vector<KernelInfo>& MutableKernelTable() {
  static std::vector<KernelInfo> table;
  return table;
}

const std::vector<KernelInfo>& KernelTable() { return MutableKernelTable(); }

// An output's values, row-major.
template <typename Out>
std::vector<double> Values(const Out& o) {
  if constexpr (std::is_same_v<Out, double>) {
    return {o};
  } else if constexpr (requires { o.rows(); }) {
    return RowMajor(o);
  } else {
    return std::vector<double>(o.begin(), o.end());
  }
}

// ---- verification --------------------------------------------------------------------------------

// max_i |a_i - b_i| / max_i |b_i| (b: the generated kernel).
double RelativeError(const std::vector<double>& a, const std::vector<double>& b) {
  double scale = 0, err = 0;
  for (std::size_t i = 0; i < b.size(); ++i) {
    scale = std::max(scale, std::abs(b[i]));
    err = std::max(err, std::abs(a[i] - b[i]));
  }
  if (a.size() != b.size() || !std::isfinite(err)) return INFINITY;
  return scale > 0 ? err / scale : err;
}

std::map<std::string, double>& Errors() {
  static std::map<std::string, double> errors;
  return errors;
}

// Worst relative error of `variant` against the generated kernel over the first `count` samples;
// aborts above `tolerance`, so a wrong baseline is never timed.
double Verify(const std::string& name, const Eval& generated, const Eval& variant, std::size_t count,
              double tolerance) {
  double worst = 0;
  const std::vector<Sample>& pool = Pool();
  for (std::size_t i = 0; i < std::min(count, pool.size()); ++i) {
    const double e = RelativeError(variant(pool[i]), generated(pool[i]));
    if (!(e <= tolerance)) {
      std::fprintf(stderr,
                   "locogen_bench: %s disagrees with the generated kernel at alpha = (%.17g, %.17g): relative error "
                   "%.3g > %.1g\n",
                   name.c_str(), pool[i].r(0), pool[i].r(1), e, tolerance);
      std::abort();
    }
    worst = std::max(worst, e);
  }
  Errors()[name] = worst;
  return worst;
}

constexpr double kNumericTolerance = 1e-8;
constexpr double kNaiveTolerance = 1e-6;  // the tan(r/2) forms lose digits next to the singular set

void VerifyAll() {
  for (const KernelInfo& k : KernelTable()) {
    const std::string base = std::string("BM_") + k.name + "/";
    const std::string name = k.name;
    Verify(
        base + "EigenInverse", k.generated, [name](const Sample& s) { return NumericKernel(name, Solve::kInverse, s); },
        kPoolSize, kNumericTolerance);
    Verify(
        base + "EigenLU", k.generated, [name](const Sample& s) { return NumericKernel(name, Solve::kLU, s); },
        kPoolSize, kNumericTolerance);
    Verify(base + "Naive", k.generated, k.naive, kPoolSize, kNaiveTolerance);
  }
}

// ---- registration --------------------------------------------------------------------------------

// One call of `body(sample, out)` per iteration on the next pool sample; DoNotOptimize on the output.
template <typename Out, typename F>
benchmark::internal::Benchmark* Register(const std::string& name, F body) {
  auto* b = benchmark::RegisterBenchmark(name.c_str(), [body, name](benchmark::State& state) {
    const std::vector<Sample>& pool = Pool();
    Out out{};
    std::size_t i = 0;
    for (auto _ : state) {
      body(pool[i], out);
      benchmark::DoNotOptimize(out);
      i = (i + 1) & (kPoolSize - 1);
    }
    state.SetItemsProcessed(state.iterations());
    auto it = Errors().find(name);
    if (it != Errors().end()) state.counters["max_rel_err"] = it->second;
  });
  b->Unit(benchmark::kNanosecond);
  return b;
}

template <typename Out>
void RegisterEvalf(const std::string& kernel, benchmark::IterationCount iterations) {
  const std::string name = "BM_" + kernel + "/Evalf";
  benchmark::RegisterBenchmark(name.c_str(),
                               [kernel, name](benchmark::State& state) {
                                 const int q = EvalfQuantity(kernel);
                                 for (const KernelInfo& k : KernelTable()) {
                                   if (kernel == k.name && !Errors().count(name)) {
                                     Verify(
                                         name, k.generated,
                                         [q](const Sample& s) {
                                           std::vector<double> v(static_cast<std::size_t>(EvalfSize(q)));
                                           Evalf(q, s, v.data());
                                           return v;
                                         },
                                         8, kNaiveTolerance);
                                   }
                                 }
                                 const std::vector<Sample>& pool = Pool();
                                 Out out{};
                                 std::size_t i = 0;
                                 for (auto _ : state) {
                                   Evalf(q, pool[i], out.data());
                                   benchmark::DoNotOptimize(out);
                                   i = (i + 1) & (kPoolSize - 1);
                                 }
                                 state.SetItemsProcessed(state.iterations());
                                 state.counters["max_rel_err"] = Errors()[name];
                               })
      ->Unit(benchmark::kNanosecond)
      ->Iterations(iterations);
}

using A1 = std::array<double, 1>;
using A2 = std::array<double, 2>;
using A3 = std::array<double, 3>;
using A4 = std::array<double, 4>;
using A5 = std::array<double, 5>;
using A6 = std::array<double, 6>;
using A8 = std::array<double, 8>;

// The variants of one kernel, as bench/README lists them: `generated(s, o)`, `numeric(s, o, solve)`
// with solve the std::integral_constant of Solve::kInverse and of Solve::kLU, `naive(s, o)`, and
// Evalf with a fixed iteration count.
template <typename Out, typename NaiveOut, typename Generated, typename Numeric, typename Naive>
void RegisterKernel(const std::string& kernel, int floor, Generated generated, Numeric numeric, Naive naive,
                    benchmark::IterationCount evalf_iterations) {
  // What the verification compares, row-major.
  MutableKernelTable().push_back({kernel, floor,
                                  [generated](const Sample& s) {
                                    Out o{};
                                    generated(s, o);
                                    return Values(o);
                                  },
                                  [naive](const Sample& s) {
                                    NaiveOut o{};
                                    naive(s, o);
                                    return Values(o);
                                  }});
  const std::string base = "BM_" + kernel + "/";
  Register<Out>(base + "Generated", generated);
  Register<Out>(base + "EigenInverse", [numeric](const Sample& s, Out& o) {
    numeric(s, o, std::integral_constant<Solve, Solve::kInverse>{});
  });
  Register<Out>(base + "EigenLU",
                [numeric](const Sample& s, Out& o) { numeric(s, o, std::integral_constant<Solve, Solve::kLU>{}); });
  Register<NaiveOut>(base + "Naive", naive);
  RegisterEvalf<NaiveOut>(kernel, evalf_iterations);
}

// The dynamics kernels: the generated one, its two numeric variants and Naive all take
// (r, rdot, u, params, out), u the torques (forward dynamics) or the shape accelerations (inverse).
// The functions are template arguments, so every call is as direct as in the other rows.
template <Vec2 Sample::*U, auto Generated, auto NumericInverse, auto NumericLU, auto Naive>
void RegisterDynamics(const std::string& kernel, benchmark::IterationCount evalf_iterations) {
  RegisterKernel<Vec2, A2>(
      kernel, 4,
      [](const Sample& s, Vec2& o) {
        benchmark::DoNotOptimize(
            Generated(s.r, s.rdot, s.*U, s.params, o, nullptr, runtime::DefaultTolerance<double>()));
      },
      [](const Sample& s, Vec2& o, auto solve) {
        if constexpr (decltype(solve)::value == Solve::kInverse) {
          NumericInverse(s.r, s.rdot, s.*U, s.params, o);
        } else {
          NumericLU(s.r, s.rdot, s.*U, s.params, o);
        }
      },
      [](const Sample& s, A2& o) { Naive(s.r.data(), s.rdot.data(), (s.*U).data(), s.p.data(), o.data()); },
      evalf_iterations);
}

void RegisterKernels() {
  using benchmark::DoNotOptimize;
  // Evalf takes microseconds to tens of milliseconds: fixed iteration counts of roughly 0.3 s each.

  RegisterKernel<double, A1>(
      "ConstraintDeterminant", 4, [](const Sample& s, double& o) { o = Kernels::ConstraintDeterminant(s.r, s.params); },
      [](const Sample& s, double& o, auto solve) {
        o = NumConstraintDeterminant<decltype(solve)::value>(s.r, s.params);
      },
      [](const Sample& s, A1& o) { NaiveConstraintDeterminant(s.r.data(), s.p.data(), o.data()); }, 10000);
  RegisterKernel<Mat32, A6>(
      "LocalConnection", 4,
      [](const Sample& s, Mat32& o) { DoNotOptimize(Kernels::LocalConnection(s.r, s.params, o)); },
      [](const Sample& s, Mat32& o, auto solve) { NumLocalConnection<decltype(solve)::value>(s.r, s.params, o); },
      [](const Sample& s, A6& o) { NaiveLocalConnection(s.r.data(), s.p.data(), o.data()); }, 4000);
  RegisterKernel<Row3, A3>(
      "HeightFunction", 4, [](const Sample& s, Row3& o) { DoNotOptimize(Kernels::HeightFunction(s.r, s.params, o)); },
      [](const Sample& s, Row3& o, auto solve) { NumHeightFunction<decltype(solve)::value>(s.r, s.params, o); },
      [](const Sample& s, A3& o) { NaiveHeightFunction(s.r.data(), s.p.data(), o.data()); }, 2000);
  RegisterKernel<Vec5, A5>(
      "LieBracket", 6, [](const Sample& s, Vec5& o) { DoNotOptimize(Kernels::LieBracket(s.r, s.theta, s.params, o)); },
      [](const Sample& s, Vec5& o, auto solve) { NumLieBracket<decltype(solve)::value>(s.r, s.theta, s.params, o); },
      [](const Sample& s, A5& o) { NaiveLieBracket(s.r.data(), s.theta, s.p.data(), o.data()); }, 1000);
  RegisterKernel<double, A1>(
      "LarcDeterminant", 4,
      [](const Sample& s, double& o) { DoNotOptimize(Kernels::LarcDeterminant(s.r, s.params, o)); },
      [](const Sample& s, double& o, auto solve) { o = NumLarcDeterminant<decltype(solve)::value>(s.r, s.params); },
      [](const Sample& s, A1& o) { NaiveLarcDeterminant(s.r.data(), s.p.data(), o.data()); }, 300);
  RegisterKernel<Mat22, A4>(
      "MassMatrix", 4, [](const Sample& s, Mat22& o) { DoNotOptimize(Kernels::MassMatrix(s.r, s.params, o)); },
      [](const Sample& s, Mat22& o, auto solve) { NumMassMatrix<decltype(solve)::value>(s.r, s.params, o); },
      [](const Sample& s, A4& o) { NaiveMassMatrix(s.r.data(), s.p.data(), o.data()); }, 300);
  RegisterDynamics<&Sample::tau, &Kernels::ForwardDynamics, &NumForwardDynamics<Solve::kInverse>,
                   &NumForwardDynamics<Solve::kLU>, &NaiveForwardDynamics>("ForwardDynamics", 10);
  RegisterDynamics<&Sample::rddot, &Kernels::InverseDynamics, &NumInverseDynamics<Solve::kInverse>,
                   &NumInverseDynamics<Solve::kLU>, &NaiveInverseDynamics>("InverseDynamics", 20);

  Register<A8>("BM_Floor/4", [](const Sample& s, A8& o) { FloorN<4>(s.r, s.theta, o.data()); });
  Register<A8>("BM_Floor/6", [](const Sample& s, A8& o) { FloorN<6>(s.r, s.theta, o.data()); });
}

// ---- simulation and grid throughput ------------------------------------------------------------------

std::vector<double> DefaultParams() {
  std::vector<double> p;
  for (const runtime::ParameterInfo& info : snake::Info().params) p.push_back(info.default_value);
  return p;
}

void RegisterSimulation(const char* name, runtime::FourierGait gait) {
  benchmark::RegisterBenchmark(name, [gait](benchmark::State& state) {
    const runtime::KinematicModel model = runtime::FromRegistry(snake::Info(), DefaultParams());
    runtime::SimulationOptions options;
    options.steps_per_period = 1000;
    for (auto _ : state) {
      runtime::SimulationResult result = runtime::SimulateKinematic(model, gait, options);
      if (result.singular) {
        state.SkipWithError(("stopped at the singular set: " + result.singular->message).c_str());
        break;
      }
      benchmark::DoNotOptimize(result.net_displacement_body);
    }
    state.SetItemsProcessed(state.iterations() * options.steps_per_period * options.periods);
  })->Unit(benchmark::kMillisecond);
}

constexpr int kGrid = 512;

// Row i of the grid alpha in [-pi, pi)^2 (alpha2 offset by a quarter cell: no exact alpha1 = alpha2).
void GridRow(int i, const Params& p, double* H) {
  const double step = 2 * std::numbers::pi / kGrid, a1 = -std::numbers::pi + (i + 0.5) * step;
  for (int j = 0; j < kGrid; ++j) {
    const Vec2 r(a1, -std::numbers::pi + (j + 0.25) * step);
    Kernels::HeightFunction(r, p, Eigen::Map<Row3>(H + 3 * (static_cast<std::ptrdiff_t>(i) * kGrid + j)));
  }
}

void RegisterGrid() {
  benchmark::RegisterBenchmark("BM_HeightFunctionGrid/Serial",
                               [](benchmark::State& state) {
                                 std::vector<double> H(3 * kGrid * kGrid);
                                 const Params p = Params::Defaults();
                                 for (auto _ : state) {
                                   for (int i = 0; i < kGrid; ++i) GridRow(i, p, H.data());
                                   benchmark::DoNotOptimize(H.data());
                                   benchmark::ClobberMemory();
                                 }
                                 state.SetItemsProcessed(state.iterations() * kGrid * kGrid);
                                 state.counters["threads"] = 1;
                               })
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime();
#ifdef _OPENMP
  benchmark::RegisterBenchmark("BM_HeightFunctionGrid/OpenMP",
                               [](benchmark::State& state) {
                                 std::vector<double> H(3 * kGrid * kGrid);
                                 const Params p = Params::Defaults();
                                 for (auto _ : state) {
#pragma omp parallel for schedule(dynamic, 16)  // dynamic: robust against a busy core
                                   for (int i = 0; i < kGrid; ++i) GridRow(i, p, H.data());
                                   benchmark::DoNotOptimize(H.data());
                                   benchmark::ClobberMemory();
                                 }
                                 state.SetItemsProcessed(state.iterations() * kGrid * kGrid);
                                 state.counters["threads"] = omp_get_max_threads();
                               })
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime();
#endif
}

}  // namespace
}  // namespace locogen::bench

int main(int argc, char** argv) {
  using namespace locogen::bench;
  std::string format = "console";
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a.rfind("--benchmark_format=", 0) == 0) format = a.substr(19);
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;

  benchmark::AddCustomContext("locogen_compiler", LOCOGEN_BENCH_COMPILER);
  benchmark::AddCustomContext("locogen_flags", LOCOGEN_BENCH_FLAGS);
  benchmark::AddCustomContext("locogen_pool",
                              "1024 random shapes (|sin d|, |cos h1|, |cos h2| > 0.05), parameters x U(0.7, 1.3)");

  RegisterKernels();
  VerifyAll();
  {
    using S = locogen::runtime::FourierGait::Series;
    // A circle of radius 0.3 about (0.8, -0.8): away from the singular set.
    RegisterSimulation("BM_SimulateKinematic/Circle",
                       locogen::runtime::FourierGait({S{0.8, {0.3}, {}}, S{-0.8, {}, {0.3}}}, {"alpha1", "alpha2"}));
    // The paper's circle of radius 0.5 about the straight shape: crosses alpha1 = alpha2 twice per
    // period (removable; the simulator regularises next to it).
    RegisterSimulation("BM_SimulateKinematic/CircleThroughSingular",
                       locogen::runtime::FourierGait({S{0.0, {0.5}, {}}, S{0.0, {}, {0.5}}}, {"alpha1", "alpha2"}));
  }
  RegisterGrid();
  RegisterMixed();

  std::unique_ptr<benchmark::BenchmarkReporter> display;
  if (format == "json") {
    display = std::make_unique<benchmark::JSONReporter>();
  } else if (format == "csv") {
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wdeprecated-declarations"
    display = std::make_unique<benchmark::CSVReporter>();
#pragma GCC diagnostic pop
  } else {
    display = std::make_unique<benchmark::ConsoleReporter>(
        isatty(fileno(stdout)) ? benchmark::ConsoleReporter::OO_Color : benchmark::ConsoleReporter::OO_None);
  }
  std::vector<KernelRow> rows;
  for (const KernelInfo& k : KernelTable()) rows.push_back({k.name.c_str(), k.floor});
  const std::unique_ptr<benchmark::BenchmarkReporter> reporter = MakeRatioReporter(display.get(), std::move(rows));
  benchmark::RunSpecifiedBenchmarks(reporter.get());
  benchmark::Shutdown();
  return 0;
}
