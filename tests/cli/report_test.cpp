// Tests of `locogen report` (cli/src/report/, docs/report.md): the files it writes,
// and that the data behind every plot is what the kernels and the simulator say: arrow
// directions of the local-connection plots, the height-function maps, the singular-set contour
// (on det = 0), the trajectory and summary.json. Needs gnuplot (and uses pdflatex when it is on
// PATH, as the report does). The robot drawing, the output directory and the reports of systems
// with momentum: report_drawing_test.cpp, report_out_dir_test.cpp, report_mixed_test.cpp.
#include "report.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <numbers>
#include <optional>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "locogen/runtime/gait.h"
#include "locogen/runtime/simulate.h"
#include "model_handle.h"
#include "report/out_dir.h"
#include "report_test_support.h"

namespace locogen::cli {
namespace {

using namespace test_support;  // NOLINT(google-build-using-namespace): the tests' helpers

constexpr double kPi = std::numbers::pi;
constexpr const char* kModel = "three_link_snake";
constexpr const char* kGaitText = "alpha1 = 0.8*sin(t); alpha2 = 0.8*sin(t - 1.5)";
constexpr int kGrid = 41;
constexpr int kSteps = 1000;
constexpr const char* kRows[3] = {"x", "y", "theta"};

/// The angle from direction a to direction b, in [0, pi].
double AngleBetween(double ax, double ay, double bx, double by) {
  double d = std::atan2(by, bx) - std::atan2(ay, ax);
  while (d > kPi) d -= 2 * kPi;
  while (d < -kPi) d += 2 * kPi;
  return std::abs(d);
}

double GridX(int i) { return -kPi + 2 * kPi * i / (kGrid - 1); }

/// (i, j) of a point of the default grid (the nearest node; checked to be within 1e-12).
std::pair<int, int> GridIndex(double x, double y) {
  const double h = 2 * kPi / (kGrid - 1);
  const int i = static_cast<int>(std::lround((x + kPi) / h));
  const int j = static_cast<int>(std::lround((y + kPi) / h));
  EXPECT_NEAR(GridX(i), x, 1e-12);
  EXPECT_NEAR(GridX(j), y, 1e-12);
  return {i, j};
}

bool Near(double a, double b, double rel) {
  return std::abs(a - b) <= rel * std::max({std::abs(a), std::abs(b), 1e-300});
}

/// Writes a report of three_link_snake with the gait into a fresh temporary directory.
class ReportTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    model_ = OpenBuiltin(kModel).release();
    gait_ = new runtime::ExpressionGait(runtime::ExpressionGait::Parse(kGaitText, model_->shape_names()));
    dir_ = new fs::path(fs::temp_directory_path() / ("locogen_report_test_" + std::to_string(::getpid())));
    fs::remove_all(*dir_);
    ReportOptions o;
    o.out_dir = dir_->string();
    o.params = DefaultParams(*model_);
    o.gait = gait_;
    o.gait_description = kGaitText;
    o.periods = 1;
    o.steps = kSteps;
    o.grid = kGrid;
    files_ = new std::vector<std::string>();
    error_ = new std::string();
    try {
      *files_ = WriteReport(*model_, o);
    } catch (const std::exception& e) {
      *error_ = e.what();
    }
  }

  static void TearDownTestSuite() {
    if (std::getenv("LOCOGEN_KEEP_REPORT_TEST") == nullptr) fs::remove_all(*dir_);
    delete model_;
    delete gait_;
    delete dir_;
    delete files_;
    delete error_;
  }

  void SetUp() override { ASSERT_TRUE(error_->empty()) << "WriteReport threw: " << *error_; }

  static fs::path Path(const std::string& name) { return *dir_ / name; }

  static runtime::SimulationResult Simulate() {
    runtime::SimulationOptions opt;
    opt.periods = 1;
    opt.steps_per_period = kSteps;
    opt.record = true;
    return runtime::SimulateKinematic(model_->Kinematic(DefaultParams(*model_)), *gait_, opt);
  }

  static ModelHandle* model_;
  static runtime::ExpressionGait* gait_;
  static fs::path* dir_;
  static std::vector<std::string>* files_;
  static std::string* error_;
};

