#include "paper_appendix.h"

namespace locogen::gen::latex {
namespace {

// One equation of the paper: what it prints (TeX, transcribed from the paper's text), the
// derived quantities to show next to it (their displays), and the verdict of
// docs/paper-differences.md with the test that establishes it.
struct PaperEquation {
  const char* title;
  const char* paper;
  std::vector<const char*> derived;
  const char* verdict;
  const char* test;
  bool paper_model_only = false;  // show the derived quantity for three_link_snake_paper only
};

const std::vector<PaperEquation>& Equations() {
  static const std::vector<PaperEquation> kEquations = {
      {"Eqs. (6) and (8), the reconstruction equation",
       "\\dot g = \\frac{1}{D} \\begin{bmatrix} \\frac{L}{2} \\cos\\theta (\\cos\\alpha_2 + 1) & \\frac{L}{2} "
       "\\cos\\theta (\\cos\\alpha_1 + 1) \\\\ \\frac{L}{2} \\sin\\theta (\\cos\\alpha_2 + 1) & \\frac{L}{2} "
       "\\sin\\theta (\\cos\\alpha_1 + 1) \\\\ \\sin\\alpha_2 & \\sin\\alpha_1 \\end{bmatrix} \\dot r, \\qquad "
       "\\xi = \\frac{1}{D} \\begin{bmatrix} \\frac{L}{2} (\\cos\\alpha_2 + 1) & \\frac{L}{2} (\\cos\\alpha_1 + 1) "
       "\\\\ 0 & 0 \\\\ \\sin\\alpha_2 & \\sin\\alpha_1 \\end{bmatrix} \\dot r",
       {"body-velocity-matrix"},
       "agrees: the same matrices, as an exact rational-function identity, $K = \\mathbb{A}_{\\mathrm{paper}} / D$. "
       "The paper calls its matrix the local connection; the literature's local connection is "
       "$\\mathbb{A} = -K$ ($\\xi = -\\mathbb{A}\\dot r$), which is what \\texttt{local-connection} is.",
       "ConnectionStageTest.PaperSnakeConnectionEqualsEquation8Symbolically, "
       "PaperSnakeTest.BodyAndWorldFormsEqualPaperEquations6And8"},
      {"The common denominator $D$",
       "D = \\sin\\alpha_1 - \\sin\\alpha_2 + \\sin(\\alpha_1 - \\alpha_2)",
       {},
       "agrees: $\\det\\omega_g = -\\tfrac{L}{2} D = -2 L \\sin\\frac{\\alpha_1 - \\alpha_2}{2} "
       "\\cos\\frac{\\alpha_1}{2} \\cos\\frac{\\alpha_2}{2}$.",
       "ConnectionStageTest.PaperSnakeConnectionEqualsEquation8Symbolically"},
      {"Eq. (12), the Lie bracket",
       "h_3 = \\begin{bmatrix} \\frac{\\sin\\theta}{\\sin\\alpha_1 - \\sin\\alpha_2 + \\sin(\\alpha_1 - \\alpha_2)} "
       "\\\\ -\\cos\\theta \\\\ 0 \\end{bmatrix}",
       {},
       "misprinted: the bracket is \\texttt{lie-bracket}, $\\mathrm{blkdiag}(R(\\theta), 1)\\, H_{12}$ with the "
       "height function $H_{12}$; the printed vector differs from it at every sampled configuration.",
       "PaperSnakeTest.FiberDeterminantEqualsEquation14AndEquation12IsNotTheBracket"},
      {"Eq. (14), the fiber controllability determinant",
       "\\det(g) = -\\frac{L^2}{8 (\\cos(\\alpha_1 - \\alpha_2) - 1)(\\cos\\alpha_1 + 1)(\\cos\\alpha_2 + 1)}",
       {"fiber-controllability-determinant"},
       "agrees with the correct bracket (group parts only, $3 \\times 3$). The rank condition on $Q$ is the "
       "$5 \\times 5$ \\texttt{larc-determinant}, never zero off the singular set.",
       "PaperSnakeTest.FiberDeterminantEqualsEquation14AndEquation12IsNotTheBracket, BracketsTest"},
      {"Eq. (15), the singular configurations",
       "D = 0 \\text{, with the slice } \\alpha_1 = 90^\\circ \\text{ giving } \\alpha_2 = 90^\\circ, 180^\\circ",
       {},
       "true but incomplete: the singular set is $\\alpha_1 = \\alpha_2$, $\\alpha_1 = \\pi$, $\\alpha_2 = \\pi$ "
       "(mod $2\\pi$, section ``Constraint determinant and singular configurations''); the slice points lie on "
       "the first and the third.",
       "ConnectionStageTest.PaperSnakeConnectionEqualsEquation8Symbolically"},
      {"Eqs. (19) and (20), the simplified Lagrangian",
       "M = \\begin{bmatrix} 3m & 0 & 0 & 0 & 0 \\\\ 0 & 3m & 0 & 0 & 0 \\\\ 0 & 0 & 5J & J & J \\\\ 0 & 0 & J & J & "
       "0 \\\\ 0 & 0 & J & 0 & J \\end{bmatrix}",
       {"lagrangian-matrix"},
       "an approximation: its $(\\theta, \\alpha_2)$ coupling $+J$ has the sign of a back link with heading "
       "$\\theta + \\alpha_2$, which contradicts (4), and it drops every translation-rotation coupling. Model "
       "\\texttt{three\\_link\\_snake\\_paper} takes it as printed (its \\texttt{lagrangian-matrix} above); "
       "\\texttt{three\\_link\\_snake} derives $M$ from the links.",
       "DynamicsTest.MatchesLagrangeMultiplierDynamics/three_link_snake_paper",
       true},
      {"Eq. (21), the mass matrix",
       "M(r) = m(r) - \\mathbb{A}(r)^T I(r) \\mathbb{A}(r)",
       {},
       "not the constrained reduced mass matrix of this system, which is $\\tilde M = [K; I]^T M [K; I]$ "
       "(\\texttt{mass-matrix}); (21) is \\texttt{paper-eq21-mass-matrix}, printed next to it. With the paper's "
       "values it is indefinite at some configurations and differs from $\\tilde M$ everywhere sampled.",
       "PaperDynamicsTest.Equation21IsNotTheMassMatrix"},
      {"Eq. (23), the Christoffel form of $C$",
       "C_{ijk} \\dot r^j \\dot r^k = \\frac12 \\Bigl(\\frac{\\partial M_{ij}}{\\partial r^k} + "
       "\\frac{\\partial M_{ji}}{\\partial r^k} - \\frac{\\partial M_{jk}}{\\partial r^i}\\Bigr) \\dot r^j \\dot r^k",
       {},
       "standard: after contraction with $\\dot r^j \\dot r^k$ equal to the Christoffel form of \\texttt{coriolis} "
       "(the energy "
       "identity $\\dot r \\cdot C = \\tfrac12 \\dot r^T \\dot{\\tilde M} \\dot r$ holds).",
       "DynamicsTest"},
      {"Eqs. (25) and (26), the nonholonomic term",
       "N = \\Bigl\\langle \\frac{\\partial l}{\\partial \\xi};\\ \\mathrm{d}\\mathbb{A}(\\dot r, \\mathrm{d}r) + "
       "[\\xi, \\mathbb{A}(\\mathrm{d}r)] \\Bigr\\rangle",
       {},
       "correct with the literature's $\\mathbb{A} = -K$: \\texttt{nonholonomic-term}, "
       "$N_k = \\sum_j \\dot r_j \\langle \\mu, H_{kj} \\rangle$; "
       "with the paper's own sign of $\\mathbb{A}$ the two terms would not combine into the curvature "
       "(docs/dynamics.md; checked against full-coordinate Lagrange multipliers).",
       "DynamicsTest"},
      {"Eqs. (27) and (28), the accelerations",
       "\\text{closed forms of } \\ddot\\alpha_1, \\ddot\\alpha_2",
       {},
       "garbled (mismatched denominators); locogen solves $\\tilde M \\ddot r = \\tau - C - N$ directly "
       "(\\texttt{forward-dynamics}).",
       "DynamicsTest"},
  };
  return kEquations;
}

// Test names in typewriter type, escaped, breakable after dots, slashes and commas.
std::string Tests(const std::string& names) {
  std::string out = "\\texttt{";
  for (char c : names) {
    out += c == '_' ? std::string("\\_") : std::string(1, c);
    if (c == '.' || c == '/' || c == ',') out += "\\allowbreak{}";
  }
  return out + "}";
}

}  // namespace

std::string PaperAppendix(Printer& printer) {
  const std::string& name = printer.model().spec->name;
  const bool paper_model = name == "three_link_snake_paper";
  if (name != "three_link_snake" && !paper_model) return "";
  std::string s =
      "\\appendix\n\\section{The paper side by side}\n"
      "Lipt\\'ak et al., ``Base Space of Nonholonomic System'' (2016), the seed of locogen, prints these "
      "equations; next to each, the quantity derived here (from the geometry, never copied) and the verdict of "
      "docs/paper-differences.md, with the test that establishes it. The paper writes $\\alpha_i$ for $r_i$ and "
      "$\\mathbb{A}$ for what is $K$ here.\n";
  for (const PaperEquation& e : Equations()) {
    s += "\\paragraph{" + std::string(e.title) + ".} The paper prints\n\\[ " + std::string(e.paper) + " \\]\n";
    for (const char* q : e.derived) {
      if (e.paper_model_only && !paper_model) continue;
      const std::string d = printer.DisplayOf(q);
      if (d.empty()) continue;
      s += "Derived (\\texttt{" + std::string(q) + "}):\n" + d;
    }
    s += "\\emph{Verdict:} " + std::string(e.verdict) + " (" + Tests(e.test) + ".)\n";
  }
  return s;
}

}  // namespace locogen::gen::latex
