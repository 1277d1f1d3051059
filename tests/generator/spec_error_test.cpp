// Tests of the spec parser's diagnostics: one per class of error, checked by its exact
// "file:line:col: error:" prefix. The corpus tests/specs/bad/*.yaml states its expected
// diagnostic in its first line ("# expect: REGEX").
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <regex>
#include <string>
#include <vector>

#include "locogen/core/diagnostics.h"
#include "locogen/spec/model_spec.h"
#include "locogen/spec/spec_parser.h"

#include "spec_test_support.h"

namespace locogen::gen {
namespace {

namespace fs = std::filesystem;
using spec_test::ExpectError;
using spec_test::ExpectPrefixesParseOrFail;
using spec_test::kBlockSpec;
using spec_test::ReadFile;
using spec_test::Replace;

// ---- diagnostics, one per class of error
// ---------------------------------------------------------

TEST(SpecErrorTest, InvalidYaml) {
  ExpectError("model: [a, b\nlinks: x\n", "t.yaml:", "invalid YAML: ");
  ExpectError("model: a\n  links: b\n", "t.yaml:2:8: error: ", "invalid YAML: ");
}

TEST(SpecErrorTest, EmptyOrNotAMap) {
  ExpectError("", "t.yaml:1:1: error: ", "the spec is empty");
  ExpectError("# just a comment\n", "t.yaml:1:1: error: ", "the spec is empty");
  ExpectError("just a string\n", "t.yaml:1:1: error: ", "the spec must be a map");
  ExpectError("\n- a\n- b\n", "t.yaml:2:1: error: ", "not a list");
  ExpectError("a: 1\n---\nb: 2\n", "t.yaml:2:1: error: ", "single YAML document");
  // yaml-cpp 0.7's LoadAll loops forever on these (jbeder/yaml-cpp#1040).
  ExpectError(",", "t.yaml:1:1: error: ", "invalid YAML: unexpected ','");
  ExpectError("# c\n,model: m\n", "t.yaml:2:1: error: ", "invalid YAML: unexpected ','");
}

TEST(SpecErrorTest, UnknownKeys) {
  ExpectError(std::string(kBlockSpec) + "colour: red\n", "t.yaml:25:1: error: ",
              "unknown key 'colour' in model spec; expected one of: model, description, "
              "parameters, links, joints, steering, rotors, inputs, body_frame, lagrangian");
  ExpectError(Replace(kBlockSpec, "    mass: m\n    wheel: {}\n  - name: middle",
                      "    mas: m\n    wheel: {}\n  - name: middle"),
              "t.yaml:10:5: error: ", "unknown key 'mas' in link; expected one of: name, length");
  ExpectError(Replace(kBlockSpec, "wheel: {}", "wheel: {position: 0, radius: 1}"),
              "t.yaml:11:26: error: ", "unknown key 'radius' in the wheel of link 'front'");
  ExpectError(Replace(kBlockSpec, "    default: 0.05\n", "    default: 0.05\n    kind: mass\n"),
              "t.yaml:7:5: error: ", "unknown key 'kind' in parameter");
  ExpectError(Replace(kBlockSpec, "  - name: alpha2", "  - {name: alpha2, angle: 0}"),
              "t.yaml:22:20: error: ", "unknown key 'angle' in joint");
  ExpectError(Replace(kBlockSpec, "  link: middle", "  link: middle\n  heading: 0"),
              "t.yaml:25:3: error: ", "unknown key 'heading' in body_frame");
  ExpectError(std::string(kBlockSpec) + "lagrangian: {matrx: []}\n",
              "t.yaml:25:14: error: ", "unknown key 'matrx' in lagrangian");
  ExpectError(Replace(kBlockSpec, "model: snake", "model: snake\n[a, b]: 1"),
              "t.yaml:2:1: error: ", "keys in model spec must be names, not a list");
}

TEST(SpecErrorTest, DuplicateKeys) {
  ExpectError(Replace(kBlockSpec, "    length: L\n    mass: m\n    wheel: {}\n  - name: middle",
                      "    length: L\n    mass: m\n    mass: 2*m\n  - name: middle"),
              "t.yaml:11:5: error: ", "duplicate key 'mass' in link (first at line 10)");
  ExpectError(std::string(kBlockSpec) + "model: other\n",
              "t.yaml:25:1: error: ", "duplicate key 'model' in model spec (first at line 1)");
}

TEST(SpecErrorTest, WrongTypes) {
  ExpectError("model: m\nlinks: {a: 1}\njoints: []\nbody_frame: {link: a}\n",
              "t.yaml:2:8: error: ", "'links' must be a list, not a map");
  ExpectError(Replace(kBlockSpec, "    length: L\n", "    length: {value: L}\n"),
              "t.yaml:9:13: error: ", "'length' must be an expression, not a map");
  ExpectError(Replace(kBlockSpec, "    length: L\n", "    length: [L]\n"),
              "t.yaml:9:13: error: ", "'length' must be an expression, not a list");
  ExpectError(Replace(kBlockSpec, "    length: L\n", "    length:\n"),
              "t.yaml:9:5: error: ", "'length' must be an expression, not null");
  ExpectError(Replace(kBlockSpec, "  - name: L\n    default: 0.16\n", "  - L\n"),
              "t.yaml:3:5: error: ", "each entry of 'parameters' must be a map, not a scalar");
  ExpectError(Replace(kBlockSpec, "wheel: {}", "wheel: true"),
              "t.yaml:11:12: error: ", "'wheel' must be a map (write 'wheel: {}'");
  ExpectError(Replace(kBlockSpec, "body_frame:\n  link: middle", "body_frame: middle"),
              "t.yaml:23:13: error: ", "'body_frame' must be a map, not a scalar");
  ExpectError(Replace(kBlockSpec, "model: snake", "model: [snake]"),
              "t.yaml:1:8: error: ", "'model' must be a string, not a list");
  ExpectError(Replace(kBlockSpec, "  - name: alpha2", "  - alpha2"),
              "t.yaml:22:5: error: ", "each entry of 'joints' must be a map");
  ExpectError(Replace(kBlockSpec, "    default: 0.16", "    default: [0.16]"),
              "t.yaml:4:14: error: ", "parameter 'L': default must be a number, not a list");
}

TEST(SpecErrorTest, MissingRequiredKeys) {
  ExpectError(Replace(kBlockSpec, "model: snake\n", ""),
              "t.yaml:1:1: error: ", "missing required key 'model' in model spec");
  ExpectError(Replace(kBlockSpec, "body_frame:\n  link: middle\n", ""),
              "t.yaml:1:1: error: ", "missing required key 'body_frame' in model spec");
  ExpectError(Replace(kBlockSpec, "  - name: middle\n    length: L\n", "  - length: L\n"),
              "t.yaml:12:5: error: ", "missing required key 'name' in link");
  ExpectError(Replace(kBlockSpec, "  - name: middle\n    length: L\n", "  - name: middle\n"),
              "t.yaml:12:5: error: ", "missing required key 'length' in link 'middle'");
  ExpectError(Replace(kBlockSpec, "    default: 0.05\n", "    unit: kg\n"),
              "t.yaml:5:5: error: ", "missing required key 'default' in parameter 'm'");
  ExpectError(Replace(kBlockSpec, "  link: middle", "  position: 0"),
              "t.yaml:24:3: error: ", "missing required key 'link' in body_frame");
  ExpectError(std::string(kBlockSpec) + "lagrangian: {}\n",
              "t.yaml:25:13: error: ", "missing required key 'matrix' in lagrangian");
}

TEST(SpecErrorTest, ValuesAtDefaults) {
  ExpectError(
      Replace(kBlockSpec, "    length: L\n    mass: m\n    wheel: {}\n  - name: back",
              "    length: L - 0.16\n    mass: m\n    wheel: {}\n  - name: back"),
      "t.yaml:13:13: error: ", "link 'middle': length evaluates to 0 at the default parameters; it must be > 0");
  ExpectError(Replace(kBlockSpec, "    length: L\n", "    length: L - 0.26\n"), "t.yaml:9:13: error: ",
              "link 'front': length evaluates to -0.1 at the default parameters; it must be > 0");
  ExpectError(Replace(kBlockSpec, "    mass: m\n", "    mass: -m\n"), "t.yaml:10:11: error: ",
              "link 'front': mass evaluates to -0.05 at the default parameters; it must be >= 0");
  ExpectError(Replace(kBlockSpec, "    mass: m\n", "    mass: m\n    inertia: -1e-6\n"),
              "t.yaml:11:14: error: ", "link 'front': inertia evaluates to -1e-06");
  ExpectError(Replace(kBlockSpec, "    length: L\n", "    length: sqrt(0.1 - L)\n"),
              "t.yaml:9:13: error: ", "link 'front': length is not real at the default parameters");
  ExpectError(Replace(kBlockSpec, "    length: L\n", "    length: 1/(L - 0.16)\n"),
              "t.yaml:9:13: error: ", "link 'front': length cannot be evaluated at the default");
  ExpectError(Replace(kBlockSpec, "wheel: {}", "wheel: {lateral: log(L - 0.16)}"),
              "t.yaml:11:22: error: ", "link 'front': wheel lateral cannot be evaluated");
  ExpectError(Replace(kBlockSpec, "  link: middle", "  link: middle\n  position: exp(exp(L*100))"),
              "t.yaml:25:13: error: ", "body_frame: position is not finite");
  // Signs are decided beyond the double range (-1.6e-601 is negative, not 0), but a nonzero value
  // below the double range is an error of its own: the kernels compute in double precision.
  ExpectError(Replace(kBlockSpec, "    length: L\n", "    length: -L*1e-300*1e-300\n"),
              "t.yaml:9:13: error: ", "link 'front': length evaluates to -1.6E-601 at the");
  ExpectError(Replace(kBlockSpec, "    length: L\n", "    length: L*1e-300*1e-300\n"), "t.yaml:9:13: error: ",
              "length evaluates to 1.6E-601 at the default parameters, below the double-precision range");
  ExpectError(Replace(kBlockSpec, "    length: L\n", "    length: -L*1e-1000\n"),
              "t.yaml:9:13: error: ", "numeric literal '1e-1000' is out of range");
  // Symbolic exponents are evaluated in floating point, not exactly: (4/25)^(20^8) exactly would
  // have billions of digits; in floating point it is a (tiny) positive number, below the double
  // range.
  ExpectError(Replace(kBlockSpec, "    length: L\n", "    length: L^(1/m^8)\n"),
              "t.yaml:9:13: error: ", "below the double-precision range");
  // A zero mass and inertia is fine (massless links are allowed).
  EXPECT_NO_THROW(ParseSpecText(Replace(kBlockSpec, "    mass: m\n", "    mass: 0\n"), "t.yaml"));
}

TEST(SpecErrorTest, ParameterDefaults) {
  ExpectError(Replace(kBlockSpec, "default: 0.16", "default: .nan"),
              "t.yaml:4:14: error: ", "parameter 'L': default must be a finite number, got '.nan'");
  ExpectError(Replace(kBlockSpec, "default: 0.16", "default: .inf"),
              "t.yaml:4:14: error: ", "default must be a finite number, got '.inf'");
  ExpectError(Replace(kBlockSpec, "default: 0.16", "default: -.Inf"),
              "t.yaml:4:14: error: ", "default must be a finite number");
  ExpectError(Replace(kBlockSpec, "default: 0.16", "default: 1e999"),
              "t.yaml:4:14: error: ", "parameter 'L': default '1e999' is out of range");
  ExpectError(Replace(kBlockSpec, "default: 0.16", "default: abc"),
              "t.yaml:4:14: error: ", "parameter 'L': default must be a number, got 'abc'");
  ExpectError(Replace(kBlockSpec, "default: 0.16", "default: 0.16 m"),
              "t.yaml:4:14: error: ", "default must be a number, got '0.16 m'");
  ExpectError(Replace(kBlockSpec, "default: 0.16", "default: 0"),
              "t.yaml:4:14: error: ", "parameter 'L': default 0 is outside the domain 'positive'; it must be > 0");
  ExpectError(Replace(kBlockSpec, "default: 0.16", "default: -1\n    domain: nonnegative"),
              "t.yaml:4:14: error: ", "default -1 is outside the domain 'nonnegative'; it must be >= 0");
  ExpectError(Replace(kBlockSpec, "default: 0.16", "default: 0.16\n    domain: Positive"),
              "t.yaml:5:13: error: ", "unknown domain 'Positive'; expected one of: positive");
  const ModelSpec spec =
      ParseSpecText(Replace(kBlockSpec, "links:", "  - {name: b, default: -2.5e-1, domain: real}\nlinks:"), "t.yaml");
  EXPECT_DOUBLE_EQ(spec.parameters[2].default_value, -0.25);
  EXPECT_EQ(spec.parameters[2].domain, ParamDomain::kReal);
  EXPECT_DOUBLE_EQ(
      ParseSpecText(Replace(kBlockSpec, "default: 0.16", "default: +2"), "t.yaml").parameters[0].default_value, 2.0);
}

TEST(SpecErrorTest, Names) {
  ExpectError(Replace(kBlockSpec, "  - name: m\n", "  - name: L\n"),
              "t.yaml:5:11: error: ", "duplicate name 'L': already declared as a parameter at line 3");
  ExpectError(Replace(kBlockSpec, "  - name: m\n", "  - name: alpha2\n"),
              "t.yaml:22:11: error: ", "duplicate name 'alpha2': already declared as a parameter at line 5");
  ExpectError(Replace(kBlockSpec, "  - name: alpha2", "  - name: alpha1"),
              "t.yaml:22:11: error: ", "duplicate name 'alpha1': already declared as a shape variable at line 21");
  ExpectError(Replace(kBlockSpec, "  - name: back", "  - name: front"),
              "t.yaml:16:11: error: ", "duplicate link name 'front' (first declared at line 8)");
  ExpectError(Replace(kBlockSpec, "  - name: m\n", "  - name: theta\n"),
              "t.yaml:5:11: error: ", "invalid name 'theta': it is reserved");
  for (const char* reserved : {"x", "y", "t", "pi", "Pi", "I", "e", "sqrt", "Euler"}) {
    ExpectError(Replace(kBlockSpec, "  - name: alpha2", std::string("  - name: ") + reserved),
                "t.yaml:22:11: error: ", "it is reserved");
  }
  ExpectError(Replace(kBlockSpec, "  - name: alpha2", "  - name: struct"),
              "t.yaml:22:11: error: ", "invalid name 'struct': it is a C++ keyword");
  ExpectError(Replace(kBlockSpec, "model: snake", "model: delete"),
              "t.yaml:1:8: error: ", "invalid name 'delete': it is a C++ keyword");
  ExpectError(Replace(kBlockSpec, "  - name: back", "  - name: 3rd"),
              "t.yaml:16:11: error: ", "invalid name '3rd': a name must start with a letter");
  ExpectError(Replace(kBlockSpec, "  - name: m\n", "  - name: _m\n"), "t.yaml:5:11: error: ", "invalid name '_m'");
  ExpectError(Replace(kBlockSpec, "model: snake", "model: my-snake"), "t.yaml:1:8: error: ", "invalid name 'my-snake'");
  // Links have their own namespace: a link may share a name with a parameter.
  EXPECT_NO_THROW(ParseSpecText(Replace(kBlockSpec, "  - name: back", "  - name: L"), "t.yaml"));
}

TEST(SpecErrorTest, Expressions) {
  ExpectError(Replace(kBlockSpec, "    mass: m\n", "    mass: m + m_tail\n"),
              "t.yaml:10:11: error: ", "undefined name 'm_tail'");
  ExpectError(Replace(kBlockSpec, "    length: L\n", "    length: abs(L)\n"),
              "t.yaml:9:13: error: ", "function 'abs' is not available; expressions may use sin");
  ExpectError(Replace(kBlockSpec, "    length: L\n", "    length: \"(L\"\n"),
              "t.yaml:9:13: error: ", "syntax error in expression '(L': expected ')'");
  ExpectError(Replace(kBlockSpec, "    length: L\n", "    length: L*cos(alpha2)\n"),
              "t.yaml:9:13: error: ", "'alpha2' is a shape variable; length may depend on parameters only");
  ExpectError(Replace(kBlockSpec, "    mass: m\n", "    mass: alpha1*m\n"),
              "t.yaml:10:11: error: ", "'alpha1' is a shape variable; mass may depend on");
  ExpectError(Replace(kBlockSpec, "    mass: m\n", "    mass: m\n    com: alpha1\n"),
              "t.yaml:11:10: error: ", "'alpha1' is a shape variable; com may depend on");
  ExpectError(Replace(kBlockSpec, "wheel: {}", "wheel: {position: alpha1}"),
              "t.yaml:11:23: error: ", "wheel position may depend on parameters only");
  ExpectError(Replace(kBlockSpec, "  link: middle", "  link: middle\n  position: alpha2"),
              "t.yaml:25:13: error: ", "body_frame position may depend on parameters only");
}

TEST(SpecErrorTest, Structure) {
  ExpectError("model: m\nlinks: []\njoints: []\nbody_frame: {link: a}\n",
              "t.yaml:2:1: error: ", "too few links (0); at least 1 is needed");
  std::string many = "model: m\nlinks:\n";
  for (int i = 0; i < 13; ++i) many += "  - {name: l" + std::to_string(i) + ", length: 1}\n";
  many += "joints: []\nbody_frame: {link: l0}\n";
  ExpectError(many, "t.yaml:2:1: error: ", "too many links (13); at most 12 are supported");
  ExpectError(Replace(kBlockSpec, "  - name: alpha2\n", ""),
              "t.yaml:20:1: error: ", "expected 2 joints for 3 links, found 1");
  ExpectError(Replace(kBlockSpec, "  - name: alpha2\n", "  - name: alpha2\n  - name: alpha3\n"),
              "t.yaml:20:1: error: ", "expected 2 joints for 3 links, found 3");
  ExpectError(Replace(kBlockSpec, "  - name: alpha2", "  - {name: alpha2, sign: 2}"),
              "t.yaml:22:26: error: ", "joint 'alpha2': sign must be 1 or -1, got '2'");
  ExpectError(Replace(kBlockSpec, "  - name: alpha2", "  - {name: alpha2, sign: x}"),
              "t.yaml:22:26: error: ", "joint 'alpha2': sign must be 1 or -1, got 'x'");
  ExpectError(Replace(kBlockSpec, "  - name: alpha2", "  - {name: alpha2, sign: 1.0}"),
              "t.yaml:22:26: error: ", "got '1.0'");
  ExpectError(Replace(kBlockSpec, "  - name: alpha2", "  - {name: alpha2, sign: [1]}"),
              "t.yaml:22:26: error: ", "sign must be 1 or -1, got a list");
  ExpectError(Replace(kBlockSpec, "  link: middle", "  link: tail"),
              "t.yaml:24:9: error: ", "body_frame link 'tail' is not a link of the model (links: front, middle, back)");
  const ModelSpec spec =
      ParseSpecText(Replace(kBlockSpec, "  - name: alpha2", "  - {name: alpha2, sign: -1}"), "t.yaml");
  EXPECT_EQ(spec.joints[1].sign, -1);
  EXPECT_EQ(spec.joints[0].sign, 1);
}

TEST(SpecErrorTest, LagrangianShapeAndSymmetry) {
  const std::string base = std::string(kBlockSpec) + "lagrangian:\n  matrix:\n";
  ExpectError(base + "    - [m, 0, 0]\n    - [0, m, 0]\n    - [0, 0, m]\n",
              "t.yaml:27:5: error: ", "the lagrangian matrix must be 5 x 5 (3 + 2 shape variables), but it has 3 rows");
  ExpectError(base +
                  "    - [m, 0, 0, 0, 0]\n    - [0, m, 0, 0, 0]\n    - [0, 0, m, 0]\n"
                  "    - [0, 0, 0, m, 0]\n    - [0, 0, 0, 0, m]\n",
              "t.yaml:29:7: error: ", "row 3 of the lagrangian matrix has 4 entries");
  ExpectError(base +
                  "    - [m, 0, 0, 0, 0]\n    - m\n    - [0, 0, m, 0, 0]\n"
                  "    - [0, 0, 0, m, 0]\n    - [0, 0, 0, 0, m]\n",
              "t.yaml:28:7: error: ", "row 2 of the lagrangian matrix must be a list");
  ExpectError(std::string(kBlockSpec) + "lagrangian:\n  matrix: 1\n",
              "t.yaml:26:11: error: ", "'matrix' must be a list of rows");
  ExpectError(base +
                  "    - [m, 0, 0, 0, 0]\n    - [0, m, 0, L*cos(alpha1), 0]\n"
                  "    - [0, 0, m, 0, 0]\n    - [0, L*sin(alpha1), 0, m, 0]\n"
                  "    - [0, 0, 0, 0, m]\n",
              "t.yaml:30:11: error: ",
              "the lagrangian matrix is not symmetric: entry (4,2) 'L*sin(alpha1)' differs from "
              "entry (2,4) 'L*cos(alpha1)'");
  ExpectError(base +
                  "    - [m, 0, 0, 0, 0]\n    - [0, m, 0, 0, 0]\n    - [0, 0, m, 0, 0]\n"
                  "    - [0, 0, 0, m, 0]\n    - [0, 0, 0, 0, m*q]\n",
              "t.yaml:31:20: error: ", "undefined name 'q'");
  ExpectError(base +
                  "    - [m, 0, 0, 0, 0]\n    - [0, m, 0, 0, 0]\n    - [0, 0, m, 0, 0]\n"
                  "    - [0, 0, 0, m, 0]\n    - [0, 0, 0, 0, {a: 1}]\n",
              "t.yaml:31:20: error: ", "lagrangian matrix entry (5,5) must be an expression");
  // Symmetry is checked symbolically: equal after normalisation is symmetric. (The diagonal is
  // 2 there so that the matrix is also positive definite, as a kinetic energy must be.)
  EXPECT_NO_THROW(ParseSpecText(base + "    - [m, 0, 0, 0, 0]\n    - [0, 2, 0, (L^2-1)/(L-1), 0]\n"
                                       "    - [0, 0, m, 0, 0]\n    - [0, L+1, 0, 2, 0]\n    - [0, 0, 0, 0, m]\n",
                                "t.yaml"));
}

TEST(SpecErrorTest, UnreadableFile) {
  try {
    ParseSpecFile("/nonexistent/dir/spec.yaml");
    ADD_FAILURE() << "no error";
  } catch (const SpecError& e) {
    EXPECT_EQ(e.loc().file, "/nonexistent/dir/spec.yaml");
    EXPECT_EQ(e.loc().line, 0);
    EXPECT_EQ(e.loc().column, 0);
    EXPECT_EQ(e.message(), "cannot read spec file");
    EXPECT_STREQ(e.what(), "/nonexistent/dir/spec.yaml: error: cannot read spec file");
  }
  EXPECT_THROW(ParseSpecFile(LOCOGEN_SOURCE_DIR), SpecError);  // a directory
}

// Every prefix of a valid spec either parses or fails with a SpecError: nothing else escapes.
TEST(SpecErrorTest, TruncatedSpecsNeverCrash) {
  const std::string full = std::string(kBlockSpec) +
                           "lagrangian:\n  matrix:\n    - [3*m, 0, 0, 0, 0]\n"
                           "    - [0, 3*m, 0, 0, 0]\n    - [0, 0, m*L^2, 0, 0]\n"
                           "    - [0, 0, 0, m*L^2, 0]\n    - [0, 0, 0, 0, m*L^2]\n";
  ExpectPrefixesParseOrFail(full);
  for (const char* junk : {"\t", "\xff\xfe", "{", "[", "&a *a", "!!binary x", "? [a]\n: b", "model: !!map {}",
                           "<<: {model: m}", "a: &a [*a]"}) {
    try {
      ParseSpecText(junk, "t.yaml");
      ADD_FAILURE() << "'" << junk << "' parsed";
    } catch (const SpecError&) {
    } catch (...) {
      ADD_FAILURE() << "non-SpecError exception for '" << junk << "'";
    }
  }
}

// Hostile input that the corpus cannot hold (sizes) and the evaluation paths GiNaC would throw
// from (it leaks the node whose evaluation throws; the asan preset checks these for leaks).
TEST(SpecErrorTest, HostileInput) {
  ExpectError(std::string(kBlockSpec) + "# " + std::string(std::size_t{1} << 20, 'x') + "\n",
              "t.yaml:1:1: error: ", "the spec is too large");
  ExpectError(std::string("model: m\0\n", 10), "t.yaml:1:9: error: ", "control character 0x00");
  ExpectError("model: \"m\n", "t.yaml:1:8: error: ", "quoted string without a closing quote");
  ExpectError("model: m\rlinks: []\r", "t.yaml:1:9: error: ", "carriage return without a line feed");
  ExpectError("model: \xc3\x28\n", "t.yaml:1:8: error: ", "not valid UTF-8 (byte 0xc3)");
  for (const char* length :
       {"1/(m - m)", "L/0", "0^0", "(L - L)^(-2)", "log(0)", "log(L - L)", "tan(pi/2)", "tan(-3*pi/2)"}) {
    SCOPED_TRACE(length);
    ExpectError(Replace(kBlockSpec, "    length: L\n", "    length: \"" + std::string(length) + "\"\n"),
                "t.yaml:9:13: error: ", "");
  }
  // exp(exp(exp(100))): CLN would try to allocate petabytes (abort under ASan).
  ExpectError(Replace(kBlockSpec, "    mass: m\n", "    mass: exp(exp(exp(100)))\n"),
              "t.yaml:10:11: error: ", "mass is not finite at the default parameters");
  for (const char* mass : {"1/(m - 0.05)", "log(m - 0.05)", "(m - 0.05)^(-1/2)"}) {
    SCOPED_TRACE(mass);
    ExpectError(Replace(kBlockSpec, "    mass: m\n", "    mass: \"" + std::string(mass) + "\"\n"),
                "t.yaml:10:11: error: ", "cannot be evaluated at the default parameters");
  }
  ExpectError(Replace(kBlockSpec, "    length: L\n", "    length: L^13\n"), "t.yaml:9:13: error: ", "has degree 13");
  ExpectError(Replace(kBlockSpec, "    length: L\n", "    length: L^L^L\n"), "t.yaml:9:13: error: ", "chained '^'");
  ExpectError(Replace(kBlockSpec, "    length: L\n", "    length: L*1e-301\n"),
              "t.yaml:9:13: error: ", "numeric literal '1e-301' is out of range");
  // A placeholder-like name and a huge identifier are ordinary names.
  ExpectError(Replace(kBlockSpec, "    length: L\n", "    length: lit0\n"),
              "t.yaml:9:13: error: ", "undefined name 'lit0'");
  ExpectError(Replace(kBlockSpec, "    length: L\n", "    length: " + std::string(100000, 'z') + "lit\n"),
              "t.yaml:9:13: error: ", "undefined name 'zzzz");
}

TEST(SpecErrorTest, NamesTheGeneratedCodeCannotUse) {
  ExpectError(Replace(kBlockSpec, "  - name: L\n", "  - name: Scalar\n  - name: L\n    default: 1\n"),
              "t.yaml:3:11: error: ", "invalid name 'Scalar'");
  ExpectError(Replace(kBlockSpec, "model: snake", "model: std"), "t.yaml:1:8: error: ", "invalid model name 'std'");
  ExpectError(Replace(kBlockSpec, "model: snake", "model: " + std::string(65, 's')),
              "t.yaml:1:8: error: ", "it has 65 characters, at most 64");
  ExpectError(Replace(kBlockSpec, "model: snake", "model: M_PI"), "t.yaml:1:8: error: ", "library macro");
  // One line of text, not ending in a backslash (generated comments and string literals).
  ExpectError(Replace(kBlockSpec, "model: snake", "model: snake\ndescription: \"a\\nb\""),
              "t.yaml:2:14: error: ", "'description' must be one line");
  ExpectError(Replace(kBlockSpec, "model: snake", "model: snake\ndescription: 'a\\'"),
              "t.yaml:2:14: error: ", "must not end with a backslash");
  // A folded block scalar's final line break is dropped.
  const ModelSpec spec =
      ParseSpecText(Replace(kBlockSpec, "model: snake", "model: snake\ndescription: >\n  one\n  two\n"), "t.yaml");
  EXPECT_EQ(spec.description, "one two");
}

// ---- the corpus of bad specs -------------------------------------------------------------------

/// The second line of a bad spec that the parser accepts and the derivation rejects.
const std::string kDerivationMarker = "# rejected by the derivation";

TEST(SpecCorpusTest, EveryBadSpecFailsWithItsExpectedDiagnostic) {
  const fs::path dir = fs::path(LOCOGEN_SOURCE_DIR) / "tests/specs/bad";
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() == ".yaml") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  EXPECT_GE(files.size(), 30u);
  const std::string marker = "# expect: ";
  for (const fs::path& file : files) {
    SCOPED_TRACE(file.filename().string());
    const std::string text = ReadFile(file);
    ASSERT_EQ(text.rfind(marker, 0), 0u) << "the first line must start with '" << marker << "'";
    const std::string expect = text.substr(marker.size(), text.find('\n') - marker.size());
    const std::regex pattern(expect, std::regex::ECMAScript);
    const std::string display = "tests/specs/bad/" + file.filename().string();
    // A few hostile specs are valid input that the derivation rejects (badspec.* checks that
    // diagnostic); the parser must accept them.
    const std::size_t second = text.find('\n') + 1;
    if (text.compare(second, kDerivationMarker.size(), kDerivationMarker) == 0) {
      EXPECT_NO_THROW(ParseSpecText(text, display));
      continue;
    }
    try {
      ParseSpecText(text, display);
      ADD_FAILURE() << "parsed without error";
    } catch (const SpecError& e) {
      EXPECT_TRUE(std::regex_search(std::string(e.what()), pattern))
          << "diagnostic: " << e.what() << "\nexpected:   " << expect;
    }
    // Reading the file gives the same diagnostic (with the path as given).
    try {
      ParseSpecFile(file.string());
      ADD_FAILURE() << "parsed without error";
    } catch (const SpecError& e) {
      EXPECT_EQ(e.loc().file, file.string());
      try {
        ParseSpecText(text, display);
      } catch (const SpecError& again) {
        EXPECT_EQ(e.message(), again.message());
        EXPECT_EQ(e.loc().line, again.loc().line);
        EXPECT_EQ(e.loc().column, again.loc().column);
      }
    }
  }
}

}  // namespace
}  // namespace locogen::gen
