// The compiled kinematic kernels of every built-in model against the independent numeric
// reference (tests/reference: forward kinematics with automatic differentiation and a pivoted
// linear solve), at random shapes, headings, momenta and parameters; and the paper's closed forms.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "kernel_eval.h"
#include "locogen/models/builtin.h"
#include "model_chains.h"
#include "three_link_snake/three_link_snake_kernels.h"

namespace locogen {
namespace {

using testing::ChainOf;
using testing::Eval;
using testing::Evaluated;
using testing::Has;
using testing::ParamsOf;
using testing::RelativeError;
using testing::SingularityRatio;

class KinematicsTest : public ::testing::TestWithParam<const runtime::ModelInfo*> {};
/// The models with momentum (mixed and purely mechanical).
class MomentumKinematicsTest : public KinematicsTest {};

// What each model has: the constraint matrix, its rank condition and the wheels' contact points
// (with wheels), the reconstruction K, W, A (with shape variables).
TEST_P(KinematicsTest, MatchesIndependentReference) {
  const runtime::ModelInfo& m = *GetParam();
  std::mt19937 rng(20161214);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  const int s = m.shape_dim;
  const bool wheels = Has(m, "constraint-matrix"), rank = Has(m, "constraint-determinant");
  const bool connection = Has(m, "body-velocity-matrix");
  // The principally kinematic models agree to 1e-12; for the others the bound is 1e-10: the
  // roller racer's singular factor is a polynomial (zero at phi = pi for d1 = d2), and next to it
  // (ratio 0.02, d1 ~ d2) its double kernels lose digits the reference keeps (measured 1.4e-12).
  const double tolerance = Has(m, "momentum-basis") ? 1e-10 : 1e-12;
  int compared = 0;
  double worst = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const std::vector<double> params = trial % 4 == 0 ? testing::DefaultParams(m) : testing::RandomParams(m, rng);
    ASSERT_EQ(m.check_params(params.data()), nullptr);
    const reference::Chain chain = ChainOf(m.name, ParamsOf(m, params));
    ASSERT_EQ(reference::NumShapes(chain), s) << m.name;
    Eigen::VectorXd r(s);
    for (int j = 0; j < s; ++j) r(j) = angle(rng);
    const double theta = trial % 3 == 0 ? 0.0 : angle(rng);
    // Near the singular set the reference's LU solve loses digits (condition ~ 1/ratio^2);
    // accuracy there is checked against 50-digit CLN evaluation instead (accuracy_test).
    if (SingularityRatio(chain, r) < 1e-2) continue;
    Eigen::VectorXd q(3 + s);
    q << 0.7, -0.2, theta, r;
    std::vector<double> errs;
    const double ref_D = reference::ConstraintDeterminant(chain, r);  // 1 without wheels
    if (wheels) {
      errs.push_back(
          RelativeError(Eval(m, "constraint-matrix", r, theta, params).value, reference::ConstraintMatrix(chain, q)));
    }
    if (wheels) {
      // The contact points against the reference's forward kinematics in the body frame
      // (q = (0, 0, 0, r)); the rolling headings psi against its constraint rows, whose group
      // part at theta = 0 is (sin psi, -cos psi, ...).
      Eigen::VectorXd q0 = Eigen::VectorXd::Zero(3 + s);
      q0.tail(s) = r;
      const Evaluated w = Eval(m, "wheel-contact-points", r, theta, params);
      const Eigen::MatrixXd ref_points = reference::ContactPoints(chain, q0);
      const Eigen::MatrixXd ref_rows = reference::ConstraintMatrix(chain, q0);
      ASSERT_EQ(w.value.rows(), ref_points.cols());
      Eigen::MatrixXd direction(w.value.rows(), 2);
      for (Eigen::Index i = 0; i < w.value.rows(); ++i)
        direction.row(i) << std::sin(w.value(i, 2)), -std::cos(w.value(i, 2));
      errs.push_back(RelativeError(w.value.leftCols(2).transpose(), ref_points));
      errs.push_back(RelativeError(direction, ref_rows.leftCols(2)));
    }
    if (rank) {
      errs.push_back(std::abs(Eval(m, "constraint-determinant", r, theta, params).value(0, 0) - ref_D) /
                     std::abs(ref_D));
    }
    if (connection) {
      const Evaluated K = Eval(m, "body-velocity-matrix", r, theta, params);
      const Evaluated W = Eval(m, "world-velocity-matrix", r, theta, params);
      const Evaluated A = Eval(m, "local-connection", r, theta, params);
      ASSERT_EQ(K.status, runtime::Status::kOk);
      ASSERT_EQ(W.status, runtime::Status::kOk);
      ASSERT_EQ(A.status, runtime::Status::kOk);
      const Eigen::MatrixXd ref_K = reference::BodyVelocityMatrix(chain, r);
      errs.push_back(RelativeError(K.value, ref_K));
      errs.push_back(RelativeError(W.value, reference::WorldVelocityMatrix(chain, q)));
      errs.push_back(RelativeError(A.value, -ref_K));
      errs.push_back(std::abs(K.determinant - ref_D) / std::abs(ref_D));
    }
    for (double e : errs) {
      worst = std::max(worst, e);
      EXPECT_LT(e, tolerance) << m.name << " r=" << r.transpose() << " theta=" << theta;
    }
    ++compared;
  }
  EXPECT_GT(compared, 250) << "too many samples near the singular set";
  RecordProperty("worst_relative_error", testing::Sci(worst));
}

// Systems with momentum: the momentum basis E spans the kernel of the wheel rows' group parts
// (omega_xi E = 0, rank m) and is the documented choice (the reference builds it from its own
// rows); Gamma, the body velocity xi from (rdot, p) (the reference solves the constraints and
// p = E^T dl/dxi with its own mass matrix) and the kinetic energy, at 1000 random states.
TEST_P(MomentumKinematicsTest, ReconstructionMatchesReference) {
  const runtime::ModelInfo& m = *GetParam();
  std::mt19937 rng(11);
  const int s = m.shape_dim;
  int compared = 0;
  double worst = 0;
  for (int trial = 0; trial < 1500 && compared < 1000; ++trial) {
    testing::Sample sample;
    if (!testing::DrawSample(m, rng, trial, 4, 1e-2, sample)) continue;
    const auto& [params, chain, r, rdot, rddot, tau, p, theta] = sample;
    const Evaluated E = Eval(m, "momentum-basis", r, theta, params);
    const Evaluated G = Eval(m, "momentum-connection", r, theta, params);
    const Evaluated xi = Eval(m, "body-velocity", r, theta, params, rdot, Eigen::VectorXd(), Eigen::VectorXd(), p);
    const Evaluated T = Eval(m, "kinetic-energy", r, theta, params, rdot, Eigen::VectorXd(), Eigen::VectorXd(), p);
    ASSERT_EQ(G.status, runtime::Status::kOk) << m.name << " r=" << r.transpose();
    ASSERT_EQ(xi.status, runtime::Status::kOk) << m.name << " r=" << r.transpose();
    ASSERT_EQ(T.status, runtime::Status::kOk) << m.name << " r=" << r.transpose();
    ASSERT_EQ(E.value.cols(), reference::NumMomenta(chain));
    // Basis-free: E spans ker omega_xi.
    Eigen::VectorXd q0 = Eigen::VectorXd::Zero(3 + s), q = q0;
    q0.tail(s) = r;
    q << 0.3, 0.5, theta, r;
    const Eigen::MatrixXd w = reference::ConstraintMatrix(chain, q0).leftCols(3);
    if (w.rows() > 0) {
      EXPECT_LT((w * E.value).cwiseAbs().maxCoeff(), 1e-13 * w.cwiseAbs().maxCoeff() * E.value.cwiseAbs().maxCoeff());
    }
    const Eigen::VectorXd sv = Eigen::JacobiSVD<Eigen::MatrixXd>(E.value).singularValues();
    EXPECT_GT(sv(sv.size() - 1), 1e-6 * sv(0)) << "rank m";
    const Eigen::VectorXd qdot = reference::FullVelocity(chain, q, rdot, p);
    const double errs[] = {RelativeError(E.value, reference::MomentumBasis(chain, r)),
                           RelativeError(G.value, reference::MomentumConnection(chain, r)),
                           RelativeError(xi.value, reference::BodyVelocity(chain, r, rdot, p)),
                           std::abs(T.value(0, 0) / reference::KineticEnergy(chain, q, qdot) - 1)};
    for (double e : errs) {
      worst = std::max(worst, e);
      EXPECT_LT(e, 1e-10) << m.name << " r=" << r.transpose() << " rdot=" << rdot.transpose() << " p=" << p.transpose();
    }
    ++compared;
  }
  EXPECT_EQ(compared, 1000) << "too many samples near the singular set";
  RecordProperty("worst_relative_error", testing::Sci(worst));
}

INSTANTIATE_TEST_SUITE_P(BuiltinModels, KinematicsTest,
                         ::testing::ValuesIn(models::BuiltinModels().begin(), models::BuiltinModels().end()),
                         testing::ModelName);
INSTANTIATE_TEST_SUITE_P(BuiltinModels, MomentumKinematicsTest,
                         ::testing::ValuesIn(testing::BuiltinModelsWith({"momentum-basis"})), testing::ModelName);

// The paper's eq. (8) and (6): xi = (1/D) A rdot with
//   A = [[L/2 (cos a2 + 1), L/2 (cos a1 + 1)], [0, 0], [sin a2, sin a1]],
//   D = sin a1 - sin a2 + sin(a1 - a2),
// and D proportional to the constraint determinant (det = -L/2 D).
TEST(PaperSnakeTest, BodyAndWorldFormsEqualPaperEquations6And8) {
  using K = models::three_link_snake::Kernels<double>;
  auto p = models::three_link_snake::Params<double>::Defaults();
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> angle(-3.0, 3.0), length(0.05, 0.5);
  int n = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const double a1 = angle(rng), a2 = angle(rng), theta = angle(rng);
    p.L = length(rng);
    const double D = std::sin(a1) - std::sin(a2) + std::sin(a1 - a2);
    if (std::abs(D) < 1e-2) continue;
    Eigen::Matrix<double, 3, 2> paper;
    paper << p.L / 2 * (std::cos(a2) + 1), p.L / 2 * (std::cos(a1) + 1), 0, 0, std::sin(a2), std::sin(a1);
    paper /= D;
    Eigen::Matrix<double, 3, 3> rot = Eigen::Matrix3d::Identity();
    rot.topLeftCorner<2, 2>() << std::cos(theta), -std::sin(theta), std::sin(theta), std::cos(theta);
    K::BodyVelocityMatrixType k;
    K::WorldVelocityMatrixType w;
    double det = 0;
    ASSERT_EQ(K::BodyVelocityMatrix(K::Shape(a1, a2), p, k, &det), runtime::Status::kOk);
    ASSERT_EQ(K::WorldVelocityMatrix(K::Shape(a1, a2), theta, p, w), runtime::Status::kOk);
    EXPECT_LT(RelativeError(k, paper), 1e-13);
    EXPECT_LT(RelativeError(w, rot * paper), 1e-13);
    EXPECT_NEAR(det / D, -p.L / 2, 1e-14);
    EXPECT_NEAR(K::ConstraintDeterminant(K::Shape(a1, a2), p), det, 1e-15);
    ++n;
  }
  EXPECT_GT(n, 1500);
}

