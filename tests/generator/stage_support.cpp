#include "stage_support.h"

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <Eigen/Dense>

#include "locogen/eval/evaluator.h"
#include "locogen/spec/spec_parser.h"

namespace locogen::gen::stage_test {
namespace {

std::size_t At(int i) { return static_cast<std::size_t>(i); }

}  // namespace

std::string SourcePath(const std::string& relative) { return std::string(LOCOGEN_SOURCE_DIR) + "/" + relative; }

std::string ExpectedDiagnostic(const std::string& relative) {
  std::ifstream in(SourcePath(relative));
  std::string line;
  std::getline(in, line);
  const std::string prefix = "# expect: ";
  if (line.rfind(prefix, 0) != 0) throw std::logic_error(relative + " has no '# expect:' line");
  return line.substr(prefix.size());
}

StageRun Parse(const std::string& relative) {
  StageRun run;
  run.spec = std::make_unique<ModelSpec>(ParseSpecFile(SourcePath(relative)));
  run.ctx = std::make_unique<Context>(*run.spec);
  run.forms = std::make_unique<HalfAngleForms>(*run.ctx, std::vector<GiNaC::ex>{});
  run.plan.shape_dim = run.spec->shape_dim();
  run.plan.velocity = VelocityPartition::ShapeInputs(run.plan.shape_dim);
  return run;
}

StageRun Constrained(const std::string& relative) {
  StageRun run = Parse(relative);
  Context& ctx = *run.ctx;
  run.kinematics = ComputeKinematics(ctx);
  run.constraints = ComputeConstraints(ctx, run.kinematics);
  run.forms = std::make_unique<HalfAngleForms>(ctx, run.constraints.determinant_factors);
  return run;
}

StageRun Exact(const std::string& relative, const DeriveOptions& options) {
  StageRun run = Constrained(relative);
  Context& ctx = *run.ctx;
  ClassifySystem(*run.spec);
  run.lagrangian = ComputeLagrangian(ctx, run.kinematics);
  run.plan = MakePlan(*run.spec, options);
  run.connection = ComputeConnection(ctx, run.plan.velocity, run.constraints, run.lagrangian);
  ChooseRepresentations(&run.plan, ctx.graph(), run.forms->Of(run.constraints.determinant), run.connection.K);
  return run;
}

KernelRun RunKernel(StageRun& run, const Plan& plan) {
  HalfAngleForms& forms = *run.forms;
  KernelRun k;
  k.poses = LinkPosesIR(*run.ctx, run.kinematics);
  k.constraints = ConstraintsOnIR(plan, forms, run.constraints, forms.Of(run.constraints.determinant));
  k.lagrangian = LagrangianOnIR(plan, forms, run.lagrangian, run.kinematics, k.poses);
  k.connection = ConnectionOnIR(plan, forms, run.connection, k.constraints);
  k.brackets = BracketsOnIR(plan, forms, run.connection, k.connection);
  return k;
}

const Quantity& Find(const std::vector<Quantity>& quantities, const std::string& name) {
  for (const Quantity& q : quantities) {
    if (q.name == name) return q;
  }
  ADD_FAILURE() << "no quantity " << name;
  throw std::logic_error("no quantity " + name);
}

State RandomState(const StageRun& run, std::mt19937& rng, bool away_from_singular) {
  const ModelSpec& spec = *run.spec;
  const int s = spec.shape_dim();
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  State x;
  for (const Parameter& p : spec.parameters) x.params.push_back(p.default_value * (1 + 0.2 * unit(rng)));
  x.theta = 3 * unit(rng);
  for (int j = 0; j < s; ++j) {
    x.rdot.push_back(2 * unit(rng));
    x.rddot.push_back(2 * unit(rng));
    x.tau.push_back(1e-3 * unit(rng));
  }
  for (int attempt = 0; attempt < 1000; ++attempt) {
    x.shape.clear();
    for (int j = 0; j < s; ++j) x.shape.push_back(2 * unit(rng));
    if (!away_from_singular) break;
    const std::vector<std::vector<double>> rows = HandConstraintRows(spec, x.params, x.shape);
    Eigen::Matrix3d og;
    double bound = 1;
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) og(i, j) = rows[At(i)][At(j)];
      bound *= og.row(i).norm();
    }
    if (std::abs(og.determinant()) >= 0.1 * bound) break;
  }
  return x;
}

