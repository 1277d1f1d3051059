// The C++ printer on tiny expressions, with exact strings (the IR itself: ir_test.cpp).
#include <gtest/gtest.h>

#include "locogen/emit/cpp_emitter.h"
#include "locogen/ir/expr.h"

namespace locogen::gen {
namespace {

using ir::Expr;
using ir::Graph;

std::string Name(int v) { return std::string(1, static_cast<char>('a' + v)); }

TEST(EmitCppTest, LiteralsAreExactAndTyped) {
  EXPECT_EQ(CppLiteral(GiNaC::numeric(3)), "Scalar(3)");
  EXPECT_EQ(CppLiteral(GiNaC::numeric(-1, 4)), "Scalar(-0.25)");
  EXPECT_EQ(CppLiteral(GiNaC::numeric(1, 3)), "(Scalar(1) / Scalar(3))");
}

TEST(EmitCppTest, StraightLineSharesSubexpressionsAndCallsOnce) {
  Graph g;
  const Expr a = g.Var(0), b = g.Var(1);
  const Expr s = g.Sin(g.Mul(g.Const(GiNaC::numeric(1, 2)), g.Sub(a, b)));
  const Expr e1 = g.Mul(g.Int(2), s);
  const Expr e2 = g.Div(a, s);
  const StraightLine code = EmitStraightLine(g, {e1, e2}, Name);
  ASSERT_EQ(code.lines.size(), 2u);
  EXPECT_EQ(code.lines[0], "const Scalar t0 = sin(Scalar(0.5) * (a - b));");
  EXPECT_EQ(code.lines[1], "const Scalar t1 = Scalar(1) / t0;");
  EXPECT_EQ(code.roots[0], "Scalar(2) * t0");
  EXPECT_EQ(code.roots[1], "a * t1");
  EXPECT_EQ(code.ops.trig, 1);
  EXPECT_EQ(code.ops.div, 1);
}

TEST(EmitCppTest, PowersAndSignsPrintAsArithmetic) {
  Graph g;
  const Expr a = g.Var(0), b = g.Var(1);
  const StraightLine code = EmitStraightLine(g, {g.Sub(g.Pow(a, 2), g.Mul(g.Int(3), b)), g.Pow(g.Add(a, b), 5)}, Name);
  EXPECT_EQ(code.roots[0], "a * a - Scalar(3) * b");
  ASSERT_EQ(code.lines.size(), 2u);
  EXPECT_EQ(code.lines[0], "const Scalar t0 = a + b;");
  EXPECT_EQ(code.lines[1], "const Scalar t1 = t0 * t0;");
  EXPECT_EQ(code.roots[1], "t1 * t1 * t0");
}

}  // namespace
}  // namespace locogen::gen