ModelHandle* ReportTest::model_ = nullptr;
runtime::ExpressionGait* ReportTest::gait_ = nullptr;
fs::path* ReportTest::dir_ = nullptr;
std::vector<std::string>* ReportTest::files_ = nullptr;
std::string* ReportTest::error_ = nullptr;

TEST_F(ReportTest, WritesEveryFile) {
  std::vector<std::string> expected = {
      std::string(kModel) + ".tex", "summary.json",          "index.html", "height.dat", "height_zoom.dat",
      "singular_set.dat",           "singular_set_zoom.dat", "det.dat",    "gait.dat",   "trajectory.dat"};
  if (OnPath("pdflatex")) expected.push_back(std::string(kModel) + ".pdf");
  std::vector<std::string> plots = {"trajectory", "gait"};
  for (const char* suffix : {"", "_zoom"}) {
    for (const char* row : kRows) {
      plots.push_back(std::string("connection_") + row + suffix);
      plots.push_back(std::string("height_") + row + suffix);
      expected.push_back(std::string("connection_") + row + suffix + ".dat");
    }
  }
  for (const std::string& p : plots) {
    for (const char* ext : {".png", ".svg", ".gp"}) expected.push_back(p + ext);
  }
  for (const std::string& name : expected) {
    EXPECT_NE(std::find(files_->begin(), files_->end(), name), files_->end()) << name << " is not in the returned list";
    ASSERT_TRUE(fs::is_regular_file(Path(name))) << name;
    EXPECT_GT(fs::file_size(Path(name)), 0u) << name;
  }
  for (const std::string& name : *files_) {
    EXPECT_TRUE(fs::is_regular_file(Path(name))) << name << " is listed but missing";
  }
  const std::string html = ReadFile(Path("index.html"));
  for (const std::string& p : plots) {
    const std::string png = ReadFile(Path(p + ".png"));
    ASSERT_GE(png.size(), 8u) << p;
    EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8)) << p << ".png";
    EXPECT_NE(ReadFile(Path(p + ".svg")).find("<svg"), std::string::npos) << p << ".svg";
    EXPECT_NE(html.find("<img src=\"" + p + ".png\""), std::string::npos) << p;
    EXPECT_NE(html.find("href=\"" + p + ".svg\""), std::string::npos) << p;
  }
  EXPECT_NE(html.find("href=\"" + std::string(kModel) + ".tex\""), std::string::npos);
  if (OnPath("pdflatex")) {
    EXPECT_EQ(ReadFile(Path(std::string(kModel) + ".pdf")).substr(0, 5), "%PDF-");
    EXPECT_NE(html.find("href=\"" + std::string(kModel) + ".pdf\""), std::string::npos);
  } else {
    EXPECT_NE(html.find("pdflatex was not found"), std::string::npos);
  }
  // Self-contained: no external resources.
  EXPECT_EQ(html.find("http://"), std::string::npos);
  EXPECT_EQ(html.find("https://"), std::string::npos);
  for (const char* convention : {"A = &minus;K", "[X, Y] = (DY)&nbsp;X &minus; (DX)&nbsp;Y", "counter-clockwise"}) {
    EXPECT_NE(html.find(convention), std::string::npos) << convention;
  }
}

TEST_F(ReportTest, NoNonFiniteNumbersInDataFiles) {
  const std::regex bad("(^|[^A-Za-z_])(nan|inf|infinity)([^A-Za-z_]|$)", std::regex::icase);
  for (const std::string& name : *files_) {
    const std::string ext = fs::path(name).extension().string();
    if (ext != ".dat" && ext != ".json") continue;
    std::istringstream in(ReadFile(Path(name)));
    std::string line;
    while (std::getline(in, line)) {
      if (line.empty() || line[0] == '#') continue;
      EXPECT_FALSE(std::regex_search(line, bad)) << name << ": " << line;
    }
  }
}

