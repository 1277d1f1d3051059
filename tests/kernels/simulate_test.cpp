// The kinematic simulator (RKMK4 on SE(2)) against an independent integration (the reference's
// world-frame reconstruction equation, classical RK4 on (x, y, theta) at a much finer step), its
// convergence order, the Stokes prediction for small gaits, and singular crossings.
#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "kernel_eval.h"
#include "locogen/models/builtin.h"
#include "locogen/runtime/gait.h"
#include "locogen/runtime/simulate.h"
#include "model_chains.h"

namespace locogen {
namespace {

using runtime::ExpressionGait;

const runtime::ModelInfo& Model(const char* name) {
  const runtime::ModelInfo* m = runtime::FindModel(models::BuiltinModels(), name);
  EXPECT_NE(m, nullptr);
  return *m;
}

runtime::SimulationResult Simulate(const runtime::ModelInfo& m, const runtime::Gait& gait, int steps, int periods = 1) {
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

// The error of run(n) against run(exact_steps) falls with order 4 from n = first to 8 first.
// A gait run's net world displacement and final momentum at n steps per period from p(0) =
// `momentum` (a system with one momentum component; not singular).
Eigen::VectorXd NetMotion(const runtime::KinematicModel& km, const runtime::Gait& gait, int n, double momentum = 0) {
  runtime::SimulationOptions o;
  o.steps_per_period = n;
  o.initial_momentum = {momentum};
  const runtime::SimulationResult r = runtime::SimulateKinematic(km, gait, o);
  EXPECT_FALSE(r.singular) << r.singular->message;
  Eigen::VectorXd v(4);
  v << r.net_displacement_world, r.momentum_final[0];
  return v;
}

void ExpectOrderFour(const std::function<Eigen::VectorXd(int)>& run, int exact_steps, int first = 50) {
  const Eigen::VectorXd exact = run(exact_steps);
  double previous = 0;
  for (int n : {first, 2 * first, 4 * first, 8 * first}) {
    const double err = (run(n) - exact).norm();
    if (previous > 0) {
      const double order = std::log2(previous / err);
      EXPECT_GT(order, 3.7) << "n = " << n;
      EXPECT_LT(order, 4.5) << "n = " << n;
      ::testing::Test::RecordProperty("order_n" + std::to_string(n), testing::Sci(order));
    }
    previous = err;
  }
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
  const ExpressionGait gait =
      ExpressionGait::Parse("alpha1 = 0.3; alpha2 = 3.141592653589793 + 0.4*sin(t)", {"alpha1", "alpha2"});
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
  const ExpressionGait gait =
      ExpressionGait::Parse("alpha1 = 0.6 + 0.5*cos(t); alpha2 = -0.7 + 0.4*sin(t)", {"alpha1", "alpha2"});
  ExpectOrderFour([&](int n) { return Eigen::VectorXd(Simulate(m, gait, n).net_displacement_world); }, 20000);
}

TEST(SimulateTest, StokesPredictionAgreesToFirstOrderForSmallGaits) {
  const runtime::ModelInfo& m = Model("three_link_snake");
  const runtime::KinematicModel km = runtime::FromRegistry(m, testing::DefaultParams(m));
  double previous_ratio = 0;
  for (double a : {0.08, 0.04, 0.02}) {
    const std::string text =
        "alpha1 = 0.8 + " + std::to_string(a) + "*cos(t); alpha2 = -0.5 + " + std::to_string(a) + "*sin(t)";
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
  const ExpressionGait gait =
      ExpressionGait::Parse("alpha1 = 0.6 + 0.1*cos(t); alpha2 = -0.6 + 0.1*sin(t)", {"alpha1", "alpha2"});
  runtime::SimulationOptions o;
  o.steps_per_period = 10;
  o.periods = 2;
  o.record = true;
  const runtime::SimulationResult r =
      runtime::SimulateKinematic(runtime::FromRegistry(m, testing::DefaultParams(m)), gait, o);
  const std::string csv = runtime::TrajectoryCsv(r, {"alpha1", "alpha2"});
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "t,x,y,theta,alpha1,alpha2,xi_x,xi_y,xi_theta");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 21);
  EXPECT_NEAR(r.trajectory.back().t, 4 * M_PI, 1e-12);
}

}  // namespace
}  // namespace locogen

