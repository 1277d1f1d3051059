// Small fixed-size vectors of kernel IR (their formulas: symbolic/algebra.h, written once for
// the ring and the IR).
#pragma once

#include <array>

#include "locogen/ir/expr.h"

namespace locogen::gen::ir {

using Vec3 = std::array<Expr, 3>;

}  // namespace locogen::gen::ir
