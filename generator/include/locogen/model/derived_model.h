// The derived model: every quantity of a spec as kernel IR, ready for the emitters and the
// in-process evaluator. This is where the stages are chained; each stage is a pure function.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "locogen/connection/connection.h"
#include "locogen/constraints/constraints.h"
#include "locogen/ir/expr.h"
#include "locogen/kinematics/kinematics.h"
#include "locogen/spec/model_spec.h"
#include "locogen/symbolic/context.h"
#include "locogen/symbolic/half_angle.h"

namespace locogen::gen {

/// One emitted quantity (one kernel).
struct Quantity {
  std::string name;         ///< CLI name: "local-connection"
  std::string function;     ///< C++ kernel name: "LocalConnection"
  std::string description;  ///< one line
  std::string symbol;       ///< TeX symbol, e.g. "\\mathbb{A}(r)"
  int rows = 1;
  int cols = 1;
  std::uint32_t inputs = 0;        ///< runtime::InputFlags beyond r and the parameters
  std::vector<ir::Expr> entries;   ///< row-major
  std::vector<Factor> guard;       ///< denominator factors; empty = never singular
  bool divides() const { return !guard.empty(); }
};

/// One factor of the constraint determinant: the configurations where it vanishes.
struct SingularCondition {
  ir::Expr factor;
  std::string text;   ///< e.g. "alpha1 - alpha2 = 0 (mod 2 pi)"
  std::string latex;  ///< e.g. "\\alpha_{1} - \\alpha_{2} \\equiv 0 \\pmod{2\\pi}"
};

struct DerivedModel {
  std::unique_ptr<ModelSpec> spec;
  std::unique_ptr<Context> ctx;
  Kinematics kinematics;
  Constraints constraints;
  Connection connection;
  Factored determinant;
  ir::Expr determinant_expr = -1;
  std::vector<SingularCondition> singular_set;
  std::vector<Quantity> quantities;

  const Quantity* Find(const std::string& name) const;
  ir::Graph& graph() { return ctx->graph(); }
  const ir::Graph& graph() const { return ctx->graph(); }
};

/// Runs every stage. Throws SpecError for unsupported systems (see ComputeConstraints).
DerivedModel Derive(ModelSpec spec);

}  // namespace locogen::gen
