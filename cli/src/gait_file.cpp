// Gait files (gait_file.h, docs/gaits.md): YAML -> runtime::FourierGait or
// runtime::ExpressionGait, with every problem reported as a gen::SpecError at the offending node.
#include "gait_file.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <exception>
#include <string_view>
#include <system_error>
#include <utility>

#include "locogen/core/diagnostics.h"
#include "locogen/runtime/expression.h"
#include "locogen/spec/source_text.h"

namespace locogen::cli {

namespace {

using gen::DescribeNode;
using gen::Excerpt;
using gen::Join;
using gen::SourceLoc;
using gen::SpecError;

/// Most bytes of text quoted from the file in a message.
constexpr std::size_t kExcerptBytes = 40;

/// A map entry with the positions of its key and value.
struct Entry {
  std::string key;
  YAML::Node value;
  SourceLoc key_loc;
  SourceLoc value_loc;
};

class GaitReader {
 public:
  GaitReader(const std::string& text, std::string path, const std::vector<std::string>& names)
      : text_(text), path_(std::move(path)), names_(names) {}

  std::unique_ptr<runtime::Gait> Read(const YAML::Node& root) {
    const SourceLoc root_loc = Loc(root, SourceLoc{path_, 1, 1});
    if (root.IsNull()) {
      throw SpecError(root_loc, "the gait file is empty; expected a map with keys gait and shape");
    }
    if (!root.IsMap()) {
      throw SpecError(root_loc, "the gait file must be a map with keys gait and shape, not " + DescribeNode(root));
    }
    const std::vector<Entry> top = Entries(root, root_loc, "the gait file", {"gait", "shape"});
    const Entry& gait = Require(top, "gait", root_loc, "the gait file");
    const Entry& shape = Require(top, "shape", root_loc, "the gait file");
    if (!gait.value.IsScalar()) {
      throw SpecError(gait.value_loc, "'gait' must be fourier or expression, not " + DescribeNode(gait.value));
    }
    const std::string kind = gait.value.Scalar();
    if (kind != "fourier" && kind != "expression") {
      throw SpecError(gait.value_loc,
                      "unknown gait type '" + Excerpt(kind, kExcerptBytes) + "'; expected one of: fourier, expression");
    }
    if (!shape.value.IsMap()) {
      throw SpecError(shape.value_loc, "'shape' must be a map from the shape variables (" + Join(names_, ", ") +
                                           ") to their " + (kind == "fourier" ? "series" : "expressions") + ", not " +
                                           DescribeNode(shape.value));
    }
    const std::vector<const Entry*> per_variable = ShapeEntries(shape);
    if (kind == "fourier") {
      std::vector<runtime::FourierGait::Series> series;
      for (const Entry* e : per_variable) series.push_back(ReadSeries(*e));
      return std::make_unique<runtime::FourierGait>(std::move(series), names_);
    }
    std::vector<runtime::Expression> expressions;
    for (const Entry* e : per_variable) expressions.push_back(ReadExpression(*e));
    return std::make_unique<runtime::ExpressionGait>(std::move(expressions), names_);
  }

 private:
  SourceLoc Loc(const YAML::Node& node, const SourceLoc& fallback) const { return gen::NodeLoc(node, path_, fallback); }

  /// The entries of a map, checking that keys are allowed names and unique. An empty `allowed`
  /// allows any scalar key.
  std::vector<Entry> Entries(const YAML::Node& map, const SourceLoc& map_loc, const std::string& context,
                             const std::vector<std::string>& allowed) const {
    std::vector<Entry> entries;
    for (auto it = map.begin(); it != map.end(); ++it) {
      const YAML::Node key = it->first;
      const YAML::Node value = it->second;
      const SourceLoc key_loc = Loc(key, map_loc);
      if (!key.IsScalar()) {
        throw SpecError(key_loc, "keys in " + context + " must be names, not " + DescribeNode(key));
      }
      const std::string name = key.Scalar();
      if (!allowed.empty() && std::find(allowed.begin(), allowed.end(), name) == allowed.end()) {
        throw SpecError(key_loc, "unknown key '" + Excerpt(name, kExcerptBytes) + "' in " + context +
                                     "; expected one of: " + Join(allowed, ", "));
      }
      for (const Entry& first : entries) {
        if (first.key == name) {
          throw SpecError(key_loc, "duplicate key '" + Excerpt(name, kExcerptBytes) + "' in " + context +
                                       " (first at line " + std::to_string(first.key_loc.line) + ")");
        }
      }
      // The mark of a null value is that of the next token: use the key's position.
      entries.push_back(Entry{name, value, key_loc, value.IsNull() ? key_loc : Loc(value, key_loc)});
    }
    return entries;
  }

