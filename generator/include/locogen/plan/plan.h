// The derivation plan: every choice that shapes a derivation, made once and read by every stage.
//
// - The system class, from the spec's wheel count alone (before any geometry, which is expensive
//   for long chains): k = 3 wheel constraints on SE(2) make a principally kinematic system, k = 1
//   or 2 a mixed one (m = 3 - k momentum components), k = 0 a purely mechanical one. The
//   derivation is the same for all three: the kinematic case is the one with m = 0.
// - The bracket depth of the rank test.
// - The representation of each stage's results: exact closed forms (rational functions in the
//   half-angle ring, simplified and factored by GiNaC, accurate next to the singular set), or
//   structured forms built on the kernel IR of small pieces (cofactors, IR differentiation),
//   whose size grows polynomially with the chain instead of exponentially. Long chains (and
//   chains whose body frame is far from a wheel or a mass) skip the exact phase altogether: the
//   ring sizes grow exponentially with the distance from the body frame (a 7-link chain with the
//   frame on its head spent minutes there), so the whole derivation is structured (IR geometry).
//   Otherwise the choice is made from the sizes of the exact constraint determinant and
//   connection, which the exact phase computes first (kinematics -> constraints -> connection).
// - Which quantities apply (brackets need two shape variables, the planar LARC determinant
//   exactly two, the dynamics a Lagrangian).
#pragma once

#include <functional>
#include <optional>
#include <vector>

#include <ginac/ginac.h>

#include "locogen/spec/model_spec.h"
#include "locogen/symbolic/half_angle.h"

namespace locogen::gen {

enum class SystemClass {
  kPrincipallyKinematic,  ///< three independent wheel constraints: xi = K(r) rdot
  kMixed,                 ///< one or two: xi = K(r) rdot + Gamma(r) p
  kPurelyMechanical,      ///< none: the mechanical connection, all three momenta conserved
};

/// "principally kinematic", "mixed", "purely mechanical"
const char* SystemClassName(SystemClass c);

struct DeriveOptions {
  /// Lie bracket depth for the rank test: 0 = automatic (2 for two shape variables, else 1).
  int bracket_depth = 0;
  /// Whether to run the exact phase; nullopt: automatic (Plan::exact_phase). Forcing it off gives
  /// the fully structured derivation of any principally kinematic model (tests compare the two).
  std::optional<bool> exact_phase;
  /// Called as each stage begins (its name, e.g. "connection"), for progress reports; may be empty.
  std::function<void(const char* stage)> progress;
};

/// The velocity V = (xi, rdot) on SE(2) x shape, named once: its components are the 3 group
/// components (the body velocity xi = (v_x, v_y, omega)), then the shape rates in the spec's
/// order; `inputs` are the components a gait or a controller prescribes, `dependent` those the
/// constraint rows (and, with momentum, the momentum) determine. Today every shape rate is an
/// input and xi is dependent (V_dep = K u, S = [K; I]); passive joints and driven body velocities
/// (issue 20) will make it the spec's choice. Code that indexes V reads it here.
struct VelocityPartition {
  static constexpr int kGroup = 3;  ///< dim se(2)
  int shape = 0;
  std::vector<int> inputs;     ///< indices into V, in input order
  std::vector<int> dependent;  ///< indices into V
  int size() const { return SizeOf(shape); }
  /// dim V for `shape` shape variables.
  static constexpr int SizeOf(int shape) { return kGroup + shape; }
  /// The index of rdot_j in V (in j's integer type: int or std::size_t).
  template <typename I>
  static constexpr I ShapeIndex(I j) {
    return static_cast<I>(kGroup) + j;
  }
  /// Every shape rate an input, xi dependent.
  static VelocityPartition ShapeInputs(int shape_dim);
};

struct Plan {
  SystemClass system = SystemClass::kPrincipallyKinematic;
  int shape_dim = 0;
  VelocityPartition velocity;  ///< V = (xi, rdot) and its inputs (velocity.shape == shape_dim)
  int constraint_rows = 3;     ///< k, the Pfaffian rows of every row source (ModelSpec::num_constraint_rows)
  int momentum_dim = 0;        ///< m = 3 - k
  /// The exact phase runs (the ring kinematics, constraints, Lagrangian and connection); without
  /// it every representation is structured.
  bool exact_phase = true;
  int bracket_depth = 1;
  /// The constraint determinant as its factored closed form; else as the cofactor expansion of
  /// the constraint entries on the IR (a large irreducible factor would dominate every kernel).
  bool determinant_closed_form = true;
  /// K as exact factored rational functions; else -adj(Og) Or / det on the IR of the constraint
  /// entries. The link poses, centre of mass and Lagrangian matrix follow the same choice.
  bool connection_closed_form = true;
  /// Brackets and height functions in closed form (GiNaC); else differentiated on K's IR.
  bool brackets_closed_form = true;
  bool kinematic() const { return momentum_dim == 0; }
  /// Height functions (the curvature of the local connection): two shape variables or more.
  bool has_brackets() const { return shape_dim >= 2; }
  /// The Lie algebra rank test of the control fields: principally kinematic systems only (a
  /// system with momentum has a drift, so the control fields alone do not decide it).
  bool has_larc() const { return kinematic() && has_brackets(); }
  bool has_planar_larc() const { return has_larc() && shape_dim == 2; }
};

/// The system class of a spec from its wheel count. Throws SpecError (at the spec's `links` key)
/// for an over-constrained system (more than three wheels).
SystemClass ClassifySystem(const ModelSpec& spec);

/// Throws SpecError (at the node) for inputs the derivation does not handle yet: a passive shape
/// variable, a body-velocity input, inputs out of shape order (issue 20's formulation; the spec
/// reads them).
void CheckDerivableInputs(const ModelSpec& spec);

/// The plan before the exact phase: the system class, the bracket depth, whether the exact phase
/// runs (from the chain's structure: the distance from the body frame's link to the farthest
/// link with a wheel or an inertia, and the number of links) and, without it, the structured
/// representations.
Plan MakePlan(const ModelSpec& spec, const DeriveOptions& options);

/// The representations of a plan with the exact phase, from the half-angle form of the exact
/// constraint determinant and the exact K(r) (3 x s ring elements).
void ChooseRepresentations(Plan* plan, const ir::Graph& g, const Factored& determinant,
                           const std::vector<std::vector<GiNaC::ex>>& k_ring);

}  // namespace locogen::gen
