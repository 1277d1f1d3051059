// In-process numeric evaluation of the IR, in double or in high precision (GiNaC/CLN numerics):
// the `--spec` path of the CLI, and the high-precision reference of the accuracy tests.
#pragma once

#include <vector>

#include <ginac/ginac.h>

#include "locogen/ir/expr.h"
#include "locogen/pipeline/derived_model.h"
#include "locogen/runtime/model.h"

namespace locogen::gen {

/// Values of `roots` given every IR variable's value (indexed by variable).
std::vector<double> EvaluateIR(const ir::Graph& g, const std::vector<ir::Expr>& roots, const std::vector<double>& vars);
/// The same in CLN arithmetic at `digits` decimal digits; inputs are taken as exact rationals.
std::vector<GiNaC::numeric> EvaluateIRExact(const ir::Graph& g, const std::vector<ir::Expr>& roots,
                                            const std::vector<double>& vars, int digits);

/// Evaluates a quantity with the kernels' semantics (same guard), in `digits`-digit arithmetic,
/// rounded to double.
runtime::EvalResult EvaluateQuantity(const DerivedModel& model, const Quantity& q, const runtime::EvalInputs& in,
                                     int digits = 30);

}  // namespace locogen::gen
