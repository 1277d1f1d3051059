// Tests of gait files (cli/src/gait_file.h, docs/gaits.md): the example files under
// tests/gaits, one diagnostic per class of error checked by its exact "file:line:col: error:"
// prefix, and the corpus tests/gaits/bad/*.yaml, whose first line states the expected diagnostic
// ("# expect: PATTERN": a prefix of the diagnostic in which '.' matches any character and every
// other character itself; so it is also a CMake regex without brackets, parentheses or ';').
#include "gait_file.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <numbers>
#include <string>
#include <vector>

#include "locogen/core/diagnostics.h"
#include "locogen/runtime/gait.h"

#ifndef LOCOGEN_SOURCE_DIR
#error "LOCOGEN_SOURCE_DIR must be defined (the repository root)"
#endif

namespace locogen::cli {
namespace {

namespace fs = std::filesystem;
using gen::SpecError;

const std::vector<std::string> kNames = {"alpha1", "alpha2"};

std::string ReadFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

/// True if `pattern` matches a prefix of `text`, '.' matching any character.
bool MatchesPrefix(const std::string& text, const std::string& pattern) {
  if (text.size() < pattern.size()) return false;
  for (std::size_t i = 0; i < pattern.size(); ++i) {
    if (pattern[i] != '.' && pattern[i] != text[i]) return false;
  }
  return true;
}

std::string Source(const std::string& relative) { return std::string(LOCOGEN_SOURCE_DIR) + "/" + relative; }

/// Reads `text` as "g.yaml" and expects a SpecError whose what() starts with `prefix` and
/// contains `fragment`.
void ExpectError(const std::string& text, const std::string& prefix, const std::string& fragment,
                 const std::vector<std::string>& names = kNames) {
  try {
    ReadGaitText(text, "g.yaml", names);
    ADD_FAILURE() << "no error; expected " << prefix << " ... " << fragment << "\n" << text;
  } catch (const SpecError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.substr(0, prefix.size()), prefix) << what;
    EXPECT_NE(what.find(fragment), std::string::npos) << what << "\nexpected: " << fragment;
    EXPECT_EQ(gen::FormatDiagnostic(e.loc(), e.message()), what);
  }
}

void ExpectCircle(const runtime::Gait& g, double amplitude) {
  ASSERT_EQ(g.shape_dim(), 2);
  for (double t = 0; t < 7; t += 0.25) {
    double r[2], rd[2], rdd[2];
    g.Evaluate(t, r, rd, rdd);
    EXPECT_NEAR(r[0], amplitude * std::sin(t), 1e-15);
    EXPECT_NEAR(r[1], amplitude * std::cos(t), 1e-15);
    EXPECT_NEAR(rd[0], amplitude * std::cos(t), 1e-15);
    EXPECT_NEAR(rd[1], -amplitude * std::sin(t), 1e-15);
    EXPECT_NEAR(rdd[0], -amplitude * std::sin(t), 1e-15);
    EXPECT_NEAR(rdd[1], -amplitude * std::cos(t), 1e-15);
  }
}

// ---- good files ---------------------------------------------------------------------------------

TEST(GaitFileTest, CircleAsFourierSeriesAndAsExpressions) {
  const auto fourier = ReadGaitFile(Source("tests/gaits/circle_fourier.yaml"), kNames);
  ASSERT_NE(dynamic_cast<const runtime::FourierGait*>(fourier.get()), nullptr);
  ExpectCircle(*fourier, 0.6);
  EXPECT_EQ(fourier->Describe(), "alpha1 = 0.6*sin(t); alpha2 = 0.6*cos(t)");

  const auto expression = ReadGaitFile(Source("tests/gaits/circle_expression.yaml"), kNames);
  ASSERT_NE(dynamic_cast<const runtime::ExpressionGait*>(expression.get()), nullptr);
  ExpectCircle(*expression, 0.6);
  EXPECT_EQ(expression->Describe(), fourier->Describe());
}

TEST(GaitFileTest, OptionalKeysBlockStyleAndAnyKeyOrder) {
  const auto g = ReadGaitFile(Source("tests/gaits/figure_eight.yaml"), kNames);
  const auto* f = dynamic_cast<const runtime::FourierGait*>(g.get());
  ASSERT_NE(f, nullptr);
  ASSERT_EQ(f->series().size(), 2u);
  EXPECT_EQ(f->names(), kNames);  // the order of the model, not of the file
  EXPECT_EQ(f->series()[0].a0, 0.1);
  EXPECT_EQ(f->series()[0].cos, std::vector<double>{});
  EXPECT_EQ(f->series()[0].sin, (std::vector<double>{0, 0.4}));
  EXPECT_EQ(f->series()[1].a0, 0);
  EXPECT_EQ(f->series()[1].cos, std::vector<double>{0.5});
  EXPECT_EQ(g->Describe(), "alpha1 = 0.1 + 0.4*sin(2*t); alpha2 = 0.5*cos(t)");
}

TEST(GaitFileTest, EveryExampleFileLoadsAndIsClosed) {
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(Source("tests/gaits"))) {
    if (entry.path().extension() == ".yaml") files.push_back(entry.path());
  }
  EXPECT_GE(files.size(), 4u);
  for (const fs::path& file : files) {
    SCOPED_TRACE(file.string());
    const auto g = ReadGaitFile(file.string(), kNames);
    ASSERT_NE(g, nullptr);
    EXPECT_EQ(g->shape_dim(), 2);
    EXPECT_LT(runtime::GaitClosureGap(*g), 1e-12);
    for (double t = 0; t < runtime::kGaitPeriod; t += 0.1) {
      double r[2], rd[2], rdd[2];
      g->Evaluate(t, r, rd, rdd);
      for (int j = 0; j < 2; ++j) {
        EXPECT_TRUE(std::isfinite(r[j]) && std::isfinite(rd[j]) && std::isfinite(rdd[j]));
      }
    }
  }
}

