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

constexpr std::array kQuantities = {
#define LOCOGEN_QUANTITY(...) QuantityDecl{__VA_ARGS__},
#include "quantities.def"
#undef LOCOGEN_QUANTITY
};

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
