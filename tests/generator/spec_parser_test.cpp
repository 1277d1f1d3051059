// Tests of the model-spec parser (docs/spec-format.md): the typed result of a valid spec, default
// values, exact decimal literals, and one diagnostic per class of error, checked by its exact
// "file:line:col: error:" prefix. The corpus tests/specs/bad/*.yaml states its expected
// diagnostic in its first line ("# expect: REGEX").
#include "locogen/spec/spec_parser.h"

#include <ginac/ginac.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "locogen/core/diagnostics.h"
#include "locogen/spec/model_spec.h"

#ifndef LOCOGEN_SOURCE_DIR
#error "LOCOGEN_SOURCE_DIR must be defined (the repository root)"
#endif

namespace locogen::gen {
namespace {

namespace fs = std::filesystem;

const char* const kPaperSpec = R"(model: three_link_snake
description: Three-link kinematic snake (Liptak et al. 2016)
parameters:
  - {name: L, default: 0.16, unit: m, description: link length}
  - {name: m1, default: 0.05225, unit: kg}
  - {name: m2, default: 0.05225, unit: kg}
  - {name: m3, default: 0.05225, unit: kg}
  - {name: J1, default: 0.00007487727, unit: kg m^2}
  - {name: J2, default: 0.00007487727, unit: kg m^2}
  - {name: J3, default: 0.00007487727, unit: kg m^2}
links:
  - {name: front, length: L, mass: m1, inertia: J1, wheel: {}}
  - {name: middle, length: L, mass: m2, inertia: J2, wheel: {}}
  - {name: back, length: L, mass: m3, inertia: J3, wheel: {}}
joints:
  - {name: alpha1, sign: 1}
  - {name: alpha2, sign: 1}
body_frame: {link: middle}
)";

// The paper's spec with the links, joints and body frame written out (block style), so tests can
// replace single lines.
const char* const kBlockSpec = R"(model: snake
parameters:
  - name: L
    default: 0.16
  - name: m
    default: 0.05
links:
  - name: front
    length: L
    mass: m
    wheel: {}
  - name: middle
    length: L
    mass: m
    wheel: {}
  - name: back
    length: L
    mass: m
    wheel: {}
joints:
  - name: alpha1
  - name: alpha2
body_frame:
  link: middle
)";

std::string ReadFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

/// Replaces the first occurrence of `from` in `text` (which must occur).
std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "'" << from << "' not in the spec";
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

/// 1-based column of `needle` in 1-based line `line` of `text`.
int ColumnOf(const std::string& text, int line, const std::string& needle) {
  std::istringstream in(text);
  std::string current;
  for (int i = 0; i < line; ++i) std::getline(in, current);
  const std::size_t at = current.find(needle);
  EXPECT_NE(at, std::string::npos) << "'" << needle << "' not on line " << line;
  return static_cast<int>(at) + 1;
}

/// Parses `text` as "t.yaml" and expects a SpecError whose what() starts with `prefix` and
/// contains `fragment`.
void ExpectError(const std::string& text, const std::string& prefix, const std::string& fragment) {
  try {
    ParseSpecText(text, "t.yaml");
    ADD_FAILURE() << "no error; expected " << prefix << " ... " << fragment;
  } catch (const SpecError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.substr(0, prefix.size()), prefix) << what;
    EXPECT_NE(what.find(fragment), std::string::npos) << what;
    EXPECT_EQ(FormatDiagnostic(e.loc(), e.message()), what);
  }
}

bool Equal(const GiNaC::ex& a, const GiNaC::ex& b) { return (a - b).expand().is_zero(); }

std::string TexName(const GiNaC::ex& e) { return GiNaC::ex_to<GiNaC::symbol>(e).get_TeX_name(); }

// ---- a valid spec ------------------------------------------------------------------------------

