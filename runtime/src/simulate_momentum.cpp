// The gait integrator of a system with momentum: along the prescribed shape r(t), the momentum
// p by classical RK4 from the momentum equation and g by RKMK4 on the same four stages, with
// xi = K(r) rdot + Gamma(r) p at each stage. The path between stages is watched for the singular
// set: a sign change of the constraint determinant, or a local minimum of |det| along the path
// that refines to zero (a rank drop where det touches 0, e.g. a two-wheel system's |E|^2 where
// the rows become parallel), stops the run there; the steps would otherwise straddle it and
// integrate a pole.
#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "locogen/runtime/minimize.h"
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
    if (ok) ok = Watch(0);
    if (ok && options_.record) Record(&out, 0, g, x1, p);
    for (long long k = 0; ok && k < n; ++k) {
      const double t = static_cast<double>(k) * h;
      ok = Stage(t + 0.5 * h, axpy(k1, 0.5 * h), &x2, &k2) && Watch(t + 0.5 * h) &&
           Stage(t + 0.5 * h, axpy(k2, 0.5 * h), &x3, &k3) && Stage(t + h, axpy(k3, h), &x4, &k4) && Watch(t + h);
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
    stage_det_ = det;
    if (st != Status::kOk || sp != Status::kOk) {
      return Stop(t, Meets(t, "meets"), false);
    }
    return true;
  }

  // The constraint determinant along the path at time t (NaN where it cannot be evaluated).
  double Det(double t) {
    gait_.Evaluate(t, r_.data(), nullptr, nullptr);
    double det = NAN;
    model_.body_velocity(r_.data(), zeros_.data(), zeros_.data(), xi_.data(), &det);
    return det;
  }

  // Takes det at t from the stage just evaluated there (the stages' times, in order) and stops
  // the run where the path between the last samples meets the singular set: det changes sign
  // (the crossing, bisected), or |det| has a local minimum at the previous sample that golden
  // sections along the path refine to at most 1e-12 of its neighbours' (the path passes within
  // about 1e-6 of a sample spacing of a zero of even order).
  bool Watch(double t) {
    const double d = stage_det_;
    if (!std::isfinite(d)) return true;  // Stage reports what is not finite
    if (!samples_.empty() && samples_.back().first == t) return true;
    samples_.push_back({t, d});
    if (samples_.size() > 3) samples_.erase(samples_.begin());
    if (samples_.size() >= 2) {
      const auto [ta, da] = samples_[samples_.size() - 2];
      if ((da > 0 && d < 0) || (da < 0 && d > 0)) {
        double lo = ta, hi = t;
        for (int it = 0; it < 60 && hi - lo > 0; ++it) {
          const double mid = 0.5 * (lo + hi);
          const double dm = Det(mid);
          ((dm > 0) == (da > 0) ? lo : hi) = mid;
        }
        return Stop(0.5 * (lo + hi), Meets(0.5 * (lo + hi), "crosses"), false);
      }
    }
    if (samples_.size() == 3) {
      const auto [t0, d0] = samples_[0];
      const double d1 = samples_[1].second;
      if (std::abs(d1) <= std::abs(d0) && std::abs(d1) <= std::abs(d)) {
        const double at = GoldenSectionMinimum([&](double u) { return std::abs(Det(u)); }, t0, t, 80);
        const double m = std::min(std::abs(Det(at)), std::abs(d1));
        min_abs_det_ = std::min(min_abs_det_, m);
        if (m <= 1e-12 * std::max(std::abs(d0), std::abs(d))) return Stop(at, Meets(at, "meets"), false);
      }
    }
    return true;
  }

  std::string Meets(double t, const char* verb) {
    gait_.Evaluate(t, r_.data(), nullptr, nullptr);
    return std::string("the gait ") + verb + " the singular set at t = " + Num(t) + ", r = (" + NumList(r_) +
           "): the wheel constraints lose rank there and the reconstruction is not defined";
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
  double stage_det_ = NAN;                          // det at the last stage
  std::vector<std::pair<double, double>> samples_;  // the last (t, det) along the path
  Vec zeros_ = Vec(std::max<std::size_t>(r_.size(), static_cast<std::size_t>(model_.momentum_dim)), 0.0);
  Vec3 xi_;
};

}  // namespace

SimulationResult SimulateWithMomentum(const KinematicModel& model, const Gait& gait, const SimulationOptions& options) {
  MomentumIntegrator integrator(model, gait, options);
  return integrator.Run();
}

}  // namespace locogen::runtime::detail
