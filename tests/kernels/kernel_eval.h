// Helpers for kernel tests: type-erased evaluation through the registry, and the reference's
// distance from the singular set.
#pragma once

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "locogen/runtime/model.h"
#include "reference/reference.h"

namespace locogen::testing {

struct Evaluated {
  runtime::Status status;
  Eigen::MatrixXd value;
  double determinant;
};

inline Evaluated Eval(const runtime::ModelInfo& m, const char* quantity, const Eigen::VectorXd& r,
                      double theta, const std::vector<double>& params,
                      const Eigen::VectorXd& rdot = Eigen::VectorXd(),
                      const Eigen::VectorXd& rddot = Eigen::VectorXd(),
                      const Eigen::VectorXd& tau = Eigen::VectorXd()) {
  const runtime::QuantityInfo* q = runtime::FindQuantity(m, quantity);
  EXPECT_NE(q, nullptr) << quantity;
  if (q == nullptr) return {runtime::Status::kSingular, Eigen::MatrixXd(), 0};
  std::vector<double> out(static_cast<std::size_t>(q->rows * q->cols), -1.0);
  runtime::EvalArgs a;
  a.shape = r.data();
  a.theta = theta;
  a.params = params.data();
  a.shape_velocity = rdot.size() ? rdot.data() : nullptr;
  a.shape_acceleration = rddot.size() ? rddot.data() : nullptr;
  a.torque = tau.size() ? tau.data() : nullptr;
  double det = 0;
  const runtime::Status st = q->eval(a, out.data(), &det);
  Eigen::MatrixXd v = Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
      out.data(), q->rows, q->cols);
  return {st, v, det};
}

/// Distance from singularity: Hadamard ratio |det| / prod(row norms) of the group block.
inline double SingularityRatio(const reference::Chain& chain, const Eigen::VectorXd& r) {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(3 + r.size());
  q.tail(r.size()) = r;
  const Eigen::Matrix3d a = reference::ConstraintMatrix(chain, q).leftCols(3);
  return std::abs(a.determinant()) / (a.row(0).norm() * a.row(1).norm() * a.row(2).norm());
}

/// "1.2e-15" (std::to_string prints fixed-point).
inline std::string Sci(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

}  // namespace locogen::testing
