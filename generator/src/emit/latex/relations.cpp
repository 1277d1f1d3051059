// The relations of the LaTeX printer: the printed definition of a quantity in terms of others
// (K = -omega_g^{-1} omega_r, C through the Christoffel symbols, the dynamics through Mt, C, N, ...)
// and the items it names.
#include "printer.h"

#include <stdexcept>

namespace locogen::gen::latex {

// The relations: the printed definition of a quantity in terms of others and what it names. Their
// numeric twins, which check the document against the kernels, are the tests'
// (tests/generator/latex_relation_twins.cpp).
bool Printer::Relation(const std::string& key, Item* item) {
  const Context& ctx = *m_.ctx;
  const int s = ctx.shape_dim();
  const int mdim = ctx.momentum_dim();
  const int k = m_.plan.constraint_rows;
  const bool kinematic = mdim == 0;
  const bool has_dynamics = m_.Find(QuantityId::kLagrangianMatrix) != nullptr;
  std::string tex;
  std::vector<std::string> uses;
  const std::string blkdiag = "\\begin{bmatrix} R(\\theta) & 0 \\\\ 0 & 1 \\end{bmatrix}";
  std::vector<std::string> block_uses;
  if (k > 0) block_uses.push_back("constraint-matrix");
  if (mdim > 0) block_uses.insert(block_uses.end(), {"momentum-basis", "lagrangian-matrix"});
  const bool has_k = kinematic ? k == 3 : has_dynamics;  // K is defined (mixed systems: through M)
  const std::string omega_def =
      kinematic
          ? "\\begin{bmatrix} \\omega_g & \\omega_r \\end{bmatrix} = \\omega\\big|_{\\theta = 0}"
          : std::string(k > 0 ? "\\Omega = \\begin{bmatrix} \\omega_\\xi \\\\ E^T M_{\\xi\\xi} \\end{bmatrix}, \\quad "
                                "B = \\begin{bmatrix} \\omega_r \\\\ E^T M_{\\xi r} \\end{bmatrix}"
                              : "\\Omega = E^T M_{\\xi\\xi}, \\quad B = E^T M_{\\xi r}");
  const std::string omega = kinematic ? "\\omega_g" : "\\Omega";
  const std::string bee = kinematic ? "\\omega_r" : "B";
  if (CatalogueIndex(key) >= 0) {
    switch (Declared(key).id) {
      case QuantityId::kBodyVelocityMatrix:
        if (!has_k) return false;
        tex = "\\[ K = -" + omega + "^{-1}\\, " + bee + ", \\qquad " + omega_def + " \\]\n" +
              (kinematic ? "($\\omega_g$: its first three columns).\n"
                         : "($\\omega_\\xi$, $\\omega_r$: the first three and the other columns of $\\omega$ at "
                           "$\\theta = 0$).\n");
        uses = block_uses;
        break;
      case QuantityId::kWorldVelocityMatrix:
        tex = "\\[ W = " + blkdiag +
              " K, \\qquad R(\\theta) = \\begin{bmatrix} \\cos\\theta & -\\sin\\theta \\\\ "
              "\\sin\\theta & \\cos\\theta \\end{bmatrix} \\]\n";
        uses = {"body-velocity-matrix"};
        break;
      case QuantityId::kLocalConnection:
        tex = "\\[ \\mathbb{A} = -K \\]\n";
        uses = {"body-velocity-matrix"};
        break;
      case QuantityId::kBodyVelocityMatrixJacobian:
        if (!has_k) return false;
        tex = "\\[ \\partial_i K = -" + omega + "^{-1} \\bigl(\\partial_i " + bee + " + \\partial_i" + omega +
              "\\, K\\bigr) \\]\n";
        uses = {"body-velocity-matrix"};
        if (k > 0) uses.push_back("latex:constraint-jacobian");
        if (mdim > 0) uses.insert(uses.end(), {"latex:momentum-basis-jacobian", "latex:lagrangian-jacobian"});
        uses.insert(uses.end(), block_uses.begin(), block_uses.end());
        break;
      case QuantityId::kMomentumConnection:
        tex = "\\[ \\Gamma = E\\,(E^T M_{\\xi\\xi} E)^{-1} \\]\n";
        uses = {"momentum-basis", "lagrangian-matrix"};
        break;
      case QuantityId::kLieBracket:
        tex =
            "\\[ [X_1, X_2] = \\begin{bmatrix} \\mathrm{blkdiag}(R(\\theta), 1)\\, H_{12} \\\\ 0 \\end{bmatrix} \\]\n";
        uses = {"height-function"};
        break;
      case QuantityId::kHeightFunction:
        tex = "\\[ H_{ij} = \\mathrm{d}K(i,j) + [K_i, K_j] \\]\n";
        uses = {"height-function-exterior-derivative", "height-function-bracket-term"};
        break;
      case QuantityId::kHeightFunctionExteriorDerivative:
        tex =
            "\\[ \\mathrm{d}K(i,j) = \\partial_i K_j - \\partial_j K_i \\quad (K_j \\text{ the $j$-th column of } K) "
            "\\]\n";
        uses = {"body-velocity-matrix-jacobian"};
        break;
      case QuantityId::kHeightFunctionBracketTerm:
        tex =
            "\\[ [K_i, K_j] = \\bigl(-K_{3i} K_{2j} + K_{3j} K_{2i},\\ K_{3i} K_{1j} - K_{3j} K_{1i},\\ 0\\bigr) \\]\n";
        uses = {"body-velocity-matrix"};
        break;
      case QuantityId::kLarcDeterminant:
        tex = "\\[ \\det\\mathcal{L} = \\det\\mathcal{B} \\]\n";
        uses = {"larc-matrix"};
        break;
      case QuantityId::kFiberControllabilityDeterminant:
        tex = "\\[ \\det[h_1, h_2, h_3] = \\det[K_1, K_2, H_{12}] \\]\n";
        uses = {"body-velocity-matrix", "height-function"};
        break;
      case QuantityId::kLarcSingularValues:
        tex = "\\[ \\sigma_1 \\ge \\sigma_2 \\ge \\sigma_3, \\text{ the singular values of } \\mathcal{B} \\]\n";
        uses = {"larc-matrix"};
        break;
      case QuantityId::kMassMatrix:
        if (!has_dynamics) return false;
        tex = "\\[ \\tilde M = S^T M S, \\qquad S = \\begin{bmatrix} K \\\\ I \\end{bmatrix} \\]\n";
        uses = {"body-velocity-matrix", "lagrangian-matrix"};
        break;
      case QuantityId::kMassMatrixJacobian:
        if (!has_dynamics) return false;
        tex =
            "\\[ \\partial_i\\tilde M = (\\partial_i S)^T M S + S^T (\\partial_i M)\\, S + S^T M\\, \\partial_i S, "
            "\\qquad \\partial_i S = \\begin{bmatrix} \\partial_i K \\\\ 0 \\end{bmatrix} \\]\n";
        uses = {"body-velocity-matrix-jacobian", "latex:lagrangian-jacobian", "body-velocity-matrix",
                "lagrangian-matrix"};
        break;
      case QuantityId::kPaperEq21MassMatrix:
        tex = "\\[ M^{(21)} = M_{rr} - K^T M_{\\xi\\xi} K \\]\n";
        uses = {"body-velocity-matrix", "lagrangian-matrix"};
        break;
      case QuantityId::kCoriolis:
        tex =
            "\\[ C_k = \\sum_{i,j} \\Gamma_{kij}\\, \\dot r_i \\dot r_j \\]\nwith the Christoffel symbols of $\\tilde "
            "M$, "
            "$\\Gamma_{kij} = \\tfrac12 (\\partial_j \\tilde M_{ki} + \\partial_i \\tilde M_{kj} - \\partial_k \\tilde "
            "M_{ij})$ "
            "($\\Gamma_{kij} = \\Gamma_{kji}$):\n";
        uses = {"latex:christoffel"};
        break;
      case QuantityId::kNonholonomicTerm:
        if (kinematic) {
          tex =
              "\\[ N_k = \\sum_{j} \\dot r_j \\langle \\mu, H_{kj} \\rangle, \\qquad \\mu = M_{\\xi\\xi} K \\dot r + "
              "M_{\\xi r} \\dot r, \\qquad H_{jk} = -H_{kj} \\]\n";
          uses = {"height-function", "body-velocity-matrix", "lagrangian-matrix"};
        } else if (!kinematic && has_dynamics) {
          tex =
              "\\[ \\begin{aligned} N_k &= \\sum_j \\dot r_j \\langle \\mu_0, H_{kj} \\rangle - \\langle \\dot K_k, "
              "\\mu_p "
              "\\rangle "
              "- \\bigl\\langle K_k,\\ \\mathrm{ad}^*_{\\xi_0} \\mu_p + \\mathrm{ad}^*_{\\xi_p} \\mu_0 + "
              "\\mathrm{ad}^*_{\\xi_p} "
              "\\mu_p \\bigr\\rangle - v_0^T\\, \\partial_k M_{\\cdot\\xi}\\, \\xi_p - \\tfrac12\\, \\xi_p^T\\, "
              "\\partial_k "
              "M_{\\xi\\xi}\\, "
              "\\xi_p, \\\\ \\xi_0 &= K \\dot r, \\quad \\xi_p = \\Gamma p, \\quad v_0 = (\\xi_0, \\dot r), \\quad "
              "\\mu_0 = "
              "M_{\\xi\\xi} \\xi_0 + M_{\\xi r} \\dot r, \\quad \\mu_p = M_{\\xi\\xi} \\xi_p, \\quad \\dot K_k = "
              "\\sum_l "
              "\\partial_l K_k\\, \\dot r_l, \\\\ \\mathrm{ad}^*_\\xi \\mu &= (\\xi_\\theta \\mu_y,\\ -\\xi_\\theta "
              "\\mu_x,\\ "
              "\\mu_x \\xi_y - \\mu_y \\xi_x), \\quad H_{jk} = -H_{kj}, \\quad M_{\\cdot\\xi} \\text{ the first three "
              "columns of } M "
              "\\end{aligned} \\]\n";
          uses = {"body-velocity-matrix", "body-velocity-matrix-jacobian", "momentum-connection", "lagrangian-matrix",
                  "latex:lagrangian-jacobian"};
          if (s >= 2) uses.push_back("height-function");
        } else {
          return false;
        }
        break;
      case QuantityId::kForwardDynamics:
        tex =
            "\\[ \\ddot r = \\tilde M^{-1} (\\tau - C - N) \\]\n(the kernel evaluates it as the range-space solve of "
            "the body-frame multiplier equations, which stays well conditioned next to the singular set; "
            "docs/dynamics.md).\n";
        uses = {"mass-matrix", "coriolis", "nonholonomic-term"};
        break;
      case QuantityId::kInverseDynamics:
        tex = "\\[ \\tau = \\tilde M \\ddot r + C + N \\]\n";
        uses = {"mass-matrix", "coriolis", "nonholonomic-term"};
        break;
      case QuantityId::kKineticEnergy:
        if (!kinematic && s == 0) return false;
        if (kinematic) {
          tex = "\\[ T = \\tfrac12\\, \\dot r^T \\tilde M \\dot r \\]\n";
          uses = {"mass-matrix"};
        } else {
          tex = "\\[ T = \\tfrac12\\, v^T M v, \\qquad v = (K \\dot r + \\Gamma p,\\ \\dot r) \\]\n";
          uses = {"body-velocity-matrix", "momentum-connection", "lagrangian-matrix"};
        }
        break;
      case QuantityId::kBodyVelocity:
        if (!kinematic && s == 0) return false;
        tex = kinematic ? "\\[ \\xi = K \\dot r \\]\n" : "\\[ \\xi = K \\dot r + \\Gamma p \\]\n";
        uses = kinematic ? std::vector<std::string>{"body-velocity-matrix"}
                         : std::vector<std::string>{"body-velocity-matrix", "momentum-connection"};
        break;
      case QuantityId::kMomentumEquation:
        if (s == 0) return false;
        tex =
            "\\[ \\dot p_i = \\Bigl\\langle \\mu,\\ [\\xi, e_i] + \\sum_a \\partial_a e_i\\, \\dot r_a "
            "\\Bigr\\rangle, "
            "\\qquad "
            "\\xi = K \\dot r + \\Gamma p, \\qquad \\mu = M_{\\xi\\xi} \\xi + M_{\\xi r} \\dot r \\]\n"
            "($e_i$ the columns of $E$; $[U, V]$ the $\\mathfrak{se}(2)$ bracket).\n";
        uses = {"body-velocity-matrix", "momentum-connection", "momentum-basis", "latex:momentum-basis-jacobian",
                "lagrangian-matrix"};
        break;
      case QuantityId::kBodyAcceleration:
        if (!kinematic && has_dynamics && s > 0) {
          tex =
              "\\[ \\dot\\xi = K \\ddot r + \\sum_i \\partial_i K\\, \\dot r_i\\, \\dot r + \\sum_i \\partial_i "
              "\\Gamma\\, "
              "\\dot r_i\\, p "
              "+ \\Gamma \\dot p \\]\n";
          uses = {"body-velocity-matrix", "body-velocity-matrix-jacobian", "momentum-connection",
                  "latex:momentum-connection-jacobian", "momentum-equation"};
        } else if (kinematic) {
          tex = "\\[ \\dot\\xi = K \\ddot r + \\sum_i \\partial_i K\\, \\dot r_i\\, \\dot r \\]\n";
          uses = {"body-velocity-matrix", "body-velocity-matrix-jacobian"};
        } else {
          return false;
        }
        break;
      default: return false;
    }
  } else if (key == "latex:christoffel") {
    tex =
        "\\[ \\Gamma_{kij} = \\tfrac12 \\bigl(\\partial_j \\tilde M_{ki} + \\partial_i \\tilde M_{kj} - "
        "\\partial_k \\tilde M_{ij}\\bigr) \\]\n";
    uses = {"mass-matrix-jacobian"};
  } else if (key == "latex:momentum-connection-jacobian") {
    tex =
        "\\[ \\partial_i\\Gamma = \\partial_i E\\, G + E\\, \\partial_i G, \\qquad G = (E^T M_{\\xi\\xi} E)^{-1}, "
        "\\qquad \\partial_i G = -G \\bigl(\\partial_i E^T M_{\\xi\\xi} E + E^T \\partial_i M_{\\xi\\xi} E + "
        "E^T M_{\\xi\\xi} \\partial_i E\\bigr) G \\]\n";
    uses = {"momentum-basis", "latex:momentum-basis-jacobian", "lagrangian-matrix", "latex:lagrangian-jacobian"};
  } else {
    return false;
  }
  for (const std::string& u : uses) {
    if (u.rfind("latex:", 0) == 0) continue;
    if (CatalogueIndex(u) < 0) throw std::logic_error("latex: relation of " + key + " names unknown quantity " + u);
    if (!m_.Find(u)) return false;  // not derived for this model
  }
  item->out.form = "In terms of named intermediates.";
  item->display = tex;
  item->out.tex = item->out.form + "\n" + tex;
  item->out.relation = true;
  item->uses = uses;
  return true;
}

}  // namespace locogen::gen::latex
