// The shape variables beyond the joints (docs/spec-format.md): steering variables, which turn
// wheel axles (an axle angle is an integer combination of them plus a parameter expression), and
// rotors (discs spinning on a link); and ModelSpec::shape, every shape variable in shape order.
#include <algorithm>
#include <array>
#include <cstddef>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "locogen/spec/source_text.h"
#include "locogen/spec/spec_parser.h"

#include "spec_reader.h"

namespace locogen::gen::spec_internal {

namespace {

/// At most this many steering angles turn one axle (the sum of the coefficients' magnitudes):
/// each one raises the degree of the axle direction in the half-angle tangents by two.
constexpr int kMaxSteeringTurns = 6;

/// Why an axle angle is not an integer combination of the steering variables plus a parameter
/// expression: the steering variable concerned (index in spec order) and the reason. The lowest
/// (index, reason) is reported, so that the message does not depend on GiNaC's term order.
struct Failure {
  int steering = 0;
  std::string why;
  bool operator<(const Failure& o) const { return std::pair(steering, why) < std::pair(o.steering, o.why); }
};

/// Splits an axle angle into sum_k n_k s_k + rest (s_k the steering symbols, n_k numbers, rest
/// free of them), term by term: a steering variable may appear only as a term or a numeric
/// multiple of one.
class AxleSplit {
 public:
  AxleSplit(const std::vector<GiNaC::ex>& symbols, const std::vector<std::string>& names)
      : coefficients(symbols.size(), GiNaC::numeric(0)), symbols_(symbols), names_(names) {}

  /// Adds factor * e to the split; the failure if e is not of that form.
  std::optional<Failure> Split(const GiNaC::ex& e, const GiNaC::numeric& factor) {
    const int k = FirstSteering(e);
    if (k < 0) {
      rest += factor * e;
      return std::nullopt;
    }
    const std::string name = "'" + names_[static_cast<std::size_t>(k)] + "'";
    if (GiNaC::is_a<GiNaC::symbol>(e)) {
      coefficients[static_cast<std::size_t>(k)] += factor;
      return std::nullopt;
    }
    if (GiNaC::is_a<GiNaC::add>(e)) {
      std::optional<Failure> first;
      for (std::size_t i = 0; i < e.nops(); ++i) {
        std::optional<Failure> f = Split(e.op(i), factor);
        if (f && (!first || *f < *first)) first = std::move(f);
      }
      return first;
    }
    if (GiNaC::is_a<GiNaC::mul>(e)) {
      GiNaC::numeric coefficient = factor;
      std::vector<GiNaC::ex> dependent;
      bool constant = true;
      for (std::size_t i = 0; i < e.nops(); ++i) {
        if (FirstSteering(e.op(i)) >= 0) {
          dependent.push_back(e.op(i));
        } else if (GiNaC::is_a<GiNaC::numeric>(e.op(i))) {
          coefficient *= GiNaC::ex_to<GiNaC::numeric>(e.op(i));
        } else {
          constant = false;
        }
      }
      if (dependent.size() > 1) return Failure{k, name + " is multiplied by an expression in a steering variable"};
      if (!constant) return Failure{k, "the coefficient of " + name + " is not a constant integer"};
      return Split(dependent.front(), coefficient);
    }
    if (GiNaC::is_a<GiNaC::power>(e)) return Failure{k, name + " appears in a power or a denominator"};
    if (GiNaC::is_a<GiNaC::function>(e)) {
      return Failure{k, name + " appears inside " + GiNaC::ex_to<GiNaC::function>(e).get_name() + "()"};
    }
    return Failure{k, name + " appears in an unsupported form"};
  }

  std::vector<GiNaC::numeric> coefficients;  ///< n_k, in spec order
  GiNaC::ex rest = 0;

 private:
  /// The first steering variable (spec order) that `e` contains, or -1.
  int FirstSteering(const GiNaC::ex& e) const {
    for (std::size_t k = 0; k < symbols_.size(); ++k) {
      if (e.has(symbols_[k])) return static_cast<int>(k);
    }
    return -1;
  }

