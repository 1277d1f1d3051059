// `locogen eval --shapes-file FILE`: the quantity at every configuration of a CSV file, so that a
// sweep pays for one process start (and, with --spec, one derivation).
//
// The file: a header naming the columns, then one configuration per row; blank lines and lines
// starting with '#' are skipped. Columns: every shape variable (required), `theta`, and per shape
// variable NAME_dot (velocity), NAME_ddot (acceleration), then tau1..tauS (torques) and p1..pM
// (momentum), in any order. A group of columns is given completely or not at all; where it is not,
// the option (--shape-velocity, ...) gives one value for every row. Every input error names its
// line and is found before anything is evaluated. Output: one JSON object a line
// ({"line", "model", "quantity", "shape", "theta", "value"}) or, with --format csv, a header and one
// row per configuration. A row at a singular configuration prints "value": null with "singular":
// MESSAGE (CSV: empty values, status "singular") and the command exits 3 after the last row.
#include <algorithm>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>

#include "eval.h"

namespace locogen::cli {
namespace {

/// One group of columns: one per shape variable (or momentum component).
struct Group {
  std::string name;        ///< for messages, e.g. "shape velocity"
  std::string option;      ///< the option giving a value for every row
  std::uint32_t flag = 0;  ///< the input flag of the quantities that need it
  std::vector<std::string> columns;
  std::vector<int> index;  ///< column index in the file per entry (-1: absent)
  std::vector<double> runtime::EvalInputs::*member = nullptr;
};

std::string Trim(const std::string& s) {
  const std::size_t a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos) return "";
  return s.substr(a, s.find_last_not_of(" \t\r") - a + 1);
}

std::vector<std::string> SplitFields(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string item;
  while (std::getline(ss, item, ',')) out.push_back(Trim(item));
  if (!line.empty() && line.back() == ',') out.push_back("");
  return out;
}

/// The rows of the file (line number, fields) after its header.
struct Table {
  std::vector<std::string> header;
  int header_line = 0;
  std::vector<std::pair<int, std::vector<std::string>>> rows;
};

/// The bounds of a shapes file: a line (a device such as /dev/zero has no end of line) and the
/// configurations of one run.
constexpr std::size_t kMaxLineBytes = 1 << 16;
constexpr std::size_t kMaxRows = 1000000;

/// std::getline with a bound: false at the end of the input; throws past kMaxLineBytes.
bool ReadLine(std::istream& in, std::string& line, const std::string& path, int n) {
  line.clear();
  for (int c = in.get(); c != std::char_traits<char>::eof(); c = in.get()) {
    if (c == '\n') return true;
    if (line.size() == kMaxLineBytes) {
      throw UsageError(path + ":" + std::to_string(n) + ": the line is longer than " + std::to_string(kMaxLineBytes) +
                       " bytes (not a shapes file?)");
    }
    line.push_back(static_cast<char>(c));
  }
  return !line.empty();
}

Table ReadTable(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw UsageError("--shapes-file: cannot read '" + path + "'");
  Table t;
  std::string line;
  int n = 0;
  while (ReadLine(f, line, path, n + 1)) {
    ++n;
    if (n == 1 && line.rfind("\xEF\xBB\xBF", 0) == 0) line.erase(0, 3);  // a UTF-8 byte order mark
    if (t.rows.size() == kMaxRows) {
      throw UsageError(path + ":" + std::to_string(n) + ": more than " + std::to_string(kMaxRows) +
                       " configurations in one file: split it");
    }
    const std::string trimmed = Trim(line);
    if (trimmed.empty() || trimmed[0] == '#') continue;
    if (t.header.empty()) {
      t.header = SplitFields(trimmed);
      t.header_line = n;
    } else {
      t.rows.emplace_back(n, SplitFields(trimmed));
    }
  }
  if (t.header.empty()) throw UsageError(path + ": no header line (the column names: the shape variables, ...)");
  return t;
}

/// 1-based names: prefix1, prefix2, ...
std::vector<std::string> Numbered(const std::string& prefix, int n) {
  std::vector<std::string> out;
  for (int j = 1; j <= n; ++j) out.push_back(prefix + std::to_string(j));
  return out;
}

std::vector<std::string> Suffixed(const std::vector<std::string>& names, const std::string& suffix) {
  std::vector<std::string> out;
  for (const std::string& n : names) out.push_back(n + suffix);
  return out;
}

/// The CSV column names of a quantity's value: value, value1.. (vectors), value1_1.. (matrices).
std::vector<std::string> ValueColumns(const QuantityDesc& q) {
  if (q.rows == 1 && q.cols == 1) return {"value"};
  std::vector<std::string> out;
  for (int i = 1; i <= q.rows; ++i) {
    for (int j = 1; j <= q.cols; ++j) {
      out.push_back("value" + std::to_string(i) + (q.cols == 1 ? "" : "_" + std::to_string(j)));
    }
  }
  return out;
}

std::string CsvLine(const std::vector<std::string>& fields) {
  std::string line;
  for (std::size_t k = 0; k < fields.size(); ++k) line += (k ? "," : "") + fields[k];
  return line;
}

}  // namespace

