// The derived model: every quantity of a spec as kernel IR, ready for the emitters and the
// in-process evaluator. This is where the stages are chained; each stage is a pure function.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "locogen/brackets/brackets.h"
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
  /// A quantity computed from another one's kernel output instead of a kernel of its own:
  /// `derived_from` names the source quantity; postprocess "singular-values" gives the singular
  /// values (descending, Eigen's JacobiSVD) of the source's 3 x M matrix.
  std::string derived_from;
  std::string postprocess;
  bool has_kernel() const { return derived_from.empty(); }
  /// Exact rational closed form (simplified, factored) rather than a DAG built on another
  /// quantity's IR (e.g. brackets differentiated on K for large models).
  bool closed_form = true;
  /// How the quantity is defined, in TeX (printed when its entries are too large to print).
  std::string definition;
  bool divides() const { return !guard.empty(); }
  /// For a scalar formed on the IR whose value can cancel (a cofactor expansion): a bound on the
  /// magnitude of its terms (prod of the columns' 1-norms). The kernel evaluates in the wider type
  /// where |value| < 0.01 * bound. -1: none.
  ir::Expr cancellation_bound = -1;
};

/// One factor of the constraint determinant: the configurations where it vanishes.
struct SingularCondition {
  ir::Expr factor;
  std::string text;   ///< e.g. "alpha1 - alpha2 = 0 (mod 2 pi)", or "<polynomial> = 0"
  std::string latex;  ///< e.g. "\\alpha_{1} - \\alpha_{2} \\equiv 0 \\pmod{2\\pi}"; empty for polynomials
};

struct DerivedModel {
  std::unique_ptr<ModelSpec> spec;
  std::unique_ptr<Context> ctx;
  Kinematics kinematics;
  Constraints constraints;
  Connection connection;
  Brackets brackets;  ///< closed-form brackets (empty when derived on the IR instead)
  Factored determinant;
  ir::Expr determinant_expr = -1;
  std::vector<SingularCondition> singular_set;
  std::vector<Quantity> quantities;

  const Quantity* Find(const std::string& name) const;
  ir::Graph& graph() { return ctx->graph(); }
  const ir::Graph& graph() const { return ctx->graph(); }
};

struct DeriveOptions {
  /// Lie bracket depth for the rank test: 0 = automatic (2 for two shape variables, else 1).
  int bracket_depth = 0;
};

/// Runs every stage. Throws SpecError for unsupported systems (see ComputeConstraints).
DerivedModel Derive(ModelSpec spec, const DeriveOptions& options = {});

}  // namespace locogen::gen