namespace locogen {
namespace {

runtime::DynamicResult SimulateTorque(const runtime::ModelInfo& m, double tau1, double tau2, std::vector<double> r0,
                                      std::vector<double> v0, double duration, int steps) {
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
      RecordProperty(std::string(name) + "_drift",
                     testing::Sci((r.energy_final - r.energy_initial) / r.energy_initial));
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

// ---- systems with momentum ----------------------------------------------------------------------

namespace locogen {
namespace {

// The floating snake (models/floating_snake.yaml) as a reference chain: three links, no wheels.
reference::Chain FloatingChain(const runtime::ModelInfo& m) {
  const testing::ParamMap p = testing::ParamsOf(m, testing::DefaultParams(m));
  reference::Chain c;
  for (const char* k : {"1", "2", "3"}) {
    c.links.push_back(reference::Link{p.at("L"), p.at(std::string("m") + k), p.at(std::string("J") + k), 0, {}});
  }
  c.joint_signs = {1, 1};
  c.body_link = 1;
  return c;
}

// World-frame linear and angular momentum (about the world origin) of the links: the generalised
// momenta (M_full(q) qdot) conjugate to x, y (linear) and theta (angular about the body origin),
// the latter moved to the world origin.
Eigen::Vector3d SpatialMomentum(const reference::Chain& chain, const Eigen::Vector3d& g, const std::vector<double>& r,
                                const std::vector<double>& rdot, const Eigen::Vector3d& xi) {
  const int s = static_cast<int>(r.size());
  Eigen::VectorXd q(3 + s), qdot(3 + s);
  const double c = std::cos(g(2)), sn = std::sin(g(2));
  q << g, Eigen::Map<const Eigen::VectorXd>(r.data(), s);
  qdot << c * xi(0) - sn * xi(1), sn * xi(0) + c * xi(1), xi(2), Eigen::Map<const Eigen::VectorXd>(rdot.data(), s);
  const Eigen::VectorXd P = reference::FullMassMatrix(chain, q) * qdot;
  return Eigen::Vector3d(P(0), P(1), P(2) + g(0) * P(1) - g(1) * P(0));
}

runtime::DynamicOptions FreeOptions(std::vector<double> r0, std::vector<double> v0, std::vector<double> p0,
                                    double duration, int steps) {
  runtime::DynamicOptions o;
  o.duration = duration;
  o.steps = steps;
  o.initial_shape = std::move(r0);
  o.initial_shape_velocity = std::move(v0);
  o.initial_momentum = std::move(p0);
  return o;
}

TEST(MomentumSimulateTest, EnergyIsConservedWithoutTorque) {
  // Initial states (shape, shape velocity, momentum) whose free motion stays off the singular set.
  struct Case {
    const char* model;
    std::vector<double> r0, v0, p0;
  };
  const Case cases[] = {
      {"two_wheel_snake", {0.6, -0.5}, {0.2, -0.1}, {0.002}},
      {"roller_racer", {0.4}, {0.3}, {0.5}},
      {"snakeboard", {0.3, 0.0}, {0.004, 1.0}, {0.8}},
      {"floating_snake", {0.7, -0.4}, {0.3, 0.2}, {0.001, -0.002, 0.0005}},
  };
  for (const Case& c : cases) {
    const runtime::ModelInfo& m = Model(c.model);
    const runtime::DynamicModel dm = runtime::DynamicFromRegistry(m, testing::DefaultParams(m));
    ASSERT_EQ(dm.momentum_dim, static_cast<int>(c.p0.size())) << c.model;
    const runtime::DynamicResult r = runtime::SimulateDynamic(
        dm, [&](double, const double*, const double*, double* tau) { std::fill_n(tau, dm.shape_dim, 0.0); },
        FreeOptions(c.r0, c.v0, c.p0, 100, 1000));
    ASSERT_FALSE(r.singular) << c.model << ": " << r.singular->message;
    EXPECT_GT(r.energy_initial, 0);
    EXPECT_LT(std::abs(r.energy_final - r.energy_initial), 1e-10 * r.energy_initial) << c.model;
    EXPECT_GT(std::abs(r.momentum_final[0] - c.p0[0]), 1e-6 * std::abs(c.p0[0]) + 1e-12) << c.model << ": p moves";
    RecordProperty(std::string(c.model) + "_drift",
                   testing::Sci((r.energy_final - r.energy_initial) / r.energy_initial));
    RecordProperty(std::string(c.model) + "_steps", std::to_string(r.steps_taken));
  }
}

TEST(MomentumSimulateTest, FloatingSnakeConservesSpatialMomentumUnderTorques) {
  const runtime::ModelInfo& m = Model("floating_snake");
  const reference::Chain chain = FloatingChain(m);
  const runtime::DynamicModel dm = runtime::DynamicFromRegistry(m, testing::DefaultParams(m));
  const std::vector<double> r0{0.5, -0.3}, v0{0.2, 0.4};
  const Eigen::Vector3d xi0(0.01, -0.02, 0.3);
  std::vector<double> p0(3), residual, scale;
  ASSERT_EQ(dm.momentum_of_body_velocity(r0.data(), v0.data(), xi0.data(), p0.data(), residual.data(), scale.data()),
            runtime::Status::kOk);
  const runtime::TorqueLaw law = [](double t, const double*, const double*, double* tau) {
    tau[0] = 1e-4 * std::sin(t);
    tau[1] = -2e-4 * std::cos(2 * t);
  };
  const runtime::DynamicResult r = runtime::SimulateDynamic(dm, law, FreeOptions(r0, v0, p0, 20, 200));
  ASSERT_FALSE(r.singular) << r.singular->message;
  const Eigen::Vector3d P0 = SpatialMomentum(chain, Eigen::Vector3d::Zero(), r0, v0, xi0);
  const Eigen::Vector3d P1 =
      SpatialMomentum(chain, r.net_displacement_world, r.final_shape, r.final_shape_velocity, r.body_velocity_final);
  EXPECT_GT(std::abs(r.work), 1e-6);
  EXPECT_LT((P1 - P0).norm(), 1e-10 * P0.norm()) << P0.transpose() << " -> " << P1.transpose();
  RecordProperty("spatial_momentum_drift", testing::Sci((P1 - P0).norm() / P0.norm()));
}

TEST(MomentumSimulateTest, FloatingSnakeKeepsItsCentreOfMassUnderAnyGait) {
  const runtime::ModelInfo& m = Model("floating_snake");
  const reference::Chain chain = FloatingChain(m);
  for (const char* text : {"alpha1 = 0.5 + 0.8*sin(t); alpha2 = -0.3 + 0.8*cos(t)",
                           "alpha1 = 0.3 + 1.2*sin(t); alpha2 = -0.5 + 0.4*sin(2*t)"}) {
    const ExpressionGait gait = ExpressionGait::Parse(text, {"alpha1", "alpha2"});
    runtime::SimulationOptions o;
    o.steps_per_period = 2000;
    o.periods = 2;
    o.record = true;
    const runtime::SimulationResult r =
        runtime::SimulateKinematic(runtime::FromRegistry(m, testing::DefaultParams(m)), gait, o);
    ASSERT_FALSE(r.singular) << r.singular->message;
    EXPECT_GT(std::abs(r.net_displacement_world(2)), 1e-3) << text << ": the chain turns (the falling cat)";
    EXPECT_LT(r.com_displacement.norm(), 1e-10) << text;
    double worst = 0, scale = 0;
    for (const runtime::TrajectorySample& x : r.trajectory) {
      std::vector<double> rr(2), rdot(2);
      gait.Evaluate(x.t, rr.data(), rdot.data(), nullptr);
      worst = std::max(worst, SpatialMomentum(chain, x.g, rr, rdot, x.xi).norm());
      // the momentum of the links' own motion, for scale
      scale = std::max(scale, SpatialMomentum(chain, x.g, rr, rdot, Eigen::Vector3d::Zero()).norm());
    }
    EXPECT_LT(worst, 1e-12 * scale) << text;
    RecordProperty("com_displacement", testing::Sci(r.com_displacement.norm()));
  }
}

// The Chaplygin sleigh, knife edge at the body origin, centre of mass a ahead of it on the body x
// axis. With xi = (v, 0, w) (no sideways slip at the knife edge), the kinetic energy is
// 1/2 m v^2 + 1/2 J w^2, J = Jc + m a^2 (about the contact point), and the equations of motion are
//   m vdot = m a w^2,   J wdot = -m a v w.
// Energy is conserved: m v^2 + J w^2 = m V^2, V = sqrt(v0^2 + J w0^2 / m). Then
// vdot = (a m / J)(V^2 - v^2), so with lambda = a m V / J and tanh(c) = v0 / V:
//   v(t) = V tanh(lambda t + c),   w(t) = sign(w0) sqrt(m / J) V sech(lambda t + c),
//   theta(t) = sign(w0) (sqrt(J / m) / a) (gd(lambda t + c) - gd(c)),  gd(u) = atan(sinh u).
// The total turn is sign(w0) (sqrt(J / m) / a) (pi/2 - gd(c)): finite from any start, and
// (pi/2) sqrt(J / m) / a exactly from v0 = 0 (at rest but turning: c = 0).
TEST(MomentumSimulateTest, ChaplyginSleighFollowsItsClosedForm) {
  const runtime::ModelInfo& m = Model("chaplygin_sleigh");
  const testing::ParamMap p = testing::ParamsOf(m, testing::DefaultParams(m));
  const double a = p.at("a"), mass = p.at("m"), J = p.at("Jc") + mass * a * a;
  const runtime::DynamicModel dm = runtime::DynamicFromRegistry(m, testing::DefaultParams(m));
  ASSERT_EQ(dm.shape_dim, 0);
  ASSERT_EQ(dm.momentum_dim, 2);
  for (const auto& [v0, w0, T] :
       {std::tuple{0.0, 1.0, 60.0}, std::tuple{0.4, -0.7, 20.0}, std::tuple{-0.3, 2.0, 20.0}}) {
    const double xi0[3] = {v0, 0, w0};
    std::vector<double> p0(2), residual(1), scale(1);
    ASSERT_EQ(dm.momentum_of_body_velocity(nullptr, nullptr, xi0, p0.data(), residual.data(), scale.data()),
              runtime::Status::kOk);
    EXPECT_EQ(residual[0], 0.0);
    runtime::DynamicOptions o = FreeOptions({}, {}, p0, T, 400);
    o.record = true;
    const runtime::DynamicResult r = runtime::SimulateDynamic(dm, nullptr, o);
    ASSERT_FALSE(r.singular) << r.singular->message;
    const double V = std::sqrt(v0 * v0 + J * w0 * w0 / mass), lambda = a * mass * V / J, c = std::atanh(v0 / V);
    const double sign = w0 > 0 ? 1 : -1, turn = std::sqrt(J / mass) / a;
    double worst = 0;
    for (const runtime::TrajectorySample& x : r.trajectory) {
      const double u = lambda * x.t + c;
      worst = std::max({worst, std::abs(x.xi(0) - V * std::tanh(u)) / V,
                        std::abs(x.xi(2) - sign * std::sqrt(mass / J) * V / std::cosh(u)) / (std::sqrt(mass / J) * V),
                        std::abs(x.xi(1)) / V,
                        std::abs(x.g(2) - sign * turn * (std::atan(std::sinh(u)) - std::atan(std::sinh(c)))) / turn});
    }
    EXPECT_LT(worst, 1e-10) << "v0 = " << v0 << ", w0 = " << w0;
    EXPECT_LT(std::abs(r.energy_final - r.energy_initial), 1e-12 * r.energy_initial);
    RecordProperty("sleigh_error_v0_" + std::to_string(v0), testing::Sci(worst));
    if (v0 == 0) {  // from rest with a turning push: (pi/2) sqrt(J/m)/a in total (1.4e-14 left at T)
      EXPECT_NEAR(r.net_displacement_world(2), M_PI / 2 * turn, 1e-10);
    }
  }
}

TEST(MomentumSimulateTest, GaitRunWithMomentumConvergesWithOrderFour) {
  const runtime::ModelInfo& m = Model("two_wheel_snake");
  const runtime::KinematicModel km = runtime::FromRegistry(m, testing::DefaultParams(m));
  const ExpressionGait gait =
      ExpressionGait::Parse("alpha1 = 0.6 + 0.5*cos(t); alpha2 = -0.7 + 0.4*sin(t)", {"alpha1", "alpha2"});
  ExpectOrderFour([&](int n) { return NetMotion(km, gait, n, 0.001); }, 16000);
}

// The snakeboard gait phi = 2 sin t, psi = cos t crosses phi = +-pi/2, where the two axles are
// parallel (the wheel rows' rank drops to 1) while the line of allowed group motions extends
// through (the board turns about its centre). With the common factor cos phi removed from the
// momentum basis the run converges at the integrator's order and the default 1000 steps are
// accurate to 1e-9 (issue 23; with w1 x w2 as the basis the error fell like N^-0.8 and theta was
// -1.5e-4 at 100000 steps). Checked against a classical RK4 integration of the reference's own
// (x, y, theta, p) equations (body velocity and momentum rate from full-coordinate solves) with 8x
// the steps, and the symmetry of the gait: theta returns to 0 after a period.
// A gait through a true rank drop of a mixed system stops there (issue 23): the two-wheel snake's
// wheel rows are parallel at r = (-pi/2, -pi/2) (the reference's rank ratio is 0 there), its
// |E|^2 touches zero without changing sign, and a gait that passes through it between steps
// used to integrate the pole (theta 34 rad at 1000 steps, 153477 at 4000). It must stop at
// t = 0.3 whatever the steps; a gait that passes 0.05 away converges at order 4.
TEST(MomentumSimulateTest, TwoWheelSnakeThroughARankDropStops) {
  const runtime::ModelInfo& m = Model("two_wheel_snake");
  const std::vector<double> params = testing::DefaultParams(m);
  const reference::Chain chain = testing::ChainOf("two_wheel_snake", testing::ParamsOf(m, params));
  EXPECT_LT(reference::RankRatio(chain, Eigen::Vector2d(-M_PI / 2, -M_PI / 2)), 1e-12);
  const runtime::KinematicModel km = runtime::FromRegistry(m, params);
  const ExpressionGait through = ExpressionGait::Parse(
      "alpha1 = -1.5707963267948966 + 0.5*sin(t - 0.3); alpha2 = -1.5707963267948966 + 0.3*sin(t - 0.3)",
      {"alpha1", "alpha2"});
  for (int n : {1000, 4000, 10007}) {
    runtime::SimulationOptions o;
    o.steps_per_period = n;
    const runtime::SimulationResult r = runtime::SimulateKinematic(km, through, o);
    ASSERT_TRUE(r.singular) << n << " steps: theta " << r.net_displacement_world(2);
    EXPECT_NEAR(r.singular->t, 0.3, 1e-6) << n;
    EXPECT_NE(r.singular->message.find("meets the singular set"), std::string::npos) << r.singular->message;
  }
  const ExpressionGait near = ExpressionGait::Parse(
      "alpha1 = -1.5207963267948966 + 0.5*sin(t - 0.3); alpha2 = -1.5707963267948966 + 0.3*sin(t - 0.3)",
      {"alpha1", "alpha2"});
  ExpectOrderFour([&](int n) { return NetMotion(km, near, n); }, 51200, 800);
}

TEST(MomentumSimulateTest, SnakeboardThroughParallelAxlesIsAccurate) {
  const runtime::ModelInfo& m = Model("snakeboard");
  const std::vector<double> params = testing::DefaultParams(m);
  const runtime::KinematicModel km = runtime::FromRegistry(m, params);
  const ExpressionGait gait = ExpressionGait::Parse("phi = 2*sin(t); psi = cos(t)", {"phi", "psi"});
  const auto run = [&](int n) { return NetMotion(km, gait, n); };
  const Eigen::VectorXd pose = run(1000);
  EXPECT_NEAR(pose(2), 0, 1e-9) << "theta after one period";
  ExpectOrderFour(run, 12800, 200);  // phi sweeps +-2 rad: asymptotic from about 200 steps

  const reference::Chain chain = testing::ChainOf("snakeboard", testing::ParamsOf(m, params));
  const auto rhs = [&](double t, const Eigen::Vector4d& y) {
    Eigen::VectorXd r(2), rdot(2), p(1);
    r << 2 * std::sin(t), std::cos(t);
    rdot << 2 * std::cos(t), -std::sin(t);
    p << y(3);
    const Eigen::Vector3d xi = reference::BodyVelocity(chain, r, rdot, p);
    const double c = std::cos(y(2)), sn = std::sin(y(2));
    Eigen::Vector4d dy;
    dy << c * xi(0) - sn * xi(1), sn * xi(0) + c * xi(1), xi(2), reference::MomentumRate(chain, {r, rdot, p, y(2)})(0);
    return dy;
  };
  const int n = 8000;
  const double h = 2 * M_PI / n;
  Eigen::Vector4d y = Eigen::Vector4d::Zero();
  for (int k = 0; k < n; ++k) {
    const double t = k * h;
    const Eigen::Vector4d k1 = rhs(t, y), k2 = rhs(t + h / 2, y + h / 2 * k1), k3 = rhs(t + h / 2, y + h / 2 * k2),
                          k4 = rhs(t + h, y + h * k3);
    y += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  EXPECT_LT((pose - y).cwiseAbs().maxCoeff(), 1e-9)
      << "kernels " << pose.transpose() << "\nreference " << y.transpose();
  RecordProperty("difference_to_reference", testing::Sci((pose - y).cwiseAbs().maxCoeff()));
}

TEST(MomentumSimulateTest, CoarseGaitRunsWarn) {
  const runtime::ModelInfo& m = Model("three_link_snake");
  const runtime::KinematicModel km = runtime::FromRegistry(m, testing::DefaultParams(m));
  const ExpressionGait gait =
      ExpressionGait::Parse("alpha1 = 0.6 + 0.5*cos(t); alpha2 = -0.7 + 0.4*sin(t)", {"alpha1", "alpha2"});
  runtime::SimulationOptions o;
  o.estimate_error = true;
  for (int n : {1, 2, 20}) {
    o.steps_per_period = n;
    const runtime::SimulationResult r = runtime::SimulateKinematic(km, gait, o);
    ASSERT_TRUE(r.estimated_error);
    EXPECT_GT(*r.estimated_error, runtime::kAccuracyTarget) << n;
    EXPECT_NE(r.accuracy_warning.find("too coarse"), std::string::npos) << n;
  }
  o.steps_per_period = 2000;
  const runtime::SimulationResult fine = runtime::SimulateKinematic(km, gait, o);
  ASSERT_TRUE(fine.estimated_error);
  EXPECT_LT(*fine.estimated_error, runtime::kAccuracyTarget);
  EXPECT_TRUE(fine.accuracy_warning.empty());
  // The estimate is the error: against a run at 20000 steps.
  o.steps_per_period = 100;
  o.estimate_error = true;
  const runtime::SimulationResult coarse = runtime::SimulateKinematic(km, gait, o);
  o.steps_per_period = 20000;
  const double actual =
      (coarse.net_displacement_world - runtime::SimulateKinematic(km, gait, o).net_displacement_world).norm() /
      std::max(coarse.net_displacement_world.norm(), coarse.path_length);
  EXPECT_NEAR(*coarse.estimated_error, actual, 0.2 * actual);
}

TEST(MomentumSimulateTest, StiffTorquesStopAtTheWorkBound) {
  const runtime::ModelInfo& m = Model("three_link_snake");
  const runtime::DynamicModel dm = runtime::DynamicFromRegistry(m, testing::DefaultParams(m));
  const runtime::TorqueLaw law = [](double t, const double*, const double*, double* tau) {
    tau[0] = std::exp(t * t * t);
    tau[1] = 0;
  };
  runtime::DynamicOptions o = FreeOptions({1, -1}, {0, 0}, {}, 3, 1000);
  o.max_evaluations = 100000;
  const runtime::DynamicResult r = runtime::SimulateDynamic(dm, law, o);
  ASSERT_TRUE(r.singular);
  EXPECT_TRUE(r.singular->work_bound || r.singular->non_finite) << r.singular->message;
  EXPECT_LE(r.evaluations, o.max_evaluations);
  EXPECT_LT(r.singular->t, 3.0);
}

TEST(MomentumSimulateTest, TrajectoryCsvHasMomentumColumns) {
  const runtime::ModelInfo& m = Model("two_wheel_snake");
  const ExpressionGait gait =
      ExpressionGait::Parse("alpha1 = 0.6 + 0.1*cos(t); alpha2 = -0.6 + 0.1*sin(t)", {"alpha1", "alpha2"});
  runtime::SimulationOptions o;
  o.steps_per_period = 10;
  o.record = true;
  const runtime::SimulationResult r =
      runtime::SimulateKinematic(runtime::FromRegistry(m, testing::DefaultParams(m)), gait, o);
  ASSERT_FALSE(r.singular);
  const std::string csv = runtime::TrajectoryCsv(r, {"alpha1", "alpha2"});
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "t,x,y,theta,alpha1,alpha2,xi_x,xi_y,xi_theta,p1");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 11);
  ASSERT_EQ(r.trajectory.back().p.size(), 1u);
  EXPECT_EQ(r.trajectory.back().p[0], r.momentum_final[0]);
}

}  // namespace
}  // namespace locogen
