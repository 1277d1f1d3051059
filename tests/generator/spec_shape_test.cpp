// Tests of the spec keys beyond a chain of one-wheel links (docs/spec-format.md): several wheels
// per link (`wheels:`, wheel inertia), steering variables (in axle angles only, as integer
// combinations), rotors, a single body (`joints: []`), the shape order, and their diagnostics.
#include <ginac/ginac.h>
#include <gtest/gtest.h>

#include <string>
#include <utility>

#include "locogen/core/diagnostics.h"
#include "locogen/spec/model_spec.h"
#include "locogen/spec/spec_parser.h"

#include "spec_test_support.h"

namespace locogen::gen {
namespace {

using spec_test::ColumnOf;
using spec_test::Equal;
using spec_test::ExpectError;
using spec_test::ExpectPrefixesParseOrFail;
using spec_test::kBlockSpec;
using spec_test::Replace;
using spec_test::TexName;

// A snakeboard: one board, two steered axles, a rotor (block style, so tests can edit lines).
const char* const kBoardSpec = R"(model: board
parameters:
  - {name: m, default: 1}
  - {name: l, default: 0.5}
  - {name: J, default: 0.1}
  - {name: Jr, default: 0.05}
  - {name: Jw, default: 0.01}
links:
  - name: board
    length: 2*l
    mass: m
    inertia: J
    wheels:
      - {position: l, axle_angle: phi, inertia: Jw}
      - {position: -l, axle_angle: -phi, inertia: Jw}
joints: []
steering:
  - {name: phi, latex: '\varphi'}
rotors:
  - {name: psi, link: board, inertia: Jr}
body_frame: {link: board}
)";

/// Expects the error `fragment` of `text` at the first `needle` on `line`.
void ExpectErrorAt(const std::string& text, int line, const std::string& needle, const std::string& fragment) {
  ExpectError(text, "t.yaml:" + std::to_string(line) + ":" + std::to_string(ColumnOf(text, line, needle)) + ": error: ",
              fragment);
}

TEST(SpecShapeTest, Snakeboard) {
  const ModelSpec spec = ParseSpecText(kBoardSpec, "t.yaml");
  const GiNaC::ex l = spec.parameters[1].symbol;
  const GiNaC::ex jw = spec.parameters[4].symbol;
  ASSERT_EQ(spec.links.size(), 1u);
  EXPECT_TRUE(spec.joints.empty());
  EXPECT_EQ(spec.body.link_index, 0);

  ASSERT_EQ(spec.steering.size(), 1u);
  const Steering& phi = spec.steering[0];
  EXPECT_EQ(phi.name, "phi");
  EXPECT_EQ(phi.latex, "\\varphi");
  ASSERT_TRUE(GiNaC::is_a<GiNaC::realsymbol>(phi.symbol));
  EXPECT_EQ(TexName(phi.symbol), "\\varphi");
  EXPECT_EQ(phi.loc.line, 18);

  const Link& board = spec.links[0];
  ASSERT_EQ(board.wheels.size(), 2u);
  EXPECT_EQ(spec.num_wheels(), 2);
  EXPECT_TRUE(Equal(board.wheels[0].position.value, l));
  EXPECT_TRUE(Equal(board.wheels[1].position.value, -l));
  EXPECT_TRUE(board.wheels[0].lateral.value.is_zero());
  EXPECT_TRUE(Equal(board.wheels[0].axle_angle.value, phi.symbol));
  EXPECT_TRUE(Equal(board.wheels[1].axle_angle.value, -phi.symbol));
  EXPECT_EQ(board.wheels[1].axle_angle.text, "-phi");
  EXPECT_EQ(board.wheels[1].axle_angle.loc.line, 15);
  EXPECT_EQ(board.wheels[1].axle_angle.loc.column, ColumnOf(kBoardSpec, 15, "-phi"));
  for (const Wheel& w : board.wheels) EXPECT_TRUE(Equal(w.inertia.value, jw));
  EXPECT_EQ(board.wheels[0].loc.line, 14);
  EXPECT_EQ(board.wheels[0].loc.column, 9);

  ASSERT_EQ(spec.rotors.size(), 1u);
  const Rotor& psi = spec.rotors[0];
  EXPECT_EQ(psi.name, "psi");
  EXPECT_EQ(psi.latex, "\\psi");
  EXPECT_EQ(psi.link_index, 0);
  EXPECT_TRUE(psi.position.value.is_zero());
  EXPECT_TRUE(Equal(psi.inertia.value, spec.parameters[3].symbol));
  EXPECT_EQ(psi.loc.line, 20);
  ASSERT_TRUE(GiNaC::is_a<GiNaC::realsymbol>(psi.symbol));

  // Shape order: joints (none), steering, rotors.
  ASSERT_EQ(spec.shape_dim(), 2);
  EXPECT_EQ(spec.shape[0].kind, ShapeKind::kSteering);
  EXPECT_EQ(spec.shape[0].index, 0);
  EXPECT_EQ(spec.shape[0].name, "phi");
  EXPECT_EQ(spec.shape[0].latex, "\\varphi");
  EXPECT_TRUE(spec.shape[0].symbol.is_equal(phi.symbol));
  EXPECT_EQ(spec.shape[0].loc.line, 18);
  EXPECT_EQ(spec.shape[1].kind, ShapeKind::kRotor);
  EXPECT_EQ(spec.shape[1].index, 0);
  EXPECT_EQ(spec.shape[1].name, "psi");
  EXPECT_TRUE(spec.shape[1].symbol.is_equal(psi.symbol));
  EXPECT_EQ(spec.shape[1].loc.line, 20);
}

TEST(SpecShapeTest, ShapeOrderIsJointsSteeringRotors) {
  const std::string text = R"(model: racer
parameters:
  - {name: L, default: 1}
  - {name: beta, default: 0.1, domain: real}
rotors:
  - {name: rho, link: rear, position: L/4, inertia: 1, latex: '\varrho'}
  - {name: sigma, link: front, inertia: 0}
steering:
  - {name: phi}
  - {name: psi2}
links:
  - {name: front, length: L, wheel: {axle_angle: beta + phi, inertia: 0.5}}
  - name: rear
    length: L
    wheels:
      - {axle_angle: 2*phi - psi2}
      - {}
joints:
  - {name: alpha}
body_frame: {link: front}
lagrangian:
  matrix:
    - [1, 0, 0, 0, 0, 0, 0, 0]
    - [0, 1, 0, 0, 0, 0, 0, 0]
    - [0, 0, 1, 0, 0, 0, 0, 0]
    - [0, 0, 0, 1, 0, 0, 0, 0]
    - [0, 0, 0, 0, 2 + cos(phi), 0, 0, 0]
    - [0, 0, 0, 0, 0, 1, 0, 0]
    - [0, 0, 0, 0, 0, 0, 2 + sin(rho + alpha), 0]
    - [0, 0, 0, 0, 0, 0, 0, 1 + sigma^2]
)";
  const ModelSpec spec = ParseSpecText(text, "t.yaml");
  const GiNaC::ex L = spec.parameters[0].symbol;
  const GiNaC::ex beta = spec.parameters[1].symbol;
  ASSERT_EQ(spec.shape_dim(), 5);
  const char* const names[] = {"alpha", "phi", "psi2", "rho", "sigma"};
  const ShapeKind kinds[] = {ShapeKind::kJoint, ShapeKind::kSteering, ShapeKind::kSteering, ShapeKind::kRotor,
                             ShapeKind::kRotor};
  const int indices[] = {0, 0, 1, 0, 1};
  for (std::size_t j = 0; j < 5; ++j) {
    EXPECT_EQ(spec.shape[j].name, names[j]);
    EXPECT_EQ(spec.shape[j].kind, kinds[j]);
    EXPECT_EQ(spec.shape[j].index, indices[j]);
  }
  EXPECT_EQ(spec.shape[2].latex, "\\psi_{2}");
  EXPECT_EQ(spec.shape[3].latex, "\\varrho");
  const GiNaC::ex phi = spec.steering[0].symbol;
  const GiNaC::ex psi2 = spec.steering[1].symbol;
  ASSERT_EQ(spec.links[0].wheels.size(), 1u);
  EXPECT_TRUE(Equal(spec.links[0].wheels[0].axle_angle.value, beta + phi));
  EXPECT_TRUE(Equal(spec.links[0].wheels[0].inertia.value, GiNaC::numeric(1, 2)));
  ASSERT_EQ(spec.links[1].wheels.size(), 2u);
  EXPECT_TRUE(Equal(spec.links[1].wheels[0].axle_angle.value, 2 * phi - psi2));
  EXPECT_TRUE(spec.links[1].wheels[1].axle_angle.value.is_zero());
  EXPECT_EQ(spec.num_wheels(), 3);
  ASSERT_EQ(spec.rotors.size(), 2u);
  EXPECT_EQ(spec.rotors[0].link_index, 1);
  EXPECT_TRUE(Equal(spec.rotors[0].position.value, L / 4));
  EXPECT_EQ(spec.rotors[1].link_index, 0);
  ASSERT_TRUE(spec.lagrangian.has_value());
  EXPECT_TRUE(Equal(spec.lagrangian->matrix[7][7].value, 1 + GiNaC::pow(spec.rotors[1].symbol, 2)));
}