TEST(SpecParserTest, PaperSpecAllFields) {
  const ModelSpec spec = ParseSpecText(kPaperSpec, "models/three_link_snake.yaml");
  EXPECT_EQ(spec.name, "three_link_snake");
  EXPECT_EQ(spec.description, "Three-link kinematic snake (Liptak et al. 2016)");
  EXPECT_EQ(spec.path, "models/three_link_snake.yaml");
  EXPECT_EQ(spec.source_text, kPaperSpec);
  EXPECT_EQ(spec.loc.file, "models/three_link_snake.yaml");
  EXPECT_EQ(spec.loc.line, 1);
  EXPECT_EQ(spec.loc.column, 1);
  EXPECT_EQ(spec.links_loc.line, 11);
  EXPECT_EQ(spec.links_loc.column, 1);

  ASSERT_EQ(spec.parameters.size(), 7u);
  const Parameter& l = spec.parameters[0];
  EXPECT_EQ(l.name, "L");
  EXPECT_EQ(l.latex, "L");
  EXPECT_DOUBLE_EQ(l.default_value, 0.16);
  EXPECT_EQ(l.unit, "m");
  EXPECT_EQ(l.description, "link length");
  EXPECT_EQ(l.domain, ParamDomain::kPositive);
  ASSERT_TRUE(GiNaC::is_a<GiNaC::possymbol>(l.symbol));
  EXPECT_TRUE(l.symbol.info(GiNaC::info_flags::positive));
  EXPECT_EQ(GiNaC::ex_to<GiNaC::symbol>(l.symbol).get_name(), "L");
  EXPECT_EQ(TexName(l.symbol), "L");
  EXPECT_EQ(l.loc.line, 4);
  EXPECT_EQ(l.loc.column, 5);
  const char* const names[] = {"L", "m1", "m2", "m3", "J1", "J2", "J3"};
  const char* const latex[] = {"L", "m_{1}", "m_{2}", "m_{3}", "J_{1}", "J_{2}", "J_{3}"};
  for (std::size_t i = 0; i < spec.parameters.size(); ++i) {
    const Parameter& p = spec.parameters[i];
    EXPECT_EQ(p.name, names[i]);
    EXPECT_EQ(p.latex, latex[i]);
    EXPECT_EQ(TexName(p.symbol), latex[i]);
    EXPECT_EQ(p.loc.line, static_cast<int>(i) + 4);
    EXPECT_EQ(p.domain, ParamDomain::kPositive);
    EXPECT_TRUE(p.description.empty() || i == 0);
  }
  EXPECT_DOUBLE_EQ(spec.parameters[1].default_value, 0.05225);
  EXPECT_EQ(spec.parameters[1].unit, "kg");
  EXPECT_DOUBLE_EQ(spec.parameters[4].default_value, 0.00007487727);
  EXPECT_EQ(spec.parameters[4].unit, "kg m^2");

  ASSERT_EQ(spec.links.size(), 3u);
  const char* const link_names[] = {"front", "middle", "back"};
  for (std::size_t i = 0; i < 3; ++i) {
    const Link& link = spec.links[i];
    const int line = 12 + static_cast<int>(i);
    EXPECT_EQ(link.name, link_names[i]);
    EXPECT_EQ(link.loc.line, line);
    EXPECT_EQ(link.loc.column, 5);
    EXPECT_EQ(link.length.text, "L");
    EXPECT_TRUE(Equal(link.length.value, spec.parameters[0].symbol));
    EXPECT_EQ(link.length.loc.line, line);
    EXPECT_EQ(link.length.loc.column, ColumnOf(kPaperSpec, line, "length: ") + 8);
    EXPECT_TRUE(Equal(link.mass.value, spec.parameters[1 + i].symbol));
    EXPECT_EQ(link.mass.text, "m" + std::to_string(i + 1));
    EXPECT_EQ(link.mass.loc.column, ColumnOf(kPaperSpec, line, "mass: ") + 6);
    EXPECT_TRUE(Equal(link.inertia.value, spec.parameters[4 + i].symbol));
    EXPECT_EQ(link.inertia.loc.column, ColumnOf(kPaperSpec, line, "inertia: ") + 9);
    // com is defaulted: "0" at the link's position.
    EXPECT_EQ(link.com.text, "0");
    EXPECT_TRUE(link.com.value.is_zero());
    EXPECT_EQ(link.com.loc.line, line);
    EXPECT_EQ(link.com.loc.column, 5);
    ASSERT_TRUE(link.wheel.has_value());
    const Wheel& wheel = *link.wheel;
    EXPECT_EQ(wheel.loc.line, line);
    EXPECT_EQ(wheel.loc.column, ColumnOf(kPaperSpec, line, "{}"));
    for (const SpecExpr* e : {&wheel.position, &wheel.lateral, &wheel.axle_angle}) {
      EXPECT_EQ(e->text, "0");
      EXPECT_TRUE(e->value.is_zero());
      EXPECT_EQ(e->loc.line, wheel.loc.line);
      EXPECT_EQ(e->loc.column, wheel.loc.column);
    }
  }
  EXPECT_EQ(spec.num_wheels(), 3);

  ASSERT_EQ(spec.joints.size(), 2u);
  EXPECT_EQ(spec.shape_dim(), 2);
  EXPECT_EQ(spec.joints[0].name, "alpha1");
  EXPECT_EQ(spec.joints[0].latex, "\\alpha_{1}");
  EXPECT_EQ(spec.joints[0].sign, 1);
  EXPECT_EQ(spec.joints[0].loc.line, 16);
  EXPECT_EQ(spec.joints[0].loc.column, 5);
  ASSERT_TRUE(GiNaC::is_a<GiNaC::realsymbol>(spec.joints[0].symbol));
  EXPECT_FALSE(GiNaC::is_a<GiNaC::possymbol>(spec.joints[0].symbol));
  EXPECT_EQ(TexName(spec.joints[0].symbol), "\\alpha_{1}");
  EXPECT_EQ(spec.joints[1].name, "alpha2");
  EXPECT_EQ(spec.joints[1].latex, "\\alpha_{2}");
  EXPECT_EQ(spec.joints[1].sign, 1);
  EXPECT_FALSE(spec.joints[0].symbol.is_equal(spec.joints[1].symbol));

  EXPECT_EQ(spec.body.link_index, 1);
  EXPECT_EQ(spec.body.loc.line, 18);
  EXPECT_EQ(spec.body.loc.column, 13);
  EXPECT_EQ(spec.body.position.text, "0");
  EXPECT_TRUE(spec.body.position.value.is_zero());
  EXPECT_EQ(spec.body.position.loc.line, 18);
  EXPECT_EQ(spec.body.position.loc.column, 13);
  EXPECT_FALSE(spec.lagrangian.has_value());
}

