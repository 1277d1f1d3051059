// The body of one kernel: guard tests, the wider-evaluation branches and the straight-line code of
// its entries, and the C++ names and types the file emitter declares it with. Internal to the
// C++ emitter.
#pragma once

#include <string>

#include "locogen/emit/straight_line.h"
#include "locogen/pipeline/derived_model.h"

namespace locogen::gen {

/// The wider-evaluation switch of the velocity kernels (docs/accuracy.md, "Wider evaluation").
extern const char* const kWiderBelow;

struct KernelBody {
  std::string code;
  OpCounts ops;
};

/// The kernel of q; `g` is a scratch copy of the model's graph (the printer interns helper nodes).
KernelBody EmitKernel(const DerivedModel& m, ir::Graph& g, const Quantity& q);

bool IsScalar(const Quantity& q);
/// Eigen::Matrix<Scalar, rows, cols[, Eigen::RowMajor]>
std::string MatrixType(const Quantity& q, bool row_major);
/// The output type alias of a kernel, e.g. "LocalConnectionType".
std::string TypeName(const Quantity& q);
/// "larc-singular-values" -> "LarcSingularValues"
std::string Camel(const std::string& name);
/// The kernel's declaration (`declaration`) or definition head (qualifier "Kernels<Scalar>::").
std::string Signature(const Quantity& q, bool declaration, const std::string& qualifier);

}  // namespace locogen::gen