TEST(SpecShapeTest, AxleAnglesAreIntegerCombinations) {
  const std::string text = Replace(kBoardSpec, "  - {name: J, default: 0.1}\n",
                                   "  - {name: J, default: 0.1}\n  - {name: beta, default: 0.2, domain: real}\n");
  const std::pair<const char*, int> ok[] = {
      {"beta + phi", 1}, {"-(phi - beta)", -1}, {"2*(phi + beta/2)", 2}, {"phi/2 + phi/2", 1}, {"3*phi - phi", 2}};
  for (const auto& [axle, n] : ok) {
    SCOPED_TRACE(axle);
    const ModelSpec spec =
        ParseSpecText(Replace(text, "axle_angle: phi,", std::string("axle_angle: '") + axle + "',"), "t.yaml");
    const GiNaC::ex v = spec.links[0].wheels[0].axle_angle.value;
    const GiNaC::ex phi = spec.steering[0].symbol;
    EXPECT_EQ(v.coeff(phi, 1), n);
    EXPECT_FALSE((v - n * phi).has(phi));
  }
  // The steering variable is used by the other wheel, so the first may also not depend on it.
  EXPECT_NO_THROW(ParseSpecText(Replace(text, "axle_angle: phi,", "axle_angle: phi - phi,"), "t.yaml"));
}