std::vector<double> VarValues(const Context& ctx, const State& x) {
  auto at = [](const std::vector<double>& values, int i) {
    return static_cast<std::size_t>(i) < values.size() ? values[static_cast<std::size_t>(i)] : 0.0;
  };
  std::vector<double> vars;
  for (const VarInfo& v : ctx.vars()) {
    switch (v.kind) {
      case VarKind::kTheta: vars.push_back(x.theta); break;
      case VarKind::kShape: vars.push_back(at(x.shape, v.index)); break;
      case VarKind::kParam: vars.push_back(at(x.params, v.index)); break;
      case VarKind::kShapeVelocity: vars.push_back(at(x.rdot, v.index)); break;
      case VarKind::kShapeAcceleration: vars.push_back(at(x.rddot, v.index)); break;
      case VarKind::kTorque: vars.push_back(at(x.tau, v.index)); break;
      default: throw std::logic_error("VarValues: an input the stage tests do not set");
    }
  }
  return vars;
}

std::vector<double> EvaluateAt(const Context& ctx, const State& x, const std::vector<ir::Expr>& roots) {
  return EvaluateIR(ctx.graph(), roots, VarValues(ctx, x));
}

double EvaluateAt(const Context& ctx, const State& x, ir::Expr root) {
  return EvaluateAt(ctx, x, std::vector<ir::Expr>{root})[0];
}

std::vector<double> RingValues(const Context& ctx, const State& x, const std::vector<GiNaC::ex>& ring) {
  const std::vector<double> vars = VarValues(ctx, x);
  GiNaC::exmap at;
  for (const RingVar& v : ctx.ring()) {
    const double value = v.kind == RingVar::kHalfTangent ? std::tan(x.shape.at(At(ctx.angle(v.angle).shape_index)) / 2)
                                                         : EvaluateIR(ctx.graph(), {v.value}, vars)[0];
    at[v.symbol] = GiNaC::numeric(value);
  }
  std::vector<double> out;
  for (const GiNaC::ex& e : ring) {
    const GiNaC::ex value = e.subs(at).evalf();
    if (!GiNaC::is_a<GiNaC::numeric>(value)) throw std::logic_error("RingValues: not a number");
    out.push_back(GiNaC::ex_to<GiNaC::numeric>(value).to_double());
  }
  return out;
}

double RingValue(const Context& ctx, const State& x, const GiNaC::ex& e) { return RingValues(ctx, x, {e})[0]; }

::testing::AssertionResult Close(const std::vector<double>& a, const std::vector<double>& b, double tolerance,
                                 double floor) {
  if (a.size() != b.size()) {
    return ::testing::AssertionFailure() << "sizes " << a.size() << " and " << b.size();
  }
  double scale = floor, worst = 0;
  std::size_t where = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    scale = std::max(scale, std::abs(b[i]));
    if (!(std::abs(a[i] - b[i]) <= worst)) {
      worst = std::abs(a[i] - b[i]);
      where = i;
    }
  }
  if (worst <= tolerance * scale) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "entry " << where << ": " << a[where] << " vs " << b[where] << " (difference "
                                       << worst << ", scale " << scale << ")";
}

double SpecValue(const ModelSpec& spec, const std::vector<double>& params, const std::vector<double>& shape,
                 const GiNaC::ex& e) {
  GiNaC::exmap at;
  for (std::size_t k = 0; k < spec.parameters.size(); ++k) at[spec.parameters[k].symbol] = GiNaC::numeric(params[k]);
  for (std::size_t j = 0; j < spec.shape.size(); ++j) at[spec.shape[j].symbol] = GiNaC::numeric(shape[j]);
  const GiNaC::ex value = e.subs(at).evalf();
  if (!GiNaC::is_a<GiNaC::numeric>(value)) throw std::logic_error("SpecValue: not a number");
  return GiNaC::ex_to<GiNaC::numeric>(value).to_double();
}

