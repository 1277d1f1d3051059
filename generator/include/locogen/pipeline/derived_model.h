// The derived model: every quantity of a spec as kernel IR, ready for the emitters and the
// in-process evaluator. Derive() chains the stages (docs/architecture.md):
//   spec -> kinematics -> constraints -> inertia -> connection   (exact, in the half-angle ring)
//        -> plan                                                   (every representation choice)
//        -> the same stages on the kernel IR -> brackets -> dynamics -> quantities (catalogue order)
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "locogen/brackets/brackets.h"
#include "locogen/connection/connection.h"
#include "locogen/constraints/constraints.h"
#include "locogen/inertia/inertia.h"
#include "locogen/ir/expr.h"
#include "locogen/kinematics/kinematics.h"
#include "locogen/catalogue/quantity.h"
#include "locogen/plan/plan.h"
#include "locogen/spec/model_spec.h"
#include "locogen/symbolic/context.h"
#include "locogen/symbolic/half_angle.h"

namespace locogen::gen {

/// A parsed spec, its derivation context and the exact (ring) results of the stages before the
/// plan, as Derive() keeps them (for tests and the benchmarks' naive baseline; the stage tests run
/// them one at a time).
struct ExactStages {
  std::unique_ptr<ModelSpec> spec;
  std::unique_ptr<Context> ctx;
  Kinematics kinematics;
  Constraints constraints;
  Lagrangian lagrangian;
  Connection connection;
};

struct DerivedModel : ExactStages {
  Plan plan;
  Brackets brackets;  ///< closed-form brackets (empty for structured plans)
  // What the kernels are emitted from.
  Factored determinant;
  ir::Expr determinant_expr = -1;
  std::vector<SingularCondition> singular_set;
  std::vector<ParameterCheck> parameter_checks;
  std::vector<Quantity> quantities;  ///< catalogue order

  const Quantity* Find(const std::string& name) const;
  const Quantity* Find(QuantityId id) const;
  const ir::Graph& graph() const { return ctx->graph(); }
};

/// Runs every stage. Throws SpecError for unsupported or degenerate systems.
DerivedModel Derive(ModelSpec spec, const DeriveOptions& options = {});

/// The kinematics stage only, and its quantities `link-poses` and `center-of-mass` (structured
/// IR forms, no exact phase): what drawing a robot needs, for any parsed spec whatever its system
/// class (an over-constrained or unsupported one too), in a fraction of a second.
DerivedModel DeriveGeometry(ModelSpec spec);

}  // namespace locogen::gen