// ---- diagnostics -------------------------------------------------------------------------------

TEST(SpecShapeErrorTest, Wheels) {
  ExpectError(Replace(kBlockSpec, "    mass: m\n    wheel: {}\n  - name: middle",
                      "    mass: m\n    wheel: {}\n    wheels: []\n  - name: middle"),
              "t.yaml:12:5: error: ", "link 'front' has both 'wheel' and 'wheels'");
  ExpectError(Replace(kBlockSpec, "    length: L\n    mass: m\n    wheel: {}\n  - name: middle",
                      "    length: L\n    wheels: [{}]\n    mass: m\n    wheel: {}\n  - name: middle"),
              "t.yaml:12:5: error: ", "has both 'wheel' and 'wheels'");
  ExpectError(Replace(kBlockSpec, "wheel: {}", "wheels: {}"),
              "t.yaml:11:13: error: ", "'wheels' must be a list, not a map");
  ExpectError(Replace(kBlockSpec, "wheel: {}", "wheels: [{}, 1]"), "t.yaml:11:18: error: ",
              "each entry of 'wheels' must be a map (write '{}' for a wheel with the default placement), not a "
              "scalar");
  ExpectError(Replace(kBlockSpec, "wheel: {}", "wheels: [{}, {radius: 1}]"), "t.yaml:11:19: error: ",
              "unknown key 'radius' in wheel 2 of link 'front'; expected one of: position, lateral, axle_angle, "
              "inertia");
  ExpectError(Replace(kBlockSpec, "wheel: {}", "wheel: [{}, {}]"),
              "t.yaml:11:12: error: ", "not a list (several wheels go in 'wheels: [...]')");
  std::string many = "[{}";
  for (int i = 0; i < 12; ++i) many += ", {}";
  ExpectError(Replace(kBlockSpec, "wheel: {}", "wheels: " + many + "]"),
              "t.yaml:11:5: error: ", "link 'front': too many wheels (13); at most 12 per link are supported");
  // Wheel inertia: a parameter expression, >= 0 at the default parameters.
  ExpectError(Replace(kBlockSpec, "wheel: {}", "wheel: {inertia: -m/100}"), "t.yaml:11:22: error: ",
              "link 'front': wheel inertia evaluates to -0.0005 at the default parameters; it must be >= 0");
  ExpectError(Replace(kBlockSpec, "wheel: {}", "wheels: [{}, {inertia: -1}]"), "t.yaml:11:28: error: ",
              "link 'front': wheel 2 inertia evaluates to -1 at the default parameters; it must be >= 0");
  ExpectError(Replace(kBlockSpec, "wheel: {}", "wheel: {inertia: alpha1}"),
              "t.yaml:11:22: error: ", "'alpha1' is a shape variable; wheel inertia may depend on parameters only");
  // Several wheels on every link parse (the derivation counts them).
  const ModelSpec spec =
      ParseSpecText(Replace(kBlockSpec, "wheel: {}", "wheels: [{position: L/4}, {position: -L/4}]"), "t.yaml");
  EXPECT_EQ(spec.num_wheels(), 4);
  EXPECT_EQ(spec.links[0].wheels[1].loc.line, 11);
  EXPECT_EQ(spec.links[0].wheels[1].loc.column, 31);
}

