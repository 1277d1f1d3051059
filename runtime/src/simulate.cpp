// The simulators' model callbacks (from the registry or any QuantitySource), the gait-driven
// entry point with its accuracy check, and the trajectory CSV. The integrators are in
// simulate_kinematic.cpp, simulate_momentum.cpp and simulate_dynamic.cpp.
#include "locogen/runtime/simulate.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "locogen/runtime/text.h"
#include "simulate_internal.h"

namespace locogen::runtime {
namespace {

// Evaluates a bound quantity at (r, rdot, p, tau); null pointers for inputs it does not take.
Status Call(const BoundQuantity& q, const double* r, const double* rdot, const double* p, const double* tau,
            double* out, double* det = nullptr) {
  EvalArgs a;
  a.shape = r;
  a.shape_velocity = rdot;
  a.momentum = p;
  a.torque = tau;
  double unused = 0;
  return q(a, out, det ? det : &unused);
}

// p = E^T (M_xixi xi + M_xir rdot) and the residual omega_xi xi + omega_r rdot with the size of its
// terms (omega at theta = 0, where the world and body frames agree), from momentum-basis,
// lagrangian-matrix and (for k > 0) constraint-matrix.
Status MomentumOfBodyVelocity(const BoundQuantity& basis, const BoundQuantity& lagrangian,
                              const BoundQuantity& constraints, int s, int m, const double* r, const double* rdot,
                              const double* xi, double* p, double* residual, double* scale) {
  const int n = 3 + s, k = 3 - m;
  std::vector<double> E(static_cast<std::size_t>(3 * m)), M(static_cast<std::size_t>(n * n)),
      W(static_cast<std::size_t>(k * n)), v(static_cast<std::size_t>(n));
  for (int i = 0; i < 3; ++i) v[static_cast<std::size_t>(i)] = xi[i];
  for (int j = 0; j < s; ++j) v[static_cast<std::size_t>(3 + j)] = rdot[j];
  if (Call(basis, r, nullptr, nullptr, nullptr, E.data()) != Status::kOk ||
      Call(lagrangian, r, nullptr, nullptr, nullptr, M.data()) != Status::kOk ||
      (k > 0 && Call(constraints, r, nullptr, nullptr, nullptr, W.data()) != Status::kOk)) {
    return Status::kSingular;
  }
  const auto at = [](const std::vector<double>& a, int cols, int i, int j) {
    return a[static_cast<std::size_t>(i * cols + j)];
  };
  for (int a = 0; a < m; ++a) {
    p[a] = 0;
    for (int i = 0; i < 3; ++i) {
      double mu = 0;
      for (int j = 0; j < n; ++j) mu += at(M, n, i, j) * v[static_cast<std::size_t>(j)];
      p[a] += at(E, m, i, a) * mu;
    }
  }
  // The scale of a row's residual: |omega_xi| |xi| + |omega_r| |rdot| (not the sum of its own
  // terms, which a body velocity with a tiny component makes as small as the rounding).
  double xi_norm = 0, rdot_norm = 0;
  for (int j = 0; j < n; ++j) (j < 3 ? xi_norm : rdot_norm) += v[static_cast<std::size_t>(j)] * v[static_cast<std::size_t>(j)];
  for (int w = 0; w < k; ++w) {
    residual[w] = 0;
    double group = 0, shape = 0;
    for (int j = 0; j < n; ++j) {
      residual[w] += at(W, n, w, j) * v[static_cast<std::size_t>(j)];
      (j < 3 ? group : shape) += at(W, n, w, j) * at(W, n, w, j);
    }
    scale[w] = std::sqrt(group * xi_norm) + std::sqrt(shape * rdot_norm);
  }
  return Status::kOk;
}

void WireMotion(const QuantitySource& src, MotionCallbacks* m) {
  m->shape_dim = src.shape_dim;
  m->momentum_dim = src.momentum_dim;
  if (BoundQuantity bv = src.find("body-velocity")) {
    m->body_velocity = [bv](const double* r, const double* rdot, const double* p, double* xi, double* det) {
      return Call(bv, r, rdot, p, nullptr, xi, det);
    };
  }
  if (BoundQuantity c = src.find("center-of-mass")) {
    m->center_of_mass = [c](const double* r, double* out) { return Call(c, r, nullptr, nullptr, nullptr, out); };
  }
  if (src.momentum_dim == 0) return;
  if (BoundQuantity me = src.find("momentum-equation")) {
    m->momentum_equation = [me](const double* r, const double* rdot, const double* p, double* pdot) {
      return Call(me, r, rdot, p, nullptr, pdot);
    };
  }
  BoundQuantity basis = src.find("momentum-basis"), lagrangian = src.find("lagrangian-matrix"),
                constraints = src.find("constraint-matrix");
  if (basis && lagrangian && (constraints || src.momentum_dim == 3)) {
    const int s = src.shape_dim, mm = src.momentum_dim;
    m->momentum_of_body_velocity = [=](const double* r, const double* rdot, const double* xi, double* p,
                                       double* residual, double* scale) {
      return MomentumOfBodyVelocity(basis, lagrangian, constraints, s, mm, r, rdot, xi, p, residual, scale);
    };
  }
}

}  // namespace

QuantitySource RegistrySource(const ModelInfo& model, const std::vector<double>& params) {
  QuantitySource src;
  src.shape_dim = model.shape_dim;
  const QuantityInfo* basis = FindQuantity(model, "momentum-basis");
  src.momentum_dim = basis ? basis->cols : 0;
  const ModelInfo* info = &model;
  src.find = [info, params](std::string_view name) -> BoundQuantity {
    const QuantityInfo* q = FindQuantity(*info, name);
    if (q == nullptr) return {};
    const QuantityFn fn = q->eval;
    return [fn, params](const EvalArgs& args, double* out, double* det) {
      EvalArgs a = args;
      a.params = params.data();
      return fn(a, out, det);
    };
  };
  return src;
}

KinematicModel KinematicFromSource(const QuantitySource& src) {
  KinematicModel m;
  WireMotion(src, &m);
  if (BoundQuantity k = src.find("body-velocity-matrix")) {
    m.body_velocity_matrix = [k](const double* r, double* K, double* det) {
      return Call(k, r, nullptr, nullptr, nullptr, K, det);
    };
  }
  if (BoundQuantity h = src.find("height-function")) {
    m.height_function = [h](const double* r, double* H) { return Call(h, r, nullptr, nullptr, nullptr, H); };
  }
  return m;
}

KinematicModel FromRegistry(const ModelInfo& model, const std::vector<double>& params) {
  return KinematicFromSource(RegistrySource(model, params));
}

DynamicModel DynamicFromSource(const QuantitySource& src) {
  DynamicModel m;
  WireMotion(src, &m);
  BoundQuantity fd = src.find("forward-dynamics"), ke = src.find("kinetic-energy");
  if (!ke || !m.body_velocity || !m.center_of_mass || (src.momentum_dim > 0 && !m.momentum_equation)) return m;
  m.kinetic_energy = [ke](const double* r, const double* rdot, const double* p, double* T) {
    return Call(ke, r, rdot, p, nullptr, T);
  };
  if (fd && src.shape_dim > 0) {
    m.forward_dynamics = [fd](const double* r, const double* rdot, const double* p, const double* tau, double* rddot,
                              double* det) { return Call(fd, r, rdot, p, tau, rddot, det); };
  }
  return m;
}

DynamicModel DynamicFromRegistry(const ModelInfo& model, const std::vector<double>& params) {
  return DynamicFromSource(RegistrySource(model, params));
}

SimulationResult SimulateKinematic(const KinematicModel& model, const Gait& gait, const SimulationOptions& options) {
  if (options.periods < 1 || options.steps_per_period < 1 || !(options.period > 0) || !std::isfinite(options.period)) {
    throw std::invalid_argument("SimulateKinematic: periods and steps_per_period must be >= 1 and the period positive");
  }
  const std::size_t m = static_cast<std::size_t>(model.momentum_dim);
  bool finite = true;
  for (double v : options.initial_momentum) finite = finite && std::isfinite(v);
  if (!finite || (!options.initial_momentum.empty() && options.initial_momentum.size() != m)) {
    throw std::invalid_argument("SimulateKinematic: the initial momentum must have momentum_dim finite values");
  }
  if (m > 0 && (!model.body_velocity || !model.momentum_equation)) {
    throw std::invalid_argument(
        "SimulateKinematic: a system with momentum needs its body velocity and momentum "
        "equation (link masses)");
  }
  const auto run = [&](const SimulationOptions& o) {
    return m > 0 ? detail::SimulateWithMomentum(model, gait, o) : detail::SimulateWithoutMomentum(model, gait, o);
  };
  SimulationResult out = run(options);
  if (!options.estimate_error || out.singular) return out;
  // Richardson: with g_N = g + C N^-4, the error of g_N is (g_N - g_M) / (1 - (N/M)^4).
  SimulationOptions coarse = options;
  coarse.record = false;
  coarse.estimate_error = false;
  const int n = options.steps_per_period;
  coarse.steps_per_period = n >= 2 ? n / 2 : 2;
  const SimulationResult other = run(coarse);
  if (other.singular) return out;
  const double ratio = static_cast<double>(n) / coarse.steps_per_period;
  const double error =
      (out.net_displacement_world - other.net_displacement_world).norm() / std::abs(1 - std::pow(ratio, 4));
  const double scale = std::max(out.net_displacement_world.norm(), out.path_length);
  out.estimated_error = error == 0 ? 0 : error / scale;
  if (*out.estimated_error > kAccuracyTarget) {
    const double needed = std::ceil(n * std::pow(*out.estimated_error / kAccuracyTarget, 0.25));
    out.accuracy_warning = std::to_string(n) + " steps per period are too coarse for a relative accuracy of " +
                           detail::Num(kAccuracyTarget) + ": the estimated relative error of the net displacement is " +
                           detail::Num(*out.estimated_error) + " (against a run at " +
                           std::to_string(coarse.steps_per_period) + " steps per period); about " +
                           detail::Num(needed) + " steps per period would do";
  }
  return out;
}

std::string TrajectoryCsv(const SimulationResult& result, const std::vector<std::string>& shape_names) {
  const std::size_t m = result.trajectory.empty() ? result.momentum_final.size() : result.trajectory.front().p.size();
  std::ostringstream os;
  os << "t,x,y,theta";
  for (const std::string& n : shape_names) os << "," << n;
  os << ",xi_x,xi_y,xi_theta";
  for (std::size_t a = 1; a <= m; ++a) os << ",p" << a;
  os << "\n";
  const auto num = [](double v) { return FormatNumber(v); };
  for (const TrajectorySample& p : result.trajectory) {
    os << num(p.t) << "," << num(p.g(0)) << "," << num(p.g(1)) << "," << num(p.g(2));
    for (double v : p.r) os << "," << num(v);
    os << "," << num(p.xi(0)) << "," << num(p.xi(1)) << "," << num(p.xi(2));
    for (double v : p.p) os << "," << num(v);
    os << "\n";
  }
  return os.str();
}

}  // namespace locogen::runtime
