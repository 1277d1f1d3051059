#include "locogen/pipeline/derived_model.h"

#include <optional>

#include "locogen/dynamics/dynamics.h"

namespace locogen::gen {

const Quantity* DerivedModel::Find(const std::string& name) const {
  for (const Quantity& q : quantities) {
    if (q.name == name) return &q;
  }
  return nullptr;
}

const Quantity* DerivedModel::Find(QuantityId id) const {
  for (const Quantity& q : quantities) {
    if (q.id == id) return &q;
  }
  return nullptr;
}

DerivedModel DeriveGeometry(ModelSpec spec_in) {
  DerivedModel m;
  m.spec = std::make_unique<ModelSpec>(std::move(spec_in));
  m.plan.exact_phase = false;
  m.plan.connection_closed_form = false;
  m.ctx = std::make_unique<Context>(*m.spec);
  Context& ctx = *m.ctx;
  m.kinematics = ComputeKinematics(ctx, /*exact=*/false);
  HalfAngleForms forms(ctx, std::vector<GiNaC::ex>{});
  m.quantities = GeometryQuantities(m.plan, forms, m.kinematics, LinkPosesIR(ctx, m.kinematics));
  SortByCatalogue(&m.quantities);
  for (Quantity& q : m.quantities) PrepareKernel(ctx.graph(), m.determinant, &q);
  m.determinant_expr = ctx.graph().Int(1);  // no constraints derived: nothing is singular
  m.parameter_checks = ParameterChecks(ctx);
  return m;
}

DerivedModel Derive(ModelSpec spec_in, const DeriveOptions& options) {
  DerivedModel m;
  m.spec = std::make_unique<ModelSpec>(std::move(spec_in));
  m.plan = MakePlan(*m.spec, options);  // the system class first: before any (expensive) geometry
  Plan& plan = m.plan;
  m.ctx = std::make_unique<Context>(*m.spec);
  Context& ctx = *m.ctx;
  const auto stage = [&options](const char* name) {
    if (options.progress) options.progress(name);
  };

  // The exact phase, in the half-angle ring (plan.exact_phase); it fixes the representations.
  stage("kinematics");
  m.kinematics = ComputeKinematics(ctx, plan.exact_phase);
  std::optional<HalfAngleForms> half_angle;  // with the determinant's factors, once they are known
  if (plan.exact_phase) {
    stage("constraints");
    m.constraints = ComputeConstraints(ctx, m.kinematics);
    half_angle.emplace(ctx, m.constraints.determinant_factors, /*merge_atom_pairs=*/!plan.kinematic());
    if (!plan.kinematic()) {  // the connection involves the inertia
      stage("inertia");
      m.lagrangian = ComputeLagrangian(ctx, m.kinematics);
    }
    stage("connection");
    m.connection = ComputeConnection(ctx, plan.velocity, m.constraints, m.lagrangian);
    ChooseRepresentations(&plan, ctx.graph(), half_angle->Of(m.constraints.determinant), m.connection.K);
    if (plan.kinematic() && (plan.connection_closed_form || m.spec->lagrangian)) {
      stage("inertia");
      m.lagrangian = ComputeLagrangian(ctx, m.kinematics);
    }
  }
  if (m.lagrangian.M.empty()) m.lagrangian = LagrangianStructure(ctx, m.kinematics);
  if (!half_angle) half_angle.emplace(ctx, std::vector<GiNaC::ex>{});
  HalfAngleForms& forms = *half_angle;

  // The stages on the kernel IR, each contributing its quantities.
  stage("kernel forms: constraints, inertia, connection");
  const std::vector<IrPose> poses =
      plan.connection_closed_form ? std::vector<IrPose>{} : LinkPosesIR(ctx, m.kinematics);
  ConstraintsIR constraints = plan.exact_phase
                                  ? ConstraintsOnIR(plan, forms, m.constraints, forms.Of(m.constraints.determinant))
                                  : ConstraintsFromIR(plan, ctx, m.kinematics, WheelsIR(ctx, m.kinematics, poses));
  LagrangianIR lagrangian = LagrangianOnIR(plan, forms, m.lagrangian, m.kinematics, poses);
  ConnectionIR connection = ConnectionOnIR(plan, forms, m.connection, constraints);
  stage("brackets");
  BracketsIR brackets = BracketsOnIR(plan, forms, m.connection, connection);
  stage("dynamics");
  std::vector<Quantity> dynamics = DynamicsQuantities(plan, ctx, lagrangian, constraints, connection, brackets);
  std::vector<Quantity> scaling = ScaledMomentumQuantities(plan, forms, m.constraints, m.lagrangian, m.connection);
  std::vector<Quantity> geometry = GeometryQuantities(plan, forms, m.kinematics, poses);

  for (std::vector<Quantity>* part : {&constraints.quantities, &lagrangian.quantities, &connection.quantities,
                                      &brackets.quantities, &dynamics, &scaling, &geometry}) {
    for (Quantity& q : *part) m.quantities.push_back(std::move(q));
  }
  stage("kernels");
  CheckAgainstCatalogue(m.quantities,
                        {plan.shape_dim, plan.constraint_rows, plan.momentum_dim, !m.lagrangian.empty()});
  SortByCatalogue(&m.quantities);
  for (Quantity& q : m.quantities) PrepareKernel(ctx.graph(), constraints.determinant, &q);
  m.brackets = std::move(brackets.ring);
  m.determinant = std::move(constraints.determinant);
  m.determinant_expr = constraints.determinant_expr;
  m.singular_set = std::move(constraints.singular_set);
  m.parameter_checks = ParameterChecks(ctx);
  return m;
}

}  // namespace locogen::gen