TEST(SpecParserTest, SymbolsAreSharedBetweenExpressions) {
  const ModelSpec spec = ParseSpecText(kPaperSpec, "t.yaml");
  // The same GiNaC symbol in every expression: L - L' must vanish.
  EXPECT_TRUE((spec.links[0].length.value - spec.links[2].length.value).is_zero());
  EXPECT_TRUE(spec.links[0].length.value.is_equal(spec.parameters[0].symbol));
}

TEST(SpecParserTest, OptionalFieldsAndDomains) {
  const std::string text = R"(model: m
parameters:
  - {name: L, default: 1.5e-1}
  - {name: d, default: 0, domain: nonnegative, latex: 'd_w', unit: m}
  - {name: beta, default: -0.25, domain: real}
links:
  - name: front
    length: 2*L
    com: L/4
    wheel: {position: L/2, lateral: -d, axle_angle: beta + pi/2}
  - name: back
    length: L
joints:
  - {name: r1, sign: -1, latex: '\rho'}
body_frame:
  link: back
  position: -L/3
)";
  const ModelSpec spec = ParseSpecText(text, "t.yaml");
  ASSERT_EQ(spec.parameters.size(), 3u);
  const GiNaC::ex L = spec.parameters[0].symbol;
  const GiNaC::ex d = spec.parameters[1].symbol;
  const GiNaC::ex beta = spec.parameters[2].symbol;
  EXPECT_DOUBLE_EQ(spec.parameters[0].default_value, 0.15);
  EXPECT_EQ(spec.parameters[1].domain, ParamDomain::kNonnegative);
  EXPECT_TRUE(GiNaC::is_a<GiNaC::realsymbol>(d));
  EXPECT_FALSE(GiNaC::is_a<GiNaC::possymbol>(d));
  EXPECT_EQ(spec.parameters[1].latex, "d_w");
  EXPECT_EQ(TexName(d), "d_w");
  EXPECT_EQ(spec.parameters[2].domain, ParamDomain::kReal);
  EXPECT_EQ(spec.parameters[2].latex, "\\beta");
  EXPECT_DOUBLE_EQ(spec.parameters[2].default_value, -0.25);

  const Link& front = spec.links[0];
  EXPECT_TRUE(Equal(front.length.value, 2 * L));
  EXPECT_TRUE(Equal(front.com.value, L / 4));
  EXPECT_EQ(front.com.text, "L/4");
  EXPECT_TRUE(front.mass.value.is_zero());
  EXPECT_TRUE(front.inertia.value.is_zero());
  ASSERT_TRUE(front.wheel.has_value());
  EXPECT_TRUE(Equal(front.wheel->position.value, L / 2));
  EXPECT_TRUE(Equal(front.wheel->lateral.value, -d));
  EXPECT_TRUE(Equal(front.wheel->axle_angle.value, beta + GiNaC::Pi / 2));
  EXPECT_EQ(front.wheel->axle_angle.text, "beta + pi/2");
  EXPECT_FALSE(spec.links[1].wheel.has_value());
  EXPECT_EQ(spec.num_wheels(), 1);

  ASSERT_EQ(spec.joints.size(), 1u);
  EXPECT_EQ(spec.joints[0].sign, -1);
  EXPECT_EQ(spec.joints[0].latex, "\\rho");
  EXPECT_EQ(spec.body.link_index, 1);
  EXPECT_TRUE(Equal(spec.body.position.value, -L / 3));
  EXPECT_EQ(spec.body.position.loc.line, 17);
  EXPECT_EQ(spec.body.position.loc.column, 13);
}

