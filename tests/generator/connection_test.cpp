// The connection stage: K(r) of xi = K rdot against the paper's eq. (8), against the constraints
// (exactly, in the ring), against a numeric solve of the hand geometry's constraints, and the
// structured form (-adj(Og) Or / det on the IR) against the closed form.
#include <cmath>
#include <random>

#include <gtest/gtest.h>
#include <Eigen/Dense>

#include "stage_support.h"

namespace locogen::gen {
namespace {

using GiNaC::ex;
using stage_test::Close;
using stage_test::EvaluateAt;
using stage_test::Exact;
using stage_test::StageRun;
using stage_test::State;

// For three_link_snake K(r) equals the paper's eq. (8) identically (exact rational functions):
//   K = [L/2 (cos a2 + 1), L/2 (cos a1 + 1); 0, 0; sin a2, sin a1] / D.
TEST(ConnectionStageTest, PaperSnakeConnectionEqualsEquation8Symbolically) {
  StageRun run = Exact("models/three_link_snake.yaml");
  Context& ctx = *run.ctx;
  const Connection conn = ComputeConnection(ctx, run.plan.velocity, run.constraints, run.lagrangian);
  const ex L = ctx.Param(0);
  const ex s1 = ctx.Sin(0), c1 = ctx.Cos(0), s2 = ctx.Sin(1), c2 = ctx.Cos(1);
  const ex D = s1 - s2 + (s1 * c2 - c1 * s2);  // sin a1 - sin a2 + sin(a1 - a2)
  const ex paper[3][2] = {{L / 2 * (c2 + 1) / D, L / 2 * (c1 + 1) / D}, {0, 0}, {s2 / D, s1 / D}};
  ASSERT_EQ(conn.K.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    ASSERT_EQ(conn.K[i].size(), 2u);
    for (std::size_t j = 0; j < 2; ++j) {
      EXPECT_TRUE(GiNaC::normal(conn.K[i][j] - paper[i][j]).is_zero()) << "K(" << i << "," << j << ")";
      EXPECT_TRUE(GiNaC::normal(conn.Column(static_cast<int>(j))[i] - conn.K[i][j]).is_zero());
    }
  }
}

// omega_body (K rdot, rdot) = 0 for every rdot: each row times [K; I] vanishes identically in the
// ring (body frame, theta = 0).
TEST(ConnectionStageTest, ReconstructionSolvesTheConstraintsExactly) {
  for (const char* path :
       {"models/three_link_snake.yaml", "models/offset_wheel_snake.yaml", "models/five_link_snake.yaml"}) {
    StageRun run = Exact(path);
    const Connection conn = ComputeConnection(*run.ctx, run.plan.velocity, run.constraints, run.lagrangian);
    const std::size_t s = static_cast<std::size_t>(run.ctx->shape_dim());
    for (const auto& row : run.constraints.body_rows) {
      for (std::size_t j = 0; j < s; ++j) {
        ex sum = row[3 + j];
        for (std::size_t i = 0; i < 3; ++i) sum += row[i] * conn.K[i][j];
        EXPECT_TRUE(GiNaC::normal(sum).is_zero()) << path << " column " << j;
      }
    }
  }
}

// Any choice of inputs (issue 20): with the heading rate and rdot_2 prescribed on the paper's
// snake, the dependent components (xi_x, xi_y, rdot_1) = K u solve the constraints identically
// (each row times the velocity vanishes in the ring), and agree with the default choice: the
// rdot_1 this K gives, put back into the default K, reproduces the prescribed heading rate.
TEST(ConnectionStageTest, AnyChoiceOfInputsSolvesTheConstraints) {
  StageRun run = Exact("models/three_link_snake.yaml");
  VelocityPartition v = run.plan.velocity;
  v.dependent = {0, 1, v.ShapeIndex(0)};
  v.inputs = {2, v.ShapeIndex(1)};
  const Connection chosen = ComputeConnection(*run.ctx, v, run.constraints, run.lagrangian);
  ASSERT_EQ(chosen.K.size(), 3u);
  for (const auto& row : run.constraints.body_rows) {
    for (std::size_t u = 0; u < v.inputs.size(); ++u) {
      ex sum = row[static_cast<std::size_t>(v.inputs[u])];
      for (std::size_t d = 0; d < v.dependent.size(); ++d)
        sum += row[static_cast<std::size_t>(v.dependent[d])] * chosen.K[d][u];
      EXPECT_TRUE(GiNaC::normal(sum).is_zero()) << "input " << u;
    }
  }
  // Default K: xi_theta = K_31 rdot_1 + K_32 rdot_2. With u = (omega, rdot_2) = (1, 0):
  // rdot_1 = chosen K(2, 0), and K_31 rdot_1 must be 1.
  const Connection base = ComputeConnection(*run.ctx, run.plan.velocity, run.constraints, run.lagrangian);
  EXPECT_TRUE(GiNaC::normal(base.K[2][0] * chosen.K[2][0] - 1).is_zero());
}

// K from the hand geometry: Og (3x3) and Or (3xs, contact velocities by central differences)
// of HandConstraintRows, K = -Og^{-1} Or by Eigen.
std::vector<double> HandK(const ModelSpec& spec, const State& x) {
  const std::vector<std::vector<double>> rows = stage_test::HandConstraintRows(spec, x.params, x.shape);
  const long s = static_cast<long>(x.shape.size());
  Eigen::Matrix3d og;
  Eigen::MatrixXd orr(3, s);
  for (long i = 0; i < 3; ++i) {
    const auto& row = rows[static_cast<std::size_t>(i)];
    for (long j = 0; j < 3; ++j) og(i, j) = row[static_cast<std::size_t>(j)];
    for (long j = 0; j < s; ++j) orr(i, j) = row[static_cast<std::size_t>(3 + j)];
  }
  const Eigen::MatrixXd k = -og.partialPivLu().solve(orr);
  std::vector<double> out;
  for (long i = 0; i < 3; ++i) {
    for (long j = 0; j < s; ++j) out.push_back(k(i, j));
  }
  return out;
}

// The connection stage's three quantities under the model's own plan equal the numeric solve:
// `body-velocity-matrix` K, `local-connection` -K, `world-velocity-matrix` blkdiag(R(theta), 1) K.
TEST(ConnectionStageTest, QuantitiesMatchANumericSolveOfTheHandConstraints) {
  std::mt19937 rng(41);
  for (const char* path :
       {"models/three_link_snake.yaml", "models/offset_wheel_snake.yaml", "models/five_link_snake.yaml"}) {
    SCOPED_TRACE(path);
    StageRun run = Exact(path);
    Context& ctx = *run.ctx;
    const ConstraintsIR cir =
        ConstraintsOnIR(run.plan, *run.forms, run.constraints, run.forms->Of(run.constraints.determinant));
    const ConnectionIR k = ConnectionOnIR(run.plan, *run.forms, run.connection, cir);
    const std::size_t s = static_cast<std::size_t>(ctx.shape_dim());
    for (const Quantity& q : k.quantities) {
      // K and what is formed from it follow the plan; its Jacobian is differentiated on the IR.
      if (q.name != "body-velocity-matrix-jacobian") {
        EXPECT_EQ(q.closed_form, run.plan.connection_closed_form) << q.name;
      }
    }
    for (int trial = 0; trial < 5; ++trial) {
      const State x = stage_test::RandomState(run, rng);
      const std::vector<double> K = HandK(*run.spec, x);
      std::vector<double> minus_k, world(3 * s);
      for (double e : K) minus_k.push_back(-e);
      for (std::size_t j = 0; j < s; ++j) {
        world[j] = std::cos(x.theta) * K[j] - std::sin(x.theta) * K[s + j];
        world[s + j] = std::sin(x.theta) * K[j] + std::cos(x.theta) * K[s + j];
        world[2 * s + j] = K[2 * s + j];
      }
      EXPECT_TRUE(Close(EvaluateAt(ctx, x, k.K.entries), K, 1e-8));
      EXPECT_TRUE(Close(EvaluateAt(ctx, x, stage_test::Find(k.quantities, "body-velocity-matrix").entries), K, 1e-8));
      EXPECT_TRUE(Close(EvaluateAt(ctx, x, stage_test::Find(k.quantities, "local-connection").entries), minus_k, 1e-8));
      EXPECT_TRUE(
          Close(EvaluateAt(ctx, x, stage_test::Find(k.quantities, "world-velocity-matrix").entries), world, 1e-8));
      for (const Factor& f : k.K.guard) EXPECT_NE(EvaluateAt(ctx, x, f.expr), 0.0);
    }
  }
}

// -adj(Og) Or / det built on the IR (plan.connection_closed_form = false, with either
// determinant) equals the closed form: the ring's K at random shapes, and for the paper's snake
// also its conversion to the IR (plan.connection_closed_form = true) in all three quantities. The
// structured guard is the determinant's configuration-dependent factors.
TEST(ConnectionStageTest, StructuredConnectionEqualsTheClosedForm) {
  std::mt19937 rng(42);
  for (const char* path :
       {"models/three_link_snake.yaml", "models/offset_wheel_snake.yaml", "models/five_link_snake.yaml"}) {
    SCOPED_TRACE(path);
    StageRun run = Exact(path);
    Context& ctx = *run.ctx;
    const Factored& det = run.forms->Of(run.constraints.determinant);
    std::vector<ex> ring;
    for (const auto& row : run.connection.K) ring.insert(ring.end(), row.begin(), row.end());
    // Closed forms of the larger models' K are slow to convert: only the paper's snake has both.
    const bool with_closed = run.plan.connection_closed_form;
    std::vector<ConnectionIR> forms;
    for (const auto& [connection_closed, determinant_closed] :
         {std::pair{true, true}, std::pair{false, true}, std::pair{false, false}}) {
      if (connection_closed && !with_closed) continue;
      Plan plan = run.plan;
      plan.connection_closed_form = connection_closed;
      plan.determinant_closed_form = determinant_closed;
      const ConstraintsIR cir = ConstraintsOnIR(plan, *run.forms, run.constraints, det);
      forms.push_back(ConnectionOnIR(plan, *run.forms, run.connection, cir));
      if (!connection_closed) {
        std::vector<ir::Expr> expected;
        for (const Factor& f : cir.determinant.factors) {
          if (!f.positive) expected.push_back(f.expr);
        }
        std::vector<ir::Expr> guard;
        for (const Factor& f : forms.back().K.guard) guard.push_back(f.expr);
        EXPECT_EQ(guard, expected);
      }
    }
    EXPECT_EQ(forms.size(), with_closed ? 3u : 2u);
    for (int trial = 0; trial < 4; ++trial) {
      const State x = stage_test::RandomState(run, rng);
      const std::vector<double> exact = stage_test::RingValues(ctx, x, ring);
      for (const ConnectionIR& k : forms) {
        EXPECT_TRUE(Close(EvaluateAt(ctx, x, k.K.entries), exact, 1e-11));
        for (const Quantity& q : k.quantities) {
          const std::vector<double> a = EvaluateAt(ctx, x, q.entries);
          const std::vector<double> b = EvaluateAt(ctx, x, stage_test::Find(forms[0].quantities, q.name).entries);
          EXPECT_TRUE(Close(a, b, 1e-11)) << q.name;
        }
      }
    }
  }
}

}  // namespace
}  // namespace locogen::gen
