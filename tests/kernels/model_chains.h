// The geometry of each built-in model (models/*.yaml), restated by hand as a reference Chain at
// given parameter values, and random states to compare the kernels with the reference at.
// Deliberately independent of the spec parser and the generator: if a spec or the derivation
// drifts, the kernel tests notice.
#pragma once

#include <cmath>
#include <functional>
#include <map>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "locogen/runtime/model.h"
#include "reference/reference.h"

namespace locogen::testing {

using ParamMap = std::map<std::string, double>;

inline ParamMap ParamsOf(const runtime::ModelInfo& info, const std::vector<double>& v) {
  ParamMap m;
  for (std::size_t k = 0; k < info.params.size(); ++k) m[info.params[k].name] = v[k];
  return m;
}

inline reference::Chain ChainOf(const std::string& model, const ParamMap& p) {
  using reference::Chain;
  using reference::Link;
  using reference::Wheel;
  auto at = [&](const char* k) { return p.at(k); };
  // Three links of length L with masses m1..m3 and inertias J1..J3, wheels at the centres of the
  // links `wheeled` says, body frame at the centre of the middle link.
  auto three_links = [&](std::vector<bool> wheeled) {
    Chain c = reference::PaperSnake(at("L"), at("m1"), at("m2"), at("m3"), at("J1"), at("J2"), at("J3"));
    for (std::size_t j = 0; j < 3; ++j) {
      if (!wheeled[j]) c.links[j].wheels.clear();
    }
    return c;
  };
  if (model == "three_link_snake") return three_links({true, true, true});
  if (model == "three_link_snake_paper") {
    return reference::PaperSnake(at("L"), 0, 0, 0, 0, 0, 0);
  }
  if (model == "offset_wheel_snake") {
    Chain c;
    c.links = {
        Link{at("l1"), at("m1"), at("J1"), 0, {Wheel{.position = at("d1"), .axle_angle = at("beta")}}},
        Link{at("l2"), at("m2"), at("J2"), 0.01, {Wheel{.lateral = at("w2")}}},
        Link{at("l3"), at("m3"), at("J3"), 0, {Wheel{.position = -at("d3"), .axle_angle = -at("beta")}}},
    };
    c.joint_signs = {1, -1};
    c.body_link = 0;
    c.body_position = at("l1") / 4;
    return c;
  }
  if (model == "five_link_snake") {
    Chain c;
    const Link wheeled{at("L"), at("m"), at("J"), 0, {Wheel{}}};
    const Link free_link{at("l"), at("mf"), at("Jf"), 0, {}};
    c.links = {wheeled, free_link, wheeled, free_link, wheeled};
    c.joint_signs = {1, 1, 1, 1};
    c.body_link = 2;
    return c;
  }
  if (model == "two_wheel_snake") return three_links({true, false, true});
  if (model == "floating_snake") return three_links({false, false, false});
  if (model == "roller_racer") {
    // Each body's axle at its centre: the front one d1 ahead of the joint, the rear one d2 behind.
    Chain c;
    c.links = {Link{2 * at("d1"), at("m1"), at("J1"), 0, {Wheel{}}},
               Link{2 * at("d2"), at("m2"), at("J2"), 0, {Wheel{}}}};
    c.joint_signs = {1};
    c.body_link = 1;
    return c;
  }
  if (model == "snakeboard") {
    // Shape (phi, psi): the axles at +-l steered by +-phi, the rotor at the centre.
    Chain c;
    c.links = {Link{2 * at("l"),
                    at("m"),
                    at("J"),
                    0,
                    {Wheel{.position = at("l"), .steering = {1}, .inertia = at("Jw")},
                     Wheel{.position = -at("l"), .steering = {-1}, .inertia = at("Jw")}}}};
    c.body_link = 0;
    c.num_steering = 1;
    c.rotors = {reference::Rotor{.link = 0, .inertia = at("Jr")}};
    // w1 x w2 = -2 cos(phi) (l cos phi, 0, sin phi): at phi = pi/2 the axles are parallel, but the
    // line ker W extends through it (the board turns about its centre); E = 2 (l cos phi, 0, sin phi).
    c.basis_divisor = {reference::CosineFactor{.shape = 0}};
    c.basis_scale = -1;
    return c;
  }
  if (model == "chaplygin_sleigh") {
    // The knife edge at the body origin (the link centre), the centre of mass a ahead of it.
    Chain c;
    c.links = {Link{2 * at("l"), at("m"), at("Jc"), at("a"), {Wheel{}}}};
    c.body_link = 0;
    return c;
  }
  throw std::invalid_argument("no reference chain for model " + model);
}

/// Random admissible parameters: positive ones scaled by [0.7, 1.3], real ones shifted.
inline std::vector<double> RandomParams(const runtime::ModelInfo& info, std::mt19937& rng) {
  std::uniform_real_distribution<double> scale(0.7, 1.3), shift(-0.5, 0.5);
  std::vector<double> v;
  for (const runtime::ParameterInfo& p : info.params) {
    v.push_back(p.domain == runtime::ParamDomain::kReal ? p.default_value + 0.1 * shift(rng)
                                                        : p.default_value * scale(rng));
  }
  return v;
}

inline std::vector<double> DefaultParams(const runtime::ModelInfo& info) {
  std::vector<double> v;
  for (const runtime::ParameterInfo& p : info.params) v.push_back(p.default_value);
  return v;
}

/// The momentum p = E^T mu of the motion with shape velocity rdot and body velocity K rdot + E c,
/// c uniform in [-1, 1]^m: a momentum of the size the shape motion gives (empty if m = 0).
inline Eigen::VectorXd RandomMomentum(const reference::Chain& chain, const Eigen::VectorXd& r,
                                      const Eigen::VectorXd& rdot, std::mt19937& rng) {
  const int m = reference::NumMomenta(chain);
  if (m == 0) return Eigen::VectorXd();
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  Eigen::VectorXd c(m);
  for (int i = 0; i < m; ++i) c(i) = unit(rng);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(3 + r.size()), qdot(3 + r.size());
  q.tail(r.size()) = r;
  qdot << reference::BodyVelocityMatrix(chain, r) * rdot + reference::MomentumBasis(chain, r) * c, rdot;
  return reference::Momentum(chain, q, qdot);
}

/// A random state of a model: parameters (the defaults on every `default_every`-th trial, else
/// random), the reference chain, shape and heading uniform in [-pi, pi), shape velocities and
/// accelerations in [-2, 2), torques in [-0.01, 0.01), a momentum from RandomMomentum.
struct Sample {
  std::vector<double> params;
  reference::Chain chain;
  Eigen::VectorXd r, rdot, rddot, tau, p;
  double theta = 0;
  reference::State State() const { return {r, rdot, p, theta}; }
};

/// Draws a sample; false (and no momentum drawn) if its shape has reference::RankRatio below
/// `min_ratio` (the reference loses digits next to the singular set).
inline bool DrawSample(const runtime::ModelInfo& m, std::mt19937& rng, int trial, int default_every, double min_ratio,
                       Sample& x) {
  std::uniform_real_distribution<double> angle(-M_PI, M_PI), speed(-2.0, 2.0), torque(-0.01, 0.01);
  x.params = trial % default_every == 0 ? DefaultParams(m) : RandomParams(m, rng);
  x.chain = ChainOf(m.name, ParamsOf(m, x.params));
  const int s = m.shape_dim;
  x.r.resize(s);
  x.rdot.resize(s);
  x.rddot.resize(s);
  x.tau.resize(s);
  for (int j = 0; j < s; ++j) {
    x.r(j) = angle(rng);
    x.rdot(j) = speed(rng);
    x.rddot(j) = speed(rng);
    x.tau(j) = torque(rng);
  }
  if (reference::RankRatio(x.chain, x.r) < min_ratio) return false;
  x.theta = angle(rng);
  x.p = RandomMomentum(x.chain, x.r, x.rdot, rng);
  return true;
}

/// Normwise relative difference max|a - b| / max(max|b|, floor).
inline double RelativeError(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, double floor = 1e-300) {
  return (a - b).cwiseAbs().maxCoeff() / std::max(b.cwiseAbs().maxCoeff(), floor);
}

}  // namespace locogen::testing