TEST(SpecParserTest, Lagrangian) {
  const std::string text = std::string(kBlockSpec) + R"(lagrangian:
  matrix:
    - [3*m, 0, 0, 0, 0]
    - [0, 3*m, 0, m*L*cos(alpha1), 0]
    - [0, 0, m*L^2, 0, 0]
    - [0, m*L*cos(alpha1), 0, m*L^2, 0.5*m*L^2*sin(alpha2)]
    - [0, 0, 0, m*L^2*sin(alpha2)/2, m*L^2]
)";
  const ModelSpec spec = ParseSpecText(text, "t.yaml");
  ASSERT_TRUE(spec.lagrangian.has_value());
  const BodyLagrangian& lag = *spec.lagrangian;
  EXPECT_EQ(lag.loc.line, 26);
  EXPECT_EQ(lag.loc.column, 3);
  ASSERT_EQ(lag.matrix.size(), 5u);
  for (const auto& row : lag.matrix) EXPECT_EQ(row.size(), 5u);
  const GiNaC::ex L = spec.parameters[0].symbol;
  const GiNaC::ex m = spec.parameters[1].symbol;
  const GiNaC::ex a1 = spec.joints[0].symbol;
  EXPECT_TRUE(Equal(lag.matrix[0][0].value, 3 * m));
  EXPECT_TRUE(Equal(lag.matrix[1][3].value, m * L * GiNaC::cos(a1)));
  EXPECT_EQ(lag.matrix[1][3].text, "m*L*cos(alpha1)");
  EXPECT_EQ(lag.matrix[1][3].loc.line, 28);
  EXPECT_EQ(lag.matrix[1][3].loc.column, 19);
}

TEST(SpecParserTest, GoodFixturesParse) {
  const fs::path dir = fs::path(LOCOGEN_SOURCE_DIR) / "tests/specs/good";
  int count = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() != ".yaml") continue;
    ++count;
    SCOPED_TRACE(entry.path().string());
    try {
      const ModelSpec spec = ParseSpecFile(entry.path().string());
      EXPECT_EQ(spec.path, entry.path().string());
      EXPECT_EQ(spec.source_text, ReadFile(entry.path()));
      EXPECT_GE(spec.links.size(), 2u);
      EXPECT_EQ(spec.joints.size(), spec.links.size() - 1);
    } catch (const SpecError& e) {
      ADD_FAILURE() << e.what();
    }
  }
  EXPECT_GE(count, 3);
}

TEST(SpecParserTest, OffsetWheelsFixture) {
  const ModelSpec spec =
      ParseSpecFile(std::string(LOCOGEN_SOURCE_DIR) + "/tests/specs/good/offset_wheels.yaml");
  EXPECT_EQ(spec.name, "offset_wheels");
  ASSERT_EQ(spec.parameters.size(), 4u);
  EXPECT_EQ(spec.parameters[2].latex, "\\beta_w");
  EXPECT_EQ(spec.joints[1].sign, -1);
  EXPECT_EQ(spec.joints[0].latex, "\\alpha_1");
  const GiNaC::ex L = spec.parameters[0].symbol;
  const GiNaC::ex beta = spec.parameters[2].symbol;
  EXPECT_TRUE(Equal(spec.links[1].length.value, GiNaC::numeric(3, 2) * L));
  EXPECT_TRUE(Equal(spec.links[2].wheel->axle_angle.value, -beta + GiNaC::Pi / 36));
  EXPECT_TRUE(Equal(spec.body.position.value, -L / 8));
  EXPECT_EQ(spec.num_wheels(), 3);
}

// ---- names -------------------------------------------------------------------------------------

TEST(SpecParserTest, DefaultLatexName) {
  EXPECT_EQ(DefaultLatexName("alpha1"), "\\alpha_{1}");
  EXPECT_EQ(DefaultLatexName("alpha"), "\\alpha");
  EXPECT_EQ(DefaultLatexName("m1"), "m_{1}");
  EXPECT_EQ(DefaultLatexName("J_3"), "J_{3}");
  EXPECT_EQ(DefaultLatexName("l_front"), "l_{\\mathrm{front}}");
  EXPECT_EQ(DefaultLatexName("L"), "L");
  EXPECT_EQ(DefaultLatexName("mass"), "\\mathrm{mass}");
  EXPECT_EQ(DefaultLatexName("theta2"), "\\theta_{2}");
  EXPECT_EQ(DefaultLatexName("Omega"), "\\Omega");
  EXPECT_EQ(DefaultLatexName("Gamma_12"), "\\Gamma_{12}");
  EXPECT_EQ(DefaultLatexName("phi_b"), "\\phi_{b}");
  EXPECT_EQ(DefaultLatexName("r_beta"), "r_{\\beta}");
  EXPECT_EQ(DefaultLatexName("len12"), "\\mathrm{len}_{12}");
  EXPECT_EQ(DefaultLatexName("d_front_left"), "d_{\\mathrm{front\\_left}}");
  EXPECT_EQ(DefaultLatexName("m1a"), "\\mathrm{m1a}");
  EXPECT_EQ(DefaultLatexName("Alpha"), "\\mathrm{Alpha}");  // not a TeX Greek letter
}

