// The kernel IR (ir/expr.h, ir/text.h) on its own: interning and canonical order, the chain rule
// against central differences, substitution and negation, and its text form read back by
// GiNaC's parser. Values come from the evaluator (eval/evaluator.h) in double and in CLN.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <ginac/ginac.h>

#include "locogen/eval/evaluator.h"
#include "locogen/ir/expr.h"
#include "locogen/ir/text.h"

namespace locogen::gen::ir {
namespace {

double Value(const Graph& g, Expr e, const std::vector<double>& vars) { return EvaluateIR(g, {e}, vars)[0]; }

// A test expression in x = v0, y = v1 with every operation the kernels use: sums, products,
// rational powers, sin, cos, tan, exp, log, |.|, a shared subexpression.
Expr Sample(Graph& g) {
  const Expr x = g.Var(0), y = g.Var(1);
  const Expr shared = g.Add(g.Mul(x, y), g.Int(3));  // xy + 3 > 0 near the test points
  return g.Add({g.Mul(g.Sin(x), g.Pow(y, 2)),
                g.Div(g.Call(Op::kExp, g.Mul(g.Const(GiNaC::numeric(1, 3)), shared)), g.Add(g.Int(1), g.Pow(x, 2))),
                g.Mul(g.Cos(shared), g.Pow(shared, GiNaC::numeric(1, 2))), g.Call(Op::kLog, shared),
                g.Call(Op::kTan, g.Mul(g.Const(GiNaC::numeric(1, 5)), y)), g.Call(Op::kAbs, g.Sub(x, g.Int(2)))});
}

TEST(IrTest, CanonicalOrderIsIndependentOfConstructionOrder) {
  Graph g;
  const Expr a = g.Var(0), b = g.Var(1), c = g.Var(2);
  EXPECT_EQ(g.Add({a, b, c}), g.Add({c, a, b}));
  EXPECT_EQ(g.Mul({a, g.Add(b, c)}), g.Mul({g.Add(c, b), a}));
  EXPECT_EQ(g.Mul(a, a), g.Pow(a, 2));
  EXPECT_EQ(g.Add(g.Mul(g.Int(2), a), g.Mul(g.Int(3), a)), g.Mul(g.Int(5), a));
  EXPECT_EQ(g.Sub(a, a), g.Int(0));
  // sin(-u) = -sin(u), cos(-u) = cos(u); sums inside products get a positive leading term.
  EXPECT_EQ(g.Sin(g.Sub(b, a)), g.Neg(g.Sin(g.Sub(a, b))));
  EXPECT_EQ(g.Cos(g.Sub(b, a)), g.Cos(g.Sub(a, b)));
  EXPECT_EQ(g.Mul(c, g.Sub(b, a)), g.Neg(g.Mul(c, g.Sub(a, b))));
}

TEST(IrTest, CompareIsATotalContentOrder) {
  Graph g1, g2;
  // Build the same expressions in opposite orders in two graphs: same relative order.
  const Expr x1 = g1.Sin(g1.Var(0)), y1 = g1.Add(g1.Var(1), g1.Int(1));
  const Expr y2 = g2.Add(g2.Var(1), g2.Int(1)), x2 = g2.Sin(g2.Var(0));
  EXPECT_EQ(g1.Compare(x1, y1) < 0, g2.Compare(x2, y2) < 0);
  EXPECT_EQ(g1.Compare(x1, x1), 0);
}

TEST(IrTest, InterningAndCanonicalOrder) {
  Graph g;
  const Expr x = g.Var(0), y = g.Var(1);
  EXPECT_EQ(g.Var(0), x);
  EXPECT_EQ(g.Add(x, y), g.Add(y, x));
  EXPECT_EQ(g.Mul(x, y), g.Mul(y, x));
  EXPECT_EQ(g.Add({x, g.Add(y, g.Int(1))}), g.Add({g.Int(1), y, x})) << "sums are flattened and sorted";
  EXPECT_EQ(g.Add(g.Int(2), g.Int(3)), g.Int(5)) << "constants fold";
  EXPECT_TRUE(g.IsZero(g.Sub(x, x)));
  EXPECT_EQ(Sample(g), Sample(g)) << "the same expression built twice is one node";
  EXPECT_EQ(g.Compare(g.Add(x, y), g.Add(y, x)), 0);
  EXPECT_NE(g.Compare(x, y), 0);
  EXPECT_EQ(g.Variables(Sample(g)), (std::vector<int>{0, 1}));
}

// d/dx and d/dy of the sample against fourth-order central differences at random points.
TEST(IrTest, DiffMatchesCentralDifferences) {
  Graph g;
  const Expr e = Sample(g);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.9, 0.9);
  for (int trial = 0; trial < 20; ++trial) {
    const std::vector<double> at{u(rng), u(rng)};
    for (int var = 0; var < 2; ++var) {
      const double h = 1e-3;
      const auto f = [&](double d) {
        std::vector<double> v = at;
        v[static_cast<std::size_t>(var)] += d;
        return Value(g, e, v);
      };
      const double fd = (-f(2 * h) + 8 * f(h) - 8 * f(-h) + f(-2 * h)) / (12 * h);
      const double exact = Value(g, g.Diff(e, var), at);
      EXPECT_NEAR(exact, fd, 1e-8 * std::max(1.0, std::abs(fd))) << "d/dv" << var << " at " << at[0] << ", " << at[1];
    }
  }
}

TEST(IrTest, SubstituteAndNegate) {
  Graph g;
  const Expr e = Sample(g);
  const Expr y2 = g.Mul(g.Int(2), g.Var(1));
  const Expr sub = g.Substitute(e, 0, y2);  // x -> 2y
  EXPECT_EQ(g.Variables(sub), std::vector<int>{1});
  for (double y : {-0.7, 0.1, 0.45}) {
    EXPECT_NEAR(Value(g, sub, {0, y}), Value(g, e, {2 * y, y}), 1e-14);
    EXPECT_NEAR(Value(g, g.Negate(e), {0.3, y}), -Value(g, e, {0.3, y}), 1e-14);
  }
}

// TextOf prints GiNaC input syntax (the singular set's conditions, the generated comments): read
// back by GiNaC's parser, it evaluates to the IR's value in 30-digit arithmetic.
TEST(IrTest, TextReadsBackInGiNaC) {
  Graph g;
  const Expr e = Sample(g);
  const std::string text = TextOf(g, e, [](int v) { return v == 0 ? std::string("x") : std::string("y"); });
  const GiNaC::symbol x("x"), y("y");
  GiNaC::symtab table{{"x", x}, {"y", y}};
  GiNaC::parser reader(table);
  const GiNaC::ex parsed = reader(text);
  for (const auto& [a, b] : {std::pair{0.3, -0.2}, {-0.8, 0.6}}) {
    const GiNaC::ex v = GiNaC::evalf(parsed.subs(GiNaC::lst{x == GiNaC::numeric(a), y == GiNaC::numeric(b)}));
    ASSERT_TRUE(GiNaC::is_a<GiNaC::numeric>(v)) << text;
    const double exact = EvaluateIRExact(g, {e}, {a, b}, 30)[0].to_double();
    EXPECT_NEAR(GiNaC::ex_to<GiNaC::numeric>(v).to_double(), exact, 1e-13 * std::abs(exact)) << text;
  }
}

}  // namespace
}  // namespace locogen::gen::ir
