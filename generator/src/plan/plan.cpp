#include "locogen/plan/plan.h"

#include <algorithm>
#include <sstream>

namespace locogen::gen {
namespace {

// Size thresholds of the closed forms (terms of a numerator or of an irreducible factor).
constexpr std::size_t kClosedFormDetTerms = 24;
constexpr std::size_t kClosedFormKTerms = 12;
constexpr std::size_t kClosedFormBracketTerms = 6;
constexpr int kClosedFormMaxShape = 3;

std::size_t Terms(const GiNaC::ex& e) {
  const GiNaC::ex n = GiNaC::numer(e);
  return GiNaC::is_a<GiNaC::add>(n) ? n.nops() : 1;
}

std::size_t MaxNumeratorTerms(const std::vector<std::vector<GiNaC::ex>>& m) {
  std::size_t most = 0;
  for (const auto& row : m) {
    for (const GiNaC::ex& e : row) most = std::max(most, Terms(e));
  }
  return most;
}

std::size_t LargestPolynomialFactor(const ir::Graph& g, const Factored& f) {
  std::size_t most = 0;
  for (const Factor& x : f.factors) {
    const ir::Node& n = g.node(x.expr);
    if (!x.trig_atom && n.op == ir::Op::kAdd) most = std::max(most, n.args.size());
  }
  return most;
}

}  // namespace

const char* SystemClassName(SystemClass c) {
  switch (c) {
    case SystemClass::kPrincipallyKinematic: return "principally kinematic";
    case SystemClass::kMixed: return "mixed";
    case SystemClass::kPurelyMechanical: return "purely mechanical";
  }
  return "";
}

SystemClass ClassifySystem(const ModelSpec& spec) {
  const int s = spec.shape_dim();
  const int k = spec.num_constraint_rows();
  if (k == 3) return SystemClass::kPrincipallyKinematic;
  if (k == 0) return SystemClass::kPurelyMechanical;
  if (k < 3) return SystemClass::kMixed;
  std::ostringstream msg;
  msg << "the model has " << k << " wheels, i.e. " << k << " no-slip constraints on SE(2) x " << s << " shape variable"
      << (s == 1 ? "" : "s")
      << "; more than 3 makes it over-constrained (the constraints also restrict the shape "
         "velocities), which locogen does not support: it handles 0 to 3 wheel constraints (3: "
         "principally kinematic, 1 or 2: mixed, 0: purely mechanical)";
  throw SpecError(spec.links_loc, msg.str());
}

namespace {

// The exact phase is skipped at this distance (in joints) from the body frame's link to the
// farthest link with a wheel or an inertia, and at this many links.
constexpr int kExactPhaseMaxDistance = 3;
constexpr int kExactPhaseMaxLinks = 7;

int FarthestInertialLink(const ModelSpec& spec) {
  int farthest = 0;
  for (std::size_t i = 0; i < spec.links.size(); ++i) {
    const Link& l = spec.links[i];
    const bool inertial = !l.wheels.empty() || !l.mass.value.is_zero() || !l.inertia.value.is_zero();
    if (inertial) farthest = std::max(farthest, std::abs(static_cast<int>(i) - spec.body.link_index));
  }
  return farthest;
}

}  // namespace

VelocityPartition VelocityPartition::ShapeInputs(int shape_dim) {
  VelocityPartition v;
  v.shape = shape_dim;
  for (int i = 0; i < kGroup; ++i) v.dependent.push_back(i);
  for (int j = 0; j < shape_dim; ++j) v.inputs.push_back(v.ShapeIndex(j));
  return v;
}

void CheckDerivableInputs(const ModelSpec& spec) {
  for (const ShapeVariable& v : spec.shape) {
    if (!v.actuation.actuated) {
      throw SpecError(v.actuation.loc, "shape variable '" + v.name +
                                           "' is passive (actuated: false): the spec is read, but locogen does not "
                                           "derive passive shape variables yet; every shape variable must be an input");
    }
  }
  for (std::size_t u = 0; u < spec.inputs.size(); ++u) {
    const Input& in = spec.inputs[u];
    if (in.kind == Input::Kind::kBodyVelocity) {
      throw SpecError(in.loc, "a body_velocity input is read, but locogen does not derive body-velocity inputs yet; "
                              "the inputs must be the shape variables");
    }
    if (in.index != static_cast<int>(u)) {
      throw SpecError(in.loc, "inputs in another order than the shape variables' (joints, steering, rotors) are read, "
                              "but not derived yet: list them in shape order");
    }
  }
}

Plan MakePlan(const ModelSpec& spec, const DeriveOptions& options) {
  Plan p;
  CheckDerivableInputs(spec);
  p.system = ClassifySystem(spec);
  p.shape_dim = spec.shape_dim();
  p.velocity = VelocityPartition::ShapeInputs(p.shape_dim);
  p.constraint_rows = spec.num_constraint_rows();
  p.momentum_dim = 3 - p.constraint_rows;
  const int s = p.shape_dim;
  // Depth 2 is needed whenever the first brackets alone are fewer than the 3 group directions.
  const int pairs = s * (s - 1) / 2;
  p.bracket_depth = options.bracket_depth > 0 ? options.bracket_depth : (s == 2 ? 2 : 1);
  if (pairs > 0 && pairs < 3) p.bracket_depth = std::max(p.bracket_depth, 2);
  if (!p.kinematic()) p.bracket_depth = 1;  // the height functions only; no rank test (drift)
  // Systems with momentum and user-supplied Lagrangians (expressions in the shape) need the ring.
  p.exact_phase = !p.kinematic() || spec.lagrangian.has_value() ||
                  (FarthestInertialLink(spec) <= kExactPhaseMaxDistance &&
                   static_cast<int>(spec.links.size()) <= kExactPhaseMaxLinks);
  if (options.exact_phase.has_value() && p.kinematic() && !spec.lagrangian) p.exact_phase = *options.exact_phase;
  if (!p.exact_phase) p.determinant_closed_form = p.connection_closed_form = p.brackets_closed_form = false;
  return p;
}

void ChooseRepresentations(Plan* plan, const ir::Graph& g, const Factored& determinant,
                           const std::vector<std::vector<GiNaC::ex>>& k_ring) {
  Plan& p = *plan;
  const int s = p.shape_dim;
  const std::size_t k_terms = MaxNumeratorTerms(k_ring);
  if (p.kinematic()) {
    p.determinant_closed_form = LargestPolynomialFactor(g, determinant) <= kClosedFormDetTerms;
    p.connection_closed_form = p.determinant_closed_form && k_terms <= kClosedFormKTerms;
  } else {
    // Systems with momentum are derived in closed form (their connection involves the inertia,
    // and its structured form is not implemented): docs/mixed-systems.md.
    p.determinant_closed_form = p.connection_closed_form = true;
  }
  p.brackets_closed_form = p.connection_closed_form && s <= kClosedFormMaxShape && k_terms <= kClosedFormBracketTerms;
}

}  // namespace locogen::gen
