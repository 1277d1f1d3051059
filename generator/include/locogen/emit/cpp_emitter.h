// C++ emitter: straight-line, CSE'd, templated kernels from the IR (STYLE.md section 5).
//
// CSE: the IR is hash-consed, so a subexpression reached from two places is one node; the
// emitter gives every node with more than one use (and every transcendental call and division)
// a `const Scalar tN` temporary, numbered in emission (post-)order, which follows the IR's
// canonical operand order. Nothing depends on GiNaC's term order, so output is byte-identical
// across runs.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "locogen/ir/expr.h"
#include "locogen/model/derived_model.h"

namespace locogen::gen {

/// Operation counts of emitted code.
struct OpCounts {
  int add = 0;    ///< additions, subtractions, negations
  int mul = 0;
  int div = 0;
  int trig = 0;   ///< sin, cos, tan
  int other = 0;  ///< sqrt, exp, log, abs, pow
  std::string ToString() const;
};

/// Straight-line code for `roots`: `lines` define temporaries, `roots[i]` is an expression
/// (usually a temporary name or a short inline expression).
struct StraightLine {
  std::vector<std::string> lines;
  std::vector<std::string> roots;
  OpCounts ops;
};

/// `var_name` maps an IR variable to its C++ expression. Nodes in `force_temps` always get a
/// temporary (e.g. guard factors that are tested and then reused).
StraightLine EmitStraightLine(ir::Graph& g, const std::vector<ir::Expr>& roots,
                              const std::function<std::string(int)>& var_name,
                              const std::vector<ir::Expr>& force_temps = {},
                              const std::string& temp_prefix = "t");

/// A C++ literal for a rational constant of type Scalar: Scalar(2), Scalar(0.5), (Scalar(1) / Scalar(3)).
std::string CppLiteral(const GiNaC::numeric& v);

struct EmitOptions {
  std::string spec_path;    ///< as shown in headers (relative to the project root)
  std::string spec_sha256;  ///< of the spec file's bytes
};

struct GeneratedFile {
  std::string name;  ///< relative to the output directory, e.g. "three_link_snake_kernels.h"
  std::string contents;
};

/// <model>_kernels.h, <model>_kernels-inl.h, <model>_kernels.cpp
std::vector<GeneratedFile> EmitCpp(DerivedModel& model, const EmitOptions& options);

}  // namespace locogen::gen
