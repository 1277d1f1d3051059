#include "locogen/runtime/model.h"

namespace locogen::runtime {

const QuantityInfo* FindQuantity(const ModelInfo& model, std::string_view name) noexcept {
  for (const QuantityInfo& q : model.quantities) {
    if (name == q.name) return &q;
  }
  return nullptr;
}

int FindParameter(const ModelInfo& model, std::string_view name) noexcept {
  for (std::size_t i = 0; i < model.params.size(); ++i) {
    if (name == model.params[i].name) return static_cast<int>(i);
  }
  return -1;
}

const ModelInfo* FindModel(std::span<const ModelInfo* const> models, std::string_view name) noexcept {
  for (const ModelInfo* m : models) {
    if (name == m->name) return m;
  }
  return nullptr;
}

}  // namespace locogen::runtime
