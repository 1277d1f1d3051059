#include <cerrno>
#include <cmath>
#include <iostream>
#include <limits>
#include <regex>
#include <sstream>

#include <CLI/CLI.hpp>

#include "commands.h"
#include "locogen/driver/derive_command.h"
#include "locogen/plan/plan.h"

namespace locogen::cli {
namespace {

/// `arg` quoted, shortened to a readable length.
std::string Quoted(const std::string& arg) {
  constexpr std::size_t kMax = 60;
  return "'" + (arg.size() > kMax ? arg.substr(0, kMax) + "..." : arg) + "'";
}

/// The option called `name` in the subcommand that was being parsed (or in `app`); null if none.
const CLI::Option* FindOption(const CLI::App& app, const std::string& name) {
  for (const CLI::App* sub : app.get_subcommands()) {
    if (const CLI::Option* o = sub->get_option_no_throw(name)) return o;
  }
  return app.get_option_no_throw(name);
}

}  // namespace

std::string ParseErrorMessage(const CLI::App& app, const CLI::ParseError& e) {
  const std::string what = e.what();
  if (app.get_subcommands().empty()) {  // no command recognised: name the commands
    std::vector<std::string> commands;
    for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
      commands.push_back(sub->get_name());
    }
    const std::vector<std::string> args = app.remaining();
    const std::string list = "(commands: " + Join(commands) + "; see locogen --help)";
    if (args.empty()) return "give a command " + list;
    if (args.front().rfind("-", 0) != 0) return "unknown command " + Quoted(args.front()) + " " + list;
  }
  if (dynamic_cast<const CLI::ExtrasError*>(&e) != nullptr || dynamic_cast<const CLI::RequiredError*>(&e) != nullptr) {
    const std::vector<std::string> extras = app.remaining(/*recurse=*/true);
    if (!extras.empty()) {
      std::string msg = "unexpected argument " + Quoted(extras.front());
      if (extras.size() > 1) msg += " (and " + std::to_string(extras.size() - 1) + " more)";
      return msg + "; see locogen --help";
    }
    return what;
  }
  std::smatch m;
  // "--out: 1 required TEXT missing"
  if (std::regex_match(what, m, std::regex("(\\S+): [0-9]+ required \\S+ missing"))) {
    return m[1].str() + " needs a value";
  }
  // "Could not convert: --steps = 1e3"
  if (std::regex_match(what, m, std::regex("Could not convert: (\\S+) = (.*)"))) {
    const CLI::Option* o = FindOption(app, m[1].str());
    const std::string type = o != nullptr ? o->get_type_name() : "";
    const std::string kind = type == "INT"     ? "a whole number in -2147483648..2147483647"
                             : type == "FLOAT" ? "a number"
                                               : "a valid value";
    return m[1].str() + ": " + Quoted(m[2].str()) + " is not " + kind;
  }
  return what;
}

void Print(const Json& j, const JsonLayout& layout) { std::cout << DumpJson(j, layout) << "\n"; }

double ParseNumber(const std::string& text_in, const std::string& what) {
  // Spaces around a number are allowed ("--shape '0.3, -0.7'").
  const std::size_t first = text_in.find_first_not_of(" \t");
  const std::size_t last = text_in.find_last_not_of(" \t");
  const std::string text = first == std::string::npos ? std::string() : text_in.substr(first, last - first + 1);
  const char* begin = text.c_str();
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(begin, &end);
  if (text.empty() || end != begin + text.size()) {
    throw UsageError(what + ": '" + text_in + "' is not a number");
  }
  if (!std::isfinite(v) || (errno == ERANGE && std::abs(v) > 1)) {
    throw UsageError(what + ": '" + text_in + "' is not a finite number");
  }
  if (errno == ERANGE || (v != 0 && std::abs(v) < std::numeric_limits<double>::min())) {
    throw UsageError(what + ": '" + text_in + "' is below the normal double range (use 0 or a larger value)");
  }
  return v;
}

void RequireFinite(const double* v, std::size_t n, const std::string& what) {
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(v[i])) {
      throw UsageError("the " + what +
                       " is not finite: the inputs (parameters, initial state, gait or "
                       "torques) are too large for double precision");
    }
  }
}

std::vector<double> ParseList(const std::string& text, const std::string& what) {
  std::vector<double> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) out.push_back(ParseNumber(item, what));
  if (!text.empty() && text.back() == ',') throw UsageError(what + ": trailing comma in '" + text + "'");
  return out;
}

