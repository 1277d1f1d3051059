// Stage 3: inertia. The reduced Lagrangian (kinetic energy, SE(2)-invariant)
// l(xi, r, rdot) = 1/2 v^T M(r) v with v = (xi, rdot), exact (ring) and on the kernel IR, and the
// quantity `lagrangian-matrix`.
//
// From the links: the centre of mass of link i moves with xi_v + xi_theta J p_i + (dp_i/dr) rdot
// and its heading with xi_theta + c_i . rdot, so
//     M = sum_i m_i E_i^T E_i + J_i e_i e_i^T,   E_i = [I_2, J p_i, dp_i/dr],  e_i = (0, 0, 1, c_i).
// Wheel assemblies (inertia about the vertical axis through the contact point, turning with the
// wheel's rolling heading) and rotors (turning with their link plus their own angle) add
// J e e^T with e = (0, 0, 1, heading coefficients). A spec may instead give M itself (the paper's
// eq. (20), "as printed").
#pragma once

#include <vector>

#include <ginac/ginac.h>

#include "locogen/kinematics/kinematics.h"
#include "locogen/catalogue/quantity.h"
#include "locogen/plan/plan.h"
#include "locogen/symbolic/context.h"
#include "locogen/symbolic/half_angle.h"

namespace locogen::gen {

struct Lagrangian {
  /// (3+s) x (3+s) ring entries of M(r); empty if the spec gives neither masses nor a matrix, or
  /// without the exact phase.
  std::vector<std::vector<GiNaC::ex>> M;
  bool user_supplied = false;
  /// The spec gives masses or inertias (of links, wheels or rotors).
  bool from_links = false;
  bool empty() const { return !user_supplied && !from_links; }
};

/// A part that only turns about a vertical axis: a wheel assembly or a rotor. Its heading rate is
/// xi_theta + sum_j heading_of[j] rdot_j.
struct SpinningPart {
  GiNaC::ex inertia;  ///< a parameter expression
  std::vector<int> heading_of;
};
std::vector<SpinningPart> SpinningParts(const Context& ctx, const Kinematics& kin);

/// The exact Lagrangian matrix. Throws SpecError if it is singular at every configuration (the
/// dynamics need it invertible).
Lagrangian ComputeLagrangian(Context& ctx, const Kinematics& kin);

/// Without the exact phase: whether the model has a Lagrangian from its links (M is then built on
/// the IR).
Lagrangian LagrangianStructure(const Context& ctx, const Kinematics& kin);

/// M on the kernel IR and the factors its entries divide by.
struct LagrangianIR {
  ir::Matrix M;
  std::vector<Factor> guard;
  std::vector<Quantity> quantities;  ///< lagrangian-matrix
};

/// From the ring entries, or for structured plans (a Lagrangian from the links) from the IR
/// poses. Empty (no quantities) if the model has no Lagrangian. Without the exact phase the
/// invertibility test of ComputeLagrangian runs here, numerically (SpecError if M is singular at
/// every configuration).
LagrangianIR LagrangianOnIR(const Plan& plan, HalfAngleForms& forms, const Lagrangian& lag, const Kinematics& kin,
                            const std::vector<IrPose>& poses);

}  // namespace locogen::gen
