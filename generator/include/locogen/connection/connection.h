// Stage 3: the reconstruction equation of a principally kinematic system.
//
// With omega_body = [Og(r) | Or(r)] (3x3 group block, 3xs shape block), the constraints
// Og xi + Or rdot = 0 give the body velocity xi = K(r) rdot with
//     K = -Og^{-1} Or = -adj(Og) Or / det(Og),
// the local connection of the literature A(r) = -K(r) (xi = -A(r) rdot), and the world form
// gdot = blkdiag(R(theta), 1) K(r) rdot.
#pragma once

#include <vector>

#include <ginac/ginac.h>

#include "locogen/constraints/constraints.h"
#include "locogen/symbolic/context.h"

namespace locogen::gen {

struct Connection {
  /// K(r): 3 x s ring elements, xi = K rdot.
  std::vector<std::vector<GiNaC::ex>> K;
  /// Column j of K as a 3-vector (the body velocity per unit rdot_j).
  std::vector<GiNaC::ex> Column(int j) const;
};

Connection ComputeConnection(Context& ctx, const Constraints& c);

}  // namespace locogen::gen