HandChain HandGeometry(const ModelSpec& spec, const std::vector<double>& params, const std::vector<double>& shape,
                       const Pose& pose) {
  const int n = static_cast<int>(spec.links.size()), b = spec.body.link_index;
  auto value = [&](const GiNaC::ex& e) { return SpecValue(spec, params, shape, e); };
  auto length = [&](int i) { return value(spec.links[At(i)].length.value); };
  HandChain h;
  h.heading.assign(At(n), 0);
  h.cx.assign(At(n), 0);
  h.cy.assign(At(n), 0);
  // r_i = sign_i (phi_i - phi_{i+1}); joint i is the rear end of link i, the front end of link i + 1.
  h.heading[At(b)] = pose.theta;
  for (int i = b - 1; i >= 0; --i) {
    h.heading[At(i)] = h.heading[At(i + 1)] + spec.joints[At(i)].sign * shape[At(i)];
  }
  for (int i = b + 1; i < n; ++i) {
    h.heading[At(i)] = h.heading[At(i - 1)] - spec.joints[At(i - 1)].sign * shape[At(i - 1)];
  }
  auto ux = [&](int i) { return std::cos(h.heading[At(i)]); };
  auto uy = [&](int i) { return std::sin(h.heading[At(i)]); };
  const double p = value(spec.body.position.value);
  h.cx[At(b)] = pose.x - p * ux(b);
  h.cy[At(b)] = pose.y - p * uy(b);
  // The centre of link i from that of its neighbour `from` through their joint (ahead: +1).
  auto place = [&](int i, int from, double ahead) {
    h.cx[At(i)] = h.cx[At(from)] + ahead * (length(from) / 2 * ux(from) + length(i) / 2 * ux(i));
    h.cy[At(i)] = h.cy[At(from)] + ahead * (length(from) / 2 * uy(from) + length(i) / 2 * uy(i));
  };
  for (int i = b - 1; i >= 0; --i) place(i, i + 1, +1);
  for (int i = b + 1; i < n; ++i) place(i, i - 1, -1);
  for (int i = 0; i < n; ++i) {
    const Link& link = spec.links[At(i)];
    const double com = value(link.com.value);
    h.comx.push_back(h.cx[At(i)] + com * ux(i));
    h.comy.push_back(h.cy[At(i)] + com * uy(i));
    for (const Wheel& w : link.wheels) {
      const double along = value(w.position.value), left = value(w.lateral.value);
      h.wheels.push_back({i, h.cx[At(i)] + along * ux(i) - left * uy(i), h.cy[At(i)] + along * uy(i) + left * ux(i),
                          h.heading[At(i)] + value(w.axle_angle.value)});
    }
  }
  return h;
}

std::vector<std::vector<double>> HandConstraintRows(const ModelSpec& spec, const std::vector<double>& params,
                                                    const std::vector<double>& shape) {
  const HandChain h = HandGeometry(spec, params, shape);
  std::vector<std::vector<double>> rows;
  for (const HandWheel& w : h.wheels) {
    const double nx = std::sin(w.heading), ny = -std::cos(w.heading);
    rows.push_back({nx, ny, -nx * w.y + ny * w.x});
  }
  constexpr double kStep = 1e-5;
  for (std::size_t j = 0; j < shape.size(); ++j) {
    std::vector<double> plus = shape, minus = shape;
    plus[j] += kStep;
    minus[j] -= kStep;
    const HandChain hp = HandGeometry(spec, params, plus), hm = HandGeometry(spec, params, minus);
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const double dx = (hp.wheels[i].x - hm.wheels[i].x) / (2 * kStep);
      const double dy = (hp.wheels[i].y - hm.wheels[i].y) / (2 * kStep);
      rows[i].push_back(rows[i][0] * dx + rows[i][1] * dy);
    }
  }
  return rows;
}

std::vector<double> Se2Commutator(const std::vector<double>& u, const std::vector<double>& v) {
  auto hat = [](const std::vector<double>& t) {
    Eigen::Matrix3d m;
    m << 0, -t[2], t[0], t[2], 0, t[1], 0, 0, 0;
    return m;
  };
  const Eigen::Matrix3d c = hat(u) * hat(v) - hat(v) * hat(u);
  return {c(0, 2), c(1, 2), c(1, 0)};
}

}  // namespace locogen::gen::stage_test