TEST(GaitFileTest, InlineGoodVariants) {
  // Integers, signs, exponents, an empty series, comments, a document marker.
  auto g = ReadGaitText(
      "---\ngait: fourier  # comment\nshape:\n  alpha1: {a0: -1, cos: [+2, 1e-1], sin: []}\n"
      "  alpha2: {}\n",
      "g.yaml", kNames);
  double r[2];
  g->Evaluate(0, r, nullptr, nullptr);
  EXPECT_EQ(r[0], -1 + 2 + 0.1);
  EXPECT_EQ(r[1], 0);
  // Three shape variables; expressions in plain, single- and double-quoted and block style.
  g = ReadGaitText("gait: expression\nshape:\n  a: t\n  b: 'pi - t'\n  c: |\n    2*t\n", "g.yaml", {"a", "b", "c"});
  double q[3];
  g->Evaluate(1, q, nullptr, nullptr);
  EXPECT_EQ(q[0], 1);
  EXPECT_EQ(q[1], std::numbers::pi - 1);
  EXPECT_EQ(q[2], 2);
  // 64 harmonics are allowed.
  std::string sin64 = "[";
  for (int k = 0; k < 64; ++k) sin64 += k == 0 ? "0" : ", 0";
  g = ReadGaitText("gait: fourier\nshape:\n  alpha1: {sin: " + sin64 + "]}\n  alpha2: {}\n", "g.yaml", kNames);
  EXPECT_EQ(dynamic_cast<const runtime::FourierGait&>(*g).series()[0].sin.size(), 64u);
}

// ---- bad files ----------------------------------------------------------------------------------

