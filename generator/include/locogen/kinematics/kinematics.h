// Stage 1: link poses and wheel geometry in the body frame (theta = 0, body origin at 0), as exact
// ring elements (rational in the half-angle tangents and the parameters).
#pragma once

#include <vector>

#include <ginac/ginac.h>

#include "locogen/symbolic/context.h"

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
  Point contact;         ///< contact point in the body frame
  Direction rolling;     ///< rolling direction relative to the body frame
  SourceLoc loc;
};

struct Kinematics {
  std::vector<LinkPose> links;
  std::vector<WheelGeometry> wheels;  ///< in link order
};

/// Pure function of the spec (through the context's symbols).
Kinematics ComputeKinematics(Context& ctx);

}  // namespace locogen::gen
