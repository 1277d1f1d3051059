#include "locogen/catalogue/catalogue.h"

#include <array>
#include <stdexcept>

#include "locogen/runtime/model.h"

namespace locogen::gen {
namespace {

using runtime::kInputShapeAcceleration;
using runtime::kInputShapeVelocity;
using runtime::kInputTheta;
using runtime::kInputTorque;

constexpr std::uint32_t kVelocity = kInputShapeVelocity;
constexpr std::uint32_t kMomentum = runtime::kInputMomentum;

// A row of quantities.def: the kernel is named by the id unless the quantity is derived from
// another's kernel output.
constexpr QuantityDecl Row(QuantityId id, const char* function, const char* name, const char* description,
                           const char* symbol, std::uint32_t inputs, Section section, std::uint32_t needs,
                           std::uint32_t latex, const char* derived_from = nullptr,
                           const char* variant_description = nullptr, std::uint32_t momentum_inputs = 0) {
  return QuantityDecl{id,
                      name,
                      description,
                      symbol,
                      inputs,
                      section,
                      needs,
                      latex,
                      derived_from,
                      variant_description,
                      momentum_inputs,
                      derived_from == nullptr ? function : ""};
}

using enum Section;

constexpr std::array kQuantities = {
#define LOCOGEN_QUANTITY(id, ...) Row(QuantityId::k##id, #id, __VA_ARGS__),
#include "locogen/catalogue/quantities.def"
#undef LOCOGEN_QUANTITY
};

// The ids are the rows' positions.
constexpr bool IdsArePositions() {
  for (std::size_t i = 0; i < kQuantities.size(); ++i) {
    if (static_cast<std::size_t>(kQuantities[i].id) != i) return false;
  }
  return true;
}
static_assert(IdsArePositions());

// Whether a system with these facts meets one requirement.
bool Meets(std::uint32_t requirement, const SystemFacts& f) {
  switch (requirement) {
    case kNeedsNoDrift: return f.momentum_dim == 0;
    case kNeedsBracketPair:
    case kNeedsHeightPair: return f.shape_dim >= 2;
    case kNeedsPlanarShape: return f.shape_dim == 2;
    case kNeedsMomentum: return f.momentum_dim > 0;
    case kNeedsRows: return f.constraint_rows > 0;
    case kNeedsKinematic: return f.momentum_dim == 0;
    case kNeedsDynamics: return f.dynamics;
    case kNeedsExactMomentumScale: return f.momentum_dim == 1;
    case kNeedsShape: return f.shape_dim > 0;
    case kNeedsConnection: return f.momentum_dim == 0 || f.dynamics;
    default: return false;
  }
}

}  // namespace

const char* SectionTitle(Section section) {
  switch (section) {
    case Section::kCoordinates: return "Coordinates";
    case Section::kConstraints: return "Pfaffian constraints";
    case Section::kReconstruction: return "Reconstruction equation";
    case Section::kDeterminant: return "Constraint determinant and singular configurations";
    case Section::kBrackets: return "Control vector fields and Lie brackets";
    case Section::kCurvature: return "Curvature: height functions";
    case Section::kDynamics: return "Reduced base dynamics";
    case Section::kGeometry: return "Geometry";
  }
  return "";
}

std::span<const QuantityDecl> Catalogue() { return kQuantities; }

int CatalogueIndex(std::string_view name) {
  for (std::size_t i = 0; i < kQuantities.size(); ++i) {
    if (name == kQuantities[i].name) return static_cast<int>(i);
  }
  return -1;
}

const QuantityDecl& Declared(QuantityId id) { return kQuantities[static_cast<std::size_t>(id)]; }

std::uint32_t Unmet(const QuantityDecl& q, const SystemFacts& facts) {
  for (std::uint32_t bit = 1; bit != 0 && bit <= q.needs; bit <<= 1) {
    if ((q.needs & bit) != 0 && !Meets(bit, facts)) return bit;
  }
  return 0;
}

const QuantityDecl& Declared(std::string_view name) {
  const int i = CatalogueIndex(name);
  if (i < 0) throw std::logic_error("quantity '" + std::string(name) + "' is not in the catalogue");
  return kQuantities[static_cast<std::size_t>(i)];
}

std::string CatalogueMarkdownTable() {
  std::string out = "| quantity | kernel | meaning |\n|---|---|---|\n";
  for (const QuantityDecl& q : kQuantities) {
    out += std::string("| `") + q.name + "` | " +
           (q.derived_from == nullptr ? std::string("`") + q.function + "`"
                                      : std::string("(singular values of `") + q.derived_from + "`)") +
           " | " + q.description + " |\n";
  }
  return out;
}

}  // namespace locogen::gen