TEST(GaitFileErrorTest, StructureErrors) {
  ExpectError("", "g.yaml:1:1: error: ", "the gait file is empty");
  ExpectError("# only a comment\n", "g.yaml:1:1: error: ", "the gait file is empty");
  ExpectError("---\n", "g.yaml:", "the gait file is empty");
  ExpectError("fourier\n", "g.yaml:1:1: error: ",
              "must be a map with keys gait and shape, not a "
              "scalar");
  ExpectError("gait: fourier\nshape: {alpha1: {}, alpha2: {}}\nextra: 1\n",
              "g.yaml:3:1: error: ", "unknown key 'extra' in the gait file; expected one of: gait, shape");
  ExpectError("shape: {alpha1: {}, alpha2: {}}\n",
              "g.yaml:1:1: error: ", "missing required key 'gait' in the gait file");
  ExpectError("gait: fourier\n", "g.yaml:1:1: error: ", "missing required key 'shape'");
  ExpectError("gait: [fourier]\nshape: {alpha1: {}, alpha2: {}}\n",
              "g.yaml:1:7: error: ", "'gait' must be fourier or expression, not a list");
  ExpectError("gait: Fourier\nshape: {alpha1: {}, alpha2: {}}\n",
              "g.yaml:1:7: error: ", "unknown gait type 'Fourier'; expected one of: fourier, expression");
  ExpectError("gait: fourier\nshape:\n", "g.yaml:2:1: error: ",
              "'shape' must be a map from the shape variables (alpha1, alpha2) to their series, "
              "not null");
  ExpectError("gait: expression\nshape: t\n", "g.yaml:2:8: error: ", "to their expressions, not a scalar");
  ExpectError("gait: fourier\nshape: {alpha1: {}, alpha2: {}, alpha3: {}}\n", "g.yaml:2:33: error: ",
              "unknown shape variable 'alpha3'; the model's shape variables are: alpha1, alpha2");
  ExpectError("gait: fourier\nshape: {alpha1: {}}\n",
              "g.yaml:2:8: error: ", "missing shape variable 'alpha2' in 'shape'");
  ExpectError("gait: fourier\nshape: {alpha1: {}}\n",
              "g.yaml:2:8: error: ", "missing shape variables 'b', 'c' in 'shape'", {"alpha1", "b", "c"});
  ExpectError("gait: fourier\nshape: {alpha1: {}, alpha1: {}, alpha2: {}}\n",
              "g.yaml:2:21: error: ", "duplicate key 'alpha1' in 'shape' (first at line 2)");
  ExpectError("gait: fourier\nshape: {[a]: {}}\n", "g.yaml:2:9: error: ", "keys in 'shape' must be names, not a list");
  ExpectError("gait: fourier\nshape: {alpha1: {}, alpha2: {}}\n---\n",
              "g.yaml:3:1: error: ", "the gait file must be a single YAML document");
  ExpectError("gait: fourier\nshape: {alpha1: [}\n", "g.yaml:2:", "invalid YAML: ");
  ExpectError(",", "g.yaml:1:1: error: ", "invalid YAML: unexpected ','");
}

