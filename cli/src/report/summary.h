// summary.json: the model, its parameters and singular set, the slice and the simulation results.
#pragma once

#include <string>

#include "report/report_data.h"

namespace locogen::cli::report {

/// The text of summary.json (nlohmann_json's dump(2): shortest round-trip numbers, null for
/// non-finite ones), ending in a newline.
std::string SummaryJson(const ReportData& r);

}  // namespace locogen::cli::report