TEST(SpecParserTest, IsValidIdentifier) {
  for (const char* ok : {"L", "alpha1", "J_3", "l_front", "x2", "Mass", "final", "override"}) {
    EXPECT_TRUE(IsValidIdentifier(ok)) << ok;
  }
  for (const char* bad :
       {"", "_x", "1a", "a-b", "a b", "a.b", "\xce\xb1", "class", "int", "and", "co_await",
        "char8_t", "requires", "consteval", "nullptr", "xor_eq", "thread_local"}) {
    EXPECT_FALSE(IsValidIdentifier(bad)) << bad;
  }
}

// ---- expressions -------------------------------------------------------------------------------

class ExpressionTest : public ::testing::Test {
 protected:
  ExpressionTest() {
    symbols_["L"] = L_;
    symbols_["m1"] = m1_;
    symbols_["J_3"] = j3_;
  }
  GiNaC::ex Parse(const std::string& text) const {
    return ParseExpression(text, symbols_, SourceLoc{"e.yaml", 3, 7});
  }
  void ExpectFails(const std::string& text, const std::string& fragment) const {
    try {
      Parse(text);
      ADD_FAILURE() << "'" << text << "' parsed";
    } catch (const SpecError& e) {
      EXPECT_EQ(std::string(e.what()).rfind("e.yaml:3:7: error: ", 0), 0u) << e.what();
      EXPECT_NE(e.message().find(fragment), std::string::npos) << e.what();
    }
  }

  GiNaC::possymbol L_{"L"};
  GiNaC::possymbol m1_{"m1"};
  GiNaC::possymbol j3_{"J_3"};
  std::map<std::string, GiNaC::ex> symbols_;
};

TEST_F(ExpressionTest, DecimalsAreExactRationals) {
  const GiNaC::ex v = Parse("0.16");
  ASSERT_TRUE(GiNaC::is_a<GiNaC::numeric>(v));
  EXPECT_TRUE(GiNaC::ex_to<GiNaC::numeric>(v).is_rational());
  EXPECT_TRUE(v.is_equal(GiNaC::numeric(4, 25)));
  EXPECT_TRUE(Parse("1.5e-3").is_equal(GiNaC::numeric(3, 2000)));
  EXPECT_TRUE(Parse("1.5E+3").is_equal(GiNaC::numeric(1500)));
  EXPECT_TRUE(Parse("2e2").is_equal(GiNaC::numeric(200)));
  EXPECT_TRUE(Parse(".5").is_equal(GiNaC::numeric(1, 2)));
  EXPECT_TRUE(Parse("5.").is_equal(GiNaC::numeric(5)));
  EXPECT_TRUE(Parse("007").is_equal(GiNaC::numeric(7)));
  EXPECT_TRUE(Parse("0.00007487727").is_equal(GiNaC::numeric(7487727, 100000000000LL)));
  EXPECT_TRUE(Parse("-0.25").is_equal(GiNaC::numeric(-1, 4)));
  EXPECT_TRUE(Parse("0.1 + 0.2 - 0.3").is_zero());
  EXPECT_TRUE(Equal(Parse("0.5*L^2"), GiNaC::pow(L_, 2) / 2));
  EXPECT_TRUE(Equal(Parse("L^0.5"), GiNaC::sqrt(L_)));
}

TEST_F(ExpressionTest, IdentifiersWithDigitsAreUntouched) {
  EXPECT_TRUE(Parse("m1").is_equal(m1_));
  EXPECT_TRUE(Parse("J_3").is_equal(j3_));
  EXPECT_TRUE(Equal(Parse("2.5*m1*J_3 + L"), GiNaC::numeric(5, 2) * m1_ * j3_ + L_));
}

TEST_F(ExpressionTest, FunctionsAndPi) {
  EXPECT_TRUE(Parse("pi").is_equal(GiNaC::Pi));
  EXPECT_TRUE(
      Equal(Parse("sin(L) + cos(L) + tan(L)"), GiNaC::sin(L_) + GiNaC::cos(L_) + GiNaC::tan(L_)));
  EXPECT_TRUE(Equal(Parse("exp(L) * log(m1)"), GiNaC::exp(L_) * GiNaC::log(m1_)));
  EXPECT_TRUE(Equal(Parse("sqrt(L)"), GiNaC::pow(L_, GiNaC::numeric(1, 2))));
  EXPECT_TRUE(Equal(Parse("sin (pi/6)"), GiNaC::numeric(1, 2)));
  EXPECT_TRUE(Equal(Parse("(L + 1)^2 / -2"), -GiNaC::pow(L_ + 1, 2) / 2));
}