TEST(GaitFileErrorTest, SeriesErrors) {
  const std::string head = "gait: fourier\nshape:\n  alpha2: {}\n  alpha1: ";
  ExpectError(head + "0.6\n",
              "g.yaml:4:11: error: ", "the series of 'alpha1' must be a map with keys a0, cos and sin, not a scalar");
  ExpectError(head + "{a0: 0, cosine: []}\n",
              "g.yaml:4:19: error: ", "unknown key 'cosine' in the series of 'alpha1'; expected one of: a0, cos, sin");
  ExpectError(head + "{a0: 0, a0: 1}\n",
              "g.yaml:4:19: error: ", "duplicate key 'a0' in the series of 'alpha1' (first at line 4)");
  ExpectError(head + "{a0: x}\n", "g.yaml:4:16: error: ", "a0 of 'alpha1' must be a number, got 'x'");
  ExpectError(head + "{a0: }\n", "g.yaml:4:12: error: ", "a0 of 'alpha1' must be a number, not null");
  ExpectError(head + "{a0: '1'}\n", "g.yaml:4:16: error: ", "a0 of 'alpha1' must be a number, not the string '1'");
  ExpectError(head + "{sin: [1, 2, 0x10]}\n",
              "g.yaml:4:24: error: ", "sin[2] of 'alpha1' must be a number, got '0x10'");
  ExpectError(head + "{sin: [1, [2]]}\n", "g.yaml:4:21: error: ", "sin[1] of 'alpha1' must be a number, not a list");
  ExpectError(head + "{cos: [-.inf]}\n",
              "g.yaml:4:18: error: ", "cos[0] of 'alpha1' must be a finite number, got '-.inf'");
  ExpectError(head + "{cos: [nan]}\n", "g.yaml:4:18: error: ", "must be a finite number");
  ExpectError(head + "{cos: [-1e400]}\n",
              "g.yaml:4:18: error: ", "cos[0] of 'alpha1' is out of range for a double, got '-1e400'");
  ExpectError(head + "{cos: [1e-400]}\n", "g.yaml:4:18: error: ", "out of range");
  ExpectError(head + "{cos: [+-1]}\n", "g.yaml:4:18: error: ", "must be a number, got '+-1'");
  ExpectError(head + "{cos: [1 2]}\n", "g.yaml:4:18: error: ", "must be a number, got '1 2'");
  ExpectError(head + "{cos: {a: 1}}\n", "g.yaml:4:17: error: ", "cos of 'alpha1' must be a list of numbers, not a map");
  std::string many = "[";
  for (int k = 0; k < 70; ++k) many += k == 0 ? "1" : ", 1";
  ExpectError(head + "{sin: " + many + "]}\n", "g.yaml:4:" + std::to_string(18 + 3 * 64) + ": error: ",
              "too many harmonics in sin of 'alpha1' (at most 64)");
}

TEST(GaitFileErrorTest, ExpressionErrorsPointAtTheCharacter) {
  const std::string head = "gait: expression\nshape:\n  alpha2: t\n  alpha1: ";
  // Plain scalar: column of the scalar + offset.
  ExpectError(head + "0.5*sin(x)\n",
              "g.yaml:4:19: error: ", "in the expression for 'alpha1': unknown name 'x' (variables: t; constant: pi)");
  // Double- and single-quoted: one more for the quote.
  ExpectError(head + "\"0.5*sin(x)\"\n", "g.yaml:4:20: error: ", "unknown name 'x'");
  ExpectError(head + "'0.5 * q'\n", "g.yaml:4:18: error: ", "unknown name 'q'");
  ExpectError(head + "\"(t\"\n", "g.yaml:4:14: error: ", "missing ')' to close the '(' at offset 0");
  ExpectError(head + "\"\"\n", "g.yaml:4:12: error: ", "in the expression for 'alpha1': empty expression");
  // An escape before the offset: the scalar's own position and the character number.
  ExpectError(head + "\"\\t0.5*x\"\n", "g.yaml:4:11: error: ",
              "unknown name 'x' (variables: t; "
              "constant: pi) (at character 6)");
  // A block scalar: likewise.
  ExpectError(head + "|\n    t + y\n", "g.yaml:4:11: error: ", "(at character 5)");
  // Not a scalar.
  ExpectError(head + "[t]\n", "g.yaml:4:11: error: ", "the expression for 'alpha1' must be a string, not a list");
  ExpectError(head + "\n", "g.yaml:4:3: error: ", "the expression for 'alpha1' must be a string, not null");
  // Deep nesting in a file is an error, not a crash.
  ExpectError(head + "\"" + std::string(5000, '(') + "\"\n", "g.yaml:4:212: error: ", "nested too deeply");
}

TEST(GaitFileErrorTest, UnreadableFiles) {
  try {
    ReadGaitFile("/nonexistent/dir/gait.yaml", kNames);
    ADD_FAILURE() << "no error";
  } catch (const SpecError& e) {
    EXPECT_EQ(e.loc().file, "/nonexistent/dir/gait.yaml");
    EXPECT_EQ(e.loc().line, 0);
    EXPECT_EQ(e.loc().column, 0);
    EXPECT_STREQ(e.what(), "/nonexistent/dir/gait.yaml: error: cannot read gait file");
  }
  EXPECT_THROW(ReadGaitFile(LOCOGEN_SOURCE_DIR, kNames), SpecError);  // a directory
}