std::string Join(const std::vector<std::string>& xs) {
  std::string s;
  for (std::size_t i = 0; i < xs.size(); ++i) s += (i ? ", " : "") + xs[i];
  return s;
}

void AddModelOptions(CLI::App* command, std::string& model, std::string& spec) {
  command->add_option("--model", model, "built-in model name");
  command->add_option("--spec", spec, "derive this spec in-process instead of a built-in model (CLN evaluation)");
}

void AddParamOption(CLI::App* command, std::vector<std::string>& assignments) {
  command->add_option("--param", assignments, "NAME=VALUE (repeatable)")->allow_extra_args(false);
}

void AddGaitOptions(CLI::App* command, std::string& gait, std::string& gait_file, int& periods) {
  command->add_option("--gait", gait, "'alpha1 = EXPR; alpha2 = EXPR' in t over one period [0, 2 pi)");
  command->add_option("--gait-file", gait_file, "YAML gait file (Fourier series or expressions; docs/gaits.md)");
  command->add_option("--periods", periods, "number of gait periods (default 1)");
}

std::unique_ptr<ModelHandle> Open(const std::string& model, const std::string& spec, bool geometry_only) {
  if (model.empty() == spec.empty()) throw UsageError("give exactly one of --model NAME or --spec SPEC");
  if (!spec.empty()) return geometry_only ? OpenSpecGeometry(spec) : OpenSpec(spec);
  auto handle = OpenBuiltin(model);
  if (!handle) {
    throw UsageError("unknown model '" + model + "' (built-in models: " + Join(BuiltinNames()) + ")");
  }
  return handle;
}

std::vector<double> Params(const ModelHandle& m, const std::vector<std::string>& assignments) {
  const std::vector<ParamDesc> params = m.params();
  std::vector<double> values;
  for (const auto& p : params) values.push_back(p.default_value);
  std::vector<bool> given(params.size(), false);
  for (const std::string& a : assignments) {
    const std::size_t eq = a.find('=');
    if (eq == std::string::npos) throw UsageError("--param expects NAME=VALUE, got '" + a + "'");
    const std::string name = a.substr(0, eq);
    std::size_t k = 0;
    while (k < params.size() && params[k].name != name) ++k;
    if (k < params.size() && given[k]) throw UsageError("--param " + name + " is given more than once");
    if (k < params.size()) given[k] = true;
    if (k == params.size()) {
      std::vector<std::string> names;
      for (const auto& p : params) names.push_back(p.name);
      throw UsageError("unknown parameter '" + name + "' for model " + m.name() + " (parameters: " + Join(names) + ")");
    }
    values[k] = ParseNumber(a.substr(eq + 1), "--param " + name);
  }
  if (auto problem = m.CheckParams(values)) throw UsageError("invalid parameters: " + *problem);
  return values;
}

std::string ModelFacts::system() const {
  const gen::SystemClass c = momentum_dim == 0        ? gen::SystemClass::kPrincipallyKinematic
                             : constraint_rows == 0   ? gen::SystemClass::kPurelyMechanical
                                                      : gen::SystemClass::kMixed;
  return gen::SystemClassName(c);
}

ModelFacts FactsOf(const ModelHandle& m) {
  ModelFacts f;
  f.shape_dim = static_cast<int>(m.shape_names().size());
  if (const auto c = m.FindQuantity("constraint-matrix")) f.constraint_rows = c->rows;
  if (const auto e = m.FindQuantity("momentum-basis")) f.momentum_dim = e->cols;
  f.dynamics = m.FindQuantity("lagrangian-matrix").has_value();
  return f;
}

const CLI::Validator& NonEmpty() {
  static const CLI::Validator v(
      [](const std::string& value) { return value.empty() ? std::string("the value is empty") : std::string(); },
      "NOT EMPTY");
  return v;
}

void CheckOutputDirectory(const std::string& dir, const std::string& option) {
  const std::string problem = gen::OutputDirectoryProblem(dir);
  if (!problem.empty()) throw UsageError(option + ": " + problem);
}

Json Value(const QuantityDesc& q, const std::vector<double>& v) {
  if (q.rows == 1 && q.cols == 1) return v[0];
  Json rows = Json::array();
  for (int i = 0; i < q.rows; ++i) {
    const auto row = v.begin() + static_cast<std::ptrdiff_t>(i * q.cols);
    if (q.cols == 1) {
      rows.push_back(*row);
    } else {
      rows.push_back(std::vector<double>(row, row + q.cols));
    }
  }
  return rows;
}

}  // namespace locogen::cli
