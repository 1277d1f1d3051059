// Stage 2: the Pfaffian no-slip constraints omega(q) qdot = 0, one row per wheel (link order),
// and the classification of the system.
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
#include "locogen/symbolic/context.h"

namespace locogen::gen {

struct Constraints {
  /// k rows of 3 + s ring entries: the body-frame Pfaffian matrix (theta = 0).
  std::vector<std::vector<GiNaC::ex>> body_rows;
  /// For each row, the world heading of the rolling direction minus theta:
  /// sum_j heading_of[j] r_j + axle_angle (a parameter expression, 0 if none).
  std::vector<std::vector<int>> heading_of;
  std::vector<GiNaC::ex> axle_angle;
  /// The 3x3 group block's determinant (ring element), the constraint determinant.
  GiNaC::ex determinant;
};

/// Derives the constraints and checks that the system is principally kinematic: exactly three
/// wheels whose constraints are independent somewhere. Throws SpecError otherwise (at the spec's
/// `links` key), saying whether it is mixed, over-constrained or dependent everywhere.
Constraints ComputeConstraints(Context& ctx, const Kinematics& kin);

/// The part of the classification that needs only the spec: exactly three wheels. Throws the
/// same SpecError as ComputeConstraints for a mixed or over-constrained system. ComputeKinematics
/// calls it first, so that such a spec fails at once instead of after the (for long chains
/// expensive) link geometry.
void CheckWheelCount(const ModelSpec& spec);

}  // namespace locogen::gen