/// The board spec with its first `from` replaced by `to`.
std::string Board(const std::string& from, const std::string& to) { return Replace(kBoardSpec, from, to); }

TEST(SpecShapeErrorTest, SteeringDeclarations) {
  const std::string phi = "  - {name: phi, latex: '\\varphi'}";
  ExpectErrorAt(Replace(Board("axle_angle: -phi", "axle_angle: 0"), "axle_angle: phi", "axle_angle: 0"), 18, "phi",
                "steering variable 'phi' turns no axle: no wheel's axle_angle depends on it (write e.g. "
                "'axle_angle: phi' on a wheel)");
  ExpectErrorAt(Board(phi, "  - {name: l}"), 18, "l}", "duplicate name 'l': already declared as a parameter at line 4");
  ExpectErrorAt(Board("{name: psi, link", "{name: phi, link"), 20, "phi",
                "duplicate name 'phi': already declared as a steering variable at line 18");
  ExpectErrorAt(Board(phi, "  - {name: theta}"), 18, "theta", "invalid name 'theta': it is reserved");
  ExpectErrorAt(Board(phi, "  - {name: phi, angle: 0}"), 18, "angle",
                "unknown key 'angle' in steering variable; expected one of: name, latex, actuated, spring, damping");
  ExpectErrorAt(Board(phi, "  - phi"), 18, "phi", "each entry of 'steering' must be a map, not a scalar");
  ExpectError(Board("steering:\n" + phi + "\n", "steering: {}\n"),
              "t.yaml:17:11: error: ", "'steering' must be a list, not a map");
  std::string many = "steering:\n";
  for (int i = 0; i < 13; ++i) many += "  - {name: s" + std::to_string(i) + "}\n";
  ExpectError(Board("steering:\n" + phi + "\n", many),
              "t.yaml:17:1: error: ", "too many steering variables (13); at most 12 are supported");
}

