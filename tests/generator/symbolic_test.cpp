// The symbolic layer on its own (symbolic/half_angle.h, symbolic/algebra.h): ring elements in
// t = tan(r/2) back to half-angle IR, exactly (the IR evaluates to the ring's value) and with the
// sine atoms recognised that keep kernels accurate next to the singular set; and the formulas
// written once for both algebras (the se(2) bracket, the cross product, the 3 x 3 determinant),
// which must give one value in the ring and on the IR, and the value of an independent
// computation (Eigen, the se(2) commutator of matrices).
#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "locogen/eval/evaluator.h"
#include "locogen/symbolic/algebra.h"
#include "stage_support.h"

namespace locogen::gen {
namespace {

using GiNaC::ex;
using stage_test::EvaluateAt;
using stage_test::RingValue;

// Ring elements of the paper's snake (t0, t1 the half tangents of alpha1, alpha2, L the link
// length) and their half-angle IR agree at random states; the determinant's factors are
// recognised as the sines sin((alpha1 - alpha2)/2) and cosines cos(alpha_i/2) (one trig atom
// each), not as polynomials.
TEST(HalfAngleTest, RingToHalfAngleIsExactAndFindsTheAtoms) {
  stage_test::StageRun run = stage_test::Constrained("models/three_link_snake.yaml");
  Context& ctx = *run.ctx;
  const ex t0 = ctx.angle(0).t, t1 = ctx.angle(1).t, L = ctx.ToRing(ctx.Param(0));
  const std::vector<ex> elements{
      (1 - t0 * t0) / (1 + t0 * t0),                                      // cos alpha1
      2 * t0 / (1 + t0 * t0) * L,                                         // L sin alpha1
      (t0 - t1) * (1 + t0 * t1) / ((1 + t0 * t0) * (1 + t1 * t1)),        // sin(alpha1 - alpha2) / 2
      L * L * (3 - t0 * t1) / ((1 + t0 * t0) * (2 + t1 * t1 + t0 * t0)),  // no closed atom
      run.constraints.determinant,
  };
  std::mt19937 rng(3);
  for (const ex& e : elements) {
    const ex normal = GiNaC::normal(e);
    const Factored f = run.forms->Convert(normal);
    const ir::Expr ir = ToIR(ctx.graph(), f);
    for (int trial = 0; trial < 10; ++trial) {
      const stage_test::State x = stage_test::RandomState(run, rng);
      const double ring = RingValue(ctx, x, normal), half = EvaluateAt(ctx, x, ir);
      EXPECT_NEAR(half, ring, 1e-12 * std::max(1.0, std::abs(ring))) << normal;
    }
  }
  const Factored det = run.forms->Convert(GiNaC::normal(run.constraints.determinant));
  int atoms = 0;
  for (const Factor& f : det.factors) atoms += f.trig_atom;
  EXPECT_EQ(atoms, 3) << "sin((alpha1 - alpha2)/2), cos(alpha1/2), cos(alpha2/2)";
}

// One formula, both algebras: the ring (exact rationals) and the IR (evaluated in double) give
// the same values, which are Eigen's cross product and determinant and the se(2) commutator.
TEST(AlgebraTest, FormulasAgreeInBothAlgebrasAndWithEigen) {
  stage_test::StageRun run = stage_test::Parse("models/three_link_snake.yaml");
  Context& ctx = *run.ctx;
  ir::Graph g;  // the vectors' entries as variables v0 .. v8 (the graph has no non-rational constants)
  const RingAlgebra ring{ctx};
  const IrAlgebra irs{g, ctx};
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-2, 2);
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::Vector3d a, b, c;
    for (int i = 0; i < 3; ++i) {
      a(i) = u(rng);
      b(i) = u(rng);
      c(i) = u(rng);
    }
    const auto rv = [](const Eigen::Vector3d& v) {
      return RingVec3{GiNaC::numeric(v(0)), GiNaC::numeric(v(1)), GiNaC::numeric(v(2))};
    };
    std::vector<double> vars;
    const auto iv = [&](const Eigen::Vector3d& v) {
      ir::Vec3 out;
      for (int i = 0; i < 3; ++i) {
        out[static_cast<std::size_t>(i)] = g.Var(static_cast<int>(vars.size()));
        vars.push_back(v(i));
      }
      return out;
    };
    const auto num = [](const ex& e) { return GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(e)).to_double(); };
    const auto val = [&](ir::Expr e) { return EvaluateIR(g, {e}, vars)[0]; };

    const Eigen::Vector3d cross = a.cross(b);
    const std::vector<double> se2 = stage_test::Se2Commutator({a(0), a(1), a(2)}, {b(0), b(1), b(2)});
    Eigen::Matrix3d cols;
    cols << a, b, c;
    const double det = cols.determinant();

    const RingVec3 rc = Cross(ring, rv(a), rv(b)), rs = Se2Bracket(ring, rv(a), rv(b));
    const ir::Vec3 ia = iv(a), ib = iv(b), ic3 = iv(c);
    const ir::Vec3 ic = Cross(irs, ia, ib), is = Se2Bracket(irs, ia, ib);
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(num(rc[static_cast<std::size_t>(i)]), cross(i), 1e-13);
      EXPECT_NEAR(val(ic[static_cast<std::size_t>(i)]), cross(i), 1e-13);
      EXPECT_NEAR(num(rs[static_cast<std::size_t>(i)]), se2[static_cast<std::size_t>(i)], 1e-13);
      EXPECT_NEAR(val(is[static_cast<std::size_t>(i)]), se2[static_cast<std::size_t>(i)], 1e-13);
    }
    EXPECT_NEAR(num(Det3(ring, rv(a), rv(b), rv(c))), det, 1e-12);
    EXPECT_NEAR(val(Det3(irs, ia, ib, ic3)), det, 1e-12);
  }
}

}  // namespace
}  // namespace locogen::gen
