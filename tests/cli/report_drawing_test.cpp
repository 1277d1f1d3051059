// The robot drawing (cli/src/report/robot_drawing.h) that `locogen draw` and the report's
// trajectory plot share: every wheel at its contact point with its rolling direction, as the spec
// puts it, checked against closed forms of the geometry (not against link-poses); no wheel on a
// link without one; rotors; and the report's wheels.dat of a spec with wheels at the link ends.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <memory>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "locogen/runtime/gait.h"
#include "model_handle.h"
#include "report/contour.h"
#include "report/plane_sampling.h"
#include "report/robot_drawing.h"
#include "report_test_support.h"

namespace locogen::cli {
namespace {

using namespace test_support;  // NOLINT(google-build-using-namespace): the tests' helpers

constexpr const char* kRearWheelSpec = LOCOGEN_SOURCE_DIR "/tests/cli/specs/rear_wheel_snake.yaml";
constexpr double kL = 0.16;  // the link length of rear_wheel_snake (its default)

/// The picture of `model` (its spec: `spec_path`, or the built-in one) at shape `r` and pose `g`.
report::RobotPicture Draw(ModelHandle& model, const std::string& spec_path, const std::vector<double>& r,
                          const Eigen::Vector3d& g = Eigen::Vector3d::Zero()) {
  const std::vector<double> params = DefaultParams(model);
  const report::RobotGeometry geo = report::GeometryOf(report::ModelSpecOf(model.name(), spec_path), params);
  report::Sampler sampler(model, params, r);
  const auto p = report::Picture(sampler, geo, r, g);
  EXPECT_TRUE(p.has_value());
  return p.value_or(report::RobotPicture{});
}

/// The heading difference a - b, wrapped to (-pi, pi].
double AngleDiff(double a, double b) { return std::remainder(a - b, 2 * std::numbers::pi); }

TEST(ReportDrawingTest, WheelsAtTheRearEndsWhereTheSpecPutsThem) {
  const auto model = OpenSpec(kRearWheelSpec);
  const double a1 = 0.3, a2 = -0.5;
  const report::RobotPicture p = Draw(*model, kRearWheelSpec, {a1, a2});
  ASSERT_EQ(p.links.size(), 3u);
  ASSERT_EQ(p.joints.size(), 2u);
  ASSERT_EQ(p.wheels.size(), 3u);
  // Body frame on the middle link: front link heading alpha1, back link heading -alpha2 (README
  // conventions); each wheel at the rear end of its link, rolling along it.
  const double want[3][3] = {{kL / 2, 0, a1}, {-kL / 2, 0, 0}, {-kL / 2 - kL * std::cos(a2), kL * std::sin(a2), -a2}};
  for (int k = 0; k < 3; ++k) {
    const auto& w = p.wheels[static_cast<std::size_t>(k)];
    EXPECT_NEAR(w[0], want[k][0], 1e-15) << "wheel " << k;
    EXPECT_NEAR(w[1], want[k][1], 1e-15) << "wheel " << k;
    EXPECT_NEAR(AngleDiff(w[2], want[k][2]), 0, 1e-15) << "wheel " << k;
    // ... which is where the link's rear end is drawn.
    EXPECT_NEAR(w[0], p.links[static_cast<std::size_t>(k)][0], 1e-15);
    EXPECT_NEAR(w[1], p.links[static_cast<std::size_t>(k)][1], 1e-15);
  }
  // The joints: the rear ends of the front and middle links.
  EXPECT_NEAR(p.joints[0][0], kL / 2, 1e-15);
  EXPECT_NEAR(p.joints[1][0], -kL / 2, 1e-15);
  EXPECT_TRUE(p.com.has_value());
}

TEST(ReportDrawingTest, NoWheelOnALinkWithoutOne) {
  const auto model = OpenBuiltin("five_link_snake");
  const std::vector<double> r = {0.3, 1.0, -0.2, 0.4};
  const report::RobotPicture p = Draw(*model, "", r);
  ASSERT_EQ(p.links.size(), 5u);
  ASSERT_EQ(p.wheels.size(), 3u);  // head, body and tail; neck and hip have none
  const std::size_t wheeled[3] = {0, 2, 4};
  for (int k = 0; k < 3; ++k) {
    const auto& l = p.links[wheeled[k]];
    const auto& w = p.wheels[static_cast<std::size_t>(k)];
    EXPECT_NEAR(w[0], 0.5 * (l[0] + l[2]), 1e-15) << "wheel " << k << " is not at its link's centre";
    EXPECT_NEAR(w[1], 0.5 * (l[1] + l[3]), 1e-15) << "wheel " << k;
    EXPECT_NEAR(AngleDiff(w[2], std::atan2(l[3] - l[1], l[2] - l[0])), 0, 1e-14) << "wheel " << k;
  }
  // The body link (frame origin, heading 0) and the head (heading q1 + q2).
  EXPECT_NEAR(p.wheels[1][0], 0, 1e-15);
  EXPECT_NEAR(p.wheels[1][2], 0, 1e-15);
  EXPECT_NEAR(AngleDiff(p.wheels[0][2], r[0] + r[1]), 0, 1e-14);
}

TEST(ReportDrawingTest, SteeredWheelsAndTheRotorTurnWithTheirShapeVariables) {
  const auto model = OpenBuiltin("snakeboard");
  const double phi = 0.3, psi = 1.0, l = 0.4;
  const report::RobotPicture p = Draw(*model, "", {phi, psi});
  ASSERT_EQ(p.wheels.size(), 2u);
  ASSERT_EQ(p.rotors.size(), 1u);
  EXPECT_NEAR(p.wheels[0][0], l, 1e-15);
  EXPECT_NEAR(AngleDiff(p.wheels[0][2], phi), 0, 1e-15);
  EXPECT_NEAR(p.wheels[1][0], -l, 1e-15);
  EXPECT_NEAR(AngleDiff(p.wheels[1][2], -phi), 0, 1e-15);
  EXPECT_NEAR(p.rotors[0][0], 0, 1e-15);
  EXPECT_NEAR(AngleDiff(p.rotors[0][2], psi), 0, 1e-15);
  EXPECT_TRUE(p.joints.empty());
}

TEST(ReportDrawingTest, APoseMovesTheWholePictureRigidly) {
  const auto model = OpenSpec(kRearWheelSpec);
  const std::vector<double> r = {0.7, 0.2};
  const Eigen::Vector3d g(0.3, -1.2, 0.9);
  const report::RobotPicture at0 = Draw(*model, kRearWheelSpec, r);
  const report::RobotPicture atg = Draw(*model, kRearWheelSpec, r, g);
  const double c = std::cos(g[2]), s = std::sin(g[2]);
  ASSERT_EQ(at0.wheels.size(), atg.wheels.size());
  for (std::size_t k = 0; k < at0.wheels.size(); ++k) {
    const auto& a = at0.wheels[k];
    const auto& b = atg.wheels[k];
    EXPECT_NEAR(b[0], g[0] + c * a[0] - s * a[1], 1e-15);
    EXPECT_NEAR(b[1], g[1] + s * a[0] + c * a[1], 1e-15);
    EXPECT_NEAR(AngleDiff(b[2], a[2] + g[2]), 0, 1e-15);
  }
  EXPECT_NEAR(atg.body[0], g[0], 0);
  EXPECT_NEAR(atg.body[2], g[2], 0);
}

// The report of a spec draws the snapshots of the run with the same wheels: in wheels.dat, every
// instant of snake.dat and snake_final.dat has one row per wheel, at the rear end of its link.
TEST(ReportDrawingTest, TrajectoryPlotDrawsTheSpecsWheels) {
  const auto model = OpenSpec(kRearWheelSpec);
  const auto gait =
      runtime::ExpressionGait::Parse("alpha1 = 0.8*sin(t); alpha2 = 0.8*sin(t - 1.5)", model->shape_names());
  const SmallReport rep(*model, &gait, "drawing", 5, kRearWheelSpec);
  std::map<double, Rows> links;  // t -> rows "x y t", two per link (rear, front)
  for (const char* file : {"snake.dat", "snake_final.dat"}) {
    for (const auto& row : ReadDat(rep.dir / file)) links[row.at(2)].push_back(row);
  }
  std::map<double, Rows> wheels;
  for (const auto& row : ReadDat(rep.dir / "wheels.dat")) wheels[row.at(2)].push_back(row);
  ASSERT_GE(links.size(), 8u);
  ASSERT_EQ(wheels.size(), links.size());
  for (const auto& [t, rows] : links) {
    ASSERT_EQ(rows.size(), 6u) << "t = " << t;
    const Rows& w = wheels[t];
    ASSERT_EQ(w.size(), 3u) << "t = " << t;
    for (std::size_t k = 0; k < 3; ++k) {
      EXPECT_NEAR(w[k][0], rows[2 * k][0], 1e-12) << "t = " << t << ", wheel " << k;
      EXPECT_NEAR(w[k][1], rows[2 * k][1], 1e-12) << "t = " << t << ", wheel " << k;
      // The mark lies along the link (rear to front).
      const double lx = rows[2 * k + 1][0] - rows[2 * k][0], ly = rows[2 * k + 1][1] - rows[2 * k][1];
      EXPECT_NEAR(w[k][3] * ly - w[k][4] * lx, 0, 1e-12) << "t = " << t << ", wheel " << k;
    }
  }
  EXPECT_EQ(ReadFile(rep.dir / "trajectory.gp").find("link centres"), std::string::npos);
}

}  // namespace
}  // namespace locogen::cli