TEST_F(ExpressionTest, Errors) {
  ExpectFails("foo", "undefined name 'foo'");
  ExpectFails("2*L + m2", "undefined name 'm2'");
  ExpectFails("I", "undefined name 'I'");
  ExpectFails("Euler", "undefined name 'Euler'");
  ExpectFails("abs(L)", "function 'abs' is not available");
  ExpectFails("zeta(2)", "function 'zeta' is not available");
  ExpectFails("L(2)", "'L' is not a function");
  ExpectFails("sin", "'sin' is a function");
  ExpectFails("L*", "syntax error in expression 'L*'");
  ExpectFails("(L", "syntax error");
  ExpectFails("L L", "syntax error");
  ExpectFails("", "empty expression");
  ExpectFails("   ", "empty expression");
  ExpectFails("L # comment", "unexpected character '#'");
  ExpectFails("L == L", "unexpected character '='");
  ExpectFails("{L, 1}", "unexpected character '{'");
  ExpectFails("2L", "invalid numeric literal '2L'");
  ExpectFails("1.2.3", "invalid numeric literal '1.2.3'");
  ExpectFails("1e9999999", "out of range");
  ExpectFails("1/0", "division by zero");
  ExpectFails("log(0)", "singular");
  ExpectFails("sqrt(-1)", "not real");
  ExpectFails("sin(L, L)", "unexpected character ','");
  ExpectFails("cos()", "function 'cos' needs an argument");  // would crash GiNaC 1.8's parser
  ExpectFails("L*sqrt( )", "function 'sqrt' needs an argument");
  ExpectFails("cos(())", "syntax error");
  // Deep nesting is refused before GiNaC's recursive parser could exhaust the stack.
  ExpectFails(std::string(20000, '(') + "1" + std::string(20000, ')'), "nested too deeply");
  ExpectFails(std::string(20000, '-') + "1", "too many unary signs");
}

// GiNaC computes numbers exactly and eagerly; huge powers are refused before anything is
// computed (each of these would otherwise take minutes and gigabytes).
TEST_F(ExpressionTest, HugeExactNumbersAreRefused) {
  ExpectFails("2^(10^9)", "exponent 1e+09 in expression '2^(10^9)' is too large");
  ExpectFails("L^100000000", "is too large (at most 1000 in magnitude)");
  ExpectFails("2^(2^(2^(2^5)))", "is too large");
  ExpectFails("((1.000001^1000)^1000)^1000", "has a number too large to compute exactly");
  ExpectFails("(1e300)^1000", "has a number too large to compute exactly");
  // The exponent is symbolic until 0*L vanishes during substitution.
  ExpectFails("3^(10^8 + 0*L)", "exponent 1e+08 in expression");
  // GiNaC merges exponents: (L^1000)^1000 = L^1000000.
  ExpectFails("((L + 1)^1000)^1000", "exponent 1e+06 in expression");
  ExpectFails("1e1001", "numeric literal '1e1001' is out of range");
  ExpectFails("0/0", "division by zero");
  ExpectFails("1/(1-1)", "division by zero");
  EXPECT_TRUE(Parse("(2^10)^3").is_equal(GiNaC::numeric(1073741824)));
  // Polynomial degree is bounded (the derivation factors polynomials in the parameters).
  EXPECT_TRUE(Equal(Parse("L^12"), GiNaC::pow(L_, 12)));
  ExpectFails("L^1000", "has degree 1000 in its variables; at most 12");
  EXPECT_TRUE(Parse("1e-300*1e300").is_equal(GiNaC::numeric(1)));
}

