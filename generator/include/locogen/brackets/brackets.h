// Stage 5: brackets. Control vector fields on Q = SE(2) x shape, their Lie brackets, and the
// curvature of the local connection (height functions), in closed form (ring) or differentiated on
// K's IR; the quantities `lie-bracket`, `height-function` (and its two parts), the LARC and fiber
// determinants (two shape variables), `larc-matrix` and `larc-singular-values`.
//
// X_i = (blkdiag(R(theta), 1) K_i(r), e_i) with K_i the i-th column of K (xi = K rdot). Bracket
// convention [X, Y] = (DY) X - (DX) Y (the paper's eq. (11)). For fields of the form
// Z = (blkdiag(R, 1) U(r), u) with constant shape part u,
//     [Z, W] = (blkdiag(R, 1) (d_u V - d_w U + [U, V]), 0),
// where d_u = sum_k u_k d/dr_k and [U, V] is the se(2) bracket of twists (matrix commutator):
//     [U, V] = (-U_th V_y + V_th U_y,  U_th V_x - V_th U_x,  0).
// Hence every bracket is theta-independent in the body frame. For a pair i < j,
//     H_ij = dK(i, j) + [K_i, K_j],   dK(i, j) = d_i K_j - d_j K_i,
// is the body-frame group part of [X_i, X_j]: a small counter-clockwise loop of area S in the
// (r_i, r_j) plane displaces the body by H_ij S (first order, body frame at the start). With the
// literature's A = -K this is H = -(dA - [A_i, A_j]) in our bracket convention.
#pragma once

#include <array>
#include <utility>
#include <vector>

#include <ginac/ginac.h>

#include "locogen/connection/connection.h"
#include "locogen/ir/matrix.h"
#include "locogen/catalogue/quantity.h"
#include "locogen/plan/plan.h"
#include "locogen/symbolic/context.h"
#include "locogen/symbolic/half_angle.h"

namespace locogen::gen {

using RingVec3 = std::array<GiNaC::ex, 3>;

struct Brackets {
  std::vector<std::pair<int, int>> pairs;  ///< (i, j), i < j, lexicographic
  std::vector<RingVec3> exterior;          ///< dK(i, j) per pair
  std::vector<RingVec3> bracket_term;      ///< [K_i, K_j] per pair
  std::vector<RingVec3> height;            ///< H_ij = exterior + bracket_term
  /// Depth 2: [X_k, [X_i, X_j]] body group parts, for k = 0..s-1 and each pair (k major).
  std::vector<RingVec3> second;
  int depth = 1;
};

/// depth 1: first brackets only; depth 2: also [X_k, [X_i, X_j]].
Brackets ComputeBrackets(Context& ctx, const Connection& conn, int depth);

// ---- the same on the kernel IR ---------------------------------------------------------------
// For structured plans the brackets are differentiated on the (unexpanded, hash-consed) IR of K, so
// sizes stay linear in the structure instead of exploding through expansion and gcds.
struct BracketsIR {
  std::vector<std::pair<int, int>> pairs;
  std::vector<ir::Vec3> exterior, bracket_term, height, second;
  int depth = 1;
  /// The factors everything derived from K divides by.
  std::vector<Factor> guard;
  /// The closed forms the IR was converted from (empty for structured plans).
  Brackets ring;
  std::vector<Quantity> quantities;
  /// H_kj for any k != j (H_jk = -H_kj), component a.
  ir::Expr Height(ir::Graph& g, int k, int j, int a) const;
};

/// `k` is K(r) as IR, 3 x s row-major: brackets differentiated on the IR (no quantities).
BracketsIR ComputeBracketsIR(Context& ctx, const std::vector<ir::Expr>& k, int depth);

/// The brackets stage: closed forms or IR as the plan says, and the bracket quantities.
/// Nothing for fewer than two shape variables.
BracketsIR BracketsOnIR(const Plan& plan, HalfAngleForms& forms, const Connection& conn, const ConnectionIR& k);

}  // namespace locogen::gen
