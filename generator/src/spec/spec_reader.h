// The reader of a spec's YAML document (internal to the spec library): YAML nodes -> ModelSpec.
// spec_reader.cpp has its building blocks (maps, strings, names, expressions and their values),
// spec_parser.cpp the document's structure, shape_variables.cpp the steering variables, rotors
// and axle angles, lagrangian.cpp the user-supplied Lagrangian.
#pragma once

#include <map>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <ginac/ginac.h>
#include <yaml-cpp/yaml.h>

#include "locogen/core/diagnostics.h"
#include "locogen/spec/model_spec.h"

#include "expression_scan.h"

namespace locogen::gen::spec_internal {

inline constexpr int kMinLinks = 1;  // a single body (joints: [])
inline constexpr int kMaxLinks = 12;
inline constexpr int kMaxSteering = 12;
inline constexpr int kMaxRotors = 12;
inline constexpr int kMaxWheelsPerLink = 12;
/// Shape variables of every kind: joints, steering variables, rotors.
inline constexpr int kMaxShape = kMaxLinks - 1 + kMaxSteering + kMaxRotors;

/// One key/value pair of a YAML map.
struct Entry {
  std::string key;
  YAML::Node value;
  SourceLoc key_loc;
  SourceLoc value_loc;  ///< the key's position when the value is empty (null)
};

/// A YAML map whose keys have been checked: scalars, unique, and from an allowed set. `loc` is the
/// map's position; its file is that of the keys and values too.
class MapView {
 public:
  MapView(const YAML::Node& node, SourceLoc loc, std::string context, const std::vector<std::string_view>& allowed);

  const Entry* Find(std::string_view key) const;
  /// The entry of `key`; SpecError "missing required key" at the map if there is none.
  const Entry& Require(std::string_view key) const;

  void set_context(std::string context) { context_ = std::move(context); }

 private:
  std::vector<Entry> entries_;
  SourceLoc loc_;
  std::string context_;
};

class SpecReader {
 public:
  explicit SpecReader(std::string path) : path_(std::move(path)) {}

  /// Reads the document `root` into `spec`; every problem is a SpecError at its node.
  void Read(const YAML::Node& root, ModelSpec& spec);

 private:
  // The document's parts (spec_parser.cpp, shape_variables.cpp, lagrangian.cpp).
  void ReadParameter(const YAML::Node& node, const SourceLoc& loc, ModelSpec& spec);
  void ReadJoint(const YAML::Node& node, const SourceLoc& loc, ModelSpec& spec);
  void ReadLink(const YAML::Node& node, const SourceLoc& loc, ModelSpec& spec);
  /// One wheel; `label` names it in messages ("wheel", "wheel 2"), `context` its link.
  Wheel ReadWheel(const YAML::Node& node, const SourceLoc& loc, const std::string& label, const std::string& context);
  /// A steering variable or rotor declaration: its name, TeX name and symbol.
  static const std::vector<std::string_view> kSteeringKeys, kRotorKeys;
  struct DeclaredShape {
    std::string name;
    std::string latex;
    GiNaC::ex symbol;
    Actuation actuation;
    SourceLoc loc;       ///< the entry
    SourceLoc name_loc;  ///< its name
  };
  /// The shape variables declared by the list `entry` (at most `limit` maps with keys from `keys`),
  /// each a `noun` ("rotor"; `plural` "rotors") in messages.
  std::vector<DeclaredShape> DeclareShapeList(const Entry& entry, const std::string& noun, const std::string& plural,
                                              int limit, const std::vector<std::string_view>& keys);
  void ReadSteeringList(const Entry& entry, ModelSpec& spec);
  /// A shape variable's `actuated`, `spring` and `damping` keys (`context` names it).
  Actuation ReadActuation(const MapView& m, const SourceLoc& loc, const std::string& context) const;
  /// `inputs:` (after BuildShape), or its default: the actuated shape variables in shape order.
  void ReadInputs(const Entry* entry, ModelSpec& spec) const;
  /// Rotors are read in two passes: their names (before the links, so that every expression
  /// knows them as shape variables), then their fields (after the links, which they name).
  void DeclareRotors(const Entry& entry, ModelSpec& spec);
  void ReadRotors(const Entry& entry, ModelSpec& spec);
  /// A wheel's axle angle: an integer combination of steering variables plus a parameter
  /// expression; marks the steering variables it turns.
  SpecExpr ReadAxleAngle(const Entry& entry, const std::string& what);
  /// Every steering variable must turn an axle (after the links).
  void CheckSteeringUsed() const;
  /// ModelSpec::shape from the joints, steering variables and rotors.
  static void BuildShape(ModelSpec& spec);
  void ReadBodyFrame(const Entry& entry, ModelSpec& spec);
  void ReadLagrangian(const Entry& entry, ModelSpec& spec);
  void CheckSymmetric(const BodyLagrangian& lag) const;
  void CheckSemidefinite(const BodyLagrangian& lag, const SourceLoc& loc) const;

