// Stage 2: constraints. The Pfaffian no-slip constraints omega(q) qdot = 0, one row per wheel (link
// order), exact (ring) and on the kernel IR; the constraint determinant, its factors (the known
// denominators of everything derived from K) and the singular set; the quantities
// `constraint-matrix` and `constraint-determinant`.
//
// Row of a wheel with contact point w(r) and rolling direction rho(r) (body frame), at theta = 0:
//   v_contact . (sin psi, -cos psi) = 0,  v_contact = (xi_x, xi_y) + xi_theta J w + (dw/dr) rdot,
// so the body-frame row is [n_x, n_y, n . J w, n . dw/dr_1, ...] with n = (sin psi, -cos psi), the
// sign of the paper's eq. (5). The world-frame matrix is omega(q) = omega_body(r) P(theta) with
// P = blkdiag(R(theta)^T, 1, I).
#pragma once

#include <vector>

#include <ginac/ginac.h>

#include "locogen/kinematics/kinematics.h"
#include "locogen/catalogue/quantity.h"
#include "locogen/plan/plan.h"
#include "locogen/symbolic/context.h"
#include "locogen/symbolic/half_angle.h"

namespace locogen::gen {

struct Constraints {
  /// k rows of 3 + s ring entries: the body-frame Pfaffian matrix (theta = 0).
  std::vector<std::vector<GiNaC::ex>> body_rows;
  /// For each row, the world heading of the rolling direction minus theta:
  /// sum_j heading_of[j] r_j + axle_angle (a parameter expression, 0 if none).
  std::vector<std::vector<int>> heading_of;
  std::vector<GiNaC::ex> axle_angle;
  /// The rank condition of the group block omega_xi (k x 3), the constraint determinant: for
  /// k = 3 wheels its determinant; for k < 3 the Gram determinant det(omega_xi omega_xi^T)
  /// (|w1 x w2|^2 for two, |w1|^2 >= 1 for one; 1 without wheels). Zero exactly where the
  /// wheel constraints lose rank.
  GiNaC::ex determinant;
  /// A basis E of ker omega_xi (m = 3 - k columns, each a ring 3-vector), without division:
  /// k = 2: w1 x w2; k = 1: rolling along the wheel (rho, 0) and spinning about its contact point
  /// (w_y, -w_x, 1); k = 0: the identity. The group motions the wheels allow at frozen shape.
  std::vector<std::vector<GiNaC::ex>> momentum_basis;
  /// The irreducible factors of its numerator: the expected denominators of everything derived
  /// from K (HalfAngleForms divides them out first).
  std::vector<GiNaC::ex> determinant_factors;
  /// Factors of the determinant proved nonzero at every configuration and admissible parameter
  /// value (for two wheels: the part of |w1 x w2|^2 that is not a common factor of w1 x w2).
  std::vector<GiNaC::ex> never_zero_factors;
};

/// Derives the constraints of 0 to 3 wheels (ClassifySystem has checked the count). Throws
/// SpecError (at the spec's `links` key) if two or three constraints are dependent everywhere.
Constraints ComputeConstraints(Context& ctx, const Kinematics& kin);

/// One factor of the constraint determinant: the configurations where it vanishes.
struct SingularCondition {
  ir::Expr factor;
  /// e.g. "alpha1 - alpha2 = 0 (mod 2 pi)", or "<polynomial> = 0: <at_defaults>"
  std::string text;
  std::string latex;  ///< e.g. "\\alpha_{1} - \\alpha_{2} \\equiv 0 \\pmod{2\\pi}"; empty for polynomials
  /// A polynomial factor: where it vanishes at the default parameters, sampled on the shape torus
  /// ("at the default parameters it has no zero (...)", "... it vanishes at phi = ..."), and its TeX.
  std::string at_defaults, at_defaults_tex;
};

/// The constraints on the kernel IR.
struct ConstraintsIR {
  /// Body-frame Pfaffian matrix (theta = 0), k x (3 + s): x/y columns from the wheel headings.
  ir::Matrix W;
  /// The body rows' half-angle forms, as polynomials (the pieces of the structured forms).
  ir::Matrix rows;
  /// The constraint determinant: factored closed form, or (structured plans) one factor, the
  /// cofactor expansion of `rows`.
  Factored determinant;
  ir::Expr determinant_expr = -1;
  std::vector<SingularCondition> singular_set;
  /// E (3 x m, row-major); empty for principally kinematic systems.
  std::vector<ir::Expr> momentum_basis;
  std::vector<Quantity> quantities;  ///< constraint-matrix, constraint-determinant, momentum-basis
};

/// `determinant` is the half-angle form of the exact determinant (forms.Of(c.determinant)).
ConstraintsIR ConstraintsOnIR(const Plan& plan, HalfAngleForms& forms, const Constraints& c,
                              const Factored& determinant);

/// The same without the exact phase (three wheels, structured plans): the rows from the IR wheel
/// geometry (kinematics' WheelsIR), the determinant as their cofactor expansion (one factor).
/// Throws SpecError if it vanishes at every configuration (tested at random shapes and the default
/// parameters, in 40-digit arithmetic).
ConstraintsIR ConstraintsFromIR(const Plan& plan, Context& ctx, const Kinematics& kin,
                                const std::vector<IrWheel>& wheels);

}  // namespace locogen::gen
