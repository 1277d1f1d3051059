// The geometry of each built-in model (models/*.yaml), restated by hand as a reference Chain at
// given parameter values. Deliberately independent of the spec parser and the generator: if a
// spec or the derivation drifts, the kernel tests notice.
#pragma once

#include <functional>
#include <map>
#include <random>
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
  auto at = [&](const char* k) { return p.at(k); };
  if (model == "three_link_snake") {
    return reference::PaperSnake(at("L"), at("m1"), at("m2"), at("m3"), at("J1"), at("J2"), at("J3"));
  }
  if (model == "three_link_snake_paper") {
    return reference::PaperSnake(at("L"), 0, 0, 0, 0, 0, 0);
  }
  if (model == "offset_wheel_snake") {
    Chain c;
    c.links = {
        Link{at("l1"), true, at("d1"), 0, at("beta"), at("m1"), at("J1"), 0},
        Link{at("l2"), true, 0, at("w2"), 0, at("m2"), at("J2"), 0.01},
        Link{at("l3"), true, -at("d3"), 0, -at("beta"), at("m3"), at("J3"), 0},
    };
    c.joint_signs = {1, -1};
    c.body_link = 0;
    c.body_position = at("l1") / 4;
    return c;
  }
  if (model == "five_link_snake") {
    Chain c;
    const Link wheeled{at("L"), true, 0, 0, 0, at("m"), at("J"), 0};
    const Link free_link{at("l"), false, 0, 0, 0, at("mf"), at("Jf"), 0};
    c.links = {wheeled, free_link, wheeled, free_link, wheeled};
    c.joint_signs = {1, 1, 1, 1};
    c.body_link = 2;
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

/// Normwise relative difference max|a - b| / max(max|b|, floor).
inline double RelativeError(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, double floor = 1e-300) {
  return (a - b).cwiseAbs().maxCoeff() / std::max(b.cwiseAbs().maxCoeff(), floor);
}

}  // namespace locogen::testing
