// Stage 1: kinematics. Link poses and wheel geometry in the body frame (theta = 0, body origin at
// 0), as exact ring elements (rational in the half-angle tangents and the parameters); the same
// poses on the kernel IR for structured plans (headings as sums of angles, centres by the chain
// recursion, so sizes grow linearly with the chain); and the geometry quantities of the catalogue's
// geometry section (GeometryQuantities).
#pragma once

#include <string>
#include <vector>

#include <ginac/ginac.h>

#include "locogen/catalogue/quantity.h"
#include "locogen/plan/plan.h"
#include "locogen/symbolic/context.h"
#include "locogen/symbolic/half_angle.h"

namespace locogen::gen {

/// A planar direction (cos, sin) and point (x, y) as ring elements.
struct Direction {
  GiNaC::ex c, s;
};
struct Point {
  GiNaC::ex x, y;
};

struct LinkPose {
  Direction heading;            ///< of the link axis, relative to the body frame
  std::vector<int> heading_of;  ///< heading = sum_j heading_of[j] * r_j  (integers)
  Point centre;                 ///< link centre in the body frame
  GiNaC::ex length;             ///< ring element
};

struct WheelGeometry {
  int link = 0;
  int index = 0;      ///< among its link's wheels
  Point contact;      ///< contact point in the body frame
  Direction rolling;  ///< rolling direction relative to the body frame
  /// Rolling heading relative to theta: sum_j heading_of[j] r_j + axle (a parameter expression):
  /// the link's heading plus the axle angle's steering part, and the axle angle's parameter part.
  std::vector<int> heading_of;
  GiNaC::ex axle;
  SourceLoc loc;
};

/// A rotor: its heading (relative to theta) is sum_j heading_of[j] r_j (its link's plus its own).
struct RotorGeometry {
  int link = 0;
  std::vector<int> heading_of;
};

struct Kinematics {
  std::vector<LinkPose> links;
  std::vector<WheelGeometry> wheels;  ///< in link order, then spec order: the constraint rows
  std::vector<RotorGeometry> rotors;  ///< in spec order
};

/// Pure function of the spec (through the context's symbols). Without `exact`, only the chain's
/// structure (heading coefficients, which wheel is where, axle angles): for plans without the
/// exact phase (Plan::exact_phase), whose geometry is built on the IR (LinkPosesIR, WheelsIR).
Kinematics ComputeKinematics(Context& ctx, bool exact = true);

/// A link pose on the IR: centre (x, y), heading, and its cosine and sine.
struct IrPose {
  ir::Expr x, y, heading, c, s;
};

/// The link poses on the IR (for structured plans).
std::vector<IrPose> LinkPosesIR(Context& ctx, const Kinematics& kin);

/// A wheel on the IR: contact point and rolling heading (relative to the body frame).
struct IrWheel {
  ir::Expr x, y, heading;
};

/// The wheels on the IR, from the IR link poses (in Kinematics::wheels order).
std::vector<IrWheel> WheelsIR(Context& ctx, const Kinematics& kin, const std::vector<IrPose>& poses);

/// IR of [theta +] sum_j heading_of[j] r_j [+ axle] (axle a parameter expression, 0 for none).
ir::Expr HeadingIR(Context& ctx, const std::vector<int>& heading_of, const GiNaC::ex& axle, bool theta);

/// World frame: blkdiag(R(theta), 1) applied to the body 3-vectors in the columns of `body`
/// (3 x cols, row-major).
std::vector<ir::Expr> RotateToWorld(Context& ctx, const std::vector<ir::Expr>& body, int cols);

/// A run-time check of the parameters: `expr` (a parameter expression on the IR) `relation`
/// (" > 0" or " >= 0") must hold, else `message`.
struct ParameterCheck {
  ir::Expr expr;
  std::string relation, message;
};

/// Link lengths > 0, masses and inertias >= 0, for those that are not constants (constants were
/// validated by the spec parser); each distinct check once.
std::vector<ParameterCheck> ParameterChecks(Context& ctx);

/// The geometry section's quantities (link poses, centre of mass, wheel contact points): closed
/// forms from the ring poses, or from `poses` (the IR poses) when the plan is structured.
std::vector<Quantity> GeometryQuantities(const Plan& plan, HalfAngleForms& forms, const Kinematics& kin,
                                         const std::vector<IrPose>& poses);

}  // namespace locogen::gen
