#include "report/summary.h"

#include <cmath>
#include <nlohmann/json.hpp>

namespace locogen::cli::report {
namespace {

nlohmann::ordered_json JsonNumber(double v) {
  return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr);
}

template <typename Vec>
nlohmann::ordered_json JsonArray(const Vec& v, int n) {
  nlohmann::ordered_json a = nlohmann::ordered_json::array();
  using Index = decltype(v.size());  // std::size_t for std::vector, Eigen::Index for Eigen
  for (int i = 0; i < n; ++i) a.push_back(JsonNumber(v[static_cast<Index>(i)]));
  return a;
}

}  // namespace

std::string SummaryJson(const ReportData& r) {
  nlohmann::ordered_json j;
  j["model"] = r.model;
  j["shape"] = r.names;
  nlohmann::ordered_json params = nlohmann::ordered_json::array();
  for (std::size_t k = 0; k < r.param_descs.size(); ++k) {
    params.push_back(
        {{"name", r.param_descs[k].name}, {"value", JsonNumber(r.params[k])}, {"unit", r.param_descs[k].unit}});
  }
  j["parameters"] = params;
  j["singular_set"] = r.singular_set;
  j["grid"] = r.grid;
  if (r.s > 2) j["slice"] = {{"held", JsonArray(r.base, r.s)}, {"note", r.SliceNote()}};
  j["pdf"] = r.pdf;
  if (r.gait) {
    const runtime::SimulationResult& sim = *r.sim;
    j["gait"] = r.gait->Describe();
    if (!r.gait_description.empty()) j["gait_source"] = r.gait_description;
    j["periods"] = sim.periods;
    j["steps"] = sim.steps;
    j["net_displacement_body"] = JsonArray(sim.net_displacement_body, 3);
    j["net_displacement_world"] = JsonArray(sim.net_displacement_world, 3);
    j["com_displacement"] = JsonArray(sim.com_displacement, 2);
    j["path_length"] = JsonNumber(sim.path_length);
    j["min_abs_determinant"] = JsonNumber(sim.min_abs_determinant);
    j["removable_crossings"] = sim.removable_crossings;
    if (sim.estimated_error) j["estimated_error"] = JsonNumber(*sim.estimated_error);
    if (!sim.accuracy_warning.empty()) j["accuracy_warning"] = sim.accuracy_warning;
    if (r.m > 0) {
      j["momentum_final"] = JsonArray(sim.momentum_final, static_cast<int>(sim.momentum_final.size()));
      j["body_velocity_final"] = JsonArray(sim.body_velocity_final, 3);
    }
    if (r.stokes) j["stokes_prediction_body"] = JsonArray(*r.stokes, 3);
    if (sim.singular) {
      j["singular"] = {{"t", JsonNumber(sim.singular->t)},
                       {"r", JsonArray(sim.singular->r, static_cast<int>(sim.singular->r.size()))},
                       {"message", sim.singular->message}};
    }
  }
  return j.dump(2) + "\n";
}

}  // namespace locogen::cli::report
