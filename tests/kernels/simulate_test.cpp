// The kinematic simulator (RKMK4 on SE(2)) against an independent integration (the reference's
// world-frame reconstruction equation, classical RK4 on (x, y, theta) at a much finer step), its
// convergence order, the Stokes prediction for small gaits, and singular crossings.
#include <cmath>
#include <memory>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "locogen/models/builtin.h"
#include "locogen/runtime/gait.h"
#include "locogen/runtime/simulate.h"
#include "kernel_eval.h"
#include "model_chains.h"

namespace locogen {
namespace {

using runtime::ExpressionGait;

const runtime::ModelInfo& Model(const char* name) {
  const runtime::ModelInfo* m = runtime::FindModel(models::BuiltinModels(), name);
  EXPECT_NE(m, nullptr);
  return *m;
}

runtime::SimulationResult Simulate(const runtime::ModelInfo& m, const runtime::Gait& gait, int steps,
                                   int periods = 1) {
  runtime::SimulationOptions o;
  o.steps_per_period = steps;
  o.periods = periods;
  return runtime::SimulateKinematic(runtime::FromRegistry(m, testing::DefaultParams(m)), gait, o);
}

// Independent: (x, y, theta)' = W(q) rdot(t) from the reference, classical RK4 in coordinates.
Eigen::Vector3d ReferenceDisplacement(const runtime::ModelInfo& m, const runtime::Gait& gait, int steps) {
  const reference::Chain chain = testing::ChainOf(m.name, testing::ParamsOf(m, testing::DefaultParams(m)));
  const int s = m.shape_dim;
  auto f = [&](double t, const Eigen::Vector3d& g) {
    Eigen::VectorXd r(s), rdot(s);
    gait.Evaluate(t, r.data(), rdot.data(), nullptr);
    Eigen::VectorXd q(3 + s);
    q << g, r;
    return Eigen::Vector3d(reference::WorldVelocityMatrix(chain, q) * rdot);
  };
  Eigen::Vector3d g = Eigen::Vector3d::Zero();
  const double h = runtime::kGaitPeriod / steps;
  for (int k = 0; k < steps; ++k) {
    const double t = k * h;
    const Eigen::Vector3d k1 = f(t, g), k2 = f(t + h / 2, g + h / 2 * k1), k3 = f(t + h / 2, g + h / 2 * k2),
                          k4 = f(t + h, g + h * k3);
    g += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  return g;
}

TEST(SimulateTest, CircleGaitsMatchIndependentIntegration) {
  const std::pair<const char*, std::vector<const char*>> cases[] = {
      {"three_link_snake",
       {"alpha1 = 0.7 + 0.3*cos(t); alpha2 = -0.6 + 0.3*sin(t)",
        "alpha1 = -0.4 + 0.25*cos(t); alpha2 = 0.9 + 0.25*sin(t)",
        "alpha1 = 0.5 + 0.2*sin(t); alpha2 = -0.5 + 0.2*sin(2*t)"}},
      {"offset_wheel_snake",  // (its singular set differs: a2 has the opposite sign convention)
       {"a1 = 0.5 + 0.25*cos(t); a2 = 0.5 + 0.25*sin(t)", "a1 = -0.8 + 0.25*cos(t); a2 = -0.2 + 0.25*sin(t)",
        "a1 = 1.0 + 0.3*cos(t); a2 = 0.3 + 0.2*sin(2*t)"}},
  };
  for (const auto& [name, gaits] : cases) {
    const runtime::ModelInfo& m = Model(name);
    for (const char* text : gaits) {
      const ExpressionGait gait = ExpressionGait::Parse(text, {m.shape_names.begin(), m.shape_names.end()});
      const runtime::SimulationResult r = Simulate(m, gait, 2000);
      ASSERT_FALSE(r.singular) << r.singular->message;
      const Eigen::Vector3d ref = ReferenceDisplacement(m, gait, 40000);
      EXPECT_LT((r.net_displacement_world - ref).norm(), 1e-8 * ref.norm()) << name << " " << text;
    }
  }
}

TEST(SimulateTest, IntegratesThroughRemovableCrossingsOfTheSingularSet) {
  // A circle about the straight shape crosses alpha1 = alpha2 twice, in the removable direction.
  const runtime::ModelInfo& m = Model("three_link_snake");
  const ExpressionGait gait = ExpressionGait::Parse("alpha1 = 0.5*sin(t); alpha2 = 0.5*cos(t)", {"alpha1", "alpha2"});
  const runtime::SimulationResult r = Simulate(m, gait, 2000);
  ASSERT_FALSE(r.singular) << r.singular->message;
  EXPECT_EQ(r.removable_crossings, 2);
  EXPECT_TRUE(r.net_displacement_world.allFinite());
  // Same answer at another resolution (the regularisation does not depend on the grid).
  const runtime::SimulationResult fine = Simulate(m, gait, 8000);
  EXPECT_LT((r.net_displacement_world - fine.net_displacement_world).norm(), 1e-9);
}

TEST(SimulateTest, NonRemovableCrossingStopsWithTimeAndShape) {
  const runtime::ModelInfo& m = Model("three_link_snake");
  // alpha2 sweeps through pi with nonzero speed: the body velocity has a pole there.
  const ExpressionGait gait = ExpressionGait::Parse("alpha1 = 0.3; alpha2 = 3.141592653589793 + 0.4*sin(t)",
                                                    {"alpha1", "alpha2"});
  const runtime::SimulationResult r = Simulate(m, gait, 1000);
  ASSERT_TRUE(r.singular);
  EXPECT_FALSE(r.singular->removable);
  EXPECT_NEAR(r.singular->t, 0.0, 1e-12);  // alpha2(0) = pi
  EXPECT_NE(r.singular->message.find("not in the removable direction"), std::string::npos);
  EXPECT_TRUE(r.net_displacement_world.allFinite());
  const ExpressionGait later = ExpressionGait::Parse("alpha1 = 0.3; alpha2 = 2.9 + 0.4*sin(t)", {"alpha1", "alpha2"});
  const runtime::SimulationResult r2 = Simulate(m, later, 1000);
  ASSERT_TRUE(r2.singular);
  // alpha2 = 2.9 + 0.4 sin t reaches pi at t = asin((pi - 2.9)/0.4)
  EXPECT_NEAR(r2.singular->t, std::asin((M_PI - 2.9) / 0.4), 1e-9);
  ASSERT_EQ(r2.singular->r.size(), 2u);
  EXPECT_NEAR(r2.singular->r[1], M_PI, 1e-9);
}

TEST(SimulateTest, RkmkConvergesWithOrderFour) {
  const runtime::ModelInfo& m = Model("three_link_snake");
  const ExpressionGait gait = ExpressionGait::Parse("alpha1 = 0.6 + 0.5*cos(t); alpha2 = -0.7 + 0.4*sin(t)",
                                                    {"alpha1", "alpha2"});
  const Eigen::Vector3d exact = Simulate(m, gait, 20000).net_displacement_world;
  double previous = 0;
  for (int n : {50, 100, 200, 400}) {
    const double err = (Simulate(m, gait, n).net_displacement_world - exact).norm();
    if (previous > 0) {
      const double order = std::log2(previous / err);
      EXPECT_GT(order, 3.7) << "n = " << n;
      EXPECT_LT(order, 4.5) << "n = " << n;
      RecordProperty("order_n" + std::to_string(n), testing::Sci(order));
    }
    previous = err;
  }
}

TEST(SimulateTest, StokesPredictionAgreesToFirstOrderForSmallGaits) {
  const runtime::ModelInfo& m = Model("three_link_snake");
  const runtime::KinematicModel km = runtime::FromRegistry(m, testing::DefaultParams(m));
  double previous_ratio = 0;
  for (double a : {0.08, 0.04, 0.02}) {
    const std::string text = "alpha1 = 0.8 + " + std::to_string(a) + "*cos(t); alpha2 = -0.5 + " +
                             std::to_string(a) + "*sin(t)";
    const ExpressionGait gait = ExpressionGait::Parse(text, {"alpha1", "alpha2"});
    const Eigen::Vector3d sim = Simulate(m, gait, 2000).net_displacement_body;
    const auto stokes = runtime::StokesPrediction(km, gait);
    ASSERT_TRUE(stokes);
    // displacement ~ a^2; the first-order prediction is off by O(a^3)
    const double ratio = (sim - *stokes).norm() / sim.norm();
    EXPECT_LT(ratio, 0.2 * a / 0.08);
    if (previous_ratio > 0) {
      EXPECT_NEAR(previous_ratio / ratio, 2.0, 0.3);
    }
    EXPECT_NEAR(sim(2), (*stokes)(2), 1e-12);  // rotation: exactly Stokes (SO(2) is abelian)
    previous_ratio = ratio;
  }
}

TEST(SimulateTest, TrajectoryCsvHasOneRowPerStep) {
  const runtime::ModelInfo& m = Model("three_link_snake");
  const ExpressionGait gait = ExpressionGait::Parse("alpha1 = 0.6 + 0.1*cos(t); alpha2 = -0.6 + 0.1*sin(t)",
                                                    {"alpha1", "alpha2"});
  runtime::SimulationOptions o;
  o.steps_per_period = 10;
  o.periods = 2;
  o.record = true;
  const runtime::SimulationResult r = runtime::SimulateKinematic(runtime::FromRegistry(m, testing::DefaultParams(m)), gait, o);
  const std::string csv = runtime::TrajectoryCsv(r, {"alpha1", "alpha2"});
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "t,x,y,theta,alpha1,alpha2,xi_x,xi_y,xi_theta");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 21);
  EXPECT_NEAR(r.trajectory.back().t, 4 * M_PI, 1e-12);
}

}  // namespace
}  // namespace locogen