TEST_F(ReportTest, ConnectionArrowsPointWhereTheKernelSays) {
  const int s = 2;
  for (int row = 0; row < 3; ++row) {
    const std::string name = std::string("connection_") + kRows[row] + ".dat";
    const Rows rows = ReadDat(Path(name));
    std::map<std::pair<int, int>, std::vector<double>> by_node;
    for (const auto& r : rows) {
      ASSERT_EQ(r.size(), 10u) << name;
      EXPECT_TRUE(by_node.emplace(GridIndex(r[0], r[1]), r).second) << name << ": duplicate";
    }
    int checked = 0, singular = 0;
    for (int j = 0; j < kGrid; ++j) {
      for (int i = 0; i < kGrid; ++i) {
        const runtime::EvalResult a = Eval(*model_, "local-connection", {GridX(i), GridX(j)});
        const auto it = by_node.find({i, j});
        if (a.status != runtime::Status::kOk) {
          ++singular;
          EXPECT_EQ(it, by_node.end()) << name << ": singular grid point " << i << "," << j << " has an arrow";
          continue;
        }
        const double a0 = a.values[static_cast<std::size_t>(row * s)];
        const double a1 = a.values[static_cast<std::size_t>(row * s + 1)];
        if (std::hypot(a0, a1) == 0) {
          EXPECT_EQ(it, by_node.end()) << name << ": zero vector drawn";
          continue;
        }
        ASSERT_NE(it, by_node.end()) << name << ": regular grid point " << i << "," << j << " has no arrow";
        const std::vector<double>& r = it->second;
        EXPECT_TRUE(Near(r[2], a0, 1e-15) && Near(r[3], a1, 1e-15)) << name;
        EXPECT_LT(AngleBetween(a0, a1, r[8], r[9]), 1e-9) << name << " at " << i << "," << j;
        // The arrow is centred on its grid point.
        EXPECT_NEAR(r[6] + 0.5 * r[8], r[0], 1e-12);
        EXPECT_NEAR(r[7] + 0.5 * r[9], r[1], 1e-12);
        EXPECT_NEAR(r[5], std::log10(std::hypot(a0, a1)), 1e-12);
        ++checked;
      }
    }
    EXPECT_GT(singular, 0) << "the grid should meet the singular set (alpha1 = alpha2)";
    if (row != 1) {  // row y of this model vanishes identically
      EXPECT_GE(checked, 20) << name;
      EXPECT_EQ(checked, static_cast<int>(rows.size())) << name;
    } else {
      EXPECT_TRUE(rows.empty()) << name;
    }
  }
}

TEST_F(ReportTest, ZoomedConnectionArrowsPointWhereTheKernelSays) {
  const Rows rows = ReadDat(Path("connection_theta_zoom.dat"));
  ASSERT_GE(rows.size(), 20u);
  double x0 = 1e9, x1 = -1e9;
  for (const auto& r : rows) {
    const runtime::EvalResult a = Eval(*model_, "local-connection", {r[0], r[1]});
    ASSERT_EQ(a.status, runtime::Status::kOk);
    EXPECT_LT(AngleBetween(a.values[4], a.values[5], r[8], r[9]), 1e-9);
    x0 = std::min(x0, r[0]);
    x1 = std::max(x1, r[0]);
  }
  // The zoom is the gait's bounding box (alpha1 in [-0.8, 0.8]) padded by 30% of its extent.
  EXPECT_NEAR(x0, -0.8 - 0.3 * 1.6, 1e-6);
  EXPECT_NEAR(x1, 0.8 + 0.3 * 1.6, 1e-6);
}

