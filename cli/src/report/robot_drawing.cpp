#include "report/robot_drawing.h"

#include <cmath>
#include <stdexcept>

#include "locogen/models/builtin.h"
#include "locogen/spec/spec_parser.h"
#include "report/gnuplot.h"
#include "report/text.h"

namespace locogen::cli::report {
namespace {

/// (x, y) of g * (px, py) on SE(2).
std::array<double, 2> Apply(const Eigen::Vector3d& g, double px, double py) {
  const double c = std::cos(g[2]), s = std::sin(g[2]);
  return {g[0] + c * px - s * py, g[1] + s * px + c * py};
}

/// The shape index of the `index`-th variable of `kind`.
int ShapeIndex(const gen::ModelSpec& spec, gen::ShapeKind kind, int index) {
  for (std::size_t k = 0; k < spec.shape.size(); ++k) {
    if (spec.shape[k].kind == kind && spec.shape[k].index == index) return static_cast<int>(k);
  }
  throw std::logic_error("robot drawing: no shape variable for a rotor");
}

}  // namespace

gen::ModelSpec ModelSpecOf(const std::string& name, const std::string& spec_path) {
  if (!spec_path.empty()) return gen::ParseSpecFile(spec_path);
  const runtime::ModelInfo* info = runtime::FindModel(models::BuiltinModels(), name);
  if (info == nullptr || info->spec_text == nullptr) {
    throw std::runtime_error("no spec for model '" + name + "' (not a built-in model)");
  }
  return gen::ParseSpecText(info->spec_text, "models/" + name + ".yaml");
}

RobotGeometry GeometryOf(const gen::ModelSpec& spec, const std::vector<double>& params) {
  GiNaC::exmap at;
  for (std::size_t k = 0; k < spec.parameters.size() && k < params.size(); ++k) {
    at[spec.parameters[k].symbol] = GiNaC::numeric(params[k]);
  }
  const auto value = [&at](const GiNaC::ex& e, const std::string& what) {
    const GiNaC::ex v = e.subs(at).evalf();
    const double x = GiNaC::is_a<GiNaC::numeric>(v) ? GiNaC::ex_to<GiNaC::numeric>(v).to_double() : NAN;
    if (!std::isfinite(x)) throw std::runtime_error(what + " is not a finite number at these parameters");
    return x;
  };
  RobotGeometry geo;
  for (std::size_t l = 0; l < spec.links.size(); ++l) {
    const gen::Link& link = spec.links[l];
    geo.links.push_back(link.name);
    geo.wheel_links.insert(geo.wheel_links.end(), link.wheels.size(), static_cast<int>(l));
  }
  for (std::size_t k = 0; k < spec.rotors.size(); ++k) {
    const gen::Rotor& r = spec.rotors[k];
    geo.rotors.push_back({r.link_index, value(r.position.value, "the position of rotor " + r.name),
                          ShapeIndex(spec, gen::ShapeKind::kRotor, static_cast<int>(k))});
  }
  return geo;
}

std::optional<RobotPicture> Picture(Sampler& sampler, const RobotGeometry& geometry, const std::vector<double>& r,
                                    const Eigen::Vector3d& g) {
  const auto poses = sampler.Shape(kLinkPoses, r);
  if (!poses || poses->size() != 4 * geometry.links.size() || !g.allFinite()) return std::nullopt;
  RobotPicture p;
  const auto pose = [&poses](std::size_t l, int k) { return (*poses)[4 * l + static_cast<std::size_t>(k)]; };
  for (std::size_t l = 0; l < geometry.links.size(); ++l) {
    const double half = 0.5 * pose(l, 3), c = std::cos(pose(l, 2)), s = std::sin(pose(l, 2));
    const auto rear = Apply(g, pose(l, 0) - half * c, pose(l, 1) - half * s);
    const auto front = Apply(g, pose(l, 0) + half * c, pose(l, 1) + half * s);
    p.links.push_back({rear[0], rear[1], front[0], front[1]});
    if (l + 1 < geometry.links.size()) p.joints.push_back(rear);
    p.scale += pose(l, 3) / static_cast<double>(geometry.links.size());
  }
  // A point at (along, left) of link l, in the world frame.
  const auto on_link = [&](int l, double along, double left) {
    const auto u = static_cast<std::size_t>(l);
    const double c = std::cos(pose(u, 2)), s = std::sin(pose(u, 2));
    return Apply(g, pose(u, 0) + c * along - s * left, pose(u, 1) + s * along + c * left);
  };
  if (!geometry.wheel_links.empty()) {
    const auto contacts = sampler.Shape(kWheelContactPoints, r);
    if (!contacts || contacts->size() != 3 * geometry.wheel_links.size()) return std::nullopt;
    for (std::size_t k = 0; k < geometry.wheel_links.size(); ++k) {
      const auto x = Apply(g, (*contacts)[3 * k], (*contacts)[3 * k + 1]);
      p.wheels.push_back({x[0], x[1], g[2] + (*contacts)[3 * k + 2]});
    }
  }
  for (const RobotGeometry::Rotor& rotor : geometry.rotors) {
    const auto x = on_link(rotor.link, rotor.position, 0);
    p.rotors.push_back(
        {x[0], x[1],
         g[2] + pose(static_cast<std::size_t>(rotor.link), 2) + r[static_cast<std::size_t>(rotor.shape_index)]});
  }
  p.body = {g[0], g[1], g[2]};
  if (sampler.Has("center-of-mass")) {
    if (const auto c = sampler.Shape("center-of-mass", r)) p.com = Apply(g, (*c)[0], (*c)[1]);
  }
  return p;
}

std::string LinkRows(const RobotPicture& p, double t) {
  std::string rows;
  for (const auto& l : p.links) rows += DataLine({l[0], l[1], t}) + DataLine({l[2], l[3], t}) + "\n";
  return rows;
}

std::string WheelRows(const RobotPicture& p, double t, double mark) {
  std::string rows;
  for (const auto& w : p.wheels) rows += DataLine({w[0], w[1], t, mark * std::cos(w[2]), mark * std::sin(w[2])});
  return rows;
}

std::string WheelLayers(const std::string& data, const std::string& title, double width) {
  return data + " using ($1-$4/2):($2-$5/2):4:5 with vectors nohead lw " + Short(width, 3) +
         " lc rgb '#2ca02c' notitle, \\\n     " + data + " using 1:2 with points pt 7 ps " + Short(0.1 * width, 3) +
         " lc rgb '#145a14' title " + GpString(title);
}

double WheelMark(const RobotPicture& p) { return 0.3 * p.scale; }

}  // namespace locogen::cli::report
