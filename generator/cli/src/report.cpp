#include "report.h"

#include <stdexcept>

namespace locogen::cli {

std::vector<std::string> WriteReport(ModelHandle&, const ReportOptions&) {
  throw std::runtime_error("locogen report is not implemented yet");
}

}  // namespace locogen::cli
