// Where a factor of the constraint determinant vanishes at the default parameters, sampled on the
// shape torus: the singular set's description for a reader. A polynomial condition "f = 0" says
// little; "at the default parameters it has no zero (the smallest |f| is 0.0016, at phi = 1.62 ...)"
// or "at the default parameters it vanishes at phi = -1.571, 1.571" says what a user needs. Numeric, in double: a
// statement about the default parameters only (the symbolic condition stays the truth for any parameters). Internal to
// constraints.cpp.
#pragma once

#include <string>
#include <vector>

#include "locogen/ir/expr.h"
#include "locogen/symbolic/context.h"

namespace locogen::gen {

struct ZeroSet {
  bool evaluated = false;   ///< false: the factor has an operation the sampler does not evaluate
  std::vector<int> shape;   ///< the shape variables the factor depends on
  std::size_t samples = 0;  ///< grid points (per dimension: samples^(1 / shape.size()))
  int per_dim = 0;
  bool vanishes = false;
  bool changes_sign = false;
  double min_abs = 0;                       ///< the smallest |f| found (grid and local refinement)
  double max_abs = 0;                       ///< the largest |f| on the grid
  std::vector<double> at_min;               ///< where (one value per variable of `shape`)
  std::vector<double> at_zero;              ///< a zero (one value per variable of `shape`), if it vanishes
  std::vector<double> roots;                ///< one variable: every zero in [-pi, pi) found
  std::vector<std::vector<double>> points;  ///< several variables: the zeros found at local minima of |f|
  bool roots_truncated = false;
};

/// Samples `factor` over the shape torus at the default parameters: a grid of at most 65536
/// points, sign changes bisected, local minima of |f| refined (a zero of even order counts when
/// the refined |f| is below 1e-9 of its largest value).
ZeroSet SampleZeroSet(const Context& ctx, const ir::Graph& g, ir::Expr factor);

/// The sentence on the zero set: plain text (variable names) or TeX (math-mode names).
std::string DescribeZeroSet(const Context& ctx, const ZeroSet& z, bool tex);

}  // namespace locogen::gen
