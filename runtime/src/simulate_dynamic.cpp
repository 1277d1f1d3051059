// The torque-driven simulator: Boost.Odeint's controlled Dormand-Prince 5(4) stepper on
// z = (r, rdot, p, work, Omega), where Omega is the Lie-algebra increment of the current step,
// g(t) = g_n exp(Omega(t)) with Omega' = dexp^{-1}_{-Omega}(xi) (exact on SE(2), below), folded
// into g after every accepted step (g <- g exp(Omega), Omega <- 0): g stays on the group exactly
// and the error control covers the motion on the group too.
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <boost/numeric/odeint/stepper/controlled_runge_kutta.hpp>
#include <boost/numeric/odeint/stepper/runge_kutta_dopri5.hpp>

#include "locogen/runtime/se2.h"
#include "locogen/runtime/simulate.h"
#include "simulate_internal.h"

namespace locogen::runtime {
namespace {

namespace odeint = boost::numeric::odeint;
using Vec3 = Eigen::Vector3d;
using State = std::vector<double>;
using detail::Num;

// dexp^{-1}_{-Omega}(x) = h(ad_Omega) x, h(z) = z / (1 - e^{-z}) = 1 + z/2 + z^2/12 - z^4/720 + ...
// On se(2), with Omega = (u, w) and x = (v, om) (translation, rotation), ad_Omega =
// [[w J, -J u], [0, 0]] (J the rotation by pi/2), so ad^k = [[(w J)^k, -(w J)^(k-1) J u], [0, 0]]
// and h(ad) = [[h(w J), -((h(w J) - I) / (w J)) J u], [0, 1]]. A real function of w J is
// Re f(i w) I + Im f(i w) J: h(i w) = (w/2) cot(w/2) + i w/2, so with a = (w/2) cot(w/2) and
// c = (1 - a) / w,
//   dexp^{-1}_{-Omega}(x) = (a v + (w/2) J v - (om/2) J u + om c u, om).
// The steps keep |w| below about 1 rad (the series is used for |w| < 1e-2).
Vec3 DexpInvExact(const Vec3& omega, const Vec3& x) {
  const double w = omega(2), om = x(2);
  double a, c;
  if (std::abs(w) < 1e-2) {
    const double w2 = w * w;
    a = 1 - w2 / 12 - w2 * w2 / 720 - w2 * w2 * w2 / 30240;
    c = w / 12 + w * w2 / 720 + w * w2 * w2 / 30240;
  } else {
    a = 0.5 * w / std::tan(0.5 * w);
    c = (1 - a) / w;
  }
  const Eigen::Vector2d u = omega.head<2>(), v = x.head<2>();
  const Eigen::Vector2d Jv(-v(1), v(0)), Ju(-u(1), u(0));
  const Eigen::Vector2d t = a * v + 0.5 * w * Jv - 0.5 * om * Ju + om * c * u;
  return Vec3(t(0), t(1), om);
}

// A right-hand side that is not defined (thrown out of the stepper: the step is retried smaller).
struct RhsFailure {
  SingularEvent event;
};

// Odeint's default error checker (max-norm of err_i / (abs + rel (|z_i| + h |z_i'|))) that also
// records the value of the last step and treats a NaN error (a non-finite trial stage) as a
// rejection.
class RecordingErrorChecker {
 public:
  using value_type = double;
  using algebra_type = odeint::range_algebra;
  using operations_type = odeint::default_operations;

  RecordingErrorChecker(double abs_tol, double rel_tol, double* last) : checker_(abs_tol, rel_tol), last_(last) {}

  template <class S, class D, class E, class T>
  double error(algebra_type& algebra, const S& x_old, const D& dxdt_old, E& x_err, T dt) const {
    double e = checker_.error(algebra, x_old, dxdt_old, x_err, dt);
    if (!(e <= std::numeric_limits<double>::max())) e = std::numeric_limits<double>::infinity();
    *last_ = e;
    return e;
  }

