// The spec's inputs (issue 20): `actuated`, `spring` and `damping` on shape variables, the
// `inputs:` list and its default, every mistake an error at its node; and the plan's refusal of
// what the derivation does not handle yet (passive variables, body-velocity inputs).
#include <gtest/gtest.h>

#include "locogen/plan/plan.h"
#include "locogen/spec/spec_parser.h"
#include "spec_test_support.h"

namespace locogen::gen {
namespace {

using spec_test::ExpectError;
using spec_test::kBlockSpec;
using spec_test::Replace;

std::string WithJoints(const std::string& joints, const std::string& inputs = "") {
  std::string text = Replace(kBlockSpec, "joints:\n  - name: alpha1\n  - name: alpha2\n", "joints:\n" + joints);
  if (!inputs.empty()) text += "inputs:\n" + inputs;
  return text;
}

TEST(SpecInputsTest, DefaultInputsAreTheActuatedShapeVariables) {
  const ModelSpec spec = ParseSpecText(kBlockSpec, "t.yaml");
  ASSERT_EQ(spec.inputs.size(), 2u);
  for (int j = 0; j < 2; ++j) {
    EXPECT_EQ(spec.inputs[static_cast<std::size_t>(j)].kind, Input::Kind::kShape);
    EXPECT_EQ(spec.inputs[static_cast<std::size_t>(j)].index, j);
    EXPECT_TRUE(spec.shape[static_cast<std::size_t>(j)].actuation.actuated);
  }
  EXPECT_NO_THROW(CheckDerivableInputs(spec));
  const ModelSpec passive = ParseSpecText(
      WithJoints("  - name: alpha1\n  - {name: alpha2, actuated: false, spring: {stiffness: 2*m, rest: 0.1}, "
                 "damping: m}\n"),
      "t.yaml");
  ASSERT_EQ(passive.inputs.size(), 1u);  // the passive variable is not an input
  EXPECT_EQ(passive.inputs[0].index, 0);
  const Actuation& a = passive.shape[1].actuation;
  EXPECT_FALSE(a.actuated);
  ASSERT_TRUE(a.stiffness && a.rest && a.damping);
  EXPECT_EQ(a.stiffness->text, "2*m");
  EXPECT_EQ(a.rest->text, "0.1");
  EXPECT_EQ(a.damping->text, "m");
}

TEST(SpecInputsTest, AnExplicitListIsReadInOrder) {
  const ModelSpec spec = ParseSpecText(WithJoints("  - name: alpha1\n  - name: alpha2\n",
                                                  "  - {joint: alpha1}\n  - {body_velocity: theta}\n"
                                                  "  - {joint: alpha2}\n"),
                                       "t.yaml");
  ASSERT_EQ(spec.inputs.size(), 3u);
  EXPECT_EQ(spec.inputs[1].kind, Input::Kind::kBodyVelocity);
  EXPECT_EQ(spec.inputs[1].index, 2);
  EXPECT_EQ(spec.inputs[2].index, 1);
}

TEST(SpecInputsTest, MistakesAreErrorsAtTheirNode) {
  const std::string two = "  - name: alpha1\n  - name: alpha2\n";
  ExpectError(WithJoints("  - {name: alpha1, actuated: maybe}\n  - name: alpha2\n"),
              "t.yaml:21:30: error: ", "joint 'alpha1': actuated must be true or false, got 'maybe'");
  ExpectError(WithJoints("  - {name: alpha1, damping: m}\n  - name: alpha2\n"), "t.yaml:21:20: error: ",
              "joint 'alpha1': 'damping' acts on a passive shape variable: add 'actuated: false'");
  ExpectError(WithJoints("  - {name: alpha1, actuated: false, spring: {rest: 0}}\n  - name: alpha2\n"),
              "t.yaml:21:45: error: ", "missing required key 'stiffness'");
  ExpectError(WithJoints("  - {name: alpha1, actuated: false, spring: {stiffness: -m}}\n  - name: alpha2\n"),
              "t.yaml:21:57: error: ", "stiffness evaluates to -0.05 at the default parameters; it must be >= 0");
  ExpectError(WithJoints(two, "  - {joint: alpha1}\n"), "t.yaml:25:1: error: ",
              "shape variable 'alpha2' is actuated but not in inputs: list it, or mark it 'actuated: false'");
  ExpectError(WithJoints(two, "  - {joint: alpha1}\n  - {joint: alpha1}\n  - {joint: alpha2}\n"),
              "t.yaml:27:13: error: ", "input 'alpha1' is listed twice");
  ExpectError(WithJoints(two, "  - {joint: beta}\n"),
              "t.yaml:26:13: error: ", "unknown joint 'beta' in inputs; the joints are: alpha1, alpha2");
  ExpectError(WithJoints(two, "  - {rotor: alpha1}\n"),
              "t.yaml:26:13: error: ", "unknown rotor 'alpha1' in inputs (the spec has none)");
  ExpectError(WithJoints(two, "  - {body_velocity: z}\n"),
              "t.yaml:26:21: error: ", "body_velocity must be x, y or theta, got 'z'");
  ExpectError(WithJoints(two, "  - {joint: alpha1, body_velocity: x}\n"),
              "t.yaml:26:5: error: ", "each entry of 'inputs' names one input");
  ExpectError(WithJoints("  - name: alpha1\n  - {name: alpha2, actuated: false}\n",
                         "  - {joint: alpha1}\n  - {joint: alpha2}\n"),
              "t.yaml:27:13: error: ", "shape variable 'alpha2' is passive (actuated: false)");
}

// What the derivation does not handle yet is refused before any geometry, at its node.
TEST(SpecInputsTest, ThePlanRefusesWhatIsNotDerivedYet) {
  const auto refused = [](const std::string& text, const std::string& where, const std::string& what) {
    const ModelSpec spec = ParseSpecText(text, "t.yaml");
    try {
      CheckDerivableInputs(spec);
      ADD_FAILURE() << "no error; expected " << what;
    } catch (const SpecError& e) {
      EXPECT_NE(std::string(e.what()).find(where), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  refused(WithJoints("  - name: alpha1\n  - {name: alpha2, actuated: false}\n"),
          "t.yaml:22:20: error: ", "does not derive passive shape variables yet");
  const std::string two = "  - name: alpha1\n  - name: alpha2\n";
  refused(WithJoints(two, "  - {joint: alpha1}\n  - {joint: alpha2}\n  - {body_velocity: x}\n"),
          "t.yaml:28:21: error: ", "does not derive body-velocity inputs yet");
  refused(WithJoints(two, "  - {joint: alpha2}\n  - {joint: alpha1}\n"),
          "t.yaml:26:13: error: ", "list them in shape order");
}

}  // namespace
}  // namespace locogen::gen
