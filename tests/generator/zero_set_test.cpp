// The singular set's description at the default parameters (constraints/zero_set.h, issue 23):
// the sampler on factors with known zeros, and on the derived polynomial factors against an
// independent evaluation of the same factor in 30-digit CLN arithmetic on a finer grid.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "../../generator/src/constraints/zero_set.h"
#include "locogen/eval/evaluator.h"
#include "locogen/driver/pipeline.h"
#include "stage_support.h"

namespace locogen::gen {
namespace {

using stage_test::SourcePath;
constexpr double kPi = std::numbers::pi;

// The factor's values at the default parameters on `n` points of one shape variable from `from`
// over one period (CLN).
std::vector<double> Exact(const DerivedModel& m, ir::Expr factor, int shape, int n, double from = -kPi) {
  const Context& ctx = *m.ctx;
  std::mt19937 rng(1);
  std::vector<double> vars = ctx.SampleVars(rng);  // the parameters at their defaults
  std::vector<double> out;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < ctx.shape_dim(); ++j) vars[static_cast<std::size_t>(ctx.ShapeVar(j))] = 0.3;
    vars[static_cast<std::size_t>(ctx.ShapeVar(shape))] = from + 2 * kPi * i / n;
    out.push_back(EvaluateIRExact(ctx.graph(), {factor}, vars, 30)[0].to_double());
  }
  return out;
}

// Known zeros, on the roller racer's context (one shape variable, phi): cos(phi) changes sign at
// +-pi/2; sin(phi)^2 touches zero at 0 and -pi; 2 + cos(phi) has none, its minimum 1 at phi = pi.
TEST(ZeroSetTest, KnownFactors) {
  const DerivedModel m = DeriveSpecFile(SourcePath("models/roller_racer.yaml"));
  const Context& ctx = *m.ctx;
  ir::Graph g(ctx.graph());
  const ir::Expr phi = g.Var(ctx.ShapeVar(0));

  const ZeroSet c = SampleZeroSet(ctx, g, g.Cos(phi));
  ASSERT_TRUE(c.evaluated);
  EXPECT_TRUE(c.vanishes);
  EXPECT_TRUE(c.changes_sign);
  ASSERT_EQ(c.roots.size(), 2u);
  EXPECT_NEAR(c.roots[0], -kPi / 2, 1e-12);
  EXPECT_NEAR(c.roots[1], kPi / 2, 1e-12);
  EXPECT_EQ(DescribeZeroSet(ctx, c, false), "at the default parameters it vanishes at phi = -1.571, 1.571 (mod 2 pi)");

  const ZeroSet s2 = SampleZeroSet(ctx, g, g.Pow(g.Sin(g.Add(phi, g.Const(GiNaC::numeric(1, 10)))), 2));
  EXPECT_TRUE(s2.vanishes);
  EXPECT_FALSE(s2.changes_sign);
  ASSERT_EQ(s2.roots.size(), 2u);
  EXPECT_NEAR(s2.roots[0], -0.1, 1e-7);  // a double root: |f| ~ (phi - r)^2 resolves r to ~1e-8
  EXPECT_NEAR(s2.roots[1], kPi - 0.1, 1e-7);

  const ZeroSet none = SampleZeroSet(ctx, g, g.Add(g.Int(2), g.Cos(phi)));
  EXPECT_FALSE(none.vanishes);
  EXPECT_NEAR(none.min_abs, 1, 1e-12);
  ASSERT_EQ(none.at_min.size(), 1u);
  EXPECT_NEAR(std::abs(none.at_min[0]), kPi, 1e-6);
  EXPECT_EQ(DescribeZeroSet(ctx, none, false)
                .rfind("at the default parameters it has no zero (the smallest |f| is 1, at phi = ", 0),
            0u);
}

// The toed snakeboard's polynomial factor (the new user's variant, issue 23): no zero at the
// default parameters; the reported minimum is the minimum of an independent 30-digit evaluation
// on 20000 points, which never changes sign.
TEST(ZeroSetTest, ToedSnakeboardHasNoZeroAtTheDefaults) {
  const DerivedModel m = DeriveSpecFile(SourcePath("tests/cli/specs/snakeboard_toed.yaml"));
  ASSERT_EQ(m.singular_set.size(), 1u);
  const SingularCondition& c = m.singular_set[0];
  EXPECT_NE(c.text.find("at the default parameters it has no zero"), std::string::npos) << c.text;
  EXPECT_LT(c.text.size(), 400u) << "the condition is named, not printed as a long polynomial";
  const ZeroSet z = SampleZeroSet(*m.ctx, m.ctx->graph(), c.factor);
  ASSERT_EQ(z.shape, std::vector<int>{0});  // phi only
  const std::vector<double> v = Exact(m, c.factor, 0, 20000);
  double lo = 1e300;
  for (std::size_t i = 0; i < v.size(); ++i) {
    EXPECT_GT(v[i] * v[0], 0) << "changes sign at sample " << i;
    lo = std::min(lo, std::abs(v[i]));
  }
  EXPECT_NEAR(z.min_abs, lo, 1e-6 * lo + 1e-3 * lo);  // the grid's minimum is within (2 pi / 20000)^2
  EXPECT_LE(z.min_abs, lo * (1 + 1e-12));             // refined: not above any sample
  // Where: its value there is the minimum (the factor has two equal minima, pi apart).
  const std::vector<double> there = Exact(m, c.factor, 0, 1, z.at_min[0]);
  EXPECT_NEAR(std::abs(there[0]), z.min_abs, 1e-12 * lo);
}

// Every built-in model's polynomial factors: where the description says it vanishes, the factor
// is zero there (CLN); where it says it has no zero, no sample of a finer line through the
// minimum changes sign.
TEST(ZeroSetTest, BuiltinDescriptionsHoldInClnArithmetic) {
  int described = 0;
  for (const char* spec : {"models/roller_racer.yaml", "models/two_wheel_snake.yaml", "models/offset_wheel_snake.yaml",
                           "models/five_link_snake.yaml"}) {
    SCOPED_TRACE(spec);
    const DerivedModel m = DeriveSpecFile(SourcePath(spec));
    const Context& ctx = *m.ctx;
    for (const SingularCondition& c : m.singular_set) {
      if (!c.latex.empty()) continue;  // a trig atom: its condition is exact
      ASSERT_FALSE(c.at_defaults.empty()) << c.text;
      ++described;
      const ZeroSet z = SampleZeroSet(ctx, ctx.graph(), c.factor);
      std::mt19937 rng(1);
      std::vector<double> vars = ctx.SampleVars(rng);
      const auto at = [&](const std::vector<double>& x) {
        for (std::size_t j = 0; j < z.shape.size(); ++j)
          vars[static_cast<std::size_t>(ctx.ShapeVar(z.shape[j]))] = x[j];
        return EvaluateIRExact(ctx.graph(), {c.factor}, vars, 30)[0].to_double();
      };
      if (z.vanishes) {
        EXPECT_LE(std::abs(at(z.at_zero)), 1e-9 * z.max_abs) << c.at_defaults;
      } else {
        const double f0 = at(z.at_min);
        EXPECT_NEAR(std::abs(f0), z.min_abs, 1e-9 * z.max_abs);
        for (int i = 0; i < 2000; ++i) {
          std::vector<double> x = z.at_min;
          x[0] = -kPi + 2 * kPi * i / 2000;
          EXPECT_GT(at(x) * f0, 0) << c.at_defaults;
        }
      }
    }
  }
  EXPECT_GE(described, 4);
}

}  // namespace
}  // namespace locogen::gen
