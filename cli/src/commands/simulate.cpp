#include <cmath>
#include <fstream>
#include <iostream>
#include <numbers>

#include <CLI/CLI.hpp>

#include "commands.h"
#include "gait_file.h"
#include "locogen/runtime/expression.h"
#include "locogen/runtime/simulate.h"

namespace locogen::cli {

std::unique_ptr<runtime::Gait> OpenGait(const ModelHandle& m, const std::string& text, const std::string& file) {
  if (text.empty() == file.empty()) throw UsageError("give exactly one of --gait TEXT or --gait-file FILE");
  if (!file.empty()) return ReadGaitFile(file, m.shape_names());
  try {
    return std::make_unique<runtime::ExpressionGait>(runtime::ExpressionGait::Parse(text, m.shape_names()));
  } catch (const runtime::ExpressionError& e) {
    throw UsageError("--gait: " + runtime::FormatExpressionError(text, e));
  }
}

namespace {

Json Array(const double* v, std::size_t n) { return std::vector<double>(v, v + n); }

// The displacements both simulations report (SimulationResult, DynamicResult).
template <typename Result>
void RequireFiniteDisplacements(const Result& r) {
  RequireFinite(r.net_displacement_body.data(), 3, "net displacement");
  RequireFinite(r.net_displacement_world.data(), 3, "net displacement");
  RequireFinite(r.com_displacement.data(), 2, "centre-of-mass displacement");
}

// Appends the members both simulations print: displacements, path length and the smallest
// |determinant| met.
template <typename Result>
void AppendMotion(const Result& r, Json& out) {
  out["net_displacement_body"] = Array(r.net_displacement_body.data(), 3);
  out["net_displacement_world"] = Array(r.net_displacement_world.data(), 3);
  out["com_displacement"] = Array(r.com_displacement.data(), 2);
  out["path_length"] = r.path_length;
  out["min_abs_determinant"] = r.min_abs_determinant;
}

// The integrator's account of an adaptive (torque-driven or free) run.
void AppendWork(const runtime::DynamicResult& r, Json& out) {
  out["steps_taken"] = r.steps_taken;
  out["evaluations"] = r.evaluations;
  out["max_error_estimate"] = r.max_error_estimate;
}

std::vector<std::string> TorqueNames(int s) {
  std::vector<std::string> names;
  for (int j = 1; j <= s; ++j) names.push_back("tau" + std::to_string(j));
  return names;
}

// A stop that is not at the singular set (undefined gait or torque, overflow, the work bound) is
// bad input.
[[noreturn]] void ThrowStop(const runtime::SingularEvent& e) {
  if (e.work_bound) throw UsageError(e.message + " (the work bound is --max-evaluations)");
  if (e.non_finite) throw UsageError(e.message);
  throw SingularError(e.message);
}

void WriteTrajectory(const SimulateArgs& a, const runtime::SimulationResult& r, const ModelHandle& m) {
  if (a.out.empty()) return;
  std::ofstream f(a.out);
  f << runtime::TrajectoryCsv(r, m.shape_names());
  if (!f) throw UsageError("cannot write " + a.out);
}

constexpr int kMaxSteps = 10000000;

void CheckSteps(int steps) {
  if (steps < 1 || steps > kMaxSteps) throw UsageError("--steps must be in 1.." + std::to_string(kMaxSteps));
}

constexpr double kMaxEvaluationsLimit = 1e10;

long long MaxEvaluations(const SimulateArgs& a) {
  if (a.max_evaluations.empty()) return runtime::kDefaultMaxEvaluations;
  const double v = ParseNumber(a.max_evaluations, "--max-evaluations");
  if (!(v >= 1 && v <= kMaxEvaluationsLimit) || v != std::floor(v)) {
    throw UsageError("--max-evaluations must be a whole number in 1..1e10");
  }
  return static_cast<long long>(v);
}

// p(0) from --initial-momentum or --initial-body-velocity at the initial shape and shape
// velocity; empty (from rest) if neither is given. Exits 2 for a model without momentum and for a
// body velocity the wheel constraints do not allow.
std::vector<double> InitialMomentum(const SimulateArgs& a, const ModelHandle& m, const runtime::MotionCallbacks& cb,
                                    const std::vector<double>& r0, const std::vector<double>& rdot0) {
  if (a.initial_momentum.empty() && a.initial_body_velocity.empty()) return {};
  const int md = cb.momentum_dim;
  if (md == 0) {
    throw UsageError("model " + m.name() +
                     " has no momentum (three wheel constraints: a principally kinematic "
                     "system), so --initial-momentum and --initial-body-velocity do not apply");
  }
  if (!a.initial_momentum.empty() && !a.initial_body_velocity.empty()) {
    throw UsageError("give at most one of --initial-momentum and --initial-body-velocity");
  }
  if (!a.initial_momentum.empty()) {
    std::vector<double> p = ParseList(a.initial_momentum, "--initial-momentum");
    if (static_cast<int>(p.size()) != md) {
      throw UsageError("--initial-momentum needs " + std::to_string(md) + " values (model " + m.name() + ")");
    }
    return p;
  }
  const std::vector<double> xi = ParseList(a.initial_body_velocity, "--initial-body-velocity");
  if (xi.size() != 3) throw UsageError("--initial-body-velocity needs 3 values (xi_x, xi_y, xi_theta)");
  if (!cb.momentum_of_body_velocity) throw UsageError("model " + m.name() + " has no Lagrangian (no link masses)");
  std::vector<double> p(static_cast<std::size_t>(md)), residual(static_cast<std::size_t>(3 - md)),
      scale(residual.size());
  if (cb.momentum_of_body_velocity(r0.data(), rdot0.data(), xi.data(), p.data(), residual.data(), scale.data()) !=
      runtime::Status::kOk) {
    throw SingularError("the initial shape is singular: the momentum of --initial-body-velocity is not defined");
  }
  RequireFinite(p.data(), p.size(), "initial momentum");
  for (std::size_t w = 0; w < residual.size(); ++w) {
    if (!(std::abs(residual[w]) <= 1e-9 * scale[w])) {
      Json res = residual;
      throw UsageError(
          "--initial-body-velocity violates the wheel constraints: omega_xi xi + omega_r rdot = " + DumpJson(res) +
          " (must be 0) at the initial shape; the admissible body velocities at "
          "rdot are K rdot + Gamma p (quantities body-velocity-matrix, momentum-connection)");
    }
  }
  return p;
}

void RejectShapeOptions(const SimulateArgs& a) {
  if (!a.initial_shape.empty() || !a.initial_shape_velocity.empty()) {
    throw UsageError("the model has no shape variables: --initial-shape and --initial-shape-velocity do not apply");
  }
}

[[noreturn]] void ThrowNoDynamics(const ModelHandle& m) {
  throw UsageError("model " + m.name() + " has no dynamics (no link masses or Lagrangian in its spec)");
}

// The options of a run over --duration (torque-driven, or without shape variables).
runtime::DynamicOptions DurationOptions(const SimulateArgs& a) {
  if (!(a.duration > 0) || !std::isfinite(a.duration) || a.duration > 1e6) {
    throw UsageError("--duration must be a positive number of seconds (at most 1e6)");
  }
  CheckSteps(a.steps);
  if (a.periods != 1) throw UsageError("--periods applies to --gait only; a torque-driven run lasts --duration");
  runtime::DynamicOptions opt;
  opt.duration = a.duration;
  opt.steps = a.steps;
  opt.record = !a.out.empty();
  opt.max_evaluations = MaxEvaluations(a);
  return opt;
}

// Runs the adaptive simulator; the CSV, then exit 2 or 3 if the run stopped early or its result
// is not finite.
runtime::DynamicResult RunDuration(const SimulateArgs& a, const ModelHandle& m, const runtime::DynamicModel& dm,
                                   const runtime::TorqueLaw& law, const runtime::DynamicOptions& opt) {
  runtime::DynamicResult r = runtime::SimulateDynamic(dm, law, opt);
  WriteTrajectory(a, r, m);
  if (r.singular) ThrowStop(*r.singular);
  RequireFiniteDisplacements(r);
  RequireFinite(r.body_velocity_final.data(), 3, "final body velocity");
  RequireFinite(r.momentum_final.data(), r.momentum_final.size(), "final momentum");
  for (double v : {r.path_length, r.min_abs_determinant, r.energy_initial, r.energy_final, r.work}) {
    RequireFinite(&v, 1, "result");
  }
  return r;
}

int CmdSimulateTorque(const SimulateArgs& a, ModelHandle& m) {
  const int s = static_cast<int>(m.shape_names().size());
  if (!a.gait.empty() || !a.gait_file.empty()) throw UsageError("give either --gait/--gait-file or --torque, not both");
  runtime::DynamicOptions opt = DurationOptions(a);
  const std::vector<double> params = Params(m, a.params);
  const runtime::DynamicModel dm = m.Dynamic(params);
  if (!dm.forward_dynamics) ThrowNoDynamics(m);
  std::vector<runtime::Expression> tau_expr;
  try {
    tau_expr = runtime::ParseAssignments(a.torque, TorqueNames(s));
  } catch (const runtime::ExpressionError& e) {
    throw UsageError("--torque: " + runtime::FormatExpressionError(a.torque, e));
  }
  opt.initial_shape = a.initial_shape.empty() ? std::vector<double>(static_cast<std::size_t>(s), 0.0)
                                              : ParseList(a.initial_shape, "--initial-shape");
  opt.initial_shape_velocity = a.initial_shape_velocity.empty()
                                   ? std::vector<double>(static_cast<std::size_t>(s), 0.0)
                                   : ParseList(a.initial_shape_velocity, "--initial-shape-velocity");
  if (static_cast<int>(opt.initial_shape.size()) != s || static_cast<int>(opt.initial_shape_velocity.size()) != s) {
    throw UsageError("--initial-shape and --initial-shape-velocity need " + std::to_string(s) + " values");
  }
  opt.initial_momentum = InitialMomentum(a, m, dm, opt.initial_shape, opt.initial_shape_velocity);
  const auto law = [&tau_expr](double t, const double*, const double*, double* tau) {
    for (std::size_t j = 0; j < tau_expr.size(); ++j) tau[j] = tau_expr[j].Eval(&t);
  };
  const runtime::DynamicResult r = RunDuration(a, m, dm, law, opt);
  RequireFinite(r.final_shape.data(), r.final_shape.size(), "final shape");
  RequireFinite(r.final_shape_velocity.data(), r.final_shape_velocity.size(), "final shape velocity");
  Json out{{"model", m.name()},
           {"torque", a.torque},
           {"duration", a.duration},
           {"periods", a.duration / (2 * std::numbers::pi)},
           {"steps", r.steps}};
  AppendMotion(r, out);
  out["final_shape"] = r.final_shape;
  out["final_shape_velocity"] = r.final_shape_velocity;
  out["energy_initial"] = r.energy_initial;
  out["energy_final"] = r.energy_final;
  out["work"] = r.work;
  if (dm.momentum_dim > 0) out["momentum_final"] = r.momentum_final;
  AppendWork(r, out);
  Print(out);
  return 0;
}

// A model without shape variables (the Chaplygin sleigh): (g, p) from an initial body velocity
// or momentum for --duration.
int CmdSimulateFree(const SimulateArgs& a, ModelHandle& m) {
  RejectShapeOptions(a);
  if (a.duration == 0) {
    throw UsageError("model " + m.name() +
                     " has no shape variables: simulate it with --duration T and "
                     "--initial-body-velocity XI (or --initial-momentum P)");
  }
  runtime::DynamicOptions opt = DurationOptions(a);
  const runtime::DynamicModel dm = m.Dynamic(Params(m, a.params));
  if (!dm.kinetic_energy) ThrowNoDynamics(m);
  opt.initial_momentum = InitialMomentum(a, m, dm, {}, {});
  const runtime::DynamicResult r = RunDuration(a, m, dm, nullptr, opt);
  Json out{{"model", m.name()}, {"duration", a.duration}, {"steps", r.steps}};
  out["net_displacement_world"] = Array(r.net_displacement_world.data(), 3);
  out["body_velocity_final"] = Array(r.body_velocity_final.data(), 3);
  out["momentum_final"] = r.momentum_final;
  out["energy_initial"] = r.energy_initial;
  out["energy_final"] = r.energy_final;
  AppendWork(r, out);
  Print(out);
  return 0;
}

int CmdSimulateGait(const SimulateArgs& a, ModelHandle& m) {
  if (!a.initial_shape.empty() || !a.initial_shape_velocity.empty() || a.duration != 0) {
    throw UsageError(
        "--initial-shape, --initial-shape-velocity and --duration apply to --torque only (and "
        "--duration to a model without shape variables)");
  }
  if (!a.max_evaluations.empty()) {
    throw UsageError(
        "--max-evaluations applies to --torque and --duration runs (a gait run takes --periods x "
        "--steps steps)");
  }
  if (a.periods < 1 || a.periods > 100000) throw UsageError("--periods must be in 1..100000");
  CheckSteps(a.steps);
  if (static_cast<long long>(a.periods) * a.steps > kMaxTotalSteps) {
    throw UsageError("--periods x --steps is " + std::to_string(static_cast<long long>(a.periods) * a.steps) +
                     " steps; at most " + std::to_string(kMaxTotalSteps) + " are allowed");
  }
  const std::unique_ptr<runtime::Gait> gait = OpenGait(m, a.gait, a.gait_file);
  const std::vector<double> params = Params(m, a.params);
  const runtime::KinematicModel km = m.Kinematic(params);
  if (km.momentum_dim > 0 && (!km.body_velocity || !km.momentum_equation)) ThrowNoDynamics(m);
  runtime::SimulationOptions opt;
  opt.periods = a.periods;
  opt.steps_per_period = a.steps;
  opt.record = !a.out.empty();
  opt.estimate_error = true;
  std::vector<double> r0(static_cast<std::size_t>(km.shape_dim)), rdot0(r0.size());
  gait->Evaluate(0, r0.data(), rdot0.data(), nullptr);
  if (const std::string problem = runtime::GaitUndefinedAt(*gait, 0, m.shape_names()); !problem.empty()) {
    throw UsageError(problem);
  }
  opt.initial_momentum = InitialMomentum(a, m, km, r0, rdot0);
  const runtime::SimulationResult r = runtime::SimulateKinematic(km, *gait, opt);
  WriteTrajectory(a, r, m);
  if (r.singular) ThrowStop(*r.singular);
  RequireFiniteDisplacements(r);
  RequireFinite(&r.path_length, 1, "path length");
  RequireFinite(&r.min_abs_determinant, 1, "minimum determinant");
  Json out{{"model", m.name()}, {"gait", gait->Describe()}, {"periods", r.periods}, {"steps", r.steps}};
  AppendMotion(r, out);
  out["removable_crossings"] = r.removable_crossings;
  if (const auto stokes = runtime::StokesPrediction(km, *gait)) {
    const Eigen::Vector3d per_run = *stokes * r.periods;
    RequireFinite(per_run.data(), 3, "Stokes prediction");
    out["stokes_prediction_body"] = Array(per_run.data(), 3);
  }
  if (km.momentum_dim > 0) {
    RequireFinite(r.momentum_final.data(), r.momentum_final.size(), "final momentum");
    RequireFinite(r.body_velocity_final.data(), 3, "final body velocity");
    out["momentum_final"] = r.momentum_final;
    out["body_velocity_final"] = Array(r.body_velocity_final.data(), 3);
  }
  if (!r.accuracy_warning.empty()) {
    std::cerr << "locogen: warning: " << r.accuracy_warning << "\n";
    out["accuracy_warning"] = r.accuracy_warning;
  }
  Print(out);
  return 0;
}

}  // namespace

int RunSimulate(const SimulateArgs& a) {
  auto m = Open(a.model, a.spec);
  const bool driven = !a.torque.empty() || !a.gait.empty() || !a.gait_file.empty();
  if (m->shape_names().empty()) {
    if (driven) {
      throw UsageError("model " + m->name() +
                       " has no shape variables: no --gait or --torque; simulate it with "
                       "--duration T and --initial-body-velocity XI (or --initial-momentum P)");
    }
    return CmdSimulateFree(a, *m);
  }
  if (!a.torque.empty()) return CmdSimulateTorque(a, *m);
  return CmdSimulateGait(a, *m);
}

CLI::App* AddSimulateCommand(CLI::App& app, SimulateArgs& sim) {
  CLI::App* simulate = app.add_subcommand("simulate", "integrate the reconstruction equation along a gait (JSON)");
  AddModelOptions(simulate, sim.model, sim.spec);
  AddGaitOptions(simulate, sim.gait, sim.gait_file, sim.periods);
  simulate->add_option("--steps", sim.steps,
                       "RKMK4 steps per period (gait; default 1000), or output samples over --duration (torque, "
                       "no shape; also the largest step)");
  AddParamOption(simulate, sim.params);
  simulate->add_option("--out", sim.out, "write the trajectory as CSV (t, x, y, theta, r..., xi..., p...)");
  simulate->add_option("--torque", sim.torque, "torque-driven: 'tau1 = EXPR; tau2 = EXPR' in t (seconds)");
  simulate->add_option("--initial-shape", sim.initial_shape, "torque-driven: r(0), comma separated (default 0)");
  simulate->add_option("--initial-shape-velocity", sim.initial_shape_velocity,
                       "torque-driven: rdot(0), comma separated (default 0)");
  simulate->add_option("--initial-momentum", sim.initial_momentum,
                       "systems with momentum: p(0), comma separated (default 0: from rest)");
  simulate->add_option("--initial-body-velocity", sim.initial_body_velocity,
                       "systems with momentum: xi(0) = (xi_x, xi_y, xi_theta), admissible at the initial shape");
  simulate->add_option("--duration", sim.duration, "torque-driven or without shape variables: simulated time [s]");
  simulate->add_option("--max-evaluations", sim.max_evaluations,
                       "torque-driven or without shape variables: work bound in right-hand-side evaluations "
                       "(default 2000000)");
  return simulate;
}

}  // namespace locogen::cli
