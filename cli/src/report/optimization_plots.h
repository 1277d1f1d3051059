// The plots of a gait optimisation (`report --optimization FILE.json`, the JSON `locogen
// optimize-gait` prints): the objective per iteration of every start, and for a sweep
// (--sweep-bound) the trade-off of the optimal displacement and cost against the bound.
#pragma once

#include <string>
#include <vector>

#include "report/out_dir.h"
#include "report/report_data.h"

namespace locogen::cli::report {

/// What the report reads of an optimize-gait result.
struct OptimizationData {
  std::string path;  ///< the JSON file, for captions
  std::string model, objective, direction, metric;
  bool sweep = false;
  /// One optimum (a sweep: one per bound with a feasible gait, in the sweep's order).
  struct Run {
    double bound = 0, value = 0, displacement = 0, cost = 0;  ///< displacement: the signed component
    bool converged = false;
    int best = 0;                                ///< the optimum's start
    std::vector<std::vector<double>> histories;  ///< objective per iteration, per start
  };
  std::vector<Run> runs;
};

/// Parses the JSON text of optimize-gait (`path` names it in messages). Throws
/// std::invalid_argument saying what is missing or malformed.
OptimizationData ParseOptimization(const std::string& text, const std::string& path);

/// Every file OptimizationPlots may write (for OutDir::Claim).
std::vector<std::string> OptimizationFiles(const OptimizationData& d);

/// optimization_history.{dat,gp} and, for a sweep, tradeoff.{dat,gp}.
std::vector<Plot> OptimizationPlots(OutDir& out, const OptimizationData& d);

}  // namespace locogen::cli::report
