// What `locogen eval` and its batch form (--shapes-file, eval_batch.cpp) share: finding the
// quantity (with the reason when the model does not have it), the checked evaluation, and the
// inputs that do not change from one configuration to the next.
#pragma once

#include <string>
#include <vector>

#include "commands.h"

namespace locogen::cli {

/// The quantity `name` of model `m`. UsageError if the model has none: a name outside the
/// catalogue lists the model's quantities; a catalogue quantity that does not apply to this
/// model says why (a system with momentum has no LARC test, a height function needs two shape
/// variables, the dynamics need masses, ...).
QuantityDesc FindEvalQuantity(const ModelHandle& m, const ModelFacts& facts, const std::string& name);

/// `v` if it has `n` values; UsageError "OPTION: model M has n NOUNs DETAIL, got k values" otherwise.
std::vector<double> RequireLength(std::vector<double> v, std::size_t n, const std::string& option,
                                  const std::string& model, const std::string& noun, const std::string& detail = "");

/// Evaluates `q` at `in`: its values (row-major), or SingularError (exit 3) at a singular
/// configuration, UsageError for a value that overflows or underflows double precision.
std::vector<double> EvaluateChecked(ModelHandle& m, const QuantityDesc& q, const runtime::EvalInputs& in);

/// The remark `eval` adds to a larc-determinant that is zero: non-empty if the determinant is zero
/// at every one of a few generic shapes (identically zero: the depth-2 brackets never span the
/// group), at the parameters and tolerance of `in`.
std::string LarcRemark(ModelHandle& m, const runtime::EvalInputs& in);

/// The per-configuration values the options give for every row of a batch (the option texts
/// parsed; empty where not given).
struct EvalDefaults {
  runtime::EvalInputs in;  ///< params, tolerance, theta and the vectors the options give
  bool theta_given = false;
};

/// `eval --shapes-file`: one configuration per CSV row (README "Batch evaluation").
int RunEvalBatch(const EvalArgs& args, ModelHandle& m, const ModelFacts& facts, const QuantityDesc& q,
                 const EvalDefaults& defaults);

}  // namespace locogen::cli