TEST_F(ReportTest, HeightMapIsTheKernelsUnclippedHeightFunction) {
  for (const char* name : {"height.dat", "height_zoom.dat"}) {
    const Rows rows = ReadDat(Path(name));
    ASSERT_GE(rows.size(), 20u) << name;
    double max_abs = 0;
    for (const auto& r : rows) {
      ASSERT_EQ(r.size(), 5u);
      const runtime::EvalResult h = Eval(*model_, "height-function", {r[0], r[1]});
      ASSERT_EQ(h.status, runtime::Status::kOk) << name << " has a singular point";
      for (int c = 0; c < 3; ++c) {
        EXPECT_TRUE(Near(r[static_cast<std::size_t>(2 + c)], h.values[static_cast<std::size_t>(c)], 1e-12))
            << name << " at " << r[0] << "," << r[1];
      }
      max_abs = std::max(max_abs, std::abs(r[2]));
    }
    // Unclipped data: the clip (95th percentile) is below the largest value.
    std::vector<double> mags;
    for (const auto& r : rows) mags.push_back(std::abs(r[2]));
    std::sort(mags.begin(), mags.end());
    EXPECT_GT(max_abs, mags[mags.size() * 95 / 100]) << name;
  }
  // Every regular grid point is present, no singular one.
  const Rows rows = ReadDat(Path("height.dat"));
  std::map<std::pair<int, int>, int> seen;
  for (const auto& r : rows) ++seen[GridIndex(r[0], r[1])];
  for (int j = 0; j < kGrid; ++j) {
    for (int i = 0; i < kGrid; ++i) {
      const bool regular = Eval(*model_, "height-function", {GridX(i), GridX(j)}).status == runtime::Status::kOk;
      EXPECT_EQ(seen.count({i, j}), regular ? 1u : 0u) << i << "," << j;
    }
  }
  // The clip is applied in the script, symmetric.
  const std::string gp = ReadFile(Path("height_x.gp"));
  const std::smatch m = [&] {
    std::smatch out;
    std::regex_search(gp, out, std::regex("set cbrange \\[([^:]+):([^\\]]+)\\]"));
    return out;
  }();
  ASSERT_EQ(m.size(), 3u) << "no cbrange in height_x.gp";
  EXPECT_EQ(std::stod(m[1].str()), -std::stod(m[2].str()));
}

TEST_F(ReportTest, SingularSetContourLiesOnDeterminantZero) {
  for (const std::string suffix : {"", "_zoom"}) {
    const Rows det = ReadDat(Path("det" + suffix + ".dat"));
    ASSERT_GE(det.size(), 100u);
    std::vector<double> mags;
    for (const auto& r : det) mags.push_back(std::abs(r[2]));
    std::sort(mags.begin(), mags.end());
    const double median = mags[mags.size() / 2];
    ASSERT_GT(median, 0);
    const Rows ends = ReadDat(Path("singular_set" + suffix + ".dat"));
    ASSERT_GE(ends.size(), 40u) << suffix;
    ASSERT_EQ(ends.size() % 2, 0u);
    int on_diagonal = 0;
    for (const auto& p : ends) {
      ASSERT_EQ(p.size(), 2u);
      const runtime::EvalResult d = Eval(*model_, "constraint-determinant", {p[0], p[1]});
      EXPECT_LT(std::abs(d.values[0]), 1e-2 * median) << "at " << p[0] << "," << p[1];
      // The singular set of this model: alpha1 = alpha2, alpha1 = pi, alpha2 = pi (mod 2 pi).
      const double diag = std::abs(std::sin(0.5 * (p[0] - p[1])));
      const double f1 = std::abs(std::cos(0.5 * p[0])), f2 = std::abs(std::cos(0.5 * p[1]));
      EXPECT_LT(std::min({diag, f1, f2}), 1e-6) << "at " << p[0] << "," << p[1];
      if (diag < 1e-6 && std::abs(p[0]) < 1) ++on_diagonal;
    }
    EXPECT_GE(on_diagonal, 4) << "the contour misses the diagonal alpha1 = alpha2";
  }
}

TEST_F(ReportTest, TrajectoryIsTheSimulatorsTrajectory) {
  const runtime::SimulationResult sim = Simulate();
  ASSERT_FALSE(sim.singular.has_value());
  const Rows rows = ReadDat(Path("trajectory.dat"));
  ASSERT_EQ(rows.size(), sim.trajectory.size());
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const runtime::TrajectorySample& p = sim.trajectory[k];
    ASSERT_EQ(rows[k].size(), 9u);
    const double want[9] = {p.t, p.g[0], p.g[1], p.g[2], p.r[0], p.r[1], p.xi[0], p.xi[1], p.xi[2]};
    for (int c = 0; c < 9; ++c) EXPECT_EQ(rows[k][static_cast<std::size_t>(c)], want[c]) << k;
  }
  const Rows com = ReadDat(Path("com_path.dat"));
  ASSERT_EQ(com.size(), sim.trajectory.size());
  EXPECT_NEAR(com.back()[1] - com.front()[1], sim.com_displacement[0], 1e-12);
  EXPECT_NEAR(com.back()[2] - com.front()[2], sim.com_displacement[1], 1e-12);
  // The final snake: the middle link (the body frame's) is centred on the final body origin.
  const Rows snake = ReadDat(Path("snake_final.dat"));
  ASSERT_EQ(snake.size(), 6u);
  EXPECT_NEAR(0.5 * (snake[2][0] + snake[3][0]), sim.trajectory.back().g[0], 1e-12);
  EXPECT_NEAR(0.5 * (snake[2][1] + snake[3][1]), sim.trajectory.back().g[1], 1e-12);
  EXPECT_NEAR(std::hypot(snake[2][0] - snake[3][0], snake[2][1] - snake[3][1]), 0.16, 1e-12);
}

