// The reduced base dynamics of every built-in model against the independent full-coordinate
// Lagrange-multiplier dynamics of the reference (M_full qdd + c = B tau + omega^T lambda,
// omega qdd + omegadot qdot = 0), at random states (with random momenta for systems with
// momentum); the momentum equation along the reference's motion; structural properties of M~, C
// and N.
#include <cmath>
#include <random>

#include <gtest/gtest.h>
#include <Eigen/Dense>

#include "kernel_eval.h"
#include "locogen/models/builtin.h"
#include "locogen/runtime/linalg.h"
#include "model_chains.h"
// The kernel definitions, to instantiate them for long double (the wider type of double).
#include "three_link_snake/three_link_snake_kernels-inl.h"

namespace locogen {
namespace {

using testing::Eval;
using testing::Has;
using testing::ParamsOf;
using testing::RelativeError;

// The paper's eq. (20) as a constant body Lagrangian matrix, v = (xi_x, xi_y, xi_theta, a1dot, a2dot).
Eigen::MatrixXd PaperEq20(double m, double J) {
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(5, 5);
  M(0, 0) = M(1, 1) = 3 * m;
  M(2, 2) = 5 * J;
  M(2, 3) = M(3, 2) = M(2, 4) = M(4, 2) = J;
  M(3, 3) = M(4, 4) = J;
  return M;
}

class DynamicsTest : public ::testing::TestWithParam<const runtime::ModelInfo*> {};
/// The models with momentum (a momentum equation).
class MomentumDynamicsTest : public DynamicsTest {};

// Forward and inverse dynamics at (r, rdot, p, tau) against the reference's full-coordinate
// multiplier solve (p random for systems with momentum); M~ against the reference's S^T M S.
TEST_P(DynamicsTest, MatchesLagrangeMultiplierDynamics) {
  const runtime::ModelInfo& m = *GetParam();
  const bool user_lagrangian = std::string(m.name) == "three_link_snake_paper";
  const bool momentum = Has(m, "momentum-basis");
  std::mt19937 rng(4);
  const int s = m.shape_dim;
  int compared = 0;
  double worst = 0;
  const bool large = std::string(m.name) == "five_link_snake" || std::string(m.name) == "offset_wheel_snake";
  for (int trial = 0; trial < (large ? 300 : 2500) && compared < (large ? 200 : 1000); ++trial) {
    testing::Sample sample;
    if (!testing::DrawSample(m, rng, trial, 5, 5e-2, sample)) continue;
    // Named references, not a structured binding: the lambda `rate` below captures them (clang 14
    // cannot capture structured bindings).
    const std::vector<double>& params = sample.params;
    const reference::Chain& chain = sample.chain;
    const Eigen::VectorXd &r = sample.r, &rdot = sample.rdot, &rddot = sample.rddot, &tau = sample.tau, &p = sample.p;
    const double theta = sample.theta;
    const auto pm = ParamsOf(m, params);
    const reference::State x = sample.State();
    const Eigen::MatrixXd eq20 = user_lagrangian ? PaperEq20(pm.at("m"), pm.at("J")) : Eigen::MatrixXd();
    const Eigen::VectorXd ref_qdd = user_lagrangian
                                        ? reference::ForwardDynamicsBodyLagrangian(chain, eq20, r, rdot, tau, theta)
                                        : reference::ForwardDynamics(chain, x, tau);
    const Eigen::VectorXd ref_tau = user_lagrangian
                                        ? reference::InverseDynamicsBodyLagrangian(chain, eq20, r, rdot, rddot, theta)
                                        : reference::InverseDynamics(chain, x, rddot).tau;
    const Eigen::VectorXd none;
    const testing::Evaluated fd = Eval(m, "forward-dynamics", r, theta, params, rdot, none, tau, p);
    const testing::Evaluated id = Eval(m, "inverse-dynamics", r, theta, params, rdot, rddot, none, p);
    ASSERT_EQ(fd.status, runtime::Status::kOk);
    ASSERT_EQ(id.status, runtime::Status::kOk);
    const double e1 = RelativeError(fd.value, ref_qdd.tail(s)), e2 = RelativeError(id.value, ref_tau);
    worst = std::max({worst, e1, e2});
    EXPECT_LT(e1, 1e-10) << m.name << " r=" << r.transpose() << " rdot=" << rdot.transpose() << " p=" << p.transpose();
    EXPECT_LT(e2, 1e-10) << m.name << " r=" << r.transpose() << " p=" << p.transpose();

    // Kinetic energy and M~ of the constrained motion, against the reference's full coordinates.
    const testing::Evaluated Mt = Eval(m, "mass-matrix", r, theta, params);
    if (!user_lagrangian) {
      Eigen::VectorXd q(3 + s);
      q << 0.2, -0.4, theta, r;
      const double T = reference::KineticEnergy(chain, q, reference::FullVelocity(chain, q, rdot, p));
      const testing::Evaluated ke = Eval(m, "kinetic-energy", r, theta, params, rdot, none, none, p);
      EXPECT_NEAR(ke.value(0, 0) / T, 1.0, 1e-11) << m.name;
      const double e3 = RelativeError(Mt.value, reference::ConstrainedMassMatrix(chain, r));
      worst = std::max(worst, e3);
      EXPECT_LT(e3, 1e-10) << m.name << " r=" << r.transpose();
    }
    // Structure: M~ symmetric positive definite, N at p = 0 does no work, C from the Christoffel
    // symbols carries the energy balance: rdot . C = 1/2 rdot^T (dM~/dt) rdot. (With momentum,
    // rdot . N = d/dt of the momentum's share of the energy, which need not vanish.)
    const Eigen::VectorXd p0 = Eigen::VectorXd::Zero(p.size());
    const testing::Evaluated N = Eval(m, "nonholonomic-term", r, theta, params, rdot, none, none, p0);
    const testing::Evaluated C = Eval(m, "coriolis", r, theta, params, rdot);
    EXPECT_LT((Mt.value - Mt.value.transpose()).cwiseAbs().maxCoeff(), 1e-14 * Mt.value.cwiseAbs().maxCoeff());
    EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(Mt.value).eigenvalues().minCoeff(), 0.0);
    EXPECT_LT(std::abs(rdot.dot(N.value.col(0))), 1e-11 * N.value.norm() * rdot.norm() + 1e-300);
    // rdot^T (dM~/dt) rdot by central differences, with the change from step 2h to h as the
    // estimate of their truncation error (it dominates where dM~/dt nearly vanishes).
    const auto rate = [&](double h) {
      const testing::Evaluated Mp = Eval(m, "mass-matrix", r + h * rdot, theta, params);
      const testing::Evaluated Mm = Eval(m, "mass-matrix", r - h * rdot, theta, params);
      return rdot.dot((Mp.value - Mm.value) / (2 * h) * rdot);
    };
    const double dM = rate(1e-6), truncation = std::abs(rate(2e-6) - dM);
    EXPECT_NEAR(rdot.dot(C.value.col(0)), 0.5 * dM, 1e-6 * (std::abs(dM) + C.value.norm() * rdot.norm()) + truncation);
    ++compared;
  }
  EXPECT_GE(compared, large ? 100 : 1000);
  RecordProperty("worst_relative_error", testing::Sci(worst));
  RecordProperty("momentum", momentum ? "random" : "none");
}

// Systems with momentum: the momentum equation pdot(r, rdot, p) against d/dt (E^T mu) along the
// reference's full-coordinate motion (mu from M_full, the rate from its accelerations), and the
// body acceleration xidot(r, rdot, rddot, p) against the rate of the reference's body velocity
// along the motion with that shape acceleration, at 1000 random states.
TEST_P(MomentumDynamicsTest, MomentumEquationMatchesFullCoordinateMotion) {
  const runtime::ModelInfo& m = *GetParam();
  std::mt19937 rng(40);
  int compared = 0;
  double worst = 0;
  for (int trial = 0; trial < 2500 && compared < 1000; ++trial) {
    testing::Sample sample;
    if (!testing::DrawSample(m, rng, trial, 5, 5e-2, sample)) continue;
    const auto& [params, chain, r, rdot, rddot, tau, p, theta] = sample;
    const reference::State x = sample.State();
    const Eigen::VectorXd none;
    const testing::Evaluated pdot = Eval(m, "momentum-equation", r, theta, params, rdot, none, none, p);
    const testing::Evaluated xidot = Eval(m, "body-acceleration", r, theta, params, rdot, rddot, none, p);
    ASSERT_EQ(pdot.status, runtime::Status::kOk);
    ASSERT_EQ(xidot.status, runtime::Status::kOk);
    const Eigen::VectorXd ref_pdot = reference::MomentumRate(chain, x);
    const Eigen::Vector3d ref_xidot = reference::BodyAcceleration(chain, x, rddot);
    const double e1 = RelativeError(pdot.value, ref_pdot), e2 = RelativeError(xidot.value, ref_xidot);
    worst = std::max({worst, e1, e2});
    EXPECT_LT(e1, 1e-10) << m.name << " r=" << r.transpose() << " rdot=" << rdot.transpose() << " p=" << p.transpose()
                         << ": " << pdot.value.transpose() << " vs " << ref_pdot.transpose();
    EXPECT_LT(e2, 1e-10) << m.name << " r=" << r.transpose() << " p=" << p.transpose();
    ++compared;
  }
  EXPECT_EQ(compared, 1000);
  RecordProperty("worst_relative_error", testing::Sci(worst));
}

INSTANTIATE_TEST_SUITE_P(BuiltinModels, DynamicsTest,
                         ::testing::ValuesIn(testing::BuiltinModelsWith({"forward-dynamics"})), testing::ModelName);
INSTANTIATE_TEST_SUITE_P(BuiltinModels, MomentumDynamicsTest,
                         ::testing::ValuesIn(testing::BuiltinModelsWith({"momentum-equation"})), testing::ModelName);

// The paper's eq. (21) is not the constrained mass matrix; with the paper's values it is not even
// positive definite somewhere (NOTES.md), while M~ always is.
TEST(PaperDynamicsTest, Equation21IsNotTheMassMatrix) {
  const runtime::ModelInfo& m = *runtime::FindModel(models::BuiltinModels(), "three_link_snake_paper");
  const std::vector<double> params = testing::DefaultParams(m);
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> angle(-3.0, 3.0);
  int indefinite = 0, differs = 0, n = 0;
  for (int trial = 0; trial < 400; ++trial) {
    Eigen::VectorXd r(2);
    r << angle(rng), angle(rng);
    const testing::Evaluated p21 = Eval(m, "paper-eq21-mass-matrix", r, 0, params);
    const testing::Evaluated Mt = Eval(m, "mass-matrix", r, 0, params);
    if (p21.status != runtime::Status::kOk) continue;
    ++n;
    if (Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(p21.value).eigenvalues().minCoeff() < 0) ++indefinite;
    if (RelativeError(p21.value, Mt.value) > 1e-3) ++differs;
  }
  EXPECT_GT(indefinite, 0);
  EXPECT_EQ(differs, n);
}

// Next to the singular set (prod of the determinant's factors < 0.01) the kernels that take shape
// velocities return their evaluation in the wider type, converted: bit-identical to calling the
// wider instantiation directly. Away from it they evaluate in their own type, and the two agree to
// the accuracy of the double form on both sides of the switch.
TEST(WiderEvaluationTest, VelocityKernelsEvaluateWiderNextToTheSingularSet) {
  namespace snake = models::three_link_snake;
  using Kf = snake::Kernels<float>;
  using Kd = snake::Kernels<double>;
  using Kl = snake::Kernels<long double>;
  const auto p = snake::Params<double>::Defaults();
  const Kd::Shape rdot(0.3, -0.8), tau(1e-3, -2e-3);
  auto product = [](const Kd::Shape& r) {
    return std::abs(std::sin((r(0) - r(1)) / 2) * std::cos(r(0) / 2) * std::cos(r(1) / 2));
  };
  int wider_points = 0, float_points = 0;
  for (const double gap : {1e-4, 0.0215, 0.0240, 0.5}) {  // the product is 0.01 at gap ~ 0.0228
    const Kd::Shape r(0.7 + gap, 0.7);
    const bool wider = product(r) < 0.01;
    wider_points += wider ? 1 : 0;
    Kd::ForwardDynamicsType d;
    Kl::ForwardDynamicsType l;
    double det = 0;
    long double det_l = 0;
    ASSERT_EQ(Kd::ForwardDynamics(r, rdot, tau, p, d, &det), runtime::Status::kOk);
    ASSERT_EQ(Kl::ForwardDynamics(r.cast<long double>(), rdot.cast<long double>(), tau.cast<long double>(),
                                  p.Cast<long double>(), l, &det_l),
              runtime::Status::kOk);
    const Eigen::Vector2d narrowed = l.cast<double>();
    if (wider) {
      EXPECT_EQ(d, narrowed) << "gap " << gap;
      EXPECT_EQ(det, static_cast<double>(det_l));
    }
    EXPECT_LT(RelativeError(d, narrowed), 1e-13) << "gap " << gap;
    double energy = 0, energy_wide = 0;
    long double energy_l = 0;
    ASSERT_EQ(Kd::KineticEnergy(r, rdot, p, energy), runtime::Status::kOk);
    ASSERT_EQ(Kl::KineticEnergy(r.cast<long double>(), rdot.cast<long double>(), p.Cast<long double>(), energy_l),
              runtime::Status::kOk);
    energy_wide = static_cast<double>(energy_l);
    if (wider) {
      EXPECT_EQ(energy, energy_wide) << "gap " << gap;
    }
    // float evaluates in double there (the inputs rounded to float first: Eigen folds a
    // cast<float>().cast<double>() chain into one cast).
    const Kf::Shape rf = r.cast<float>(), rdotf = rdot.cast<float>(), tauf = tau.cast<float>();
    const snake::Params<float> pf = p.Cast<float>();
    Kf::ForwardDynamicsType f;
    ASSERT_EQ(Kf::ForwardDynamics(rf, rdotf, tauf, pf, f), runtime::Status::kOk);
    if (wider && product(rf.cast<double>()) < 0.005) {
      ++float_points;
      Kd::ForwardDynamicsType from_double;
      ASSERT_EQ(Kd::ForwardDynamics(rf.cast<double>(), rdotf.cast<double>(), tauf.cast<double>(), pf.Cast<double>(),
                                    from_double),
                runtime::Status::kOk);
      EXPECT_EQ(f, from_double.cast<float>()) << "gap " << gap;
    }
  }
  // Both sides of the switch were exercised (gaps 1e-4 and 0.0215 below it, 0.0240 and 0.5 above).
  EXPECT_EQ(wider_points, 2);
  EXPECT_EQ(float_points, 1);
}

}  // namespace
}  // namespace locogen
