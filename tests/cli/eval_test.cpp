// `locogen eval` through its command function (cli/src/commands/eval.cpp,
// eval_batch.cpp): a batch of configurations (--shapes-file) gives exactly what one evaluation per
// configuration gives, in JSON lines or CSV; input errors name their line; the momentum of a
// system with momentum enters the body velocity as Gamma(r) p. ctest names: cli.EvalTest.*.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "commands/commands.h"

namespace locogen::cli {
namespace {

namespace fs = std::filesystem;

constexpr const char* kShapes = LOCOGEN_SOURCE_DIR "/tests/cli/shapes/";

/// What `eval` printed, and its exit code.
struct Output {
  int code = 0;
  std::vector<std::string> lines;
};

Output Eval(const EvalArgs& a) {
  ::testing::internal::CaptureStdout();
  Output r;
  try {
    r.code = RunEval(a);
  } catch (...) {
    ::testing::internal::GetCapturedStdout();
    throw;
  }
  std::istringstream out(::testing::internal::GetCapturedStdout());
  for (std::string line; std::getline(out, line);) r.lines.push_back(line);
  return r;
}

EvalArgs Args(const std::string& model, const std::string& quantity) {
  EvalArgs a;
  a.model = model;
  a.quantity = quantity;
  return a;
}

/// The one-configuration evaluation's JSON.
nlohmann::json Single(EvalArgs a, const std::string& shape, const std::string& theta = "") {
  a.shape = shape;
  a.theta = theta;
  const Output r = Eval(a);
  EXPECT_EQ(r.code, 0);
  EXPECT_EQ(r.lines.size(), 1u);
  return nlohmann::json::parse(r.lines.at(0));
}

/// A CSV file of this test's own (removed with the object).
struct TempCsv {
  fs::path path;
  explicit TempCsv(const std::string& text)
      : path(fs::temp_directory_path() / ("locogen_eval_test_" + std::to_string(::getpid()) + ".csv")) {
    std::ofstream(path) << text;
  }
  ~TempCsv() { fs::remove(path); }
};

TEST(EvalTest, BatchRowsAreTheSingleEvaluations) {
  EvalArgs a = Args("three_link_snake", "constraint-determinant");
  a.shapes_file = std::string(kShapes) + "three_link.csv";  // columns alpha2, alpha1, theta
  const Output batch = Eval(a);
  EXPECT_EQ(batch.code, 0);
  ASSERT_EQ(batch.lines.size(), 3u);
  const int lines[] = {5, 6, 8};  // the file's line numbers of the rows
  const char* shapes[] = {"0.3,-0.7", "0.1,0.2", "0.4,0.4"};
  const char* thetas[] = {"0.5", "0", "0"};
  for (std::size_t k = 0; k < 3; ++k) {
    nlohmann::json row = nlohmann::json::parse(batch.lines[k]);
    EXPECT_EQ(row.at("line"), lines[k]);
    row.erase("line");
    EXPECT_EQ(row, Single(Args("three_link_snake", "constraint-determinant"), shapes[k], thetas[k])) << k;
  }
}

TEST(EvalTest, CsvOutputHasAHeaderAndOneRowPerConfiguration) {
  EvalArgs a = Args("three_link_snake", "local-connection");
  a.format = "csv";
  a.shapes_file = std::string(kShapes) + "three_link.csv";
  const Output batch = Eval(a);
  EXPECT_EQ(batch.code, kExitSingular) << "the last row is singular: exit 3 after every row";
  ASSERT_EQ(batch.lines.size(), 4u);
  EXPECT_EQ(batch.lines[0], "line,alpha2,alpha1,theta,value1_1,value1_2,value2_1,value2_2,value3_1,value3_2,status");
  const nlohmann::json one = Single(Args("three_link_snake", "local-connection"), "0.3,-0.7", "0.5");
  std::string want = "5,-0.7,0.3,0.5";
  for (const auto& row : one.at("value")) {
    for (const auto& v : row) want += "," + FormatNumber(v.get<double>());
  }
  EXPECT_EQ(batch.lines[1], want + ",ok");
  EXPECT_EQ(batch.lines[3], "8,0.4,0.4,0,,,,,,,singular");
}

TEST(EvalTest, ASingularRowIsMarkedAndTheOthersAreEvaluated) {
  EvalArgs a = Args("three_link_snake", "local-connection");
  a.shapes_file = std::string(kShapes) + "three_link.csv";
  const Output batch = Eval(a);
  EXPECT_EQ(batch.code, kExitSingular);
  ASSERT_EQ(batch.lines.size(), 3u);
  const nlohmann::json last = nlohmann::json::parse(batch.lines[2]);
  EXPECT_TRUE(last.at("value").is_null());
  EXPECT_NE(last.at("singular").get<std::string>().find("singular configuration"), std::string::npos);
  EXPECT_TRUE(nlohmann::json::parse(batch.lines[0]).at("value").is_array());
}

TEST(EvalTest, VelocityColumnsAreTheShapeVelocityOption) {
  EvalArgs a = Args("three_link_snake", "body-velocity");
  a.shapes_file = std::string(kShapes) + "velocities.csv";
  const Output batch = Eval(a);
  ASSERT_EQ(batch.lines.size(), 1u);
  nlohmann::json row = nlohmann::json::parse(batch.lines[0]);
  row.erase("line");
  EvalArgs one = Args("three_link_snake", "body-velocity");
  one.shape_velocity = "0.1,0.2";
  EXPECT_EQ(row, Single(one, "0.3,-0.7"));
}

TEST(EvalTest, InputErrorsNameTheirLine) {
  const auto error = [](const std::string& file, const std::string& quantity = "local-connection") {
    EvalArgs a = Args("three_link_snake", quantity);
    a.shapes_file = std::string(kShapes) + file;
    try {
      Eval(a);
    } catch (const UsageError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(error("bad_number.csv"), std::string(kShapes) + "bad_number.csv:3: alpha2: 'abc' is not a number");
  EXPECT_EQ(error("field_count.csv"), std::string(kShapes) + "field_count.csv:3: 3 fields, the header has 2");
  EXPECT_NE(error("unknown_column.csv").find("unknown_column.csv:1: unknown column 'beta'"), std::string::npos);
  EXPECT_NE(error("missing_column.csv")
                .find("missing_column.csv:1: the shape columns must all be given or none: "
                      "missing alpha2"),
            std::string::npos);
  EXPECT_NE(error("three_link.csv", "body-velocity")
                .find("three_link.csv:3: quantity body-velocity needs the shape "
                      "velocity"),
            std::string::npos);
  TempCsv overflow("alpha1,alpha2\n0.3,-0.7\n0.3,-0.7\n");
  EvalArgs a = Args("three_link_snake", "kinetic-energy");
  a.shapes_file = overflow.path.string();
  a.shape_velocity = "1e200,1e200";
  try {
    Eval(a);
    ADD_FAILURE() << "no error";
  } catch (const UsageError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(overflow.path.string() + ":2: the value of kinetic-energy is not finite", 0),
              0u)
        << e.what();
  }
}

// A file without an end of line (a device) stops at the line bound instead of reading until
// killed; a UTF-8 byte order mark before the header is not part of the first column's name.
TEST(EvalTest, ALineWithoutAnEndIsBoundedAndAByteOrderMarkIsSkipped) {
  EvalArgs a = Args("snakeboard", "local-connection");
  a.shapes_file = "/dev/zero";
  try {
    Eval(a);
    ADD_FAILURE() << "no error";
  } catch (const UsageError& e) {
    EXPECT_EQ(std::string(e.what()), "/dev/zero:1: the line is longer than 65536 bytes (not a shapes file?)");
  }
  TempCsv bom("\xEF\xBB\xBF" "alpha1,alpha2\n0.3,-0.7\n");
  EvalArgs b = Args("three_link_snake", "local-connection");
  b.shapes_file = bom.path.string();
  const Output r = Eval(b);
  EXPECT_EQ(r.code, 0);
  ASSERT_EQ(r.lines.size(), 1u);
  const nlohmann::json row = nlohmann::json::parse(r.lines[0]);
  nlohmann::json single = Single(Args("three_link_snake", "local-connection"), "0.3,-0.7");
  EXPECT_EQ(row["value"], single["value"]);
}

// xi = K(r) rdot + Gamma(r) p (docs/mixed-systems.md): linear in p, with Gamma from
// momentum-connection; for rows of a file as for single evaluations.
TEST(EvalTest, TheMomentumEntersTheBodyVelocityAsGammaP) {
  const nlohmann::json gamma = Single(Args("two_wheel_snake", "momentum-connection"), "0.3,-0.7");
  EvalArgs a = Args("two_wheel_snake", "body-velocity");
  a.shapes_file = std::string(kShapes) + "momentum.csv";  // p1 = 0.5, then 0
  const Output batch = Eval(a);
  ASSERT_EQ(batch.lines.size(), 2u);
  const auto with_p = nlohmann::json::parse(batch.lines[0]).at("value").get<std::vector<double>>();
  const auto without = nlohmann::json::parse(batch.lines[1]).at("value").get<std::vector<double>>();
  ASSERT_EQ(with_p.size(), 3u);
  ASSERT_EQ(gamma.at("value").size(), 3u);
  double moved = 0;
  for (std::size_t i = 0; i < 3; ++i) {
    const double g =
        gamma["value"][i].is_array() ? gamma["value"][i][0].get<double>() : gamma["value"][i].get<double>();
    EXPECT_NEAR(with_p[i] - without[i], 0.5 * g, 1e-15) << i;
    moved += std::abs(g);
  }
  EXPECT_GT(moved, 0);
  EvalArgs one = Args("two_wheel_snake", "body-velocity");
  one.shape_velocity = "0.1,0.2";
  one.momentum = "0.5";
  EXPECT_EQ(Single(one, "0.3,-0.7").at("value").get<std::vector<double>>(), with_p);
}

}  // namespace
}  // namespace locogen::cli