int RunEvalBatch(const EvalArgs& a, ModelHandle& m, const ModelFacts& facts, const QuantityDesc& q,
                 const EvalDefaults& d) {
  if (a.quantity == kSingularSet) {
    throw UsageError("singular-set does not depend on the configuration: evaluate it without --shapes-file");
  }
  const std::string& path = a.shapes_file;
  const Table table = ReadTable(path);
  const std::vector<std::string> shape = m.shape_names();
  using In = runtime::EvalInputs;
  std::vector<Group> groups = {
      {"shape", "--shape", 0, shape, {}, &In::shape},
      {"shape velocity",
       "--shape-velocity",
       runtime::kInputShapeVelocity,
       Suffixed(shape, "_dot"),
       {},
       &In::shape_velocity},
      {"shape acceleration",
       "--shape-acceleration",
       runtime::kInputShapeAcceleration,
       Suffixed(shape, "_ddot"),
       {},
       &In::shape_acceleration},
      {"torque", "--torque", runtime::kInputTorque, Numbered("tau", facts.shape_dim), {}, &In::torque},
      {"momentum", "--momentum", runtime::kInputMomentum, Numbered("p", facts.momentum_dim), {}, &In::momentum}};
  std::map<std::string, int> column;  // name -> index in the header
  const std::string at_header = path + ":" + std::to_string(table.header_line) + ": ";
  for (std::size_t k = 0; k < table.header.size(); ++k) {
    const std::string& name = table.header[k];
    if (!column.emplace(name, static_cast<int>(k)).second) throw UsageError(at_header + "column '" + name + "' twice");
  }
  std::vector<std::string> known = {"theta"};
  for (Group& g : groups) {
    known.insert(known.end(), g.columns.begin(), g.columns.end());
    std::vector<std::string> missing;
    for (const std::string& c : g.columns) {
      const auto it = column.find(c);
      g.index.push_back(it == column.end() ? -1 : it->second);
      if (it == column.end()) missing.push_back(c);
    }
    if (!missing.empty() && missing.size() != g.columns.size()) {
      throw UsageError(at_header + "the " + g.name + " columns must all be given or none: missing " + Join(missing));
    }
    if (!missing.empty() && g.option == "--shape" && !g.columns.empty()) {
      throw UsageError(at_header + "no shape columns: the header must name " + Join(g.columns));
    }
    const bool from_option = !((d.in).*(g.member)).empty();
    if (!missing.empty() && (q.inputs & g.flag) && !from_option) {
      throw UsageError(at_header + "quantity " + a.quantity + " needs the " + g.name + ": columns " + Join(g.columns) +
                       " (or " + g.option + " for every row)");
    }
  }
  for (const std::string& name : table.header) {
    if (std::find(known.begin(), known.end(), name) == known.end()) {
      throw UsageError(at_header + "unknown column '" + name + "' (columns of model " + m.name() + ": " + Join(known) +
                       ")");
    }
  }
  const auto theta_column = column.find("theta");
  if (theta_column != column.end() && d.theta_given) {
    throw UsageError(at_header + "a theta column and --theta: give one of them");
  }

  // Every row's inputs, checked before anything is evaluated.
  struct Row {
    int line;
    const std::vector<std::string>* fields;
    In in;
  };
  std::vector<Row> rows;
  for (const auto& [line, fields] : table.rows) {
    const std::string at = path + ":" + std::to_string(line) + ": ";
    if (fields.size() != table.header.size()) {
      throw UsageError(at + std::to_string(fields.size()) + " fields, the header has " +
                       std::to_string(table.header.size()));
    }
    In in = d.in;
    try {
      for (const Group& g : groups) {
        if (g.index.empty() || g.index[0] < 0) continue;
        std::vector<double>& v = in.*(g.member);
        v.clear();
        for (std::size_t j = 0; j < g.columns.size(); ++j) {
          v.push_back(ParseNumber(fields[static_cast<std::size_t>(g.index[j])], g.columns[j]));
        }
      }
      if (theta_column != column.end()) {
        in.theta = ParseNumber(fields[static_cast<std::size_t>(theta_column->second)], "theta");
      }
    } catch (const UsageError& e) {
      throw UsageError(at + e.what());
    }
    rows.push_back({line, &fields, std::move(in)});
  }

  const bool csv = a.format == "csv";
  const std::vector<std::string> value_columns = ValueColumns(q);
  if (csv) {
    std::vector<std::string> head = {"line"};
    head.insert(head.end(), table.header.begin(), table.header.end());
    head.insert(head.end(), value_columns.begin(), value_columns.end());
    head.push_back("status");
    std::cout << CsvLine(head) << "\n";
  }
  bool any_singular = false;
  for (const Row& row : rows) {
    std::optional<std::vector<double>> values;
    std::string singular;
    try {
      values = EvaluateChecked(m, q, row.in);
    } catch (const SingularError& e) {
      singular = e.what();
      any_singular = true;
    } catch (const UsageError& e) {
      throw UsageError(path + ":" + std::to_string(row.line) + ": " + e.what());
    }
    if (csv) {
      std::vector<std::string> fields = {std::to_string(row.line)};
      fields.insert(fields.end(), row.fields->begin(), row.fields->end());
      if (values) {
        for (double v : *values) fields.push_back(FormatNumber(v));
      } else {
        fields.insert(fields.end(), value_columns.size(), "");
      }
      fields.push_back(values ? "ok" : "singular");
      std::cout << CsvLine(fields) << "\n";
    } else {
      Json out{{"line", row.line},
               {"model", m.name()},
               {"quantity", a.quantity},
               {"shape", row.in.shape},
               {"theta", row.in.theta}};
      out["value"] = values ? Value(q, *values) : Json();
      if (!values) out["singular"] = singular;
      Print(out);
    }
  }
  return any_singular ? kExitSingular : 0;
}

}  // namespace locogen::cli