TEST(PaperSnakeTest, SingularConfigurationsAreReportedNotDividedBy) {
  using K = models::three_link_snake::Kernels<double>;
  const auto p = models::three_link_snake::Params<double>::Defaults();
  const K::Shape singular[] = {{0.4, 0.4}, {M_PI, 0.3}, {-0.2, -M_PI}, {M_PI, M_PI}, {1.0, 1.0 + 2 * M_PI}};
  for (const K::Shape& r : singular) {
    K::LocalConnectionType a;
    a.setConstant(7.0);
    double det = 1.0;
    EXPECT_EQ(K::LocalConnection(r, p, a, &det), runtime::Status::kSingular) << r.transpose();
    EXPECT_TRUE(a.isZero()) << "outputs must be zeroed, not divided";
    EXPECT_LT(std::abs(det), 1e-12);
  }
  // Close to, but outside, the tolerance: finite and accurate.
  const K::Shape near(0.4 + 1e-9, 0.4);
  K::LocalConnectionType a;
  ASSERT_EQ(K::LocalConnection(near, p, a), runtime::Status::kOk);
  EXPECT_TRUE(a.allFinite());
  const double D = std::sin(near(0)) - std::sin(near(1)) + std::sin(near(0) - near(1));
  EXPECT_NEAR(a(0, 0) / (-p.L / 2 * (std::cos(near(1)) + 1) / D), 1.0, 1e-6);
}