  static const Entry* Find(const std::vector<Entry>& entries, std::string_view key) {
    for (const Entry& e : entries) {
      if (e.key == key) return &e;
    }
    return nullptr;
  }

  static const Entry& Require(const std::vector<Entry>& entries, std::string_view key, const SourceLoc& loc,
                              const std::string& context) {
    const Entry* e = Find(entries, key);
    if (e == nullptr) {
      throw SpecError(loc, "missing required key '" + std::string(key) + "' in " + context);
    }
    return *e;
  }

  /// The entries of `shape`, one per shape variable, in the order of names_.
  std::vector<const Entry*> ShapeEntries(const Entry& shape) {
    shape_entries_ = Entries(shape.value, shape.value_loc, "'shape'", {});
    for (const Entry& e : shape_entries_) {
      if (std::find(names_.begin(), names_.end(), e.key) == names_.end()) {
        throw SpecError(e.key_loc, "unknown shape variable '" + Excerpt(e.key, kExcerptBytes) +
                                       "'; the model's shape variables are: " + Join(names_, ", "));
      }
    }
    std::vector<const Entry*> out;
    std::vector<std::string> missing;
    for (const std::string& name : names_) {
      const Entry* e = Find(shape_entries_, name);
      if (e == nullptr) missing.push_back(name);
      out.push_back(e);
    }
    if (!missing.empty()) {
      throw SpecError(shape.value_loc,
                      std::string(missing.size() == 1 ? "missing shape variable " : "missing shape variables ") +
                          Join(missing, ", ", "'") + " in 'shape'");
    }
    return out;
  }

  runtime::FourierGait::Series ReadSeries(const Entry& entry) const {
    const std::string context = "the series of '" + entry.key + "'";
    if (!entry.value.IsMap()) {
      throw SpecError(entry.value_loc,
                      context + " must be a map with keys a0, cos and sin, not " + DescribeNode(entry.value));
    }
    const std::vector<Entry> keys = Entries(entry.value, entry.value_loc, context, {"a0", "cos", "sin"});
    runtime::FourierGait::Series series;
    if (const Entry* a0 = Find(keys, "a0")) {
      series.a0 = ReadNumber(a0->value, a0->value_loc, "a0 of '" + entry.key + "'");
    }
    if (const Entry* c = Find(keys, "cos")) series.cos = ReadCoefficients(*c, entry.key);
    if (const Entry* s = Find(keys, "sin")) series.sin = ReadCoefficients(*s, entry.key);
    return series;
  }

  std::vector<double> ReadCoefficients(const Entry& list, const std::string& variable) const {
    const std::string what = list.key + " of '" + variable + "'";
    if (!list.value.IsSequence()) {
      throw SpecError(list.value_loc, what + " must be a list of numbers, not " + DescribeNode(list.value));
    }
    std::vector<double> out;
    int k = 0;
    for (auto it = list.value.begin(); it != list.value.end(); ++it) {
      const YAML::Node item = *it;
      const SourceLoc loc = Loc(item, list.value_loc);
      if (++k > kMaxHarmonics) {
        throw SpecError(loc, "too many harmonics in " + what + " (at most " + std::to_string(kMaxHarmonics) + ")");
      }
      const std::string name = list.key + "[" + std::to_string(k - 1) + "] of '" + variable + "'";
      const double v = ReadNumber(item, loc, name);
      // Harmonic k enters the second derivative as k^2 v: keep every term (and their sum) finite.
      if (!(static_cast<double>(k) * k * std::abs(v) <= 1e300)) {
        throw SpecError(loc, name + " is too large: the gait's second derivative (" + std::to_string(k * k) +
                                 " times it) would overflow double precision");
      }
      out.push_back(v);
    }
    return out;
  }