TEST_F(ExpressionTest, NamesThatLookLikePlaceholders) {
  // Literals are parsed as placeholder symbols; user names of any spelling must not clash.
  std::map<std::string, GiNaC::ex> symbols = symbols_;
  const GiNaC::realsymbol lit0("lit0");
  const GiNaC::realsymbol zlit0("zlit0");
  symbols["lit0"] = lit0;
  symbols["zlit0"] = zlit0;
  const GiNaC::ex v = ParseExpression("2*lit0 + zlit0/4 + 0.5", symbols, SourceLoc{"e.yaml", 1, 1});
  EXPECT_TRUE(Equal(v, 2 * lit0 + zlit0 / 4 + GiNaC::numeric(1, 2)));
}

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
              "parameters, links, joints, body_frame, lagrangian");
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
  ExpectError(Replace(kBlockSpec, "    length: L\n    mass: m\n    wheel: {}\n  - name: back",
                      "    length: L - 0.16\n    mass: m\n    wheel: {}\n  - name: back"),
              "t.yaml:13:13: error: ",
              "link 'middle': length evaluates to 0 at the default parameters; it must be > 0");
  ExpectError(Replace(kBlockSpec, "    length: L\n", "    length: L - 0.26\n"),
              "t.yaml:9:13: error: ",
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
  ExpectError(Replace(kBlockSpec, "    length: L\n", "    length: L*1e-300*1e-300\n"),
              "t.yaml:9:13: error: ", "length evaluates to 1.6E-601 at the default parameters, below the double-precision range");
  ExpectError(Replace(kBlockSpec, "    length: L\n", "    length: -L*1e-1000\n"),
              "t.yaml:9:13: error: ", "numeric literal '1e-1000' is out of range");
  // Symbolic exponents are evaluated in floating point, not exactly: (4/25)^(20^8) exactly would
  // have billions of digits; in floating point it is a (tiny) positive number, below the double
  // range.
  ExpectError(Replace(kBlockSpec, "    length: L\n", "    length: L^(1/m^8)\n"), "t.yaml:9:13: error: ",
              "below the double-precision range");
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
  ExpectError(Replace(kBlockSpec, "default: 0.16", "default: 0"), "t.yaml:4:14: error: ",
              "parameter 'L': default 0 is outside the domain 'positive'; it must be > 0");
  ExpectError(
      Replace(kBlockSpec, "default: 0.16", "default: -1\n    domain: nonnegative"),
      "t.yaml:4:14: error: ", "default -1 is outside the domain 'nonnegative'; it must be >= 0");
  ExpectError(Replace(kBlockSpec, "default: 0.16", "default: 0.16\n    domain: Positive"),
              "t.yaml:5:13: error: ", "unknown domain 'Positive'; expected one of: positive");
  const ModelSpec spec = ParseSpecText(
      Replace(kBlockSpec, "links:", "  - {name: b, default: -2.5e-1, domain: real}\nlinks:"),
      "t.yaml");
  EXPECT_DOUBLE_EQ(spec.parameters[2].default_value, -0.25);
  EXPECT_EQ(spec.parameters[2].domain, ParamDomain::kReal);
  EXPECT_DOUBLE_EQ(ParseSpecText(Replace(kBlockSpec, "default: 0.16", "default: +2"), "t.yaml")
                       .parameters[0]
                       .default_value,
                   2.0);
}

TEST(SpecErrorTest, Names) {
  ExpectError(Replace(kBlockSpec, "  - name: m\n", "  - name: L\n"), "t.yaml:5:11: error: ",
              "duplicate name 'L': already declared as a parameter at line 3");
  ExpectError(Replace(kBlockSpec, "  - name: m\n", "  - name: alpha2\n"), "t.yaml:22:11: error: ",
              "duplicate name 'alpha2': already declared as a parameter at line 5");
  ExpectError(Replace(kBlockSpec, "  - name: alpha2", "  - name: alpha1"), "t.yaml:22:11: error: ",
              "duplicate name 'alpha1': already declared as a shape variable at line 21");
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
  ExpectError(Replace(kBlockSpec, "  - name: m\n", "  - name: _m\n"),
              "t.yaml:5:11: error: ", "invalid name '_m'");
  ExpectError(Replace(kBlockSpec, "model: snake", "model: my-snake"),
              "t.yaml:1:8: error: ", "invalid name 'my-snake'");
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
  ExpectError(
      Replace(kBlockSpec, "    length: L\n", "    length: L*cos(alpha2)\n"),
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
  ExpectError(R"(model: m
links:
  - {name: a, length: 1}
joints: []
body_frame: {link: a}
)",
              "t.yaml:2:1: error: ", "too few links (1); at least 2 are needed");
  ExpectError("model: m\nlinks: []\njoints: []\nbody_frame: {link: a}\n",
              "t.yaml:2:1: error: ", "too few links (0)");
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
  ExpectError(Replace(kBlockSpec, "  link: middle", "  link: tail"), "t.yaml:24:9: error: ",
              "body_frame link 'tail' is not a link of the model (links: front, middle, back)");
  const ModelSpec spec = ParseSpecText(
      Replace(kBlockSpec, "  - name: alpha2", "  - {name: alpha2, sign: -1}"), "t.yaml");
  EXPECT_EQ(spec.joints[1].sign, -1);
  EXPECT_EQ(spec.joints[0].sign, 1);
}

