// The quantity catalogue: the one declaration of every quantity locogen derives (its id, CLI
// name, kernel function, one-line description, TeX symbol, extra inputs, the LaTeX section it is
// printed in, how it is printed and what it needs of a system), read from quantities.def. Stages
// build a quantity's entries and look its metadata up here; the registry of the generated code,
// `locogen models`, the LaTeX symbols and section titles, eval's applicability messages and the
// README's quantity table are all printed from this table (tests/generator/catalogue_test.cpp
// keeps the README in step). The table's order is the order of the kernels in the generated files.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>

namespace locogen::gen {

/// Sections of the LaTeX document, in document order.
enum class Section : std::uint8_t {
  kCoordinates,
  kConstraints,
  kReconstruction,
  kDeterminant,
  kBrackets,
  kCurvature,
  kDynamics,
  kGeometry,
};

/// The title of a LaTeX section.
const char* SectionTitle(Section section);

/// What a quantity needs of a system to apply: QuantityDecl::needs is a set of these, and
/// Unmet() names the first one a system lacks (in this order, the order `locogen eval` explains
/// them in).
enum Requirement : std::uint32_t {
  kNeedsNoDrift = 1u << 0,             ///< no momentum: the rank test of the control fields decides
  kNeedsBracketPair = 1u << 1,         ///< two shape variables or more (the Lie brackets)
  kNeedsPlanarShape = 1u << 2,         ///< exactly two shape variables (the 5 x 5 LARC determinant)
  kNeedsHeightPair = 1u << 3,          ///< two shape variables or more (a pair i < j)
  kNeedsMomentum = 1u << 4,            ///< fewer independent constraint rows than group directions
  kNeedsRows = 1u << 5,                ///< constraint rows (wheels)
  kNeedsKinematic = 1u << 6,           ///< a principally kinematic system (a formula for them only)
  kNeedsDynamics = 1u << 7,            ///< a Lagrangian (link masses and inertias, or given)
  kNeedsExactMomentumScale = 1u << 8,  ///< one momentum component whose sigma_rp is exact (a stage decides)
  kNeedsShape = 1u << 9,               ///< a shape variable
  kNeedsConnection = 1u << 10,         ///< K(r) exists: principally kinematic, or a Lagrangian
};

/// How the LaTeX document prints a quantity: QuantityDecl::latex is a set of these.
enum LatexFlag : std::uint32_t {
  /// Printed in terms of the quantities it is defined from (its relation, emit/latex/relations.cpp)
  /// where it has one, before trying a closed form.
  kRelationFirst = 1u << 0,
  /// A derivative stacked by shape variable (rows s i + a): printed as one block per d_i of the
  /// quantity whose symbol follows "\\partial" in its own.
  kStackedByShape = 1u << 1,
};

/// The facts of a system that decide which quantities apply.
struct SystemFacts {
  int shape_dim = 0;
  int constraint_rows = 0;  ///< k, independent Pfaffian rows
  int momentum_dim = 0;     ///< m = 3 - k
  bool dynamics = false;    ///< a Lagrangian
};

/// Quantity ids, one per catalogue row, in kernel order (QuantityId::kLocalConnection, ...).
enum class QuantityId : std::uint8_t {
#define LOCOGEN_QUANTITY(id, ...) k##id,
#include "locogen/catalogue/quantities.def"
#undef LOCOGEN_QUANTITY
};

struct QuantityDecl {
  QuantityId id;
  const char* name;         ///< CLI name, e.g. "local-connection"
  const char* description;  ///< one line (registry, `locogen models`, README)
  const char* symbol;       ///< its TeX symbol in the document, e.g. "\\mathbb{A}"
  std::uint32_t inputs;     ///< runtime::InputFlags beyond r and the parameters
  Section section;          ///< where the LaTeX document prints it
  std::uint32_t needs;      ///< Requirement flags: when the quantity applies
  std::uint32_t latex;      ///< LatexFlag flags: how the document prints it
  /// For a quantity without a kernel of its own: the quantity whose kernel output it is computed
  /// from (its singular values); nullptr otherwise.
  const char* derived_from = nullptr;
  /// A second description, for the one variant a stage may ask for: a user-supplied Lagrangian
  /// (lagrangian-matrix), or a system with momentum (fewer than three wheels); nullptr if none.
  const char* variant_description = nullptr;
  /// Inputs added for systems with momentum (runtime::kInputMomentum for the quantities that take
  /// the nonholonomic momentum p there).
  std::uint32_t momentum_inputs = 0;
  /// C++ kernel name, e.g. "LocalConnection" (the id); empty: no kernel of its own.
  const char* function = "";
};

/// Every quantity, in kernel order.
std::span<const QuantityDecl> Catalogue();

/// The declaration of `name`; throws std::logic_error for a name not in the catalogue.
const QuantityDecl& Declared(std::string_view name);
/// The declaration of a quantity id.
const QuantityDecl& Declared(QuantityId id);
/// The CLI name of a quantity id ("local-connection").
inline const char* NameOf(QuantityId id) { return Declared(id).name; }

/// The first requirement of `q` (in Requirement's order) that a system with these facts does
/// not meet; 0 if it meets them all (kNeedsExactMomentumScale aside, which the derivation
/// decides: a quantity needing it may be absent with every requirement met).
std::uint32_t Unmet(const QuantityDecl& q, const SystemFacts& facts);

/// Position of `name` in the catalogue; -1 if absent.
int CatalogueIndex(std::string_view name);

/// The README's quantity table (Markdown), one row per quantity: name and description.
std::string CatalogueMarkdownTable();

}  // namespace locogen::gen