 private:
  odeint::default_error_checker<double, algebra_type, operations_type> checker_;
  double* last_;
};

using Stepper = odeint::runge_kutta_dopri5<State>;
using Controlled = odeint::controlled_runge_kutta<Stepper, RecordingErrorChecker>;

class DynamicIntegrator {
 public:
  DynamicIntegrator(const DynamicModel& model, const TorqueLaw& torque, const DynamicOptions& options)
      : model_(model),
        torque_(torque),
        options_(options),
        s_(static_cast<std::size_t>(model.shape_dim)),
        m_(static_cast<std::size_t>(model.momentum_dim)),
        work_(2 * s_ + m_),
        omega_(work_ + 1),
        tau_(s_),
        rddot_(s_),
        pdot_(m_) {}

  DynamicResult Run() {
    DynamicResult out;
    out.steps = options_.steps;
    out.periods = 0;
    State z(omega_ + 3, 0.0), dz(z.size()), z_new(z.size()), dz_new(z.size());
    for (std::size_t j = 0; j < s_; ++j) {
      z[j] = options_.initial_shape[j];
      z[s_ + j] = options_.initial_shape_velocity[j];
    }
    for (std::size_t a = 0; a < options_.initial_momentum.size(); ++a) z[2 * s_ + a] = options_.initial_momentum[a];
    std::vector<double> c(2);
    model_.center_of_mass(z.data(), c.data());
    const Eigen::Vector2d com0(c[0], c[1]);
    out.energy_initial = Energy(z);
    Vec3 g = Vec3::Zero();
    double t = 0;
    const auto record = [&](double at) {
      if (!options_.record) return;
      out.trajectory.push_back({at, g, State(z.begin(), z.begin() + Off(s_)), Xi(dz),
                                State(z.begin() + Off(2 * s_), z.begin() + Off(work_))});
    };
    bool ok = Evaluate(z, dz, 0, &out);
    if (ok) record(0);
    double last_error = 0, largest_step = 0;
    Controlled stepper(RecordingErrorChecker(options_.absolute_tolerance, options_.relative_tolerance, &last_error));
    const auto sys = [this](const State& x, State& dx, double at) { Rhs(x, dx, at); };
    const double h_out = options_.duration / options_.steps;
    double dt = h_out;
    for (int k = 1; ok && k <= options_.steps; ++k) {
      const double t_end = k == options_.steps ? options_.duration : k * h_out;
      while (ok && t < t_end) {
        if (evaluations_ + kStages > options_.max_evaluations) {
          // A step size still near the largest the run has taken, and not tiny against the output
          // interval: a long run, not a stiff or blowing-up one.
          const bool steady = dt >= 0.01 * largest_step && dt >= 1e-6 * h_out;
          const double needed = static_cast<double>(evaluations_) * options_.duration / std::max(t, dt);
          Stop(&out, t, z,
               steady ? "the run is longer than the work bound: " + std::to_string(evaluations_) +
                            " evaluations reached at t = " + Num(t) + " of --duration " + Num(options_.duration) +
                            " at a steady step size of " + Num(dt) + " s (not stiff); about " + Num(needed) +
                            " evaluations would finish it: raise the bound or shorten the run"
                      : "stiff or blowing-up input: " + std::to_string(evaluations_) + " evaluations reached at t = " +
                            Num(t) + " (step size " + Num(dt) + " s, down from " + Num(largest_step) + " s)");
          ok = false;
          break;
        }
        // Keep the rotation of one step below about 1 rad (DexpInvExact) and land on t_end.
        const double spin = std::abs(dz[omega_ + 2]);
        double step = std::min(dt, spin > 0 ? 1 / spin : dt);
        const bool landing = step >= t_end - t;
        if (landing) step = t_end - t;
        if (step <= 64 * std::numeric_limits<double>::epsilon() * std::max(std::abs(t), options_.duration)) {
          StopUnderflow(&out, t, z, step);
          ok = false;
          break;
        }
        double t_try = t, tried = step;
        odeint::controlled_step_result result;
        try {
          result = stepper.try_step(sys, z, dz, t_try, z_new, dz_new, tried);
        } catch (const RhsFailure& f) {
          failure_ = f.event;
          dt = step / 2;
          continue;
        }
        if (result == odeint::fail) {
          dt = tried;
          continue;
        }
        // Accepted: fold the increment into g; the new derivative's increment part is xi itself.
        if (!landing) largest_step = std::max(largest_step, t_try - t);
        t = landing ? t_end : t_try;
        dt = landing ? std::max(tried, dt) : tried;
        const Vec3 next =
            se2::Compose<double>(g, se2::Exp<double>(Vec3(z_new[omega_], z_new[omega_ + 1], z_new[omega_ + 2])));
        out.path_length += (next.head<2>() - g.head<2>()).norm();
        g = next;
        z.swap(z_new);
        dz.swap(dz_new);
        for (int i = 0; i < 3; ++i) {
          z[omega_ + static_cast<std::size_t>(i)] = 0;
          dz[omega_ + static_cast<std::size_t>(i)] = last_xi_(i);
        }
        ++out.steps_taken;
        out.max_error_estimate = std::max(out.max_error_estimate, last_error * options_.relative_tolerance);
      }
      if (ok) record(t);
    }
    out.net_displacement_body = g;
    out.net_displacement_world = g;
    out.min_abs_determinant = min_abs_det_;
    out.evaluations = evaluations_;
    out.work = z[work_];
    out.energy_final = Energy(z);
    out.final_shape.assign(z.begin(), z.begin() + Off(s_));
    out.final_shape_velocity.assign(z.begin() + Off(s_), z.begin() + Off(2 * s_));
    out.momentum_final.assign(z.begin() + Off(2 * s_), z.begin() + Off(work_));
    out.body_velocity_final = Xi(dz);
    model_.center_of_mass(z.data(), c.data());
    out.com_displacement = se2::Compose<double>(g, Vec3(c[0], c[1], 0)).head<2>() - com0;
    return out;
  }

