// Long chains and the body frame anywhere (issue 12, bounded generation): chains of 4 to 9 links
// with wheels on the first, middle and last link and the body frame on the head or the middle
// link derive (the long ones and the head-frame ones without the exact phase, on the IR only),
// and their reconstruction, mass matrix and forward dynamics equal the independent reference
// (tests/reference: numeric constraint solve, AD, full-coordinate multiplier dynamics) at random
// shapes. Unequal lengths, masses and inertias per link keep the chain free of symmetries that
// could hide a wrong index.
#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include <gtest/gtest.h>
#include <Eigen/Dense>

#include "locogen/eval/evaluator.h"
#include "locogen/driver/pipeline.h"
#include "locogen/models/builtin.h"
#include "locogen/spec/spec_parser.h"
#include "reference/reference.h"

namespace locogen::gen {
namespace {

struct ChainCase {
  int links;
  int body;  // 0-based link of the body frame
};

double Length(int i) { return 0.08 + 0.013 * i; }
double Mass(int i) { return 0.04 + 0.007 * i; }
double Inertia(int i) { return 3e-5 + 4e-6 * i; }
bool Wheeled(int i, int links) { return i == 0 || i == links / 2 || i == links - 1; }

std::string Spec(const ChainCase& c) {
  std::string yaml = "model: chain" + std::to_string(c.links) + "\nlinks:\n";
  char line[200];
  for (int i = 0; i < c.links; ++i) {
    std::snprintf(line, sizeof line, "  - {name: l%d, length: %.17g, mass: %.17g, inertia: %.17g%s}\n", i, Length(i),
                  Mass(i), Inertia(i), Wheeled(i, c.links) ? ", wheel: {}" : "");
    yaml += line;
  }
  yaml += "joints:\n";
  for (int i = 1; i < c.links; ++i) yaml += "  - {name: r" + std::to_string(i) + "}\n";
  return yaml + "body_frame: {link: l" + std::to_string(c.body) + "}\n";
}

reference::Chain Reference(const ChainCase& c) {
  reference::Chain chain;
  for (int i = 0; i < c.links; ++i) {
    reference::Link link{Length(i), Mass(i), Inertia(i), 0, {}};
    if (Wheeled(i, c.links)) link.wheels.push_back(reference::Wheel{});
    chain.links.push_back(link);
  }
  chain.joint_signs.assign(static_cast<std::size_t>(c.links - 1), 1);
  chain.body_link = c.body;
  return chain;
}

Eigen::MatrixXd Value(const DerivedModel& m, const char* name, const runtime::EvalInputs& in) {
  const Quantity* q = m.Find(name);
  EXPECT_NE(q, nullptr) << name;
  if (q == nullptr) return {};
  const runtime::EvalResult v = EvaluateQuantity(m, *q, in);
  EXPECT_EQ(v.status, runtime::Status::kOk) << name;
  return Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(v.values.data(),
                                                                                                  q->rows, q->cols);
}

double Relative(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) { return (a - b).norm() / b.norm(); }

class LongChainTest : public ::testing::TestWithParam<ChainCase> {};

TEST_P(LongChainTest, MatchesTheReference) {
  const ChainCase c = GetParam();
  const DerivedModel m = Derive(ParseSpecText(Spec(c), "chain.yaml"), {});
  // The plan: the exact phase only for short distances from the body frame (docs/architecture.md).
  const int farthest = std::max(c.body, c.links - 1 - c.body);
  EXPECT_EQ(m.plan.exact_phase, farthest <= 3 && c.links <= 7) << "links " << c.links << " body " << c.body;
  const reference::Chain chain = Reference(c);
  const int s = c.links - 1;
  std::mt19937 rng(static_cast<unsigned>(100 * c.links + c.body));
  std::uniform_real_distribution<double> angle(-1.2, 1.2);
  int compared = 0;
  for (int trial = 0; trial < 40 && compared < 4; ++trial) {
    Eigen::VectorXd r(s), rdot(s), tau(s);
    for (int j = 0; j < s; ++j) {
      r(j) = angle(rng);
      rdot(j) = angle(rng);
      tau(j) = 1e-3 * angle(rng);
    }
    if (reference::RankRatio(chain, r) < 1e-2) continue;  // away from the singular set
    runtime::EvalInputs in;
    in.shape.assign(r.data(), r.data() + s);
    in.shape_velocity.assign(rdot.data(), rdot.data() + s);
    in.torque.assign(tau.data(), tau.data() + s);
    const Eigen::MatrixXd K = Value(m, "body-velocity-matrix", in);
    const Eigen::MatrixXd Mt = Value(m, "mass-matrix", in);
    const Eigen::MatrixXd rddot = Value(m, "forward-dynamics", in);
    EXPECT_LT(Relative(K, reference::BodyVelocityMatrix(chain, r)), 1e-10) << "r = " << r.transpose();
    EXPECT_LT(Relative(Mt, reference::ConstrainedMassMatrix(chain, r)), 1e-10) << "r = " << r.transpose();
    reference::State x;
    x.r = r;
    x.rdot = rdot;
    const Eigen::VectorXd qdd = reference::ForwardDynamics(chain, x, tau);
    EXPECT_LT(Relative(rddot.reshaped(), qdd.tail(s)), 1e-9) << "r = " << r.transpose();
    ++compared;
  }
  EXPECT_EQ(compared, 4);
}

INSTANTIATE_TEST_SUITE_P(Chains, LongChainTest,
                         ::testing::Values(ChainCase{4, 0}, ChainCase{4, 2}, ChainCase{6, 0}, ChainCase{6, 3},
                                           ChainCase{9, 0}, ChainCase{9, 4}),
                         [](const ::testing::TestParamInfo<ChainCase>& p) {
                           return std::to_string(p.param.links) + "_links_body_" + std::to_string(p.param.body);
                         });

// The structured derivation (no exact phase, forced) of every principally kinematic built-in model
// against its compiled kernels (from the exact derivation): the same quantities, equal at random
// shapes. The normalised determinant is the exception by definition: it normalises each factor
// of the determinant, and the structured derivation keeps the determinant as one factor.
TEST(StructuredDerivation, EqualsTheExactDerivationOfEveryKinematicModel) {
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> angle(-2.5, 2.5);
  int models = 0, compared = 0;
  for (const runtime::ModelInfo* info : models::BuiltinModels()) {
    if (runtime::FindQuantity(*info, "momentum-basis") != nullptr || info->shape_dim == 0) continue;
    DeriveOptions options;
    options.exact_phase = false;
    const DerivedModel m =
        Derive(ParseSpecFile(std::string(LOCOGEN_SOURCE_DIR) + "/models/" + info->name + ".yaml"), options);
    if (m.spec->lagrangian) continue;  // a user Lagrangian needs the exact phase (the plan keeps it)
    ++models;
    EXPECT_FALSE(m.plan.exact_phase) << info->name;
    for (int trial = 0; trial < 5; ++trial) {
      runtime::EvalInputs in;
      for (int j = 0; j < info->shape_dim; ++j) {
        in.shape.push_back(angle(rng));
        in.shape_velocity.push_back(angle(rng));
        in.shape_acceleration.push_back(angle(rng));
        in.torque.push_back(1e-3 * angle(rng));
      }
      in.theta = angle(rng);
      for (const runtime::ParameterInfo& p : info->params) in.params.push_back(p.default_value);
      const runtime::EvalArgs args = in.Args();
      for (const runtime::QuantityInfo& q : info->quantities) {
        const std::string name = q.name;
        if (name.rfind("normalized-determinant", 0) == 0) continue;
        const Quantity* gq = m.Find(name);
        ASSERT_NE(gq, nullptr) << info->name << " " << name << " is missing from the structured derivation";
        std::vector<double> kernel(static_cast<std::size_t>(q.rows * q.cols));
        double det = 0;
        const runtime::Status st = q.eval(args, kernel.data(), &det);
        const runtime::EvalResult v = EvaluateQuantity(m, *gq, in);
        ASSERT_EQ(st, v.status) << info->name << " " << name;
        if (st != runtime::Status::kOk) continue;
        double diff = 0, scale = 0;
        for (std::size_t k = 0; k < kernel.size(); ++k) {
          diff = std::max(diff, std::abs(kernel[k] - v.values[k]));
          scale = std::max(scale, std::abs(kernel[k]));
        }
        EXPECT_LE(diff, 1e-9 * scale + 1e-14) << info->name << " " << name;
        ++compared;
      }
    }
  }
  EXPECT_GE(models, 3);
  EXPECT_GT(compared, 300);
  RecordProperty("compared", compared);
}

}  // namespace
}  // namespace locogen::gen
