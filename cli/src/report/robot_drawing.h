// The robot as a picture: links, joints, each wheel at its contact point with its rolling
// direction, rotors, the body frame and the centre of mass, at one shape. The link poses, the
// wheels' contact points and rolling headings and the centre of mass come from the kernels
// (link-poses, wheel-contact-points, center-of-mass), so a wheel is drawn exactly where the
// constraint puts it and a link without a wheel has none; where a rotor sits on its link comes
// from the spec (its expression at the parameter values). `locogen draw`
// draws one picture (commands/draw.cpp); the report's trajectory plot draws the snapshots of a run
// with the same data rows and layers.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "locogen/spec/model_spec.h"
#include "report/plane_sampling.h"

namespace locogen::cli::report {

/// Which link carries each wheel, and where the rotors sit on their links at numeric parameter
/// values.
struct RobotGeometry {
  struct Rotor {
    int link = 0;
    double position = 0;  ///< along the link from its centre
    int shape_index = 0;  ///< its angle relative to the link
  };
  std::vector<std::string> links;  ///< names, head to tail
  std::vector<int> wheel_links;    ///< the link of each wheel, in constraint-row order
  std::vector<Rotor> rotors;
};

/// The spec of a model: parsed from `spec_path` if given, else the registry text of the built-in
/// model `name`. Throws gen::SpecError for a bad spec, std::runtime_error for an unknown model.
gen::ModelSpec ModelSpecOf(const std::string& name, const std::string& spec_path);

/// The geometry of `spec` at `params` (in the order of spec.parameters). Throws std::runtime_error
/// if a value is not a finite number there.
RobotGeometry GeometryOf(const gen::ModelSpec& spec, const std::vector<double>& params);

/// The robot at one configuration, in the world frame.
struct RobotPicture {
  std::vector<std::array<double, 4>> links;   ///< x0 y0 x1 y1: rear end, front end
  std::vector<std::array<double, 2>> joints;  ///< joint i: the rear end of link i
  std::vector<std::array<double, 3>> wheels;  ///< contact point x, y and the rolling heading
  std::vector<std::array<double, 3>> rotors;  ///< centre x, y and the heading of the rotor's mark
  std::array<double, 3> body{};               ///< the body frame: origin x, y and heading
  std::optional<std::array<double, 2>> com;   ///< centre of mass (if the model gives it)
  double scale = 0;                           ///< the mean link length (the size of the marks)
};

/// The picture at shape `r` and body pose `g` = (x, y, theta); nullopt where link-poses or
/// wheel-contact-points cannot be evaluated (a singular configuration, non-finite values).
std::optional<RobotPicture> Picture(Sampler& sampler, const RobotGeometry& geometry, const std::vector<double>& r,
                                    const Eigen::Vector3d& g);

/// Data rows of the links: "x y t" at both ends of each link, a blank line after each.
std::string LinkRows(const RobotPicture& p, double t);

/// Data rows of the wheels: "x y t dx dy", the contact point and the wheel's mark along its rolling
/// direction (length `mark`: the segment from (x, y) - (dx, dy)/2 to (x, y) + (dx, dy)/2).
std::string WheelRows(const RobotPicture& p, double t, double mark);

/// The plot clauses that draw wheel rows from `data` (a file name in quotes, or a datablock): the
/// rolling-direction segments (line width `width`) and a point at each contact, titled `title`.
std::string WheelLayers(const std::string& data, const std::string& title, double width);

/// The wheel marks' length for pictures of this scale.
double WheelMark(const RobotPicture& p);

}  // namespace locogen::cli::report
