// `locogen report`: the LaTeX of every derived formula (compiled to PDF when pdflatex is
// installed), plots a user would rather look at than read, and an index.html tying them together.
#pragma once

#include <string>
#include <vector>

#include "locogen/runtime/gait.h"
#include "model_handle.h"

namespace locogen::cli {

struct ReportOptions {
  std::string out_dir;
  std::vector<double> params;                   ///< admissible (checked by the caller)
  const runtime::Gait* gait = nullptr;          ///< optional; the stand-in gait for the main job
  std::string gait_description;                 ///< how the gait was given (for the report)
  int periods = 1;
  int steps = 1000;
  int grid = 41;                                ///< samples per shape axis for the field plots
};

/// Writes the report into options.out_dir (created). Returns the list of files written (relative
/// to out_dir). Throws std::runtime_error when a tool it needs fails (gnuplot missing is an error
/// with a clear message; pdflatex missing only skips the PDF, noted in index.html).
std::vector<std::string> WriteReport(ModelHandle& model, const ReportOptions& options);

}  // namespace locogen::cli
