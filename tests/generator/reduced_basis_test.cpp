// The momentum basis of every two-wheel model (built in, and the test specs) keeps no removable
// factor (issue 23): restated independently of the generator's reduction, E's components, over a
// common denominator prod (1 + t_a^2)^{n_a}, have numerators with no common factor in the shape, and
// no common zero of order 2 or more at any angle pi (t_a = infinity: there a numerator's degree in
// t_a would be 2 n_a - 2 or less). Checked exactly in the half-angle ring.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "locogen/driver/pipeline.h"
#include "stage_support.h"

namespace locogen::gen {
namespace {

using GiNaC::ex;
using stage_test::SourcePath;

int Multiplicity(ex x, const ex& f) {
  int k = 0;
  for (ex q; GiNaC::divide(x, f, q); x = q) ++k;
  return k;
}

TEST(ReducedBasisTest, TwoWheelBasesHaveNoRemovableFactor) {
  int checked = 0;
  for (const char* spec : {"models/two_wheel_snake.yaml", "models/roller_racer.yaml", "models/snakeboard.yaml",
                           "tests/cli/specs/snakeboard_toed.yaml"}) {
    SCOPED_TRACE(spec);
    const DerivedModel m = DeriveSpecFile(SourcePath(spec));
    ASSERT_EQ(m.constraints.body_rows.size(), 2u);
    ASSERT_EQ(m.constraints.momentum_basis.size(), 1u);
    const std::vector<ex>& e = m.constraints.momentum_basis[0];
    ex d = 1;
    for (const ex& x : e) d = GiNaC::lcm(d, GiNaC::denom(GiNaC::normal(x)));
    std::vector<ex> p;
    ex h = 0;
    for (const ex& x : e) {
      p.push_back(GiNaC::expand(GiNaC::normal(x * d)));
      if (!p.back().is_zero()) h = h.is_zero() ? p.back() : GiNaC::gcd(h, p.back());
    }
    const Context& ctx = *m.ctx;
    for (int a = 0; a < ctx.num_angles(); ++a) {
      const GiNaC::symbol& t = ctx.angle(a).t;
      EXPECT_EQ(h.degree(t), 0) << "common factor " << GiNaC::factor(h) << " in " << ctx.angle(a).name;
      const int n = Multiplicity(GiNaC::expand(d), GiNaC::expand(1 + t * t));
      int deg = 0;
      for (const ex& x : p) deg = std::max(deg, x.degree(t));
      EXPECT_GE(deg, 2 * n - 1) << "a common zero of order " << 2 * n - deg << " at " << ctx.angle(a).name << " = pi";
    }
    ++checked;
  }
  EXPECT_EQ(checked, 4);
}

}  // namespace
}  // namespace locogen::gen