 private:
  static constexpr long long kStages = 6;  // right-hand sides per Dormand-Prince step (FSAL)

  static std::ptrdiff_t Off(std::size_t i) { return static_cast<std::ptrdiff_t>(i); }

  // The body velocity in a derivative at Omega = 0.
  Vec3 Xi(const State& dz) const { return Vec3(dz[omega_], dz[omega_ + 1], dz[omega_ + 2]); }

  double Energy(const State& z) const {
    double T = 0;
    model_.kinetic_energy(z.data(), z.data() + s_, m_ ? z.data() + 2 * s_ : nullptr, &T);
    return T;
  }

  // The initial derivative: false (and the event) if it is not defined.
  bool Evaluate(const State& z, State& dz, double t, DynamicResult* out) {
    try {
      Rhs(z, dz, t);
      return true;
    } catch (const RhsFailure& f) {
      out->singular = f.event;
      return false;
    }
  }

  [[noreturn]] void Fail(double t, const State& at, const std::string& why, bool non_finite = false) const {
    SingularEvent e;
    e.t = t;
    e.non_finite = non_finite;
    e.r.assign(at.begin(), at.begin() + Off(s_));
    bool finite = true;
    for (double v : e.r) finite = finite && std::isfinite(v);
    e.message = why + " at t = " + Num(t) + (finite && s_ ? ", r = (" + detail::NumList(e.r) + ")" : std::string());
    throw RhsFailure{e};
  }

  // dz/dt at (t, z); throws RhsFailure where it is not defined.
  void Rhs(const State& z, State& dz, double t) {
    ++evaluations_;
    for (double v : z) {
      if (!std::isfinite(v)) {
        Fail(t, z,
             "the state is no longer finite (the integration diverged: the torques or velocities are too "
             "large)",
             true);
      }
    }
    const double* r = z.data();
    const double* rdot = r + s_;
    const double* p = m_ ? r + 2 * s_ : nullptr;
    double power = 0, det = 0;
    if (s_) {
      torque_(t, r, rdot, tau_.data());
      for (double v : tau_) {
        if (!std::isfinite(v)) Fail(t, z, "the torque law is not finite", true);
      }
      const Status st = model_.forward_dynamics(r, rdot, p, tau_.data(), rddot_.data(), &det);
      bool finite = std::isfinite(det);
      for (double v : rddot_) finite = finite && (st != Status::kOk || std::isfinite(v));
      if (!finite) {
        Fail(t, z,
             "the shape acceleration is not finite (the integration diverged, or the parameters, velocities "
             "or torques are too large for double precision)",
             true);
      }
      if (st != Status::kOk)
        Fail(t, z, "the state meets the singular set (the mass matrix is unbounded or not invertible)");
      min_abs_det_ = std::min(min_abs_det_, std::abs(det));
      for (std::size_t j = 0; j < s_; ++j) power += tau_[j] * rdot[j];
    }
    if (m_) {
      const Status st = model_.momentum_equation(r, rdot, p, pdot_.data());
      bool finite = true;
      for (double v : pdot_) finite = finite && std::isfinite(v);
      if (st != Status::kOk) Fail(t, z, "the state meets the singular set (the momentum equation is not defined)");
      if (!finite) Fail(t, z, "the momentum rate is not finite (the momentum or velocities are too large)", true);
    }
    Vec3 xi;
    double bdet = 0;
    if (model_.body_velocity(r, rdot, p, xi.data(), &bdet) != Status::kOk)
      Fail(t, z, "the state meets the singular set");
    if (!xi.allFinite()) {
      Fail(t, z, "the body velocity is not finite (the parameters or velocities are too large for double precision)",
           true);
    }
    if (!s_) min_abs_det_ = std::min(min_abs_det_, std::abs(bdet));
    dz.assign(z.size(), 0.0);
    for (std::size_t j = 0; j < s_; ++j) {
      dz[j] = rdot[j];
      dz[s_ + j] = rddot_[j];
    }
    for (std::size_t a = 0; a < m_; ++a) dz[2 * s_ + a] = pdot_[a];
    dz[work_] = power;
    const Vec3 d_omega = DexpInvExact(Vec3(z[omega_], z[omega_ + 1], z[omega_ + 2]), xi);
    for (int i = 0; i < 3; ++i) dz[omega_ + static_cast<std::size_t>(i)] = d_omega(i);
    last_xi_ = xi;
  }

