// Evaluates the derived local connection of the four-link crawler and checks it against the
// constraint matrix from the same kernels: omega(q) (W rdot, rdot) must vanish.
#include <cstdio>

#include <Eigen/Dense>

#include "four_link_crawler/four_link_crawler_kernels.h"

int main() {
  using K = locogen::models::four_link_crawler::Kernels<double>;
  const auto p = locogen::models::four_link_crawler::Params<double>::Defaults();
  const K::Shape r(0.3, -0.2, 0.5);
  const double theta = 0.7;

  K::LocalConnectionType A;
  K::WorldVelocityMatrixType W;
  K::ConstraintMatrixType omega;
  double det = 0;
  if (K::LocalConnection(r, p, A, &det) != locogen::runtime::Status::kOk ||
      K::WorldVelocityMatrix(r, theta, p, W) != locogen::runtime::Status::kOk) {
    std::printf("singular configuration (det = %g)\n", det);
    return 1;
  }
  K::ConstraintMatrix(r, theta, p, omega);

  // Any shape velocity: the full velocity (W rdot, rdot) satisfies all three constraints.
  const Eigen::Vector3d rdot(0.4, -1.1, 0.25);
  Eigen::Matrix<double, 6, 1> qdot;
  qdot << W * rdot, rdot;
  const double residual = (omega * qdot).cwiseAbs().maxCoeff();

  std::printf("four_link_crawler: constraint determinant %.6g\n", det);
  std::printf("local connection A(r):\n");
  for (int i = 0; i < 3; ++i) std::printf("  % .9f % .9f % .9f\n", A(i, 0), A(i, 1), A(i, 2));
  std::printf("constraint residual |omega qdot| = %.3g\n", residual);
  return residual < 1e-13 ? 0 : 2;
}