TEST_F(ReportTest, SummaryJsonHasTheSimulationResults) {
  const nlohmann::json j = nlohmann::json::parse(ReadFile(Path("summary.json")));
  const runtime::SimulationResult sim = Simulate();
  EXPECT_EQ(j.at("model"), kModel);
  const std::vector<ParamDesc> params = model_->params();
  ASSERT_EQ(j.at("parameters").size(), params.size());
  for (std::size_t k = 0; k < params.size(); ++k) {
    EXPECT_EQ(j["parameters"][k].at("name"), params[k].name);
    EXPECT_EQ(j["parameters"][k].at("value").get<double>(), params[k].default_value);
  }
  EXPECT_EQ(j.at("singular_set").get<std::vector<std::string>>(), model_->singular_set());
  const auto body = j.at("net_displacement_body").get<std::vector<double>>();
  const auto world = j.at("net_displacement_world").get<std::vector<double>>();
  const auto com = j.at("com_displacement").get<std::vector<double>>();
  ASSERT_EQ(body.size(), 3u);
  ASSERT_EQ(world.size(), 3u);
  ASSERT_EQ(com.size(), 2u);
  for (int c = 0; c < 3; ++c) {
    EXPECT_EQ(body[static_cast<std::size_t>(c)], sim.net_displacement_body[c]);
    EXPECT_EQ(world[static_cast<std::size_t>(c)], sim.net_displacement_world[c]);
  }
  for (int c = 0; c < 2; ++c) EXPECT_EQ(com[static_cast<std::size_t>(c)], sim.com_displacement[c]);
  EXPECT_EQ(j.at("path_length").get<double>(), sim.path_length);
  EXPECT_EQ(j.at("min_abs_determinant").get<double>(), sim.min_abs_determinant);
  EXPECT_EQ(j.at("removable_crossings").get<int>(), sim.removable_crossings);
  EXPECT_EQ(j.at("periods").get<int>(), 1);
  EXPECT_EQ(j.at("steps").get<int>(), kSteps);
  EXPECT_FALSE(j.contains("singular"));
  const auto stokes = runtime::StokesPrediction(model_->Kinematic(DefaultParams(*model_)), *gait_);
  ASSERT_EQ(j.contains("stokes_prediction_body"), stokes.has_value());
  if (stokes) {
    const auto predicted = j["stokes_prediction_body"].get<std::vector<double>>();
    ASSERT_EQ(predicted.size(), 3u);
    for (int c = 0; c < 3; ++c) EXPECT_EQ(predicted[static_cast<std::size_t>(c)], (*stokes)[c]);
  }
}

TEST(ReportSingular, StopAtTheSingularSetIsReportedAndThePlotsStillMade) {
  auto model = OpenBuiltin(kModel);
  // Crosses alpha2 = -pi (a pole, not removable) at t ~ 2.364.
  const auto gait =
      runtime::ExpressionGait::Parse("alpha1 = 1.2 + 0.5*sin(t); alpha2 = -2.5 + 0.9*cos(t)", model->shape_names());
  const SmallReport rep(*model, &gait, "singular", 15);
  runtime::SimulationOptions opt;
  opt.record = true;
  const runtime::SimulationResult sim = runtime::SimulateKinematic(model->Kinematic(DefaultParams(*model)), gait, opt);
  ASSERT_TRUE(sim.singular.has_value());
  ASSERT_TRUE(rep.summary.contains("singular"));
  EXPECT_EQ(rep.summary["singular"].at("t").get<double>(), sim.singular->t);
  EXPECT_EQ(rep.summary["singular"].at("r").get<std::vector<double>>(), sim.singular->r);
  EXPECT_EQ(rep.summary["singular"].at("message").get<std::string>(), sim.singular->message);
  for (const char* plot : {"connection_x", "height_theta", "connection_x_zoom", "trajectory", "gait"}) {
    EXPECT_TRUE(rep.Has(std::string(plot) + ".png")) << plot;
    EXPECT_TRUE(rep.Has(std::string(plot) + ".svg")) << plot;
  }
  const Rows traj = ReadDat(rep.dir / "trajectory.dat");
  ASSERT_FALSE(traj.empty());
  EXPECT_LE(traj.back()[0], sim.singular->t);
  EXPECT_EQ(traj.size(), sim.trajectory.size());
  for (const auto& r : ReadDat(rep.dir / "snake.dat")) EXPECT_LE(r[2], sim.singular->t);
}

