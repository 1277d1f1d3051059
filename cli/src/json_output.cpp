#include "json_output.h"

#include <cmath>

namespace locogen::cli {
namespace {

template <typename Json>
void Dump(const Json& j, const JsonLayout& layout, int level, std::string& out) {
  const bool expanded = layout.indent >= 0 && level < layout.expanded_levels;
  // Opens a line for the next element (or for the closing bracket, at `depth`).
  const auto line = [&](int depth) {
    if (expanded) out += "\n" + std::string(static_cast<std::size_t>(layout.indent * depth), ' ');
  };
  if (j.is_array()) {
    if (j.empty()) {
      out += "[]";
      return;
    }
    out += '[';
    bool first = true;
    for (const Json& element : j) {
      if (!first) out += ',';
      first = false;
      line(level + 1);
      Dump(element, layout, level + 1, out);
    }
    line(level);
    out += ']';
  } else if (j.is_object()) {
    if (j.empty()) {
      out += "{}";
      return;
    }
    out += '{';
    bool first = true;
    for (auto it = j.begin(); it != j.end(); ++it) {
      if (!first) out += ',';
      first = false;
      line(level + 1);
      out += Json(it.key()).dump() + (expanded ? ": " : ":");
      Dump(it.value(), layout, level + 1, out);
    }
    line(level);
    out += '}';
  } else if (j.is_number_float()) {
    const double v = j.template get<double>();
    out += std::isfinite(v) ? FormatNumber(v) : "null";
  } else {
    out += j.dump();
  }
}

}  // namespace

std::string DumpJson(const nlohmann::json& j, const JsonLayout& layout) {
  std::string out;
  Dump(j, layout, 0, out);
  return out;
}

std::string DumpJson(const nlohmann::ordered_json& j, const JsonLayout& layout) {
  std::string out;
  Dump(j, layout, 0, out);
  return out;
}

}  // namespace locogen::cli
