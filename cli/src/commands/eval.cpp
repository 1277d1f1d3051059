// `locogen eval`: one quantity at one configuration (JSON), or one per row of a CSV file
// (--shapes-file, eval_batch.cpp).
#include "eval.h"

#include <cfenv>
#include <cmath>
#include <limits>

#include <CLI/CLI.hpp>

#include "locogen/catalogue/catalogue.h"

namespace locogen::cli {
namespace {

std::string Count(int n, const std::string& noun) { return std::to_string(n) + " " + noun + (n == 1 ? "" : "s"); }

// Why catalogue quantity `q` was not derived for a model with these facts: the first of its
// requirements (catalogue.h) the model does not meet.
std::string WhyNotApplicable(const std::string& model, const ModelFacts& f, const std::string& q) {
  const gen::QuantityDecl& d = gen::Declared(q);
  const std::string shape = "model " + model + " has " + Count(f.shape_dim, "shape variable");
  switch (gen::Unmet(d, f)) {
    case gen::kNeedsNoDrift:
      return "a system with momentum has a drift, so the Lie algebra rank test of the control fields does not "
             "decide its controllability (model " +
             model + " is " + f.system() + ", with " + Count(f.momentum_dim, "momentum component") + ")";
    case gen::kNeedsBracketPair: return "the Lie brackets need at least two shape variables; " + shape;
    case gen::kNeedsPlanarShape:
      return "it is defined for two shape variables (the 5 x 5 determinant of X1, X2 and their brackets); " + shape +
             ": use larc-matrix or larc-singular-values";
    case gen::kNeedsHeightPair: return "height functions need two shape variables (one pair i < j); " + shape;
    case gen::kNeedsMomentum:
      return "model " + model +
             " is principally kinematic (three wheel constraints): it has no momentum, xi = K(r) rdot";
    case gen::kNeedsRows: return "model " + model + " has no wheels (" + f.system() + "): there are no constraints";
    case gen::kNeedsKinematic:
      return q + " is a formula for principally kinematic systems; model " + model + " is " + f.system();
    case gen::kNeedsDynamics:
      return "model " + model + " has no dynamics: its spec gives no link masses or inertias and no lagrangian matrix";
    case gen::kNeedsShape: return shape;
    case 0:
      if ((d.needs & gen::kNeedsExactMomentumScale) != 0) {
        return "sigma_rp of model " + model +
               " is not the differential of a function of the shape, so the momentum has no scaled form "
               "(docs/mixed-systems.md)";
      }
      return "it is not derived for model " + model;
    case gen::kNeedsExactMomentumScale:
      return "it exists for one momentum component; model " + model + " has " + std::to_string(f.momentum_dim);
    default: return "it is not derived for model " + model;
  }
}

// Generic shapes for the identically-zero test of the LARC determinant (two shape variables).
constexpr double kGenericShapes[][2] = {{0.3, -0.7}, {1.1, 0.4}, {-0.9, 2.1}, {2.3, -1.6}, {0.05, 0.6}, {-2.7, -0.2}};

}  // namespace

QuantityDesc FindEvalQuantity(const ModelHandle& m, const ModelFacts& facts, const std::string& name) {
  if (name == kSingularSet) return QuantityDesc{};
  if (const auto q = m.FindQuantity(name)) return *q;
  if (gen::CatalogueIndex(name) >= 0) {
    throw UsageError("quantity " + name + " is not applicable to model " + m.name() + ": " +
                     WhyNotApplicable(m.name(), facts, name));
  }
  std::vector<std::string> names;
  for (const auto& x : m.quantities()) names.push_back(x.name);
  names.push_back(kSingularSet);
  throw UsageError("unknown quantity '" + name + "' for model " + m.name() + " (quantities: " + Join(names) + ")");
}

std::vector<double> RequireLength(std::vector<double> v, std::size_t n, const std::string& option,
                                  const std::string& model, const std::string& noun, const std::string& detail) {
  if (v.size() != n) {
    throw UsageError(option + ": model " + model + " has " + Count(static_cast<int>(n), noun) + detail + ", got " +
                     std::to_string(v.size()) + " values");
  }
  return v;
}

std::vector<double> EvaluateChecked(ModelHandle& m, const QuantityDesc& q, const runtime::EvalInputs& in) {
  // Underflow is seen in the floating-point status flags (the kernels and the in-process
  // evaluator's rounding to double both raise FE_UNDERFLOW).
  std::feclearexcept(FE_UNDERFLOW);
  const runtime::EvalResult r = m.Evaluate(q.name, in);
  const bool underflow = std::fetestexcept(FE_UNDERFLOW) != 0;
  if (r.status == runtime::Status::kSingular && !std::isfinite(r.determinant)) {
    throw UsageError(
        "the constraint determinant is not finite here: the parameters are too large for double "
        "precision");
  }
  if (r.status == runtime::Status::kSingular && q.name != "normalized-determinant" &&
      m.FindQuantity("normalized-determinant")) {
    // A guard of the dynamics (a pivot of Mt) can fail on overflow at a regular configuration:
    // then the constraint determinant is clearly away from zero, and the inputs are to blame.
    const runtime::EvalResult n = m.Evaluate("normalized-determinant", in);
    if (n.status == runtime::Status::kOk && !n.values.empty() && std::isfinite(n.values[0]) &&
        n.values[0] > 100 * std::max(in.tolerance, runtime::DefaultTolerance<double>())) {
      throw UsageError("the value of " + q.name + " is not finite here: the inputs (parameters, velocities, torques) " +
                       "are outside double precision's range; the configuration is regular (normalized determinant " +
                       FormatNumber(n.values[0]) + ")");
    }
  }
  if (r.status == runtime::Status::kSingular) {
    throw SingularError("singular configuration: " + q.name +
                        " divides by a factor of the "
                        "constraint determinant that vanishes here (determinant = " +
                        FormatNumber(r.determinant) + ", relative tolerance " + FormatNumber(in.tolerance) + ")");
  }
  for (double v : r.values) {
    if (std::isfinite(v)) continue;
    // Kernels that divide are bounded by 1/tolerance away from the singular set, so with the
    // default tolerance a non-finite value is an overflow of huge inputs; with a lowered one the
    // configuration may be numerically singular.
    if (in.tolerance < runtime::DefaultTolerance<double>()) {
      throw SingularError(
          "non-finite result: the configuration is numerically singular (the relative "
          "tolerance " +
          FormatNumber(in.tolerance) + " is below the default)");
    }
    throw UsageError("the value of " + q.name +
                     " is not finite here: the inputs (parameters, "
                     "velocities, torques) are too large for double precision");
  }
  // A result that underflowed: every value is zero (or one is subnormal) after an underflow.
  bool all_zero = true, subnormal = false;
  for (double v : r.values) {
    all_zero = all_zero && v == 0;
    subnormal = subnormal || (v != 0 && std::abs(v) < std::numeric_limits<double>::min());
  }
  if (underflow && (all_zero || subnormal)) {
    throw UsageError("the value of " + q.name +
                     " underflows double precision here (it is below 2.2e-308 in "
                     "magnitude, printed as 0): the inputs are too small; rescale the lengths (e.g. to "
                     "millimetres) and evaluate again");
  }
  return r.values;
}

std::string LarcRemark(ModelHandle& m, const runtime::EvalInputs& in) {
  runtime::EvalInputs at = in;
  int zeros = 0;
  for (const auto& shape : kGenericShapes) {
    at.shape = {shape[0], shape[1]};
    const runtime::EvalResult r = m.Evaluate("larc-determinant", at);
    if (r.status != runtime::Status::kOk) continue;  // on the singular set: no evidence either way
    if (r.values[0] != 0) return "";
    ++zeros;
  }
  if (zeros < 3) return "";
  return "rank < 5 at every configuration at depth 2: the LARC determinant is identically zero, so the depth-2 "
         "test does not decide controllability; brackets of depth 3 are needed (larc-singular-values shows "
         "the rank of the depth-2 brackets)";
}

int RunEval(const EvalArgs& a) {
  auto m = Open(a.model, a.spec);
  const ModelFacts facts = FactsOf(*m);
  const QuantityDesc q = FindEvalQuantity(*m, facts, a.quantity);
  const bool batch = !a.shapes_file.empty();
  if (a.format != "json" && a.format != "csv") throw UsageError("--format must be json or csv");
  if (!batch && a.format != "json") throw UsageError("--format applies to --shapes-file only");
  if (batch && !a.shape.empty()) throw UsageError("give either --shape or --shapes-file, not both");
  const std::size_t s = static_cast<std::size_t>(facts.shape_dim);
  if (a.quantity == kSingularSet && !batch && a.shape.empty()) {  // the conditions: no configuration needed
    Print(Json{{"model", m->name()}, {"quantity", a.quantity}, {"value", m->singular_set()}});
    return 0;
  }
  if (!batch && a.shape.empty() && s > 0) {
    throw UsageError("give --shape v1,v2,... (" + Join(m->shape_names()) + ") or --shapes-file FILE");
  }
  EvalDefaults d;
  runtime::EvalInputs& in = d.in;
  if (!a.theta.empty()) in.theta = ParseNumber(a.theta, "--theta");
  d.theta_given = !a.theta.empty();
  if (!a.tolerance.empty()) {
    in.tolerance = ParseNumber(a.tolerance, "--tolerance");
    // |f| <= tolerance * scale(f) with |f| <= scale(f): a tolerance of 1 or more flags everything.
    if (!(in.tolerance >= 0 && in.tolerance < 1)) throw UsageError("--tolerance must be in [0, 1)");
  }
  in.params = Params(*m, a.params);
  const auto vector = [&](const std::string& text, const char* option, std::size_t n, const char* noun) {
    return text.empty() ? std::vector<double>() : RequireLength(ParseList(text, option), n, option, m->name(), noun);
  };
  in.shape_velocity = vector(a.shape_velocity, "--shape-velocity", s, "shape variable");
  in.shape_acceleration = vector(a.shape_acceleration, "--shape-acceleration", s, "shape variable");
  in.torque = vector(a.torque, "--torque", s, "shape variable");
  if (!a.momentum.empty() && facts.momentum_dim == 0) {
    throw UsageError("--momentum: model " + m->name() +
                     " is principally kinematic (three wheel constraints): it "
                     "has no momentum");
  }
  in.momentum = vector(a.momentum, "--momentum", static_cast<std::size_t>(facts.momentum_dim), "momentum component");
  if (batch) return RunEvalBatch(a, *m, facts, q, d);

  in.shape = RequireLength(ParseList(a.shape, "--shape"), s, "--shape", m->name(), "shape variable",
                           " (" + Join(m->shape_names()) + ")");
  const auto require = [&](std::uint32_t flag, const std::vector<double>& v, const std::string& option,
                           const std::string& what) {
    if ((q.inputs & flag) && v.empty()) throw UsageError("quantity " + a.quantity + " needs " + option + " " + what);
  };
  require(runtime::kInputShapeVelocity, in.shape_velocity, "--shape-velocity", "v1,v2,...");
  require(runtime::kInputShapeAcceleration, in.shape_acceleration, "--shape-acceleration", "v1,v2,...");
  require(runtime::kInputTorque, in.torque, "--torque", "v1,v2,...");
  require(runtime::kInputMomentum, in.momentum, "--momentum",
          "p1,...,p" + std::to_string(facts.momentum_dim) + " (the nonholonomic momentum)");
  Json out{{"model", m->name()}, {"quantity", a.quantity}, {"shape", in.shape}, {"theta", in.theta}};
  if (a.quantity == kSingularSet) {  // the conditions as text; independent of the configuration
    out["value"] = m->singular_set();
    Print(out);
    return 0;
  }
  out["value"] = Value(q, EvaluateChecked(*m, q, in));
  if (a.quantity == "larc-determinant" && out["value"].get<double>() == 0) {
    if (const std::string remark = LarcRemark(*m, in); !remark.empty()) out["remark"] = remark;
  }
  Print(out);
  return 0;
}

CLI::App* AddEvalCommand(CLI::App& app, EvalArgs& ev) {
  CLI::App* eval = app.add_subcommand("eval", "evaluate one quantity at one configuration (JSON)");
  AddModelOptions(eval, ev.model, ev.spec);
  eval->add_option("--quantity", ev.quantity, "quantity name (see `locogen models`)")->required();
  eval->add_option("--shape", ev.shape, "shape values, comma separated")->allow_extra_args(false);
  eval->add_option("--shapes-file", ev.shapes_file,
                   "CSV file, one configuration per row, columns named in a header (README \"Batch evaluation\")");
  eval->add_option("--format", ev.format, "output of --shapes-file: json (one object a line, default) or csv");
  eval->add_option("--theta", ev.theta, "body heading theta [rad] (default 0)");
  eval->add_option("--shape-velocity", ev.shape_velocity, "rdot, comma separated (dynamics quantities)");
  eval->add_option("--shape-acceleration", ev.shape_acceleration, "rddot, comma separated (inverse dynamics)");
  eval->add_option("--torque", ev.torque, "joint torques tau, comma separated (forward dynamics)");
  eval->add_option("--momentum", ev.momentum, "nonholonomic momentum p, comma separated (systems with momentum)");
  AddParamOption(eval, ev.params);
  eval->add_option("--tolerance", ev.tolerance, "relative singularity tolerance (default 1e-12)");
  return eval;
}

}  // namespace locogen::cli
