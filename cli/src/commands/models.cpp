#include "commands.h"

namespace locogen::cli {

// The built-in models, one a line: name, shape variables, parameters, the quantities that apply,
// the system class and (for systems with momentum) the number of momentum components.
int RunModels() {
  Json models = Json::array();
  for (const std::string& name : BuiltinNames()) {
    auto m = OpenBuiltin(name);
    Json params = Json::array();
    for (const auto& p : m->params()) {
      params.push_back(Json{{"name", p.name}, {"default", p.default_value}, {"unit", p.unit}});
    }
    Json quantities = Json::array();
    for (const auto& q : m->quantities()) quantities.push_back(q.name);
    quantities.push_back(kSingularSet);
    Json model{{"name", name}, {"shape", m->shape_names()}, {"parameters", params}, {"quantities", quantities}};
    const ModelFacts facts = FactsOf(*m);
    model["system"] = facts.system();
    if (facts.momentum_dim > 0) model["momentum"] = facts.momentum_dim;
    models.push_back(model);
  }
  Print(models, {.indent = 2, .expanded_levels = 1});
  return 0;
}

}  // namespace locogen::cli
