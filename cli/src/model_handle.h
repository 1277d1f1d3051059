// One interface over the two ways the CLI can evaluate a model: the compiled kernels of a
// built-in model (runtime::ModelInfo), or a spec derived in-process (--spec) whose IR is
// evaluated directly. Both give the same quantities with the same guard semantics.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "locogen/runtime/model.h"
#include "locogen/runtime/simulate.h"

namespace locogen::cli {

struct ParamDesc {
  std::string name, unit, description;
  double default_value = 0;
  runtime::ParamDomain domain = runtime::ParamDomain::kPositive;
};

struct QuantityDesc {
  std::string name, description;
  int rows = 1, cols = 1;
  std::uint32_t inputs = 0;
  bool divides = false;
};

class ModelHandle {
 public:
  virtual ~ModelHandle() = default;
  virtual std::string name() const = 0;
  virtual std::vector<std::string> shape_names() const = 0;
  virtual std::vector<ParamDesc> params() const = 0;
  virtual std::vector<QuantityDesc> quantities() const = 0;
  /// The singular configurations, one condition per factor of the constraint determinant.
  virtual std::vector<std::string> singular_set() const = 0;
  /// nullopt if the parameter vector is admissible, else the reason.
  virtual std::optional<std::string> CheckParams(const std::vector<double>& params) const = 0;
  virtual runtime::EvalResult Evaluate(const std::string& quantity, const runtime::EvalInputs& in) = 0;
  /// The LaTeX document of every derived formula (derived in-process from the model's spec).
  virtual std::string Latex() = 0;
  /// The callbacks the simulators need, at fixed parameters.
  virtual runtime::KinematicModel Kinematic(const std::vector<double>& params) = 0;
  /// The callbacks of the torque-driven simulator; forward_dynamics empty without dynamics.
  virtual runtime::DynamicModel Dynamic(const std::vector<double>& params) = 0;

  std::optional<QuantityDesc> FindQuantity(const std::string& name) const;
};

/// A built-in model by name; nullptr if unknown.
std::unique_ptr<ModelHandle> OpenBuiltin(const std::string& name);
/// Names of the built-in models.
std::vector<std::string> BuiltinNames();
/// Derives a spec in-process. Throws gen::SpecError on a bad spec.
std::unique_ptr<ModelHandle> OpenSpec(const std::string& path);
/// The spec's geometry only (gen::DeriveGeometry: link-poses and center-of-mass), for drawing.
std::unique_ptr<ModelHandle> OpenSpecGeometry(const std::string& path);

}  // namespace locogen::cli