  void Stop(DynamicResult* out, double t, const State& z, const std::string& why) const {
    SingularEvent e;
    e.t = t;
    e.r.assign(z.begin(), z.begin() + Off(s_));
    e.work_bound = true;
    e.message = why;
    out->singular = e;
  }

  // The step size fell to the rounding level of t: report the failure that stopped the steps
  // there if there was one (a torque that is undefined, the singular set), else stiffness.
  void StopUnderflow(DynamicResult* out, double t, const State& z, double step) const {
    if (failure_ && failure_->t >= t) {
      out->singular = failure_;
      out->singular->message = "the integration cannot pass t = " + Num(t) + ": " + failure_->message;
      return;
    }
    Stop(out, t, z, "stiff or blowing-up input: the step size fell to " + Num(step) + " s at t = " + Num(t));
  }

  const DynamicModel& model_;
  const TorqueLaw& torque_;
  const DynamicOptions& options_;
  std::size_t s_, m_, work_, omega_;  // sizes and offsets into the state
  std::vector<double> tau_, rddot_, pdot_;
  long long evaluations_ = 0;
  double min_abs_det_ = std::numeric_limits<double>::infinity();
  Vec3 last_xi_ = Vec3::Zero();           // the body velocity of the last right-hand side
  std::optional<SingularEvent> failure_;  // the last right-hand side that was not defined
};

}  // namespace

DynamicResult SimulateDynamic(const DynamicModel& model, const TorqueLaw& torque, const DynamicOptions& options) {
  const std::size_t s = static_cast<std::size_t>(model.shape_dim), m = static_cast<std::size_t>(model.momentum_dim);
  if (options.steps < 1 || !(options.duration > 0) || !std::isfinite(options.duration) ||
      options.initial_shape.size() != s || options.initial_shape_velocity.size() != s ||
      (!options.initial_momentum.empty() && options.initial_momentum.size() != m)) {
    throw std::invalid_argument(
        "SimulateDynamic: steps must be >= 1, the duration finite and positive, and the "
        "initial shape and shape velocity must have shape_dim values (the momentum "
        "momentum_dim or none)");
  }
  for (const std::vector<double>* v :
       {&options.initial_shape, &options.initial_shape_velocity, &options.initial_momentum}) {
    for (double x : *v) {
      if (!std::isfinite(x)) throw std::invalid_argument("SimulateDynamic: the initial state must be finite");
    }
  }
  if ((s && (!model.forward_dynamics || !torque)) || !model.kinetic_energy || !model.body_velocity ||
      (m && !model.momentum_equation) || !(options.relative_tolerance > 0) || !(options.absolute_tolerance > 0)) {
    throw std::invalid_argument(
        "SimulateDynamic: the model has no dynamics (or no torque law), or a tolerance is "
        "not positive");
  }
  DynamicIntegrator integrator(model, torque, options);
  return integrator.Run();
}

}  // namespace locogen::runtime