TEST(SpecShapeErrorTest, SteeringOnlyInAxleAngles) {
  const std::string axle =
      "is not an integer combination of steering variables plus a parameter expression "
      "(such as 'beta + phi' or '2*phi - psi'): ";
  const std::pair<const char*, const char*> nonlinear[] = {
      {"sin(phi)", "'phi' appears inside sin()"},
      {"phi/2", "the coefficient of 'phi' is 1/2, not an integer"},
      {"0.5*phi + l", "the coefficient of 'phi' is 1/2, not an integer"},
      {"phi*l", "the coefficient of 'phi' is not a constant integer"},
      {"pi*phi", "the coefficient of 'phi' is not a constant integer"},
      {"phi^2", "'phi' appears in a power or a denominator"},
      {"1/phi", "'phi' appears in a power or a denominator"},
      {"phi*(phi + 1)", "'phi' is multiplied by an expression in a steering variable"},
  };
  for (const auto& [text, why] : nonlinear) {
    SCOPED_TRACE(text);
    ExpectErrorAt(Board("axle_angle: phi,", std::string("axle_angle: '") + text + "',"), 14, "'",
                  "link 'board': wheel 1 axle_angle '" + std::string(text) + "' " + axle + why);
  }
  ExpectErrorAt(Board("axle_angle: phi,", "axle_angle: 7*phi,"), 14, "7*phi",
                "link 'board': wheel 1 axle_angle '7*phi' turns its axle by 7 steering angles (the sum of the "
                "coefficients' magnitudes); at most 6 are supported");
  ExpectErrorAt(Board("axle_angle: phi,", "axle_angle: 1e300*phi,"), 14, "1e300",
                "turns its axle by more than 1000 steering angles");
  ExpectErrorAt(Board("axle_angle: phi,", "axle_angle: phi + psi,"), 14, "phi +",
                "'psi' is a shape variable; wheel axle_angle may depend on parameters and steering variables only");
  ExpectErrorAt(Board("axle_angle: phi,", "axle_angle: phi + log(l - 0.5),"), 14, "phi +",
                "link 'board': wheel 1 axle_angle cannot be evaluated at the default parameters");
  // Everywhere else steering variables are errors (lengths, masses, positions, com, rotors).
  const std::string only = "'phi' is a steering variable; steering variables may only appear in wheel axle angles (";
  ExpectErrorAt(Board("length: 2*l", "length: 2*l + phi"), 10, "2*l", only + "length may depend on parameters only)");
  ExpectErrorAt(Board("mass: m", "mass: m*cos(phi)"), 11, "m*", only + "mass may depend");
  ExpectErrorAt(Board("inertia: J\n", "inertia: J\n    com: phi\n"), 13, "phi", only + "com may depend");
  ExpectErrorAt(Board("{position: l,", "{position: phi,"), 14, "phi,", only + "wheel position may depend");
  ExpectErrorAt(Board("{position: l,", "{lateral: phi, position: l,"), 14, "phi,", only + "wheel lateral may depend");
  ExpectErrorAt(Board("inertia: Jw}\n      - {position: -l", "inertia: phi}\n      - {position: -l"), 14, "phi}",
                only + "wheel inertia may depend");
  ExpectErrorAt(Board("inertia: Jr}", "inertia: Jr*phi}"), 20, "Jr*", only + "rotor inertia");
  ExpectErrorAt(Board("link: board, inertia", "link: board, position: phi, inertia"), 20, "phi,",
                only + "rotor position");
  ExpectErrorAt(Board("body_frame: {link: board}", "body_frame: {link: board, position: phi}"), 21, "phi}",
                only + "body_frame position");
}

