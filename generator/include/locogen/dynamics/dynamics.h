// Stage 5: the reduced Lagrangian and the reduced base dynamics of a principally kinematic system.
//
// Reduced Lagrangian (kinetic energy, SE(2)-invariant): l(xi, r, rdot) = 1/2 v^T M(r) v with
// v = (xi, rdot). From the links: the centre of mass of link i moves with
// xi_v + xi_theta J p_i + (dp_i/dr) rdot and its heading with xi_theta + c_i . rdot, so
//     M = sum_i m_i E_i^T E_i + J_i e_i e_i^T,   E_i = [I_2, J p_i, dp_i/dr],  e_i = (0, 0, 1, c_i).
// A spec may instead give M itself (the paper's eq. (20), "as printed").
//
// Lagrange-d'Alembert with xi = K rdot, variations eta = K dr, delta xi = etadot + [xi, eta]:
//     d/dt dl/drdot - dl/dr + K^T (d/dt mu - ad*_xi mu) = tau,   mu = dl/dxi,
// which in terms of l_c(r, rdot) = 1/2 rdot^T Mt rdot, Mt = [K; I]^T M [K; I], is
//     Mt rddot + C(r, rdot) + N(r, rdot) = tau,
//     C_i = sum_jk 1/2 (d_k Mt_ij + d_j Mt_ik - d_i Mt_jk) rdot_j rdot_k       (Christoffel),
//     N_k = sum_j rdot_j < mu, H_kj >,  mu = M_xixi K rdot + M_xir rdot,          (nonholonomic)
// with H_kj = d_k K_j - d_j K_k + [K_k, K_j] the height functions (H_jk = -H_kj). N does no
// work: rdot . N = 0. Derivation: docs/dynamics.md.
#pragma once

#include <vector>

#include <ginac/ginac.h>

#include "locogen/kinematics/kinematics.h"
#include "locogen/symbolic/context.h"

namespace locogen::gen {

struct Lagrangian {
  /// (3+s) x (3+s) ring entries of M(r); empty if the spec gives neither masses nor a matrix.
  std::vector<std::vector<GiNaC::ex>> M;
  bool user_supplied = false;
  bool empty() const { return M.empty(); }
};

Lagrangian ComputeLagrangian(Context& ctx, const Kinematics& kin);

}  // namespace locogen::gen