namespace locogen::cli::report {
namespace {

// The singular set drawn where the determinant does not change sign (issue 23: a two-wheel
// system's |E|^2 touches zero at a rank drop, and no zero contour finds it): the zero of
// (x - 0.3)^2 + 2 (y + 0.2)^2 is found to 1e-6, a sign change (x y) and a function without zero
// give no cross, and ZeroContour finds the sign change.
TEST(ReportContourTest, ZerosWithoutASignChange) {
  std::vector<double> xs, ys;
  for (int i = 0; i < 21; ++i) xs.push_back(-1.03 + 0.1 * i);
  for (int j = 0; j < 17; ++j) ys.push_back(-0.81 + 0.1 * j);
  const auto sample = [&](const PlaneFunction& f) {
    std::vector<double> v;
    for (double y : ys) {
      for (double x : xs) v.push_back(*f(x, y));
    }
    return v;
  };
  const PlaneFunction bowl = [](double x, double y) -> std::optional<double> {
    return (x - 0.3) * (x - 0.3) + 2 * (y + 0.2) * (y + 0.2);
  };
  const auto zeros = TouchingZeros(xs, ys, sample(bowl), bowl);
  ASSERT_EQ(zeros.size(), 1u);
  EXPECT_NEAR(zeros[0][0], 0.3, 1e-6);
  EXPECT_NEAR(zeros[0][1], -0.2, 1e-6);
  EXPECT_TRUE(ZeroContour(xs, ys, sample(bowl), bowl).empty());

  const PlaneFunction saddle = [](double x, double y) -> std::optional<double> { return x * y; };
  EXPECT_TRUE(TouchingZeros(xs, ys, sample(saddle), saddle).empty());
  EXPECT_FALSE(ZeroContour(xs, ys, sample(saddle), saddle).empty());

  const PlaneFunction lifted = [](double x, double y) -> std::optional<double> { return 1 + x * x + y * y; };
  EXPECT_TRUE(TouchingZeros(xs, ys, sample(lifted), lifted).empty());
}

}  // namespace
}  // namespace locogen::cli::report
