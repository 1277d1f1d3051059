// The plan stage: the system class from the spec's wheel count alone, and MakePlan's
// representation choices and bracket depth.
#include <algorithm>
#include <regex>

#include <gtest/gtest.h>

#include "locogen/spec/spec_parser.h"
#include "stage_support.h"

namespace locogen::gen {
namespace {

using stage_test::Exact;
using stage_test::ExpectedDiagnostic;
using stage_test::KernelRun;
using stage_test::RunKernel;
using stage_test::SourcePath;
using stage_test::StageRun;

// A chain of `links` links with a wheel on each of the first `wheels` links (one wheel each).
std::string ChainWithWheels(int links, int wheels) {
  std::string yaml = "model: chain\nparameters:\n  - {name: L, default: 0.1, unit: m}\nlinks:\n";
  for (int i = 0; i < links; ++i) {
    yaml += "  - {name: l" + std::to_string(i) + ", length: L" + (i < wheels ? ", wheel: {}" : "") + "}\n";
  }
  yaml += "joints:\n";
  for (int i = 0; i + 1 < links; ++i) yaml += "  - {name: r" + std::to_string(i + 1) + "}\n";
  return yaml + "body_frame: {link: l0}\n";
}

// The system class is the wheel count's, from the spec alone: 3 principally kinematic, 1 or 2
// mixed, 0 purely mechanical; more than 3 fails in ClassifySystem itself, at the `links` key,
// with the diagnostic the corpus files state (the one the CLI prints).
TEST(PlanStageTest, ClassifySystemByTheWheelCount) {
  const std::pair<int, SystemClass> supported[] = {{0, SystemClass::kPurelyMechanical},
                                                   {1, SystemClass::kMixed},
                                                   {2, SystemClass::kMixed},
                                                   {3, SystemClass::kPrincipallyKinematic}};
  for (const auto& [wheels, system] : supported) {
    const ModelSpec spec = ParseSpecText(ChainWithWheels(5, wheels), "chain.yaml");
    ASSERT_EQ(spec.num_wheels(), wheels);
    EXPECT_EQ(ClassifySystem(spec), system) << wheels << " wheels";
  }
  for (const int wheels : {4, 5}) {
    const ModelSpec spec = ParseSpecText(ChainWithWheels(5, wheels), "chain.yaml");
    try {
      ClassifySystem(spec);
      ADD_FAILURE() << wheels << " wheels accepted";
    } catch (const SpecError& e) {
      EXPECT_EQ(e.loc().line, spec.links_loc.line);
      EXPECT_EQ(e.loc().column, spec.links_loc.column);
      EXPECT_NE(e.message().find("the model has " + std::to_string(wheels) + " wheels"), std::string::npos)
          << e.message();
      EXPECT_NE(e.message().find("over-constrained"), std::string::npos) << e.message();
    }
  }
  for (const char* name : {"overconstrained_four_wheels", "five_wheels", "twelve_wheels"}) {
    const std::string relative = std::string("tests/specs/unsupported/") + name + ".yaml";
    const ModelSpec spec = ParseSpecFile(SourcePath(relative));
    try {
      ClassifySystem(spec);
      ADD_FAILURE() << name << " accepted";
    } catch (const SpecError& e) {
      EXPECT_TRUE(std::regex_search(e.what(), std::regex(ExpectedDiagnostic(relative)))) << e.what();
    }
  }
}

// The velocity partition, named once in the plan: V = (xi, rdot) with the 3 group components
// first; today every shape rate an input and xi dependent, for every class of system. The kernels'
// matrices over V (constraint matrix, Lagrangian matrix, Lie bracket) have its size.
TEST(PlanStageTest, VelocityPartitionShapeRatesAreTheInputs) {
  for (int wheels : {0, 1, 2, 3}) {
    const ModelSpec spec = ParseSpecText(ChainWithWheels(4, wheels), "chain.yaml");
    const Plan plan = MakePlan(spec, {});
    const VelocityPartition& v = plan.velocity;
    EXPECT_EQ(v.size(), 6) << wheels;
    EXPECT_EQ(v.dependent, (std::vector<int>{0, 1, 2}));
    EXPECT_EQ(v.inputs, (std::vector<int>{3, 4, 5}));
    EXPECT_EQ(v.ShapeIndex(2), 5);
  }
  StageRun run = Exact("models/three_link_snake.yaml");
  const KernelRun k = RunKernel(run, run.plan);
  EXPECT_EQ(k.constraints.W.front().size(), static_cast<std::size_t>(run.plan.velocity.size()));
  EXPECT_EQ(k.lagrangian.M.size(), static_cast<std::size_t>(run.plan.velocity.size()));
}

// The paper's snake is small: every stage in closed form. The five-link chain's exact K has
// numerators far above the closed-form budget (counted here from the ring): structured forms
// for K and the brackets. For every model the choices nest: closed brackets need a closed K,
// a closed K a closed determinant.
TEST(PlanStageTest, ClosedFormsForThreeLinksStructuredFormsForFiveLinks) {
  auto largest_numerator = [](const StageRun& run) {
    std::size_t most = 0;
    for (const auto& row : run.connection.K) {
      for (const GiNaC::ex& e : row) {
        const GiNaC::ex n = GiNaC::expand(GiNaC::numer(e));
        most = std::max(most, GiNaC::is_a<GiNaC::add>(n) ? n.nops() : std::size_t{1});
      }
    }
    return most;
  };
  const StageRun three = Exact("models/three_link_snake.yaml");
  EXPECT_EQ(three.plan.system, SystemClass::kPrincipallyKinematic);
  EXPECT_EQ(three.plan.shape_dim, 2);
  EXPECT_TRUE(three.plan.determinant_closed_form);
  EXPECT_TRUE(three.plan.connection_closed_form);
  EXPECT_TRUE(three.plan.brackets_closed_form);
  EXPECT_TRUE(three.plan.has_brackets());
  EXPECT_TRUE(three.plan.has_planar_larc());
  EXPECT_LE(largest_numerator(three), 6u);

  const StageRun five = Exact("models/five_link_snake.yaml");
  EXPECT_EQ(five.plan.shape_dim, 4);
  EXPECT_FALSE(five.plan.connection_closed_form);
  EXPECT_FALSE(five.plan.brackets_closed_form);
  EXPECT_TRUE(five.plan.has_brackets());
  EXPECT_FALSE(five.plan.has_planar_larc());
  EXPECT_GT(largest_numerator(five), 12u);

  const StageRun offset = Exact("models/offset_wheel_snake.yaml");  // closed determinant, structured K
  EXPECT_TRUE(offset.plan.determinant_closed_form);
  EXPECT_FALSE(offset.plan.connection_closed_form);
  for (const StageRun* run : {&three, &five, &offset}) {
    EXPECT_TRUE(!run->plan.brackets_closed_form || run->plan.connection_closed_form) << run->spec->name;
    EXPECT_TRUE(!run->plan.connection_closed_form || run->plan.determinant_closed_form) << run->spec->name;
  }
}

// Automatic depth: 2 for two shape variables (one first bracket cannot span the three group
// directions), 1 for more. A requested depth is honoured, never below what two shape variables
// need, and the brackets stage builds exactly the brackets of that depth.
TEST(PlanStageTest, BracketDepthAutomaticAndRequested) {
  StageRun three = Exact("models/three_link_snake.yaml");
  StageRun five = Exact("models/five_link_snake.yaml");
  auto depth = [](StageRun& run, int requested) {
    DeriveOptions options;
    options.bracket_depth = requested;
    return MakePlan(*run.spec, options).bracket_depth;
  };
  EXPECT_EQ(three.plan.bracket_depth, 2);
  EXPECT_EQ(depth(three, 1), 2);
  EXPECT_EQ(depth(three, 3), 3);
  EXPECT_EQ(five.plan.bracket_depth, 1);
  EXPECT_EQ(depth(five, 2), 2);
  EXPECT_EQ(depth(five, 3), 3);

  // Five links, four shape variables: 6 pairs; depth 2 adds [X_k, [X_i, X_j]] for 4 x 6.
  const KernelRun automatic = RunKernel(five, five.plan);
  EXPECT_EQ(automatic.brackets.height.size(), 6u);
  EXPECT_TRUE(automatic.brackets.second.empty());
  Plan deeper = five.plan;
  deeper.bracket_depth = depth(five, 2);
  const KernelRun requested = RunKernel(five, deeper);
  EXPECT_EQ(requested.brackets.depth, 2);
  EXPECT_EQ(requested.brackets.second.size(), 24u);
  const Quantity& larc = stage_test::Find(requested.brackets.quantities, "larc-matrix");
  EXPECT_EQ(larc.cols, 30);
}

}  // namespace
}  // namespace locogen::gen
