// Spec parsing: YAML text -> validated ModelSpec. The contract is docs/spec-format.md; every
// problem is reported as a SpecError at the offending YAML node (1-based line and column).
// This file reads the document's structure (model, parameters, joints, links and their wheels,
// body frame); the building blocks are in spec_reader.cpp, steering variables, rotors and axle
// angles in shape_variables.cpp, expressions in expression*.cpp, names in names.cpp, the
// Lagrangian in lagrangian.cpp, and the file and YAML checks in source_text.cpp.
#include "locogen/spec/spec_parser.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <exception>
#include <limits>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

#include "locogen/spec/source_text.h"

#include "expression.h"
#include "names.h"
#include "spec_reader.h"

namespace locogen::gen {

int ModelSpec::num_wheels() const {
  int n = 0;
  for (const Link& l : links) n += static_cast<int>(l.wheels.size());
  return n;
}

namespace spec_internal {

namespace {

constexpr std::size_t kMaxParameters = 256;

/// A parameter default: a finite number. Returns the double and sets `exact` to its exact value.
double ReadDefault(const Entry& entry, const std::string& context, GiNaC::ex& exact) {
  if (!entry.value.IsScalar()) {
    throw SpecError(entry.value_loc, context + ": default must be a number, not " + DescribeNode(entry.value));
  }
  const std::string text = entry.value.Scalar();
  std::string lower;
  for (char c : text) lower += (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c;
  std::string_view body = lower;
  if (!body.empty() && (body.front() == '+' || body.front() == '-')) body.remove_prefix(1);
  if (body == ".inf" || body == "inf" || body == "infinity" || body == ".nan" || body == "nan") {
    throw SpecError(entry.value_loc, context + ": default must be a finite number, got '" + text + "'");
  }
  std::string_view digits = text;
  if (!digits.empty() && digits.front() == '+') digits.remove_prefix(1);
  double value = 0;
  const char* end = digits.data() + digits.size();
  const auto [ptr, ec] = std::from_chars(digits.data(), end, value);
  if (ec == std::errc::result_out_of_range) {
    throw SpecError(entry.value_loc, context + ": default '" + text + "' is out of range for a double");
  }
  if (ec != std::errc() || ptr != end || digits.empty()) {
    throw SpecError(entry.value_loc, context + ": default must be a number, got '" + Excerpt(text) + "'");
  }
  if (!std::isfinite(value)) {
    throw SpecError(entry.value_loc, context + ": default must be a finite number, got '" + text + "'");
  }
  if (value != 0 && std::abs(value) < std::numeric_limits<double>::min()) {
    throw SpecError(entry.value_loc,
                    context + ": default '" + Excerpt(text) + "' is below the normal double range (subnormal)");
  }
  try {
    exact = ParseSpecExpression(text, {}, {}, entry.value_loc);
    if (!GiNaC::is_a<GiNaC::numeric>(exact)) exact = GiNaC::numeric(value);
  } catch (const std::exception&) {
    exact = GiNaC::numeric(value);
  }
  return value;
}

}  // namespace

void SpecReader::Read(const YAML::Node& root, ModelSpec& spec) {
  const SourceLoc root_loc = Loc(root, SourceLoc{path_, 1, 1});
  spec.loc = root_loc;
  if (!root.IsMap()) {
    throw SpecError(root_loc,
                    "the spec must be a map with keys model, links, joints and body_frame, not " + DescribeNode(root));
  }
  const MapView top(root, root_loc, "model spec",
                    {"model", "description", "parameters", "links", "joints", "steering", "rotors", "inputs",
                     "body_frame", "lagrangian"});
  const Entry& model = top.Require("model");
  const Entry& links = top.Require("links");
  const Entry& joints = top.Require("joints");
  const Entry& body = top.Require("body_frame");

  spec.name = ReadName(model, /*symbol=*/false);
  if (const std::string problem = CheckModelName(spec.name); !problem.empty()) {
    throw SpecError(model.value_loc, problem);
  }
  if (const Entry* e = top.Find("description")) spec.description = ReadText(*e);
  spec.links_loc = links.key_loc;

  if (const Entry* e = top.Find("parameters")) {
    if (RequireList(*e).size() > kMaxParameters) {
      throw SpecError(e->key_loc, "too many parameters (" + std::to_string(e->value.size()) + "); at most " +
                                      std::to_string(kMaxParameters) + " are supported");
    }
    for (const YAML::Node& item : RequireList(*e)) {
      const SourceLoc loc = Loc(item, e->value_loc);
      if (!item.IsMap()) {
        throw SpecError(loc, "each entry of 'parameters' must be a map, not " + DescribeNode(item));
      }
      ReadParameter(item, loc, spec);
    }
  }

  const YAML::Node& link_list = RequireList(links);
  const auto num_links = static_cast<int>(link_list.size());
  if (num_links < kMinLinks) {
    throw SpecError(links.key_loc, "too few links (" + std::to_string(num_links) + "); at least " +
                                       std::to_string(kMinLinks) + " is needed");
  }
  if (num_links > kMaxLinks) {
    throw SpecError(links.key_loc, "too many links (" + std::to_string(num_links) + "); at most " +
                                       std::to_string(kMaxLinks) + " are supported");
  }
  if (RequireList(joints).size() > static_cast<std::size_t>(kMaxLinks - 1)) {
    throw SpecError(joints.key_loc, "too many joints (" + std::to_string(joints.value.size()) + "); at most " +
                                        std::to_string(kMaxLinks - 1) + " are supported (" + std::to_string(kMaxLinks) +
                                        " links)");
  }
  for (const YAML::Node& item : RequireList(joints)) {
    const SourceLoc loc = Loc(item, joints.value_loc);
    if (!item.IsMap()) {
      throw SpecError(loc, "each entry of 'joints' must be a map, not " + DescribeNode(item));
    }
    ReadJoint(item, loc, spec);
  }
  const Entry* steering = top.Find("steering");
  if (steering != nullptr) ReadSteeringList(*steering, spec);
  const Entry* rotors = top.Find("rotors");
  if (rotors != nullptr) DeclareRotors(*rotors, spec);

  for (const YAML::Node& item : link_list) {
    const SourceLoc loc = Loc(item, links.value_loc);
    if (!item.IsMap()) {
      throw SpecError(loc, "each entry of 'links' must be a map, not " + DescribeNode(item));
    }
    ReadLink(item, loc, spec);
  }
  if (spec.joints.size() != spec.links.size() - 1) {
    const std::size_t expected = spec.links.size() - 1;
    throw SpecError(joints.key_loc, "expected " + std::to_string(expected) + (expected == 1 ? " joint" : " joints") +
                                        " for " + std::to_string(spec.links.size()) +
                                        (spec.links.size() == 1 ? " link" : " links") + ", found " +
                                        std::to_string(spec.joints.size()) +
                                        (spec.joints.empty() ? " (joints: [] is for a single link)" : ""));
  }
  CheckSteeringUsed();
  if (rotors != nullptr) ReadRotors(*rotors, spec);
  BuildShape(spec);
  ReadInputs(top.Find("inputs"), spec);

  ReadBodyFrame(body, spec);
  if (const Entry* e = top.Find("lagrangian")) ReadLagrangian(*e, spec);
}

void SpecReader::ReadParameter(const YAML::Node& node, const SourceLoc& loc, ModelSpec& spec) {
  MapView m =
      ViewMap(node, loc, "a parameter", "parameter", {"name", "default", "unit", "description", "domain", "latex"});
  Parameter p;
  p.loc = loc;
  const Entry& name = m.Require("name");
  p.name = ReadName(name, /*symbol=*/true);
  if (const std::string problem = CheckParameterName(p.name); !problem.empty()) {
    throw SpecError(name.value_loc, problem);
  }
  const std::string context = "parameter '" + p.name + "'";
  m.set_context(context);
  Declare(p.name, "a parameter", name.value_loc);
  const Entry& def = m.Require("default");

  if (const Entry* e = m.Find("domain")) {
    const std::string domain = ReadString(*e);
    if (domain == "positive") {
      p.domain = ParamDomain::kPositive;
    } else if (domain == "nonnegative") {
      p.domain = ParamDomain::kNonnegative;
    } else if (domain == "real") {
      p.domain = ParamDomain::kReal;
    } else {
      throw SpecError(e->value_loc, context + ": unknown domain '" + Excerpt(domain) +
                                        "'; expected one of: positive, nonnegative, real");
    }
  }
  GiNaC::ex exact;
  p.default_value = ReadDefault(def, context, exact);
  const std::string shown = def.value.Scalar();
  if (p.domain == ParamDomain::kPositive && !(p.default_value > 0)) {
    throw SpecError(def.value_loc,
                    context + ": default " + shown + " is outside the domain 'positive'; it must be > 0");
  }
  if (p.domain == ParamDomain::kNonnegative && !(p.default_value >= 0)) {
    throw SpecError(def.value_loc,
                    context + ": default " + shown + " is outside the domain 'nonnegative'; it must be >= 0");
  }
  if (const Entry* e = m.Find("unit")) p.unit = ReadText(*e);
  if (const Entry* e = m.Find("description")) p.description = ReadText(*e);
  p.latex = DefaultLatexName(p.name);
  if (const Entry* e = m.Find("latex")) p.latex = ReadText(*e, /*latex=*/true);

  if (p.domain == ParamDomain::kPositive) {
    p.symbol = GiNaC::possymbol(p.name, p.latex);
  } else {
    p.symbol = GiNaC::realsymbol(p.name, p.latex);
  }
  param_symbols_[p.name] = p.symbol;
  all_symbols_[p.name] = p.symbol;
  defaults_[p.symbol] = exact.evalf();
  spec.parameters.push_back(std::move(p));
}

void SpecReader::ReadJoint(const YAML::Node& node, const SourceLoc& loc, ModelSpec& spec) {
  MapView m = ViewMap(node, loc, "a joint", "joint", {"name", "sign", "latex", "actuated", "spring", "damping"});
  Joint j;
  j.loc = loc;
  const Entry& name = m.Require("name");
  j.name = ReadName(name, /*symbol=*/true);
  const std::string context = "joint '" + j.name + "'";
  m.set_context(context);
  Declare(j.name, "a shape variable", name.value_loc);
  if (const Entry* e = m.Find("sign")) {
    const std::string sign = e->value.IsScalar() ? e->value.Scalar() : std::string();
    if (sign == "1" || sign == "+1") {
      j.sign = 1;
    } else if (sign == "-1") {
      j.sign = -1;
    } else {
      const std::string got = e->value.IsScalar() ? "'" + Excerpt(sign) + "'" : DescribeNode(e->value);
      throw SpecError(e->value_loc, context + ": sign must be 1 or -1, got " + got);
    }
  }
  j.latex = DefaultLatexName(j.name);
  if (const Entry* e = m.Find("latex")) j.latex = ReadText(*e, /*latex=*/true);
  j.symbol = AddShapeSymbol(j.name, j.latex);
  j.actuation = ReadActuation(m, loc, context);
  spec.joints.push_back(std::move(j));
}

void SpecReader::ReadLink(const YAML::Node& node, const SourceLoc& loc, ModelSpec& spec) {
  MapView m = ViewMap(node, loc, "a link", "link", {"name", "length", "mass", "inertia", "com", "wheel", "wheels"});
  Link link;
  link.loc = loc;
  const Entry& name = m.Require("name");
  link.name = ReadName(name, /*symbol=*/false);
  if (auto [it, inserted] = link_names_.emplace(link.name, name.value_loc); !inserted) {
    throw SpecError(name.value_loc, "duplicate link name '" + link.name + "' (first declared at line " +
                                        std::to_string(it->second.line) + ")");
  }
  const std::string context = "link '" + link.name + "'";
  m.set_context(context);

  link.length = ReadExpr(m.Require("length"), "length", false);
  CheckPositive(link.length, context + ": length");

  const Entry* mass = m.Find("mass");
  link.mass = mass != nullptr ? ReadExpr(*mass, "mass", false) : DefaultExpr(loc);
  CheckNonnegative(link.mass, context + ": mass");
  const Entry* inertia = m.Find("inertia");
  link.inertia = inertia != nullptr ? ReadExpr(*inertia, "inertia", false) : DefaultExpr(loc);
  CheckNonnegative(link.inertia, context + ": inertia");
  const Entry* com = m.Find("com");
  link.com = com != nullptr ? ReadExpr(*com, "com", false) : DefaultExpr(loc);
  Evaluate(link.com, context + ": com");

  const Entry* wheel = m.Find("wheel");
  const Entry* wheels = m.Find("wheels");
  if (wheel != nullptr && wheels != nullptr) {
    const auto at = [](const Entry* e) { return std::pair(e->key_loc.line, e->key_loc.column); };
    const Entry& later = at(wheels) > at(wheel) ? *wheels : *wheel;
    throw SpecError(later.key_loc, context +
                                       " has both 'wheel' and 'wheels': write one wheel as 'wheel: {...}' or "
                                       "every wheel of the link in 'wheels: [...]'");
  }
  if (wheel != nullptr) {
    if (!wheel->value.IsMap()) {
      throw SpecError(wheel->value_loc,
                      "'wheel' must be a map (write 'wheel: {}' for a wheel with "
                      "the default placement), not " +
                          DescribeNode(wheel->value) +
                          (wheel->value.IsSequence() ? " (several wheels go in 'wheels: [...]')" : ""));
    }
    link.wheels.push_back(ReadWheel(wheel->value, wheel->value_loc, "wheel", context));
  }
  if (wheels != nullptr) {
    const YAML::Node& list = RequireList(*wheels);
    if (list.size() > static_cast<std::size_t>(kMaxWheelsPerLink)) {
      throw SpecError(wheels->key_loc, context + ": too many wheels (" + std::to_string(list.size()) + "); at most " +
                                           std::to_string(kMaxWheelsPerLink) + " per link are supported");
    }
    for (const YAML::Node& item : list) {
      const SourceLoc item_loc = Loc(item, wheels->value_loc);
      if (!item.IsMap()) {
        throw SpecError(item_loc,
                        "each entry of 'wheels' must be a map (write '{}' for a wheel with the "
                        "default placement), not " +
                            DescribeNode(item));
      }
      link.wheels.push_back(ReadWheel(item, item_loc, "wheel " + std::to_string(link.wheels.size() + 1), context));
    }
  }
  spec.links.push_back(std::move(link));
}

Wheel SpecReader::ReadWheel(const YAML::Node& node, const SourceLoc& loc, const std::string& label,
                            const std::string& context) {
  const MapView wm(node, loc, (label == "wheel" ? "the wheel" : label) + " of " + context,
                   {"position", "lateral", "axle_angle", "inertia"});
  Wheel wheel;
  wheel.loc = loc;
  auto read = [&](const char* key) {
    const Entry* e = wm.Find(key);
    return e != nullptr ? ReadExpr(*e, std::string("wheel ") + key, false) : DefaultExpr(wheel.loc);
  };
  for (const auto& [key, target] : {std::pair{"position", &wheel.position}, std::pair{"lateral", &wheel.lateral}}) {
    *target = read(key);
    Evaluate(*target, context + ": " + label + " " + key);
  }
  const Entry* axle = wm.Find("axle_angle");
  wheel.axle_angle =
      axle != nullptr ? ReadAxleAngle(*axle, context + ": " + label + " axle_angle") : DefaultExpr(wheel.loc);
  wheel.inertia = read("inertia");
  CheckNonnegative(wheel.inertia, context + ": " + label + " inertia");
  return wheel;
}

void SpecReader::ReadBodyFrame(const Entry& entry, ModelSpec& spec) {
  const MapView m = ViewMap(entry.value, entry.value_loc, "'body_frame'", "body_frame", {"link", "position"});
  BodyFrame& body = spec.body;
  body.loc = entry.value_loc;
  const Entry& link = m.Require("link");
  const std::string name = ReadString(link);
  auto it = std::find_if(spec.links.begin(), spec.links.end(), [&](const Link& l) { return l.name == name; });
  if (it == spec.links.end()) {
    std::vector<std::string> names;
    for (const Link& l : spec.links) names.push_back(l.name);
    throw SpecError(link.value_loc, "body_frame link '" + Excerpt(name) +
                                        "' is not a link of the model (links: " + Join(names, ", ") + ")");
  }
  body.link_index = static_cast<int>(it - spec.links.begin());
  const Entry* pos = m.Find("position");
  body.position = pos != nullptr ? ReadExpr(*pos, "body_frame position", false) : DefaultExpr(body.loc);
  Evaluate(body.position, "body_frame: position");
}

}  // namespace spec_internal

ModelSpec ParseSpecText(const std::string& text, const std::string& display_path) {
  ModelSpec spec;
  spec.path = display_path;
  spec.source_text = text;
  const YamlSource source =
      LoadYamlSource(text, display_path, "spec", "a map with keys model, links, joints and body_frame");
  ReadYamlRoot(source, display_path, "spec", [&] { spec_internal::SpecReader(display_path).Read(source.root, spec); });
  return spec;
}

ModelSpec ParseSpecFile(const std::string& path) { return ParseSpecText(ReadSourceFile(path, "spec file"), path); }

}  // namespace locogen::gen
