// One derived quantity: the kernel IR of its entries, the factors its kernel tests before it
// divides, and its metadata from the catalogue (catalogue/catalogue.h).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "locogen/catalogue/catalogue.h"
#include "locogen/ir/expr.h"
#include "locogen/symbolic/half_angle.h"

namespace locogen::gen {

/// One emitted quantity (one kernel).
struct Quantity {
  QuantityId id{};
  std::string name;         ///< CLI name: "local-connection"
  std::string function;     ///< C++ kernel name: "LocalConnection"
  std::string description;  ///< one line
  int rows = 1;
  int cols = 1;
  std::uint32_t inputs = 0;       ///< runtime::InputFlags beyond r and the parameters
  std::vector<ir::Expr> entries;  ///< row-major
  std::vector<Factor> guard;      ///< denominator factors; empty = never singular
  /// A quantity computed from another one's kernel output instead of a kernel of its own:
  /// `derived_from` names the source quantity; postprocess "singular-values" gives the singular
  /// values (descending) of the source's 3 x M matrix (runtime::SingularValues).
  std::string derived_from;
  std::string postprocess;
  bool has_kernel() const { return derived_from.empty(); }
  /// Exact rational closed form (simplified, factored) rather than a DAG built on another
  /// quantity's IR (e.g. brackets differentiated on K for large models).
  bool closed_form = true;
  bool divides() const { return !guard.empty(); }
  /// For a scalar formed on the IR whose value can cancel (a cofactor expansion): a bound on the
  /// magnitude of its terms (prod of the columns' 1-norms). The kernel evaluates in the wider type
  /// where |value| < 0.01 * bound. -1: none.
  ir::Expr cancellation_bound = -1;

  // ---- set by PrepareKernel (the emitters and the evaluator only read them) -------------------
  std::vector<ir::Expr> guard_scales;  ///< GuardScale of each guard factor
  /// Kernels that take shape velocities evaluate in the wider type next to the singular set:
  /// the constraint determinant's configuration-dependent factors, their scales, and the scale
  /// of each entry (the sum of |top-level terms|, for the cancellation test). Empty otherwise.
  std::vector<Factor> wider;
  std::vector<ir::Expr> wider_scales;
  std::vector<ir::Expr> entry_bounds;
};

/// A quantity of the catalogue with the given entries; `variant` selects the declaration's
/// variant description, `momentum` adds its momentum inputs (a system with momentum).
Quantity MakeQuantity(QuantityId id, int rows, int cols, RationalMatrix m, bool variant = false,
                      bool momentum = false);

/// prod_j sum_i |cols[j][i]|: bounds |det[cols]| and every term of its cofactor expansion.
ir::Expr ColumnNormBound(ir::Graph& g, const std::vector<std::vector<ir::Expr>>& cols);

/// Fills the kernel-support fields of q (guard scales; the wider-evaluation factors for kernels
/// that take shape velocities) from the model's factored constraint determinant.
void PrepareKernel(ir::Graph& g, const Factored& determinant, Quantity* q);

/// Checks a derivation's quantities against the catalogue's requirements (two independent
/// statements of which quantities a system has: the stages' and the catalogue's): every
/// quantity whose requirements the system meets is there, and no other (a quantity needing
/// kNeedsExactMomentumScale may be absent). Throws std::logic_error naming the first mismatch.
void CheckAgainstCatalogue(const std::vector<Quantity>& quantities, const SystemFacts& facts);

/// Sorts quantities into catalogue order (the order of the kernels in the generated files).
void SortByCatalogue(std::vector<Quantity>* quantities);

}  // namespace locogen::gen
