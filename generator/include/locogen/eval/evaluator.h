// In-process numeric evaluation of the IR, in double or in high precision (GiNaC/CLN numerics):
// the `--spec` path of the CLI, and the high-precision reference of the accuracy tests.
#pragma once

#include <vector>

#include <ginac/ginac.h>

#include "locogen/ir/expr.h"
#include "locogen/model/derived_model.h"
#include "locogen/runtime/status.h"

namespace locogen::gen {

/// Values of `roots` given every IR variable's value (indexed by variable).
std::vector<double> EvaluateIR(const ir::Graph& g, const std::vector<ir::Expr>& roots,
                               const std::vector<double>& vars);
/// The same in CLN arithmetic at `digits` decimal digits; inputs are taken as exact rationals.
std::vector<GiNaC::numeric> EvaluateIRExact(const ir::Graph& g, const std::vector<ir::Expr>& roots,
                                            const std::vector<double>& vars, int digits);

/// Numeric inputs of one evaluation (sizes: shape_dim for vectors, num params).
struct NumericInputs {
  std::vector<double> shape;
  double theta = 0;
  std::vector<double> params;
  std::vector<double> shape_velocity, shape_acceleration, torque;
  double tolerance = runtime::DefaultTolerance<double>();
};

struct QuantityValue {
  runtime::Status status = runtime::Status::kOk;
  std::vector<double> values;  ///< row-major; zeros if singular
  double determinant = 0;      ///< the constraint determinant (for quantities that divide)
};

/// Evaluates a quantity with the kernels' semantics (same guard), in `digits`-digit arithmetic,
/// rounded to double.
QuantityValue EvaluateQuantity(DerivedModel& model, const Quantity& q, const NumericInputs& in,
                               int digits = 30);

}  // namespace locogen::gen