TEST(SpecErrorTest, LagrangianShapeAndSymmetry) {
  const std::string base = std::string(kBlockSpec) + "lagrangian:\n  matrix:\n";
  ExpectError(base + "    - [m, 0, 0]\n    - [0, m, 0]\n    - [0, 0, m]\n", "t.yaml:27:5: error: ",
              "the lagrangian matrix must be 5 x 5 (3 + 2 shape variables), but it has 3 rows");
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
  EXPECT_NO_THROW(ParseSpecText(
      base + "    - [m, 0, 0, 0, 0]\n    - [0, 2, 0, (L^2-1)/(L-1), 0]\n"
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
  for (std::size_t n = 0; n <= full.size(); ++n) {
    try {
      ParseSpecText(full.substr(0, n), "t.yaml");
    } catch (const SpecError& e) {
      EXPECT_EQ(std::string(e.what()).rfind("t.yaml", 0), 0u) << e.what();
    } catch (...) {
      ADD_FAILURE() << "non-SpecError exception for a prefix of length " << n;
    }
  }
  for (const char* junk : {"\t", "\xff\xfe", "{", "[", "&a *a", "!!binary x", "? [a]\n: b",
                           "model: !!map {}", "<<: {model: m}", "a: &a [*a]"}) {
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
  for (const char* length : {"1/(m - m)", "L/0", "0^0", "(L - L)^(-2)", "log(0)", "log(L - L)",
                             "tan(pi/2)", "tan(-3*pi/2)"}) {
    SCOPED_TRACE(length);
    ExpectError(Replace(kBlockSpec, "    length: L\n", "    length: \"" + std::string(length) + "\"\n"),
                "t.yaml:9:13: error: ", "");
  }
  // exp(exp(exp(100))): CLN would try to allocate petabytes (abort under ASan).
  ExpectError(Replace(kBlockSpec, "    mass: m\n", "    mass: exp(exp(exp(100)))\n"), "t.yaml:10:11: error: ",
              "mass is not finite at the default parameters");
  for (const char* mass : {"1/(m - 0.05)", "log(m - 0.05)", "(m - 0.05)^(-1/2)"}) {
    SCOPED_TRACE(mass);
    ExpectError(Replace(kBlockSpec, "    mass: m\n", "    mass: \"" + std::string(mass) + "\"\n"),
                "t.yaml:10:11: error: ", "cannot be evaluated at the default parameters");
  }
  ExpectError(Replace(kBlockSpec, "    length: L\n", "    length: L^13\n"), "t.yaml:9:13: error: ",
              "has degree 13");
  ExpectError(Replace(kBlockSpec, "    length: L\n", "    length: L^L^L\n"), "t.yaml:9:13: error: ",
              "chained '^'");
  ExpectError(Replace(kBlockSpec, "    length: L\n", "    length: L*1e-301\n"), "t.yaml:9:13: error: ",
              "numeric literal '1e-301' is out of range");
  // A placeholder-like name and a huge identifier are ordinary names.
  ExpectError(Replace(kBlockSpec, "    length: L\n", "    length: lit0\n"), "t.yaml:9:13: error: ",
              "undefined name 'lit0'");
  ExpectError(Replace(kBlockSpec, "    length: L\n", "    length: " + std::string(100000, 'z') + "lit\n"),
              "t.yaml:9:13: error: ", "undefined name 'zzzz");
}

TEST(SpecErrorTest, NamesTheGeneratedCodeCannotUse) {
  ExpectError(Replace(kBlockSpec, "  - name: L\n", "  - name: Scalar\n  - name: L\n    default: 1\n"),
              "t.yaml:3:11: error: ", "invalid name 'Scalar'");
  ExpectError(Replace(kBlockSpec, "model: snake", "model: std"), "t.yaml:1:8: error: ", "invalid model name 'std'");
  ExpectError(Replace(kBlockSpec, "model: snake", "model: " + std::string(65, 's')), "t.yaml:1:8: error: ",
              "it has 65 characters, at most 64");
  ExpectError(Replace(kBlockSpec, "model: snake", "model: M_PI"), "t.yaml:1:8: error: ", "library macro");
  // One line of text, not ending in a backslash (generated comments and string literals).
  ExpectError(Replace(kBlockSpec, "model: snake", "model: snake\ndescription: \"a\\nb\""),
              "t.yaml:2:14: error: ", "'description' must be one line");
  ExpectError(Replace(kBlockSpec, "model: snake", "model: snake\ndescription: 'a\\'"),
              "t.yaml:2:14: error: ", "must not end with a backslash");
  // A folded block scalar's final line break is dropped.
  const ModelSpec spec = ParseSpecText(Replace(kBlockSpec, "model: snake", "model: snake\ndescription: >\n  one\n  two\n"),
                                       "t.yaml");
  EXPECT_EQ(spec.description, "one two");
}

// ---- the corpus of bad specs -------------------------------------------------------------------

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
