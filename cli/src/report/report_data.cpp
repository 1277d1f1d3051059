#include "report/report_data.h"

#include "report/text.h"

namespace locogen::cli::report {

std::string ReportData::SliceNote() const {
  if (s <= 2) return "";
  std::string held;
  for (int j = 2; j < s; ++j) {
    held += (j > 2 ? ", " : "") + names[static_cast<std::size_t>(j)] + " = " + Short(base[static_cast<std::size_t>(j)]);
  }
  return " The model has " + std::to_string(s) + " shape variables: this is the slice through the first two with " +
         held + (gait ? " (the gait's mean shape)" : " (no gait given: held at 0)") +
         "; the gait curve is its projection.";
}

}  // namespace locogen::cli::report
