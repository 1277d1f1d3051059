#include "locogen/catalogue/quantity.h"

#include <algorithm>
#include <stdexcept>

#include "locogen/runtime/model.h"

namespace locogen::gen {

Quantity MakeQuantity(QuantityId id, int rows, int cols, RationalMatrix m, bool variant, bool momentum) {
  const QuantityDecl& d = Declared(id);
  Quantity q;
  q.id = id;
  q.name = d.name;
  q.function = d.function;
  q.description = variant && d.variant_description != nullptr ? d.variant_description : d.description;
  q.rows = rows;
  q.cols = cols;
  q.inputs = d.inputs | (momentum ? d.momentum_inputs : 0);
  q.entries = std::move(m.entries);
  q.guard = std::move(m.guard);
  if (d.derived_from != nullptr) {
    q.derived_from = d.derived_from;
    q.postprocess = "singular-values";
  }
  return q;
}

ir::Expr ColumnNormBound(ir::Graph& g, const std::vector<std::vector<ir::Expr>>& cols) {
  std::vector<ir::Expr> norms;
  for (const std::vector<ir::Expr>& c : cols) {
    std::vector<ir::Expr> terms;
    for (ir::Expr e : c) terms.push_back(g.Call(ir::Op::kAbs, e));
    norms.push_back(g.Add(std::move(terms)));
  }
  return g.Mul(std::move(norms));
}

void PrepareKernel(ir::Graph& g, const Factored& determinant, Quantity* q) {
  q->guard_scales.clear();
  for (const Factor& f : q->guard) q->guard_scales.push_back(GuardScale(g, f));
  q->wider.clear();
  q->wider_scales.clear();
  q->entry_bounds.clear();
  if (!q->has_kernel() || !q->divides() || (q->inputs & runtime::kInputShapeVelocity) == 0) return;
  for (const Factor& f : determinant.factors) {
    if (!f.positive) q->wider.push_back(f);
  }
  for (const Factor& f : q->wider) q->wider_scales.push_back(GuardScale(g, f));
  if (q->wider.empty()) return;
  for (ir::Expr e : q->entries) q->entry_bounds.push_back(GuardScale(g, Factor{e, 1, false, false}));
}

void CheckAgainstCatalogue(const std::vector<Quantity>& quantities, const SystemFacts& facts) {
  for (const QuantityDecl& d : Catalogue()) {
    const bool derived =
        std::any_of(quantities.begin(), quantities.end(), [&d](const Quantity& q) { return q.id == d.id; });
    const std::uint32_t unmet = Unmet(d, facts);
    const bool optional = (d.needs & kNeedsExactMomentumScale) != 0;
    if (derived && unmet != 0) {
      throw std::logic_error(std::string("internal error: quantity ") + d.name +
                             " was derived, but the catalogue's requirement " + std::to_string(unmet) + " is not met");
    }
    if (!derived && unmet == 0 && !optional) {
      throw std::logic_error(std::string("internal error: quantity ") + d.name +
                             " meets the catalogue's requirements but was not derived");
    }
  }
}

void SortByCatalogue(std::vector<Quantity>* quantities) {
  std::stable_sort(quantities->begin(), quantities->end(),
                   [](const Quantity& a, const Quantity& b) { return a.id < b.id; });
}

}  // namespace locogen::gen
