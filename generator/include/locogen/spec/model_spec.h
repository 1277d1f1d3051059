// ModelSpec: the validated, typed form of a model spec file (models/<model>.yaml).
//
// Geometry conventions (docs/conventions.md has figures and the derivation):
// - Links are listed head to tail. Link i has a frame at its centre whose x-axis points along the
//   link towards the head; its heading (angle of that axis) is phi_i.
// - Joint i connects link i (front) and link i+1 (rear) at the rear end of link i and the front end
//   of link i+1. Its shape variable r_i satisfies  r_i = sign_i * (phi_i - phi_{i+1}).
//   With sign = +1 for both joints of the paper's snake: front heading theta + alpha1, back heading
//   theta - alpha2.
// - A wheel sits at `position` along its link (from the link centre, positive towards the head) and
//   `lateral` to its left; its rolling direction is the link axis turned by `axle_angle`
//   (counter-clockwise), i.e. the axle is the link normal turned by the same angle. A link may
//   carry several wheels. The axle angle may depend on steering variables (shape variables of
//   their own: integer combinations of them plus a parameter expression).
// - A rotor is a disc spinning about the vertical axis at a point of a link; its angle relative to
//   the link is a shape variable.
// - Shape variables, in order: the joints (spec order), the steering variables, the rotors.
// - The body frame is attached to link `body.link_index` at `position` along it, heading phi_body.
// - Link masses act at the centre of mass `com` along the link; `inertia` is about that centre.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <ginac/ginac.h>

#include "locogen/core/diagnostics.h"
#include "locogen/runtime/model.h"