TEST(PaperSnakeTest, FloatInstantiationAgreesWithDouble) {
  using Kd = models::three_link_snake::Kernels<double>;
  using Kf = models::three_link_snake::Kernels<float>;
  const auto pd = models::three_link_snake::Params<double>::Defaults();
  const auto pf = models::three_link_snake::Params<float>::Defaults();
  Kd::LocalConnectionType ad;
  Kf::LocalConnectionType af;
  ASSERT_EQ(Kd::LocalConnection(Kd::Shape(0.5, -0.9), pd, ad), runtime::Status::kOk);
  ASSERT_EQ(Kf::LocalConnection(Kf::Shape(0.5f, -0.9f), pf, af), runtime::Status::kOk);
  EXPECT_LT(RelativeError(af.cast<double>(), ad), 1e-5);
}

TEST(PaperSnakeTest, KernelsAreNoexcept) {
  using K = models::three_link_snake::Kernels<double>;
  using P = models::three_link_snake::Params<double>;
  // Binding to noexcept function pointer types fails to compile unless the kernels are noexcept.
  runtime::Status (*connection)(const K::Shape&, const P&, Eigen::Ref<K::LocalConnectionType>, double*,
                                double) noexcept = &K::LocalConnection;
  void (*omega)(const K::Shape&, double, const P&, Eigen::Ref<K::ConstraintMatrixType>) noexcept = &K::ConstraintMatrix;
  double (*det)(const K::Shape&, const P&) noexcept = &K::ConstraintDeterminant;
  EXPECT_NE(connection, nullptr);
  EXPECT_NE(omega, nullptr);
  EXPECT_NE(det, nullptr);
}

}  // namespace
}  // namespace locogen
