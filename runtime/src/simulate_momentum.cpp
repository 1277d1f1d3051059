// The gait integrator of a system with momentum: along the prescribed shape r(t), the momentum
// p by classical RK4 from the momentum equation and g by RKMK4 on the same four stages, with
// xi = K(r) rdot + Gamma(r) p at each stage.
#include <algorithm>
#include <cmath>
#include <limits>

#include "locogen/runtime/simulate.h"
#include "simulate_internal.h"

namespace locogen::runtime::detail {
namespace {

using Vec3 = Eigen::Vector3d;
using Vec = std::vector<double>;

class MomentumIntegrator {
 public:
  MomentumIntegrator(const KinematicModel& model, const Gait& gait, const SimulationOptions& options)
      : model_(model), gait_(gait), options_(options) {}

  SimulationResult Run() {
    long long n = 0;
    double h = 0;
    SimulationResult out = GaitRun(options_, &n, &h);
    const std::size_t m = static_cast<std::size_t>(model_.momentum_dim);
    Vec p = options_.initial_momentum.empty() ? Vec(m, 0.0) : options_.initial_momentum;
    Vec k1(m), k2(m), k3(m), k4(m), tmp(m);
    const auto axpy = [&](const Vec& k, double a) {
      for (std::size_t i = 0; i < m; ++i) tmp[i] = p[i] + a * k[i];
      return tmp.data();
    };
    Vec3 g = Vec3::Zero(), x1, x2, x3, x4;
    const Eigen::Vector2d com0 = WorldCenterOfMass(model_, gait_, 0, g, &r_);
    bool ok = Stage(0, p.data(), &x1, &k1);
    if (ok && options_.record) Record(&out, 0, g, x1, p);
    for (long long k = 0; ok && k < n; ++k) {
      const double t = static_cast<double>(k) * h;
      ok = Stage(t + 0.5 * h, axpy(k1, 0.5 * h), &x2, &k2) && Stage(t + 0.5 * h, axpy(k2, 0.5 * h), &x3, &k3) &&
           Stage(t + h, axpy(k3, h), &x4, &k4);
      if (!ok) break;
      RkmkStep(h, x1, x2, x3, x4, &g, &out.path_length);
      for (std::size_t i = 0; i < m; ++i) p[i] += h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
      ok = Stage(t + h, p.data(), &x1, &k1);
      if (ok && options_.record) Record(&out, t + h, g, x1, p);
    }
    if (ok) out.com_displacement = WorldCenterOfMass(model_, gait_, static_cast<double>(n) * h, g, &r_) - com0;
    out.body_velocity_final = x1;
    out.momentum_final = p;
    return EndRun(std::move(out), g, min_abs_det_, event_);
  }

 private:
  // xi and pdot at time t and momentum p; false (and the event) where they are not defined.
  bool Stage(double t, const double* p, Vec3* xi, Vec* pdot) {
    gait_.Evaluate(t, r_.data(), rdot_.data(), nullptr);
    for (std::size_t j = 0; j < r_.size(); ++j) {
      if (!std::isfinite(r_[j]) || !std::isfinite(rdot_[j])) return Stop(t, GaitUndefinedAt(gait_, t, {}), true);
    }
    double det = 0;
    const Status st = model_.body_velocity(r_.data(), rdot_.data(), p, xi->data(), &det);
    const Status sp = model_.momentum_equation(r_.data(), rdot_.data(), p, pdot->data());
    bool finite = std::isfinite(det);
    for (double v : *pdot) finite = finite && (sp != Status::kOk || std::isfinite(v));
    if (!finite || (st == Status::kOk && !xi->allFinite())) {
      return Stop(t,
                  "the body velocity or the momentum is not finite at t = " + Num(t) +
                      ": the parameters, the gait or the initial momentum are too large for double precision",
                  true);
    }
    min_abs_det_ = std::min(min_abs_det_, std::abs(det));
    if (st != Status::kOk || sp != Status::kOk) {
      return Stop(t,
                  "the gait meets the singular set at t = " + Num(t) + ", r = (" + NumList(r_) +
                      "): the wheel constraints lose rank there and the reconstruction is not defined",
                  false);
    }
    return true;
  }

  bool Stop(double t, const std::string& why, bool non_finite) {
    if (!event_) event_ = EventAt(gait_, t, &r_, why, non_finite);
    return false;
  }

  void Record(SimulationResult* out, double t, const Vec3& g, const Vec3& xi, const Vec& p) {
    gait_.Evaluate(t, r_.data(), nullptr, nullptr);
    out->trajectory.push_back({t, g, r_, xi, p});
  }

  const KinematicModel& model_;
  const Gait& gait_;
  const SimulationOptions& options_;
  Vec r_ = Vec(static_cast<std::size_t>(model_.shape_dim));
  Vec rdot_ = Vec(r_.size());
  double min_abs_det_ = std::numeric_limits<double>::infinity();
  std::optional<SingularEvent> event_;
};

}  // namespace

SimulationResult SimulateWithMomentum(const KinematicModel& model, const Gait& gait, const SimulationOptions& options) {
  MomentumIntegrator integrator(model, gait, options);
  return integrator.Run();
}

}  // namespace locogen::runtime::detail
