// The CLI's one number format and its JSON printer: numbers in their shortest form that reads back
// exactly (runtime::FormatNumber), strings escaped as nlohmann_json escapes them.
#pragma once

#include <limits>
#include <nlohmann/json.hpp>
#include <string>

#include "locogen/runtime/text.h"

namespace locogen::cli {

/// The project's one number format (locogen/runtime/text.h); DumpJson prints non-finite values as
/// null.
using runtime::FormatNumber;

/// How DumpJson breaks arrays and objects over lines.
struct JsonLayout {
  /// Spaces per level on the levels that are broken over lines; negative: everything on one line.
  int indent = -1;
  /// How many levels, counted from the outermost value, are broken over lines (when indent >= 0);
  /// deeper values are printed on one line.
  int expanded_levels = std::numeric_limits<int>::max();
};

/// `j` as JSON text, without a trailing newline. Floating-point numbers are printed with
/// FormatNumber (non-finite ones as null), everything else as nlohmann_json's dump() prints it.
/// On one line (the default layout), there are no spaces: {"a":[1,2],"b":"x"}. On expanded levels
/// each element is on a line of its own, indented, and keys are followed by ": ", as in
/// nlohmann_json's dump(indent); {.indent = 2, .expanded_levels = 1} prints a list one element a
/// line:
///   [
///     {"name":"a"},
///     {"name":"b"}
///   ]
/// (Pass a json or ordered_json value: a braced list would fit both overloads.)
std::string DumpJson(const nlohmann::json& j, const JsonLayout& layout = {});
std::string DumpJson(const nlohmann::ordered_json& j, const JsonLayout& layout = {});

}  // namespace locogen::cli