  // Building blocks (spec_reader.cpp).
  SourceLoc Loc(const YAML::Node& node, const SourceLoc& fallback) const;
  /// `node` as a map with keys from `allowed`; `what` names it in "WHAT must be a map".
  MapView ViewMap(const YAML::Node& node, const SourceLoc& loc, const std::string& what, std::string context,
                  const std::vector<std::string_view>& allowed) const;
  const YAML::Node& RequireList(const Entry& entry) const;
  std::string ReadString(const Entry& entry) const;
  /// A one-line text field (description, unit, latex) that the emitters copy into C++ comments,
  /// string literals and LaTeX.
  std::string ReadText(const Entry& entry, bool latex = false) const;
  /// An identifier; `symbol` names (parameters, shape variables) must also not be reserved.
  std::string ReadName(const Entry& entry, bool symbol) const;
  /// Adds a parameter or shape variable to the shared namespace.
  void Declare(const std::string& name, const std::string& kind, const SourceLoc& loc);
  /// The symbol (realsymbol) of a declared shape variable, added in shape order.
  GiNaC::ex AddShapeSymbol(const std::string& name, const std::string& latex);
  /// An expression over the parameters and, if `allow_shape`, the shape variables; `what` names
  /// the node in "WHAT must be an expression", `field` the quantity in "FIELD may depend on
  /// parameters only". Steering variables are allowed only with `allow_shape` (and in axle angles,
  /// ReadAxleAngle).
  SpecExpr ReadExpr(const YAML::Node& node, const SourceLoc& loc, const std::string& what, const std::string& field,
                    bool allow_shape) const;
  SpecExpr ReadExpr(const Entry& entry, const std::string& field, bool allow_shape) const;
  /// `node` parsed over `symbols` (the names in `forbidden` give their own error).
  SpecExpr ParseNode(const YAML::Node& node, const SourceLoc& loc, const std::string& what,
                     const std::map<std::string, GiNaC::ex>& symbols, const ForbiddenNames& forbidden) const;
  /// The errors for the shape variables in an expression of `field`, which may depend on the
  /// parameters only (and, if `steering`, on the steering variables).
  ForbiddenNames ForbiddenShapeVariables(const std::string& field, bool steering) const;
  bool IsSteering(const std::string& name) const;
  static SpecExpr DefaultExpr(const SourceLoc& loc);
  /// The value of a parameter-only expression at the default parameters; finite and real.
  GiNaC::numeric Evaluate(const SpecExpr& e, const std::string& what) const;
  void CheckPositive(const SpecExpr& e, const std::string& what) const;
  void CheckNonnegative(const SpecExpr& e, const std::string& what) const;
  bool DependsOnShape(const GiNaC::ex& e) const;

  std::string path_;
  std::map<std::string, GiNaC::ex> param_symbols_;
  std::map<std::string, GiNaC::ex> all_symbols_;                       // parameters and shape variables
  std::map<std::string, std::pair<std::string, SourceLoc>> declared_;  // name -> (kind, loc)
  std::vector<std::string> shape_names_;                               // every kind, in shape order
  std::vector<GiNaC::ex> shape_symbols_;
  struct SteeringState {
    std::string name;
    GiNaC::ex symbol;
    SourceLoc name_loc;
    bool used = false;  // turns some axle
  };
  std::vector<SteeringState> steering_;  // spec order
  std::map<std::string, SourceLoc> link_names_;
  GiNaC::exmap defaults_;  // parameter symbol -> default, as a (long) float
};

/// A value for messages: the double, or the long float when it is below the double range.
std::string FormatValue(const GiNaC::numeric& num);

}  // namespace locogen::gen::spec_internal
