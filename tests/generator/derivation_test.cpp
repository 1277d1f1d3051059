// End to end: every quantity of every built-in model, derived in-process (Derive()) and evaluated
// in CLN, against the compiled kernels. The stages are tested one by one in <stage>_test.cpp.
#include <random>

#include <gtest/gtest.h>

#include "locogen/eval/evaluator.h"
#include "locogen/driver/pipeline.h"
#include "locogen/models/builtin.h"

namespace locogen::gen {
namespace {

std::string ModelPath(const std::string& name) { return std::string(LOCOGEN_SOURCE_DIR) + "/models/" + name + ".yaml"; }

class DerivationTest : public ::testing::TestWithParam<const runtime::ModelInfo*> {};

// `--spec` evaluates the IR in-process; it must agree with the compiled kernels (one test per
// model, so that ctest runs them in parallel).
TEST_P(DerivationTest, InProcessEvaluationAgreesWithCompiledKernels) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> angle(-3.0, 3.0);
  {
    const runtime::ModelInfo* info = GetParam();
    DerivedModel m = DeriveSpecFile(ModelPath(info->name));
    ASSERT_EQ(m.quantities.size(), info->quantities.size()) << info->name;
    // The models with momentum have larger closed forms (the inertia is in the connection):
    // fewer points keep the 30-digit evaluation short.
    const int momentum = m.plan.momentum_dim, trials = momentum > 0 ? 4 : 20;
    for (int trial = 0; trial < trials; ++trial) {
      runtime::EvalInputs in;
      for (int j = 0; j < info->shape_dim; ++j) in.shape.push_back(angle(rng));
      in.theta = angle(rng);
      for (const auto& p : info->params) in.params.push_back(p.default_value * (1 + 0.1 * trial / 20.0));
      for (int j = 0; j < info->shape_dim; ++j) {
        in.shape_velocity.push_back(angle(rng));
        in.shape_acceleration.push_back(angle(rng));
        in.torque.push_back(0.01 * angle(rng));
      }
      for (int i = 0; i < momentum; ++i) in.momentum.push_back(0.01 * angle(rng));
      const runtime::EvalArgs a = in.Args();
      for (const runtime::QuantityInfo& q : info->quantities) {
        const Quantity* gq = m.Find(q.name);
        ASSERT_NE(gq, nullptr) << q.name;
        std::vector<double> out(static_cast<std::size_t>(q.rows * q.cols));
        double det = 0;
        const runtime::Status st = q.eval(a, out.data(), &det);
        const runtime::EvalResult v = EvaluateQuantity(m, *gq, in);
        ASSERT_EQ(st, v.status) << info->name << " " << q.name;
        double scale = 1e-300, diff = 0;
        for (std::size_t i = 0; i < out.size(); ++i) {
          scale = std::max(scale, std::abs(v.values[i]));
          diff = std::max(diff, std::abs(out[i] - v.values[i]));
        }
        // Closed forms are well-conditioned; determinants formed on a large model's IR carry the
        // conditioning of the determinant of their (accurate) columns.
        // The absolute floor covers entries that vanish by cancellation (a gradient at a symmetric
        // point): a few ulps of their terms' size, not of the result.
        EXPECT_LE(diff, (gq->closed_form ? 1e-13 : 1e-7) * scale + 1e-14) << info->name << " " << q.name;
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(BuiltinModels, DerivationTest,
                         ::testing::ValuesIn(models::BuiltinModels().begin(), models::BuiltinModels().end()),
                         [](const ::testing::TestParamInfo<const runtime::ModelInfo*>& p) {
                           return std::string(p.param->name);
                         });

}  // namespace
}  // namespace locogen::gen
