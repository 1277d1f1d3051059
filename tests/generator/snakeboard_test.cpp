// The snakeboard (models/snakeboard.yaml) derived in-process against its textbook closed forms,
// exactly in the half-angle ring (GiNaC normal() of the difference is zero).
//
// The textbook model (Lewis, Ostrowski, Murray and Burdick 1994; Ostrowski and Burdick 1998; Bullo
// and Lewis 2005, the snakeboard example), rederived by hand for our conventions: body frame at the
// board's centre, heading theta; axles at (+-l, 0) rolling along theta +- phi; rotor angle psi
// relative to the board; shape r = (phi, psi); Jt = J + Jr + 2 Jw.
//   Lagrangian  l = 1/2 m (xi_x^2 + xi_y^2) + 1/2 Jt xi_th^2 + Jr xi_th psidot + Jw phidot^2
//                 + 1/2 Jr psidot^2  (each wheel 1/2 Jw (xi_th +- phidot)^2, the rotor 1/2 Jr (xi_th + psidot)^2).
//   Wheel rows  w1 = (sin phi, -cos phi, -l cos phi), w2 = (-sin phi, -cos phi, l cos phi), no shape
//               columns (the contact points do not move with the shape).
//   Our basis   w1 x w2 = -2 cos phi e,  e = (l cos phi, 0, sin phi); the generator divides out
//               the common factor -cos phi (docs/mixed-systems.md): E = 2 e. At phi = +-pi/2 the
//               axles are parallel (the rows' rank drops to 1), but the line e of the allowed group
//               motions extends through it (the board turns about its centre), and so does E.
//   Every group motion the wheels allow is along e, so xi = gamma e, and with D = m l^2 cos^2 phi +
//   Jt sin^2 phi = e^T M_xixi e:
//     A_phi = 0,  A_psi = Jr sin phi / D e,  Gamma E^T = e e^T / D        (any parameters).
//   With the textbook's simplification Jt = m l^2 (so D = m l^2):
//     A = [0, Jr/(2 m l) sin 2phi; 0, 0; 0, Jr/(m l^2) sin^2 phi],
//     Gamma = (cos phi/(2 m l), 0, sin phi/(2 m l^2)),
//     pdot = 2 Jr cos phi phidot psidot.
//   The momentum's scale is the choice of basis: Ostrowski and Burdick pair mu with
//   2 cos phi e = cos phi E, so their p_OB = cos phi p, Gamma_OB = Gamma / cos phi =
//   (1/(2 m l), 0, tan phi/(2 m l^2)) and pdot_OB = 2 Jr cos^2 phi phidot psidot - tan phi phidot
//   p_OB, the form they print: singular at phi = +-pi/2, where ours is not.
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <ginac/ginac.h>
#include <gtest/gtest.h>

#include "locogen/eval/evaluator.h"
#include "locogen/driver/pipeline.h"