// Every prefix of a valid file and assorted junk either loads or fails with a SpecError.
TEST(GaitFileErrorTest, TruncatedAndJunkFilesNeverCrash) {
  for (const char* name : {"figure_eight.yaml", "serpenoid.yaml", "circle_fourier.yaml"}) {
    const std::string full = ReadFile(Source(std::string("tests/gaits/") + name));
    for (std::size_t n = 0; n <= full.size(); ++n) {
      try {
        ReadGaitText(full.substr(0, n), "g.yaml", kNames);
      } catch (const SpecError& e) {
        EXPECT_EQ(std::string(e.what()).rfind("g.yaml", 0), 0u) << e.what();
      } catch (...) {
        ADD_FAILURE() << "non-SpecError exception for a prefix of length " << n << " of " << name;
      }
    }
  }
  for (const char* junk : {"\t", "\xff\xfe", "{", "[", "&a *a", "!!binary x", "? [a]\n: b", "gait: !!map {}",
                           "<<: {gait: fourier}", "a: &a [*a]", "gait: fourier\nshape: &s {alpha1: *s, alpha2: {}}",
                           "gait: expression\nshape: {alpha1: &e t, alpha2: *e}\n"}) {
    try {
      ReadGaitText(junk, "g.yaml", kNames);
    } catch (const SpecError&) {
    } catch (...) {
      ADD_FAILURE() << "non-SpecError exception for '" << junk << "'";
    }
  }
}

TEST(GaitFileCorpusTest, PatternMatching) {
  EXPECT_TRUE(MatchesPrefix("f.yaml:1:2: error: x (y)", "f.yaml:1:2: error: x .y."));
  EXPECT_FALSE(MatchesPrefix("f.yaml:1:2: error: x", "f.yaml:1:3: error: x"));
  EXPECT_FALSE(MatchesPrefix("f.yaml:1:2", "f.yaml:1:2: error:"));
}

TEST(GaitFileCorpusTest, EveryBadFileFailsWithItsExpectedDiagnostic) {
  const fs::path dir = Source("tests/gaits/bad");
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() == ".yaml") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  EXPECT_GE(files.size(), 25u);
  const std::string marker = "# expect: ";
  for (const fs::path& file : files) {
    SCOPED_TRACE(file.filename().string());
    const std::string text = ReadFile(file);
    ASSERT_EQ(text.rfind(marker, 0), 0u) << "the first line must start with '" << marker << "'";
    const std::string expect = text.substr(marker.size(), text.find('\n') - marker.size());
    EXPECT_EQ(expect.find_first_of("\\[]()*+?|^$;"), std::string::npos)
        << "the pattern may use only '.' as a wildcard: " << expect;
    const std::string display = "tests/gaits/bad/" + file.filename().string();
    EXPECT_EQ(expect.rfind(display + ":", 0), 0u) << "the pattern must start with the path";
    try {
      ReadGaitText(text, display, kNames);
      ADD_FAILURE() << "loaded without error";
    } catch (const SpecError& e) {
      EXPECT_TRUE(MatchesPrefix(e.what(), expect)) << "diagnostic: " << e.what() << "\nexpected:   " << expect;
    }
    try {  // reading the file gives the same diagnostic, with the path as given
      ReadGaitFile(file.string(), kNames);
      ADD_FAILURE() << "loaded without error";
    } catch (const SpecError& e) {
      EXPECT_EQ(e.loc().file, file.string());
      try {
        ReadGaitText(text, display, kNames);
      } catch (const SpecError& again) {
        EXPECT_EQ(e.message(), again.message());
        EXPECT_EQ(e.loc().line, again.loc().line);
        EXPECT_EQ(e.loc().column, again.loc().column);
      }
    }
  }
}

}  // namespace
}  // namespace locogen::cli