TEST(ReportNoGait, OnlyTheShapePlanePlots) {
  auto model = OpenBuiltin(kModel);
  const SmallReport rep(*model, nullptr, "nogait", 11);
  EXPECT_TRUE(rep.Has("connection_x.png"));
  EXPECT_TRUE(rep.Has("height_y.svg"));
  EXPECT_TRUE(rep.Has("index.html"));
  EXPECT_FALSE(rep.Has("trajectory.png"));
  EXPECT_FALSE(rep.Has("gait.png"));
  EXPECT_FALSE(rep.Has("connection_x_zoom.png"));
  EXPECT_FALSE(rep.summary.contains("net_displacement_body"));
  // 11 x 11 grid: the node spacing is 2 pi / 10.
  const Rows rows = ReadDat(rep.dir / "connection_x.dat");
  ASSERT_FALSE(rows.empty());
  for (const auto& r : rows) {
    const double k = (r[0] + kPi) / (2 * kPi / 10);
    EXPECT_NEAR(k, std::round(k), 1e-9);
  }
}

TEST(ReportSlice, MoreThanTwoShapeVariablesUseTheGaitsMeanShape) {
  auto model = OpenBuiltin("five_link_snake");
  ASSERT_NE(model, nullptr);
  const auto gait = runtime::ExpressionGait::Parse(
      "q1 = 0.5*sin(t); q2 = 0.5*sin(t - 1); q3 = 0.2 + 0.3*sin(t - 2); "
      "q4 = -0.1 + 0.3*sin(t - 3)",
      model->shape_names());
  const SmallReport rep(*model, &gait, "slice", 9);
  const std::vector<double> held = rep.summary.at("slice").at("held").get<std::vector<double>>();
  ASSERT_EQ(held.size(), 4u);
  EXPECT_NEAR(held[2], 0.2, 1e-12);
  EXPECT_NEAR(held[3], -0.1, 1e-12);
  const Rows rows = ReadDat(rep.dir / "connection_theta.dat");
  ASSERT_GE(rows.size(), 20u);
  for (const auto& r : rows) {
    const runtime::EvalResult a = Eval(*model, "local-connection", {r[0], r[1], held[2], held[3]});
    ASSERT_EQ(a.status, runtime::Status::kOk);
    EXPECT_LT(AngleBetween(a.values[8], a.values[9], r[8], r[9]), 1e-9);
  }
  EXPECT_NE(ReadFile(rep.dir / "index.html").find("gait's mean shape"), std::string::npos);
}

/// A built-in model whose LaTeX document does not compile.
class BrokenLatex : public ModelHandle {
 public:
  explicit BrokenLatex(std::unique_ptr<ModelHandle> m) : m_(std::move(m)) {}
  std::string name() const override { return m_->name(); }
  std::vector<std::string> shape_names() const override { return m_->shape_names(); }
  std::vector<ParamDesc> params() const override { return m_->params(); }
  std::vector<QuantityDesc> quantities() const override { return m_->quantities(); }
  std::vector<std::string> singular_set() const override { return m_->singular_set(); }
  std::optional<std::string> CheckParams(const std::vector<double>& p) const override { return m_->CheckParams(p); }
  runtime::EvalResult Evaluate(const std::string& q, const runtime::EvalInputs& in) override {
    return m_->Evaluate(q, in);
  }
  std::string Latex() override { return "\\documentclass{article}\n\\begin{document}\n$M_{1}_{2}$\n\\end{document}\n"; }
  runtime::KinematicModel Kinematic(const std::vector<double>& p) override { return m_->Kinematic(p); }
  runtime::DynamicModel Dynamic(const std::vector<double>& p) override { return m_->Dynamic(p); }

