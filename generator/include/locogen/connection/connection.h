// Stage 4: connection. The reconstruction equation, exact (ring) and on the kernel IR, and the
// quantities `body-velocity-matrix`, `world-velocity-matrix`, `local-connection` and, for systems
// with momentum, `momentum-connection`.
//
// With the k wheel rows omega_body = [omega_xi(r) | omega_r(r)] (k x 3 group block, k x s shape
// block), the momentum basis E (3 x m, m = 3 - k, from the constraints stage) and the blocks
// M_xixi, M_xir of the Lagrangian matrix (inertia stage):
//     Omega = [omega_xi; E^T M_xixi] (3 x 3),   A = Omega^{-1} [omega_r; E^T M_xir],
//     Gamma = E (E^T M_xixi E)^{-1},             xi = -A(r) rdot + Gamma(r) p,
// with p = E^T (M_xixi xi + M_xir rdot) the nonholonomic momentum. K = -A is the p = 0 part (the
// literature's local connection is A). For k = 3, Omega = omega_xi and K = -adj(Og) Or / det(Og),
// the principally kinematic reconstruction; for k = 0, A = M_xixi^{-1} M_xir is the mechanical
// connection. World form: gdot = blkdiag(R(theta), 1) xi.
#pragma once

#include <vector>

#include <ginac/ginac.h>

#include "locogen/catalogue/quantity.h"
#include "locogen/constraints/constraints.h"
#include "locogen/inertia/inertia.h"
#include "locogen/ir/matrix.h"
#include "locogen/plan/plan.h"
#include "locogen/symbolic/context.h"
#include "locogen/symbolic/half_angle.h"

namespace locogen::gen {

struct Connection {
  /// K(r): 3 x s ring elements, xi = K rdot (+ Gamma p).
  std::vector<std::vector<GiNaC::ex>> K;
  /// Gamma(r): 3 x m ring elements; empty for principally kinematic systems.
  std::vector<std::vector<GiNaC::ex>> Gamma;
  /// Column j of K as a 3-vector (the body velocity per unit rdot_j).
  std::vector<GiNaC::ex> Column(int j) const;
};

/// K over the velocity partition: the constraint rows (and, with momentum, E^T M) split into the
/// columns of the dependent components and of the inputs, K = -Omega_dep^{-1} Omega_in. Throws
/// SpecError for a system with momentum but no Lagrangian (its motion depends on the inertia).
Connection ComputeConnection(Context& ctx, const VelocityPartition& v, const Constraints& c,
                             const Lagrangian& lagrangian);

struct ConnectionIR {
  /// K (3 x s, row-major) and the factors it divides by: the closed form over its common
  /// denominator, or (structured plans) -adj(Og) Or / det built on the IR of the constraint
  /// entries and guarded by the determinant's factors.
  RationalMatrix K;
  /// Gamma (3 x m, row-major) and its guard; empty for principally kinematic systems.
  RationalMatrix Gamma;
  std::vector<Quantity> quantities;  ///< body-velocity-matrix, world-velocity-matrix, local-connection,
                                     ///< momentum-connection
  /// Column j of K as a 3-vector.
  ir::Vec3 Column(int j) const;
};

ConnectionIR ConnectionOnIR(const Plan& plan, HalfAngleForms& forms, const Connection& conn,
                            const ConstraintsIR& constraints);

}  // namespace locogen::gen