namespace locogen {
namespace {

runtime::DynamicResult SimulateTorque(const runtime::ModelInfo& m, double tau1, double tau2,
                                      std::vector<double> r0, std::vector<double> v0, double duration, int steps) {
  runtime::DynamicOptions o;
  o.duration = duration;
  o.steps = steps;
  o.initial_shape = std::move(r0);
  o.initial_shape_velocity = std::move(v0);
  const auto law = [tau1, tau2](double, const double*, const double*, double* tau) {
    tau[0] = tau1;
    tau[1] = tau2;
  };
  return runtime::SimulateDynamic(runtime::DynamicFromRegistry(m, testing::DefaultParams(m)), law, o);
}

TEST(DynamicSimulateTest, EnergyIsConservedWithoutTorque) {
  for (const char* name : {"three_link_snake", "three_link_snake_paper"}) {
    const runtime::ModelInfo& m = Model(name);
    // initial states whose free motion stays away from the singular set
    for (const auto& [r0, v0] : {std::pair{std::vector<double>{1.0, -1.0}, std::vector<double>{0.1, -0.1}},
                                 std::pair{std::vector<double>{1.2, -1.2}, std::vector<double>{0.05, -0.05}}}) {
      const runtime::DynamicResult r = SimulateTorque(m, 0, 0, r0, v0, 100, 100000);
      ASSERT_FALSE(r.singular) << name << ": " << r.singular->message;
      EXPECT_GT(r.energy_initial, 0);
      EXPECT_LT(std::abs(r.energy_final - r.energy_initial), 1e-10 * r.energy_initial) << name;
      EXPECT_EQ(r.work, 0.0);
      RecordProperty(std::string(name) + "_drift", testing::Sci((r.energy_final - r.energy_initial) / r.energy_initial));
    }
  }
}

TEST(DynamicSimulateTest, EnergyChangeEqualsWorkWithConstantTorque) {
  const runtime::ModelInfo& m = Model("three_link_snake");
  const runtime::DynamicResult r = SimulateTorque(m, 2e-4, -1e-4, {1.0, -1.0}, {0.1, -0.1}, 20, 20000);
  ASSERT_FALSE(r.singular) << r.singular->message;
  EXPECT_GT(std::abs(r.work), 1e-5);
  EXPECT_NEAR(r.energy_final - r.energy_initial, r.work, 1e-10 * std::abs(r.work));
}

// The torque-driven run against the reference's full-coordinate multiplier dynamics, integrated
// independently (RK4 on (r, rdot) with the reference's forward dynamics).
TEST(DynamicSimulateTest, ShapeMotionMatchesReferenceDynamics) {
  const runtime::ModelInfo& m = Model("three_link_snake");
  const reference::Chain chain = testing::ChainOf(m.name, testing::ParamsOf(m, testing::DefaultParams(m)));
  const Eigen::Vector2d tau(3e-4, -2e-4);
  Eigen::Vector4d z(0.9, -0.8, 0.2, -0.1);
  const double T = 2.0;
  const int n = 4000;
  const double h = T / n;
  auto f = [&](const Eigen::Vector4d& x) {
    const Eigen::VectorXd qdd = reference::ForwardDynamics(chain, x.head<2>(), x.tail<2>(), tau);
    Eigen::Vector4d d;
    d << x.tail<2>(), qdd.tail<2>();
    return d;
  };
  for (int k = 0; k < n; ++k) {
    const Eigen::Vector4d k1 = f(z), k2 = f(z + h / 2 * k1), k3 = f(z + h / 2 * k2), k4 = f(z + h * k3);
    z += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  const runtime::DynamicResult r = SimulateTorque(m, tau(0), tau(1), {0.9, -0.8}, {0.2, -0.1}, T, n);
  ASSERT_FALSE(r.singular);
  for (int j = 0; j < 2; ++j) {
    EXPECT_NEAR(r.final_shape[static_cast<std::size_t>(j)], z(j), 1e-10);
    EXPECT_NEAR(r.final_shape_velocity[static_cast<std::size_t>(j)], z(2 + j), 1e-10);
  }
}

}  // namespace
}  // namespace locogen