namespace locogen::gen {

/// An expression from the spec, parsed by GiNaC's parser over the declared symbols.
/// Decimal literals are read as exact rationals (0.16 -> 4/25).
struct SpecExpr {
  std::string text;  ///< as written
  GiNaC::ex value;   ///< parsed
  SourceLoc loc;     ///< position of the YAML scalar
};

/// A parameter's admissible values: the runtime's enumeration (the registry carries it).
using runtime::ParamDomain;

struct Parameter {
  std::string name;   ///< C++ identifier; also the symbol name in expressions
  std::string latex;  ///< TeX name (derived from the name unless given)
  double default_value = 0;
  std::string unit;  ///< free text, e.g. "m", "kg", "kg m^2", "rad"
  std::string description;
  ParamDomain domain = ParamDomain::kPositive;
  GiNaC::ex symbol;  ///< GiNaC symbol (possymbol for positive domains, else realsymbol)
  SourceLoc loc;
};

struct Wheel {
  SpecExpr position;  ///< along the link from its centre, towards the head [length]
  SpecExpr lateral;   ///< perpendicular offset to the link's left [length]
  /// Rolling direction relative to the link axis, CCW [rad]: a parameter expression plus an
  /// integer combination of steering variables (e.g. `phi`, `-phi`, `beta + phi`).
  SpecExpr axle_angle;
  /// Moment of inertia of the wheel assembly about the vertical axis through its contact point
  /// (>= 0, default 0); it turns with the link heading plus the axle angle.
  SpecExpr inertia;
  SourceLoc loc;
};

struct Link {
  std::string name;
  SpecExpr length;            ///< > 0 at every admissible parameter value
  std::vector<Wheel> wheels;  ///< `wheel:` (one) or `wheels:` (a list), in spec order
  SpecExpr mass;              ///< >= 0 (default 0)
  SpecExpr inertia;           ///< about the centre of mass, >= 0 (default 0)
  SpecExpr com;               ///< centre of mass along the link from its centre (default 0)
  SourceLoc loc;
};

/// How a shape variable moves: an input (`actuated`, the default: a gait or controller prescribes
/// it) or passive (`actuated: false`), then with an optional spring (torque -stiffness (r - rest))
/// and damper (torque -damping rdot). Allowed on joints, steering variables and rotors.
struct Actuation {
  bool actuated = true;
  std::optional<SpecExpr> stiffness;  ///< the spring's, >= 0 (with `rest`)
  std::optional<SpecExpr> rest;       ///< the spring's rest angle (default 0)
  std::optional<SpecExpr> damping;    ///< >= 0
  SourceLoc loc;                      ///< the `actuated` key, else the variable's entry
};

struct Joint {
  std::string name;   ///< the shape variable's name (an identifier), e.g. alpha1
  std::string latex;  ///< TeX name, e.g. \alpha_1
  int sign = 1;       ///< r = sign * (phi_front - phi_rear)
  GiNaC::ex symbol;   ///< realsymbol
  Actuation actuation;
  SourceLoc loc;
};

/// A steering variable: a shape variable that turns axles (appears in `axle_angle` expressions).
struct Steering {
  std::string name;   ///< an identifier
  std::string latex;  ///< TeX name
  GiNaC::ex symbol;   ///< realsymbol
  Actuation actuation;
  SourceLoc loc;
};

/// A rotor: a disc spinning about the vertical axis at a point of a link. Its angle relative to
/// the link is a shape variable.
struct Rotor {
  std::string name;
  std::string latex;
  int link_index = 0;  ///< 0-based index into ModelSpec::links
  SpecExpr position;   ///< along the link from its centre (drawing only: the rotor has no mass here)
  SpecExpr inertia;    ///< about its axis, >= 0
  GiNaC::ex symbol;    ///< realsymbol
  Actuation actuation;
  SourceLoc loc;
};

enum class ShapeKind { kJoint, kSteering, kRotor };

/// One shape variable, in shape order (joints, steering variables, rotors).
struct ShapeVariable {
  ShapeKind kind = ShapeKind::kJoint;
  int index = 0;  ///< into ModelSpec::joints, ::steering or ::rotors
  std::string name;
  std::string latex;
  GiNaC::ex symbol;
  SourceLoc loc;
  Actuation actuation;
};

/// One component of the input u: a shape variable's rate, or a component of the body frame's own
/// velocity xi (a tractor's drive: xi_x = v, xi_theta = omega).
struct Input {
  enum class Kind { kShape, kBodyVelocity };
  Kind kind = Kind::kShape;
  int index = 0;  ///< the shape index, or the body-velocity component (0 x, 1 y, 2 theta)
  SourceLoc loc;
};

struct BodyFrame {
  int link_index = 0;  ///< 0-based index into ModelSpec::links
  SpecExpr position;   ///< along the link from its centre, towards the head
  SourceLoc loc;
};

/// A user-supplied reduced Lagrangian l = 1/2 v^T M v with v = (xi_x, xi_y, xi_theta, rdot...),
/// entries in the parameters and (optionally) the shape variables.
struct BodyLagrangian {
  std::vector<std::vector<SpecExpr>> matrix;  ///< (3+s) x (3+s), symmetric
  SourceLoc loc;
};

struct ModelSpec {
  std::string name;  ///< C++ identifier; the model's name in the registry and the CLI
  std::string description;
  std::string path;         ///< the spec path as given (printed in diagnostics and headers)
  std::string source_text;  ///< the file's bytes (hashed into generated headers)
  std::vector<Parameter> parameters;
  std::vector<Link> links;    ///< head to tail, size >= 1
  std::vector<Joint> joints;  ///< links.size() - 1 of them
  std::vector<Steering> steering;
  std::vector<Rotor> rotors;
  /// Every shape variable in shape order: joints, steering, rotors (built by the parser).
  std::vector<ShapeVariable> shape;
  /// The inputs, in the order of `inputs:`; without it, the actuated shape variables in shape
  /// order (today's systems: every shape variable).
  std::vector<Input> inputs;
  BodyFrame body;
  std::optional<BodyLagrangian> lagrangian;
  SourceLoc links_loc;  ///< the `links:` key (for whole-chain diagnostics)
  SourceLoc loc;        ///< the document root

  int shape_dim() const { return static_cast<int>(shape.size()); }
  /// The wheels: every wheel of every link.
  int num_wheels() const;
  /// The Pfaffian rows of the spec's row sources: one no-slip row per wheel (wheels are the only
  /// row source today; docs/architecture.md, "How to add a row source").
  int num_constraint_rows() const { return num_wheels(); }
};

}  // namespace locogen::gen