  /// A finite number written as a plain YAML scalar.
  static double ReadNumber(const YAML::Node& node, const SourceLoc& loc, const std::string& what) {
    if (!node.IsScalar()) {
      throw SpecError(loc, what + " must be a number, not " + DescribeNode(node));
    }
    const std::string text = node.Scalar();
    if (node.Tag() == "!") {
      throw SpecError(loc, what + " must be a number, not the string '" + Excerpt(text, kExcerptBytes) + "'");
    }
    std::string lower;
    for (char c : text) lower += (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c;
    std::string_view body = lower;
    if (!body.empty() && (body.front() == '+' || body.front() == '-')) body.remove_prefix(1);
    if (body == ".inf" || body == "inf" || body == "infinity" || body == ".nan" || body == "nan") {
      throw SpecError(loc, what + " must be a finite number, got '" + text + "'");
    }
    std::string_view digits = text;
    if (digits.size() > 1 && digits.front() == '+' && digits[1] != '-' && digits[1] != '+') {
      digits.remove_prefix(1);
    }
    double value = 0;
    const char* end = digits.data() + digits.size();
    const auto [ptr, ec] = std::from_chars(digits.data(), end, value);
    if (ec == std::errc::result_out_of_range) {
      throw SpecError(loc, what + " is out of range for a double, got '" + Excerpt(text, kExcerptBytes) + "'");
    }
    if (ec != std::errc() || ptr != end || digits.empty()) {
      throw SpecError(loc, what + " must be a number, got '" + Excerpt(text, kExcerptBytes) + "'");
    }
    if (!std::isfinite(value)) {
      throw SpecError(loc, what + " must be a finite number, got '" + Excerpt(text, kExcerptBytes) + "'");
    }
    return value;
  }

  runtime::Expression ReadExpression(const Entry& entry) const {
    if (!entry.value.IsScalar()) {
      throw SpecError(entry.value_loc,
                      "the expression for '" + entry.key + "' must be a string, not " + DescribeNode(entry.value));
    }
    const std::string expr = entry.value.Scalar();
    try {
      return runtime::Expression::Parse(expr, {"t"});
    } catch (const runtime::ExpressionError& e) {
      bool exact = false;
      const SourceLoc loc = ExpressionLoc(entry, e.offset(), exact);
      std::string msg = "in the expression for '" + entry.key + "': " + e.what();
      if (!exact) msg += " (at character " + std::to_string(e.offset() + 1) + ")";
      throw SpecError(loc, msg);
    }
  }

  /// The position of character `offset` of a scalar's value in the file: exact when the value is
  /// written verbatim (a plain or quoted scalar without escapes before the offset, on one line);
  /// otherwise the scalar's own position, with `exact` false.
  SourceLoc ExpressionLoc(const Entry& entry, std::size_t offset, bool& exact) const {
    exact = false;
    const YAML::Mark mark = entry.value.Mark();
    if (mark.line < 0 || mark.pos < 0) return entry.value_loc;
    std::size_t start = static_cast<std::size_t>(mark.pos);
    if (start >= text_.size()) return entry.value_loc;
    int column = mark.column + 1;
    if (text_[start] == '"' || text_[start] == '\'') {
      ++start;
      ++column;
    }
    const std::string& value = entry.value.Scalar();
    if (offset > value.size() || start + offset > text_.size()) return entry.value_loc;
    const std::string_view source = std::string_view(text_).substr(start, offset);
    if (source != std::string_view(value).substr(0, offset) || source.find('\n') != std::string_view::npos) {
      return entry.value_loc;
    }
    exact = true;
    return SourceLoc{path_, mark.line + 1, column + static_cast<int>(offset)};
  }

  const std::string& text_;
  std::string path_;
  const std::vector<std::string>& names_;
  std::vector<Entry> shape_entries_;
};

}  // namespace

std::unique_ptr<runtime::Gait> ReadGaitText(const std::string& text, const std::string& display_path,
                                            const std::vector<std::string>& shape_names) {
  const gen::YamlSource source = gen::LoadYamlSource(text, display_path, "gait file", "a map with keys gait and shape");
  return gen::ReadYamlRoot(source, display_path, "gait",
                           [&] { return GaitReader(source.text, display_path, shape_names).Read(source.root); });
}

std::unique_ptr<runtime::Gait> ReadGaitFile(const std::string& path, const std::vector<std::string>& shape_names) {
  return ReadGaitText(gen::ReadSourceFile(path, "gait file"), path, shape_names);
}

}  // namespace locogen::cli
