// Stage 6: dynamics. The reduced base dynamics on the kernel IR, for every system class: the
// quantities `mass-matrix`, `coriolis`, `nonholonomic-term`, `forward-dynamics`,
// `inverse-dynamics`, `kinetic-energy`, `body-velocity`, `body-acceleration`, for systems with
// momentum (mixed, purely mechanical) `momentum-equation` and `scaled-momentum-factor` with the
// momentum p entering through xi = K rdot + Gamma p (docs/mixed-systems.md), and, for comparison,
// `paper-eq21-mass-matrix`. Principally kinematic (p absent):
//
// Lagrange-d'Alembert with xi = K rdot, variations eta = K dr, delta xi = etadot + [xi, eta]:
//     d/dt dl/drdot - dl/dr + K^T (d/dt mu - ad*_xi mu) = tau,   mu = dl/dxi,
// which in terms of l_c(r, rdot) = 1/2 rdot^T Mt rdot, Mt = [K; I]^T M [K; I], is
//     Mt rddot + C(r, rdot) + N(r, rdot) = tau,
//     C_i = sum_jk 1/2 (d_k Mt_ij + d_j Mt_ik - d_i Mt_jk) rdot_j rdot_k       (Christoffel),
//     N_k = sum_j rdot_j < mu, H_kj >,  mu = M_xixi K rdot + M_xir rdot,          (nonholonomic)
// with H_kj = d_k K_j - d_j K_k + [K_k, K_j] the height functions (H_jk = -H_kj). N does no
// work: rdot . N = 0. Derivation and the numerically good forms the kernels use: docs/dynamics.md.
#pragma once

#include <vector>

#include "locogen/brackets/brackets.h"
#include "locogen/connection/connection.h"
#include "locogen/constraints/constraints.h"
#include "locogen/inertia/inertia.h"
#include "locogen/catalogue/quantity.h"
#include "locogen/plan/plan.h"
#include "locogen/symbolic/context.h"

namespace locogen::gen {

/// For one momentum component (m = 1) the momentum equation is
///     pdot = rdot^T sigma_rr rdot + sigma_rp(r) . rdot p      (sigma_pp = 0: Gamma is along e),
///     sigma_rp,a = < M_xixi Gamma, [K_a, e] + d_a e >.
/// Where sigma_rp = d f is exact with f = sum_k c_k log|f_k| for polynomial factors f_k of the
/// derivation (the factors of sigma_rp's numerators and denominators, rational c_k found by an
/// exact linear solve), the scaled momentum exp(-f) p obeys d/dt (exp(-f) p) = exp(-f) rdot^T
/// sigma_rr rdot: the quantity `scaled-momentum-factor` exp(-f) = prod_k |f_k|^(-c_k) (defined up
/// to a constant factor). Empty otherwise (m != 1, no Lagrangian, or no such potential).
std::vector<Quantity> ScaledMomentumQuantities(const Plan& plan, HalfAngleForms& forms, const Constraints& constraints,
                                               const Lagrangian& lagrangian, const Connection& connection);

/// The dynamics quantities; none if the model has no Lagrangian (`lagrangian.M` empty).
std::vector<Quantity> DynamicsQuantities(const Plan& plan, Context& ctx, const LagrangianIR& lagrangian,
                                         const ConstraintsIR& constraints, const ConnectionIR& connection,
                                         const BracketsIR& brackets);

}  // namespace locogen::gen