  const std::vector<GiNaC::ex>& symbols_;
  const std::vector<std::string>& names_;
};

}  // namespace

const std::vector<std::string_view> SpecReader::kSteeringKeys = {"name", "latex", "actuated", "spring", "damping"};
const std::vector<std::string_view> SpecReader::kRotorKeys = {"name",  "link",     "position", "inertia",
                                                              "latex", "actuated", "spring",   "damping"};

std::vector<SpecReader::DeclaredShape> SpecReader::DeclareShapeList(const Entry& entry, const std::string& noun,
                                                                    const std::string& plural, int limit,
                                                                    const std::vector<std::string_view>& keys) {
  const YAML::Node& list = RequireList(entry);
  if (list.size() > static_cast<std::size_t>(limit)) {
    throw SpecError(entry.key_loc, "too many " + plural + " (" + std::to_string(list.size()) + "); at most " +
                                       std::to_string(limit) + " are supported");
  }
  std::vector<DeclaredShape> out;
  for (const YAML::Node& item : list) {
    DeclaredShape v;
    v.loc = Loc(item, entry.value_loc);
    MapView m = ViewMap(item, v.loc, "each entry of '" + entry.key + "'", noun, keys);
    const Entry& name = m.Require("name");
    v.name = ReadName(name, /*symbol=*/true);
    v.name_loc = name.value_loc;
    m.set_context(noun + " '" + v.name + "'");
    Declare(v.name, "a " + noun, name.value_loc);
    v.latex = DefaultLatexName(v.name);
    if (const Entry* e = m.Find("latex")) v.latex = ReadText(*e, /*latex=*/true);
    v.symbol = AddShapeSymbol(v.name, v.latex);
    v.actuation = ReadActuation(m, v.loc, noun + " '" + v.name + "'");
    out.push_back(std::move(v));
  }
  return out;
}

void SpecReader::ReadSteeringList(const Entry& entry, ModelSpec& spec) {
  for (DeclaredShape& v :
       DeclareShapeList(entry, "steering variable", "steering variables", kMaxSteering, kSteeringKeys)) {
    steering_.push_back({v.name, v.symbol, v.name_loc});
    spec.steering.push_back({std::move(v.name), std::move(v.latex), v.symbol, std::move(v.actuation), v.loc});
  }
}

void SpecReader::DeclareRotors(const Entry& entry, ModelSpec& spec) {
  for (DeclaredShape& v : DeclareShapeList(entry, "rotor", "rotors", kMaxRotors, kRotorKeys)) {
    Rotor r;
    r.name = std::move(v.name);
    r.latex = std::move(v.latex);
    r.symbol = v.symbol;
    r.actuation = std::move(v.actuation);
    r.loc = v.loc;
    spec.rotors.push_back(std::move(r));
  }
}

void SpecReader::ReadRotors(const Entry& entry, ModelSpec& spec) {
  std::size_t i = 0;
  for (const YAML::Node& item : entry.value) {
    Rotor& r = spec.rotors[i++];
    const std::string context = "rotor '" + r.name + "'";
    const MapView m(item, r.loc, context, kRotorKeys);
    const Entry& link = m.Require("link");
    const std::string link_name = ReadString(link);
    const auto it =
        std::find_if(spec.links.begin(), spec.links.end(), [&](const Link& l) { return l.name == link_name; });
    if (it == spec.links.end()) {
      std::vector<std::string> names;
      for (const Link& l : spec.links) names.push_back(l.name);
      throw SpecError(link.value_loc, "unknown link '" + Excerpt(link_name) + "' for " + context +
                                          "; the links are: " + Join(names, ", "));
    }
    r.link_index = static_cast<int>(it - spec.links.begin());
    const Entry* position = m.Find("position");
    r.position = position != nullptr ? ReadExpr(*position, "rotor position", false) : DefaultExpr(r.loc);
    Evaluate(r.position, context + ": position");
    r.inertia = ReadExpr(m.Require("inertia"), "rotor inertia", false);
    CheckNonnegative(r.inertia, context + ": inertia");
  }
}

SpecExpr SpecReader::ReadAxleAngle(const Entry& entry, const std::string& what) {
  const std::string field = "wheel axle_angle";
  if (steering_.empty()) {  // a parameter expression, as every other
    SpecExpr e = ReadExpr(entry, field, false);
    Evaluate(e, what);
    return e;
  }
  std::map<std::string, GiNaC::ex> symbols = param_symbols_;
  std::vector<GiNaC::ex> steering_symbols;
  std::vector<std::string> steering_names;
  for (const SteeringState& s : steering_) {
    symbols[s.name] = s.symbol;
    steering_symbols.push_back(s.symbol);
    steering_names.push_back(s.name);
  }
  SpecExpr e = ParseNode(entry.value, entry.value_loc, "'" + entry.key + "'", symbols,
                         ForbiddenShapeVariables(field, /*steering=*/true));
  const std::string shown = what + " '" + Excerpt(e.text) + "'";
  auto fail = [&](const std::string& why) {
    throw SpecError(e.loc, shown +
                               " is not an integer combination of steering variables plus a parameter expression "
                               "(such as 'beta + phi' or '2*phi - psi'): " +
                               why);
  };
  AxleSplit split(steering_symbols, steering_names);
  if (const std::optional<Failure> f = split.Split(e.value, 1)) fail(f->why);
  if (std::none_of(split.coefficients.begin(), split.coefficients.end(),
                   [](const GiNaC::numeric& n) { return !n.is_zero(); })) {
    Evaluate(e, what);  // the steering variables cancel (phi - phi): a parameter expression
    return e;
  }
  GiNaC::numeric turns = 0;
  GiNaC::ex value = split.rest;
  for (std::size_t k = 0; k < steering_.size(); ++k) {
    const GiNaC::numeric& n = split.coefficients[k];
    if (n.is_zero()) continue;
    if (!n.is_integer()) {
      std::ostringstream os;
      os << n;
      fail("the coefficient of '" + steering_[k].name + "' is " + os.str() + ", not an integer");
    }
    turns += GiNaC::abs(n);
    value += n * steering_symbols[k];
    steering_[k].used = true;
  }
  if (turns > kMaxSteeringTurns) {
    const std::string count = turns > 1000 ? std::string("more than 1000") : std::to_string(turns.to_int());
    throw SpecError(e.loc, shown + " turns its axle by " + count +
                               " steering angles (the sum of the coefficients' magnitudes); at most " +
                               std::to_string(kMaxSteeringTurns) + " are supported");
  }
  Evaluate(SpecExpr{e.text, split.rest, e.loc}, what);
  e.value = value;
  return e;
}

void SpecReader::CheckSteeringUsed() const {
  for (const SteeringState& s : steering_) {
    if (!s.used) {
      throw SpecError(s.name_loc, "steering variable '" + s.name +
                                      "' turns no axle: no wheel's axle_angle depends on "
                                      "it (write e.g. 'axle_angle: " +
                                      s.name + "' on a wheel)");
    }
  }
}

void SpecReader::BuildShape(ModelSpec& spec) {
  spec.shape.clear();
  for (std::size_t j = 0; j < spec.joints.size(); ++j) {
    const Joint& v = spec.joints[j];
    spec.shape.push_back({ShapeKind::kJoint, static_cast<int>(j), v.name, v.latex, v.symbol, v.loc, v.actuation});
  }
  for (std::size_t j = 0; j < spec.steering.size(); ++j) {
    const Steering& v = spec.steering[j];
    spec.shape.push_back({ShapeKind::kSteering, static_cast<int>(j), v.name, v.latex, v.symbol, v.loc, v.actuation});
  }
  for (std::size_t j = 0; j < spec.rotors.size(); ++j) {
    const Rotor& v = spec.rotors[j];
    spec.shape.push_back({ShapeKind::kRotor, static_cast<int>(j), v.name, v.latex, v.symbol, v.loc, v.actuation});
  }
}

Actuation SpecReader::ReadActuation(const MapView& m, const SourceLoc& loc, const std::string& context) const {
  Actuation a;
  a.loc = loc;
  if (const Entry* e = m.Find("actuated")) {
    const std::string v = e->value.IsScalar() ? e->value.Scalar() : std::string();
    if (v != "true" && v != "false") {
      throw SpecError(e->value_loc, context + ": actuated must be true or false, got " +
                                        (e->value.IsScalar() ? "'" + Excerpt(v) + "'" : DescribeNode(e->value)));
    }
    a.actuated = v == "true";
    a.loc = e->key_loc;
  }
  const Entry* spring = m.Find("spring");
  const Entry* damping = m.Find("damping");
  for (const Entry* e : {spring, damping}) {
    if (e != nullptr && a.actuated) {
      throw SpecError(e->key_loc, context + ": '" + e->key +
                                      "' acts on a passive shape variable: add 'actuated: false' (an input is "
                                      "prescribed, so a spring or damper on it would change nothing)");
    }
  }
  if (spring != nullptr) {
    const std::string what = context + ": spring";
    const MapView s = ViewMap(spring->value, spring->value_loc, "'spring'", what, {"stiffness", "rest"});
    a.stiffness = ReadExpr(s.Require("stiffness"), "spring stiffness", false);
    CheckNonnegative(*a.stiffness, what + " stiffness");
    a.rest = s.Find("rest") != nullptr ? ReadExpr(*s.Find("rest"), "spring rest angle", false)
                                       : DefaultExpr(spring->value_loc);
    Evaluate(*a.rest, what + " rest angle");
  }
  if (damping != nullptr) {
    a.damping = ReadExpr(*damping, "damping", false);
    CheckNonnegative(*a.damping, context + ": damping");
  }
  return a;
}

void SpecReader::ReadInputs(const Entry* entry, ModelSpec& spec) const {
  spec.inputs.clear();
  if (entry == nullptr) {
    for (std::size_t j = 0; j < spec.shape.size(); ++j) {
      if (spec.shape[j].actuation.actuated) {
        spec.inputs.push_back({Input::Kind::kShape, static_cast<int>(j), spec.shape[j].loc});
      }
    }
    return;
  }
  static constexpr std::array<std::pair<std::string_view, ShapeKind>, 3> kKinds{
      {{"joint", ShapeKind::kJoint}, {"steering", ShapeKind::kSteering}, {"rotor", ShapeKind::kRotor}}};
  static constexpr std::array<std::string_view, 3> kComponents{"x", "y", "theta"};
  for (const YAML::Node& item : RequireList(*entry)) {
    const SourceLoc loc = Loc(item, entry->value_loc);
    const MapView m(item, loc, "each entry of 'inputs'", {"joint", "steering", "rotor", "body_velocity"});
    std::vector<const Entry*> given;
    for (std::string_view key : {"joint", "steering", "rotor", "body_velocity"}) {
      if (const Entry* e = m.Find(key)) given.push_back(e);
    }
    if (given.size() != 1) {
      throw SpecError(loc,
                      "each entry of 'inputs' names one input: {joint: NAME}, {steering: NAME}, {rotor: NAME} "
                      "or {body_velocity: x | y | theta}");
    }
    const Entry& e = *given[0];
    const std::string value = ReadString(e);
    Input in;
    in.loc = e.value_loc;
    if (e.key == "body_velocity") {
      const auto it = std::find(kComponents.begin(), kComponents.end(), value);
      if (it == kComponents.end()) {
        throw SpecError(e.value_loc, "body_velocity must be x, y or theta, got '" + Excerpt(value) + "'");
      }
      in.kind = Input::Kind::kBodyVelocity;
      in.index = static_cast<int>(it - kComponents.begin());
    } else {
      const ShapeKind kind =
          std::find_if(kKinds.begin(), kKinds.end(), [&](const auto& k) { return k.first == e.key; })->second;
      const auto v = std::find_if(spec.shape.begin(), spec.shape.end(),
                                  [&](const ShapeVariable& x) { return x.kind == kind && x.name == value; });
      if (v == spec.shape.end()) {
        std::vector<std::string> names;
        for (const ShapeVariable& x : spec.shape) {
          if (x.kind == kind) names.push_back(x.name);
        }
        throw SpecError(e.value_loc, "unknown " + e.key + " '" + Excerpt(value) + "' in inputs" +
                                         (names.empty() ? " (the spec has none)"
                                                        : "; the " + e.key + "s are: " + Join(names, ", ")));
      }
      if (!v->actuation.actuated) {
        throw SpecError(e.value_loc, "shape variable '" + value +
                                         "' is passive (actuated: false): an input is prescribed, so it cannot be one");
      }
      in.index = static_cast<int>(v - spec.shape.begin());
    }
    for (const Input& before : spec.inputs) {
      if (before.kind == in.kind && before.index == in.index) {
        throw SpecError(e.value_loc, "input '" + value + "' is listed twice");
      }
    }
    spec.inputs.push_back(in);
  }
  for (std::size_t j = 0; j < spec.shape.size(); ++j) {
    const bool listed = std::any_of(spec.inputs.begin(), spec.inputs.end(), [j](const Input& in) {
      return in.kind == Input::Kind::kShape && in.index == static_cast<int>(j);
    });
    if (spec.shape[j].actuation.actuated && !listed) {
      throw SpecError(entry->key_loc, "shape variable '" + spec.shape[j].name +
                                          "' is actuated but not in inputs: list it, or mark it 'actuated: false'");
    }
  }
}

}  // namespace locogen::gen::spec_internal
