// index.html: the model, its parameters and singular set, the gait and the simulation results,
// the conventions, and every plot with its caption and files. Self-contained (loads nothing).
#pragma once

#include <string>

#include "report/report_data.h"

namespace locogen::cli::report {

std::string IndexHtml(const ReportData& r);

}  // namespace locogen::cli::report