TEST(SpecShapeErrorTest, Rotors) {
  ExpectErrorAt(Board("link: board, inertia", "link: deck, inertia"), 20, "deck",
                "unknown link 'deck' for rotor 'psi'; the links are: board");
  ExpectErrorAt(Board(", inertia: Jr}", "}"), 20, "{", "missing required key 'inertia' in rotor 'psi'");
  ExpectErrorAt(Board(", inertia: Jr}", ", inertia: -Jr}"), 20, "-Jr",
                "rotor 'psi': inertia evaluates to -0.05 at the default parameters; it must be >= 0");
  ExpectErrorAt(Board("{name: psi, link: board,", "{name: psi,"), 20, "{",
                "missing required key 'link' in rotor 'psi'");
  ExpectErrorAt(Board("{name: psi, link: board,", "{name: psi, link: [board],"), 20, "[board]",
                "'link' must be a string, not a list");
  ExpectErrorAt(
      Board("inertia: Jr}", "inertia: Jr, speed: 1}"), 20, "speed",
      "unknown key 'speed' in rotor; expected one of: name, link, position, inertia, latex, actuated, spring, damping");
  // A rotor angle is a shape variable: not in lengths, not as a second name.
  ExpectErrorAt(Board("length: 2*l", "length: 2*l + psi"), 10, "2*l",
                "'psi' is a shape variable; length may depend on parameters only");
  ExpectErrorAt(Board("inertia: Jr}", "inertia: Jr}\n  - {name: psi, link: board, inertia: 0}"), 21, "psi",
                "duplicate name 'psi': already declared as a rotor at line 20");
  // Every rotor's name is known to the rotors before it.
  ExpectErrorAt(Board("inertia: Jr}", "inertia: Jr*psi2}\n  - {name: psi2, link: board, inertia: 0}"), 20, "Jr*",
                "'psi2' is a shape variable; rotor inertia may depend on parameters only");
  std::string many = "rotors:\n";
  for (int i = 0; i < 13; ++i) many += "  - {name: r" + std::to_string(i) + ", link: board, inertia: 0}\n";
  ExpectError(Board("rotors:\n  - {name: psi, link: board, inertia: Jr}\n", many),
              "t.yaml:19:1: error: ", "too many rotors (13); at most 12 are supported");
}

TEST(SpecShapeErrorTest, SingleBody) {
  const ModelSpec sleigh = ParseSpecText(R"(model: sleigh
parameters:
  - {name: a, default: 0.1}
links:
  - {name: body, length: 1, mass: 1, inertia: 0.1, com: a, wheel: {}}
joints: []
body_frame: {link: body}
)",
                                         "t.yaml");
  EXPECT_EQ(sleigh.links.size(), 1u);
  EXPECT_EQ(sleigh.shape_dim(), 0);
  EXPECT_EQ(sleigh.num_wheels(), 1);
  ExpectError(Replace(kBlockSpec, "joints:\n  - name: alpha1\n  - name: alpha2\n", "joints: []\n"),
              "t.yaml:20:1: error: ", "expected 2 joints for 3 links, found 0 (joints: [] is for a single link)");
  ExpectError(Replace(kBoardSpec, "joints: []", "joints: [{name: alpha}]"),
              "t.yaml:16:1: error: ", "expected 0 joints for 1 link, found 1");
  ExpectError(Replace(kBoardSpec, "joints: []\n", ""),
              "t.yaml:1:1: error: ", "missing required key 'joints' in model spec");
  // The Lagrangian is (3 + s) x (3 + s) with s the shape variables of every kind.
  ExpectError(
      std::string(kBoardSpec) + "lagrangian:\n  matrix: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]\n",
      "t.yaml:23:11: error: ", "the lagrangian matrix must be 5 x 5 (3 + 2 shape variables), but it has 3 rows");
}

// Every prefix of the board spec either parses or fails with a SpecError: nothing else escapes.
TEST(SpecShapeErrorTest, TruncatedSpecsNeverCrash) { ExpectPrefixesParseOrFail(kBoardSpec); }

}  // namespace
}  // namespace locogen::gen