namespace locogen::gen {
namespace {

using GiNaC::ex;

struct Snakeboard {
  DerivedModel model = DeriveSpecFile(std::string(LOCOGEN_SOURCE_DIR) + "/models/snakeboard.yaml");
  const Context& ctx = *model.ctx;
  // Parameters in spec order: l, m, J, Jr, Jw; shape (phi, psi).
  const ex l = ctx.Param(0), m = ctx.Param(1), J = ctx.Param(2), Jr = ctx.Param(3), Jw = ctx.Param(4);
  const ex s = ctx.Sin(0), c = ctx.Cos(0);
  /// J + Jr + 2 Jw = m l^2.
  ex Simplified(const ex& e) const { return e.subs(J == m * l * l - Jr - 2 * Jw); }
};

// Derived once for all tests.
const Snakeboard& Board() {
  static const Snakeboard board;
  return board;
}

bool Equal(const ex& a, const ex& b) { return GiNaC::normal(a - b).is_zero(); }

// se(2) bracket of twists (v_x, v_y, omega): the matrix commutator (docs/conventions.md).
std::vector<ex> Bracket(const std::vector<ex>& u, const std::vector<ex>& v) {
  return {-u[2] * v[1] + v[2] * u[1], u[2] * v[0] - v[2] * u[0], 0};
}

TEST(SnakeboardTest, MomentumBasisIsTheCrossProductOfTheWheelRowsWithoutItsCommonFactor) {
  const Snakeboard& b = Board();
  ASSERT_EQ(b.model.constraints.momentum_basis.size(), 1u);
  const std::vector<ex>& E = b.model.constraints.momentum_basis[0];
  const ex expected[3] = {2 * b.l * b.c, 0, 2 * b.s};
  for (std::size_t i = 0; i < 3; ++i) EXPECT_TRUE(Equal(E[i], expected[i])) << "E(" << i << ") = " << E[i];
  // w1 x w2 from the derivation's own rows = -cos phi E.
  const auto& w = b.model.constraints.body_rows;
  ASSERT_EQ(w.size(), 2u);
  const ex cross[3] = {w[0][1] * w[1][2] - w[0][2] * w[1][1], w[0][2] * w[1][0] - w[0][0] * w[1][2],
                       w[0][0] * w[1][1] - w[0][1] * w[1][0]};
  for (std::size_t i = 0; i < 3; ++i) EXPECT_TRUE(Equal(cross[i], -b.c * E[i])) << "(w1 x w2)(" << i << ")";
  // The rank condition |E|^2 = 4 (l^2 cos^2 phi + sin^2 phi) vanishes nowhere: no singular set.
  EXPECT_TRUE(b.model.singular_set.empty());
  // The Lagrangian matrix as the hand derivation has it (v = (xi, phidot, psidot)).
  const ex Jt = b.J + b.Jr + 2 * b.Jw;
  const ex M[5][5] = {
      {b.m, 0, 0, 0, 0}, {0, b.m, 0, 0, 0}, {0, 0, Jt, 0, b.Jr}, {0, 0, 0, 2 * b.Jw, 0}, {0, 0, b.Jr, 0, b.Jr}};
  for (std::size_t i = 0; i < 5; ++i) {
    for (std::size_t j = 0; j < 5; ++j) EXPECT_TRUE(Equal(b.model.lagrangian.M[i][j], M[i][j])) << i << "," << j;
  }
}

TEST(SnakeboardTest, ConnectionsEqualTheClosedFormsForAnyParameters) {
  const Snakeboard& b = Board();
  const Connection& conn = b.model.connection;
  const ex D = b.m * b.l * b.l * b.c * b.c + (b.J + b.Jr + 2 * b.Jw) * b.s * b.s;
  const ex e[3] = {b.l * b.c, 0, b.s};
  const std::vector<ex>& E = b.model.constraints.momentum_basis[0];
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_TRUE(Equal(-conn.K[i][0], 0)) << "A_phi(" << i << ")";
    EXPECT_TRUE(Equal(-conn.K[i][1], b.Jr * b.s / D * e[i])) << "A_psi(" << i << ")";
    for (std::size_t j = 0; j < 3; ++j) {
      // Gamma E^T does not depend on the basis.
      EXPECT_TRUE(Equal(conn.Gamma[i][0] * E[j], e[i] * e[j] / D)) << "Gamma E^T(" << i << "," << j << ")";
    }
  }
}

TEST(SnakeboardTest, ConnectionsEqualTheTextbookFormsWhenJtEqualsMl2) {
  const Snakeboard& b = Board();
  const Connection& conn = b.model.connection;
  const ex A[3][2] = {{0, b.Jr / (2 * b.m * b.l) * 2 * b.s * b.c}, {0, 0}, {0, b.Jr / (b.m * b.l * b.l) * b.s * b.s}};
  const ex gamma[3] = {b.c / (2 * b.m * b.l), 0, b.s / (2 * b.m * b.l * b.l)};
  const ex gamma_ob[3] = {1 / (2 * b.m * b.l), 0, b.s / b.c / (2 * b.m * b.l * b.l)};
  for (std::size_t i = 0; i < 3; ++i) {
    for (std::size_t j = 0; j < 2; ++j) {
      EXPECT_TRUE(Equal(b.Simplified(-conn.K[i][j]), A[i][j])) << "A(" << i << "," << j << ")";
    }
    EXPECT_TRUE(Equal(b.Simplified(conn.Gamma[i][0]), gamma[i])) << "Gamma(" << i << ")";
    // Ostrowski and Burdick's momentum p_OB = cos phi p: Gamma_OB = Gamma / cos phi.
    EXPECT_TRUE(Equal(b.Simplified(conn.Gamma[i][0] / b.c), gamma_ob[i]));
  }
}

// pdot = < mu, [xi, E] + d_phi E phidot + d_psi E psidot >, mu = M_xixi xi + M_xir rdot,
// xi = K rdot + Gamma p, from the derivation's ring results.
TEST(SnakeboardTest, MomentumEquationEqualsTheTextbookForm) {
  const Snakeboard& b = Board();
  const GiNaC::symbol phidot("phidot"), psidot("psidot"), p("p");
  const ex rdot[2] = {phidot, psidot};
  const auto& K = b.model.connection.K;
  const auto& Gamma = b.model.connection.Gamma;
  const auto& M = b.model.lagrangian.M;
  const std::vector<ex>& E = b.model.constraints.momentum_basis[0];
  std::vector<ex> xi(3), mu(3), dE(3);
  for (std::size_t i = 0; i < 3; ++i) xi[i] = K[i][0] * phidot + K[i][1] * psidot + Gamma[i][0] * p;
  for (std::size_t i = 0; i < 3; ++i) {
    mu[i] = 0;
    for (std::size_t j = 0; j < 3; ++j) mu[i] += M[i][j] * xi[j];
    for (std::size_t a = 0; a < 2; ++a) mu[i] += M[i][3 + a] * rdot[a];
    dE[i] = b.ctx.DiffShape(E[i], 0) * phidot + b.ctx.DiffShape(E[i], 1) * psidot;
  }
  const std::vector<ex> br = Bracket(xi, E);
  ex pdot = 0;
  for (std::size_t i = 0; i < 3; ++i) pdot += mu[i] * (br[i] + dE[i]);
  const ex textbook = 2 * b.Jr * b.c * phidot * psidot;
  EXPECT_TRUE(Equal(b.Simplified(pdot), textbook)) << GiNaC::normal(b.Simplified(pdot) - textbook);
  // In Ostrowski and Burdick's scale p_OB = cos phi p: pdot_OB = d/dt (cos phi p)
  // = 2 Jr cos^2 phi phidot psidot - tan phi phidot p_OB.
  const ex p_ob = b.c * p, tan_phi = b.s / b.c;
  EXPECT_TRUE(Equal(-b.s * phidot * p + b.c * b.Simplified(pdot),
                    2 * b.Jr * b.c * b.c * phidot * psidot - tan_phi * phidot * p_ob));
  // [xi, E] = 0: every allowed group motion is along E.
  for (std::size_t i = 0; i < 3; ++i) EXPECT_TRUE(Equal(br[i], 0));
}

// The emitted momentum-equation kernel (the IR, evaluated in CLN) equals the closed form at
// random states with J = m l^2 - Jr - 2 Jw.
TEST(SnakeboardTest, MomentumEquationKernelEqualsTheTextbookFormNumerically) {
  const Snakeboard& b = Board();
  const Quantity* q = b.model.Find("momentum-equation");
  ASSERT_NE(q, nullptr);
  std::mt19937 rng(1994);
  std::uniform_real_distribution<double> angle(-3.1, 3.1), speed(-2.0, 2.0), scale(0.8, 1.2);
  for (int trial = 0; trial < 20; ++trial) {
    runtime::EvalInputs in;
    const double l = 0.4 * scale(rng), m = 4.0 * scale(rng), Jr = 0.2 * scale(rng), Jw = 0.05 * scale(rng);
    in.params = {l, m, m * l * l - Jr - 2 * Jw, Jr, Jw};
    in.shape = {angle(rng), angle(rng)};
    in.shape_velocity = {speed(rng), speed(rng)};
    in.momentum = {speed(rng)};
    const runtime::EvalResult v = EvaluateQuantity(b.model, *q, in);
    ASSERT_EQ(v.status, runtime::Status::kOk);
    const double phi = in.shape[0], phidot = in.shape_velocity[0], psidot = in.shape_velocity[1];
    const double expected = 2 * Jr * std::cos(phi) * phidot * psidot;
    EXPECT_NEAR(v.values[0], expected, 1e-12 * (1 + std::abs(expected))) << "phi = " << phi;
  }
}

}  // namespace
}  // namespace locogen::gen
