// `locogen report`: the LaTeX of every derived formula (compiled to PDF when pdflatex is
// installed), plots a user would rather look at than read, and an index.html tying them together.
#pragma once

#include <string>
#include <vector>

#include "locogen/runtime/gait.h"
#include "model_handle.h"

namespace locogen::cli {

namespace report {
struct OptimizationData;  // report/optimization_plots.h
}

/// The longest run a report simulates (periods x steps): the trajectory is kept in memory.
constexpr long long kMaxReportSteps = 2000000;

struct ReportOptions {
  std::string out_dir;
  /// Overwrite files in out_dir that have an output's name although no earlier report wrote them.
  bool force = false;
  /// The spec of a --spec model (for the drawing of the robot: where its wheels are); empty: the
  /// built-in model of the model's name.
  std::string spec_path;
  std::vector<double> params;           ///< admissible (checked by the caller)
  const runtime::Gait* gait = nullptr;  ///< optional; the stand-in gait for the main job
  std::string gait_description;         ///< how the gait was given (for the report)
  int periods = 1;
  int steps = 1000;
  int grid = 41;  ///< samples per shape axis for the field plots
  /// Optional: an optimize-gait result, drawn as its optimisation history (and trade-off).
  const report::OptimizationData* optimization = nullptr;
};

/// Writes the report into options.out_dir (created; see report/out_dir.h for which files it
/// replaces). Returns the list of files written (relative to out_dir). Throws report::OutDirError
/// when out_dir cannot be used (not creatable, or holding files of the user's with an output's
/// name), std::runtime_error when a tool it needs fails (gnuplot missing is an error with a clear
/// message; pdflatex missing only skips the PDF, noted in index.html).
std::vector<std::string> WriteReport(ModelHandle& model, const ReportOptions& options);

}  // namespace locogen::cli