 private:
  std::unique_ptr<ModelHandle> m_;
};

TEST(ReportLatex, PdflatexErrorsAreReportedWithTheirFirstLines) {
  if (!OnPath("pdflatex")) GTEST_SKIP() << "pdflatex is not installed";
  BrokenLatex model(OpenBuiltin(kModel));
  const fs::path dir = fs::temp_directory_path() / ("locogen_report_test_latex_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  ReportOptions o;
  o.out_dir = dir.string();
  o.grid = 5;
  try {
    WriteReport(model, o);
    ADD_FAILURE() << "WriteReport did not throw";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("pdflatex failed on"), std::string::npos) << what;
    EXPECT_NE(what.find("! Double subscript"), std::string::npos) << what;
  }
  fs::remove_all(dir);
}

/// PATH set to one directory for the lifetime of the object (the old value restored after).
class ScopedPath {
 public:
  explicit ScopedPath(const fs::path& dir) {
    if (const char* old = std::getenv("PATH")) old_ = old;
    ::setenv("PATH", dir.c_str(), 1);
  }
  ~ScopedPath() {
    if (old_) {
      ::setenv("PATH", old_->c_str(), 1);
    } else {
      ::unsetenv("PATH");
    }
  }

 private:
  std::optional<std::string> old_;
};

/// A fresh directory for the fake tools and the report of one test.
fs::path FreshDir(const std::string& name) {
  const fs::path dir = TestDir(name);
  fs::create_directories(dir / "bin");
  return dir;
}

TEST(ReportTools, WithoutPdflatexThePdfIsSkipped) {
  const std::optional<fs::path> gnuplot = Which("gnuplot");
  ASSERT_TRUE(gnuplot) << "gnuplot is not installed";
  const fs::path dir = FreshDir("no_pdflatex");
  fs::create_symlink(*gnuplot, dir / "bin" / "gnuplot");
  std::unique_ptr<ModelHandle> model = OpenBuiltin(kModel);
  ReportOptions o;
  o.out_dir = (dir / "out").string();
  o.grid = 5;
  std::vector<std::string> files;
  {
    const ScopedPath path(dir / "bin");
    files = WriteReport(*model, o);
  }
  EXPECT_EQ(std::find(files.begin(), files.end(), std::string(kModel) + ".pdf"), files.end());
  EXPECT_NE(std::find(files.begin(), files.end(), std::string(kModel) + ".tex"), files.end());
  EXPECT_NE(ReadFile(dir / "out" / "index.html").find("pdflatex was not found on PATH"), std::string::npos);
  // Nothing is left behind but the files listed and the manifest, which lists exactly them.
  for (const auto& entry : fs::directory_iterator(dir / "out")) {
    const std::string name = entry.path().filename().string();
    if (name == report::kManifest) continue;
    EXPECT_NE(std::find(files.begin(), files.end(), name), files.end()) << name;
  }
  EXPECT_EQ(ManifestOf(dir / "out"), std::set<std::string>(files.begin(), files.end()));
  fs::remove_all(dir);
}

TEST(ReportTools, GnuplotErrorsAreReportedWithTheExitCodeAndTheirFirstLines) {
  const fs::path dir = FreshDir("gnuplot_fails");
  {
    std::ofstream script(dir / "bin" / "gnuplot");
    script << "#!/bin/sh\necho \"fake gnuplot: cannot draw $1\"\nexit 3\n";
  }
  fs::permissions(dir / "bin" / "gnuplot", fs::perms::owner_all);
  std::unique_ptr<ModelHandle> model = OpenBuiltin(kModel);
  ReportOptions o;
  o.out_dir = (dir / "out").string();
  o.grid = 5;
  try {
    const ScopedPath path(dir / "bin");
    WriteReport(*model, o);
    ADD_FAILURE() << "WriteReport did not throw";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("gnuplot failed on " + (dir / "out" / "connection_x.gp").string() +
                        " (exit code 3):\nfake gnuplot: cannot draw connection_x.gp"),
              std::string::npos)
        << what;
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace locogen::cli
