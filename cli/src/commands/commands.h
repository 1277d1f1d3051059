// The locogen CLI's commands (one file each) and what they share: argument types, errors with
// their exit codes, number parsing, model opening and the JSON output.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "json_output.h"
#include "locogen/catalogue/catalogue.h"
#include "model_handle.h"

namespace CLI {
class App;
class ParseError;
class Validator;
}  // namespace CLI

namespace locogen::cli {

using Json = nlohmann::ordered_json;  // members in insertion order

constexpr int kExitBadInput = 2;
constexpr int kExitSingular = 3;
constexpr const char* kSingularSet = "singular-set";

/// A user mistake: exit 2 with "locogen: error: ...".
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};
/// A singular configuration: exit 3.
struct SingularError : std::runtime_error {
  using std::runtime_error::runtime_error;
};
/// A missing or failing external tool (gnuplot, pdflatex): exit 1.
struct ToolError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// One JSON value a line of stdout, in the CLI's number format (json_output.h).
void Print(const Json& j, const JsonLayout& layout = {});

/// A finite double in the normal range; UsageError naming `what` otherwise.
double ParseNumber(const std::string& text, const std::string& what);
/// A comma-separated list of ParseNumber values.
std::vector<double> ParseList(const std::string& text, const std::string& what);
/// Every number the CLI prints must be finite (the JSON has no NaN or inf): a non-finite value
/// means the inputs overflow double precision.
void RequireFinite(const double* v, std::size_t n, const std::string& what);
std::string Join(const std::vector<std::string>& xs);

/// The model of --model NAME or --spec SPEC (exactly one); `geometry_only`: a spec is derived only
/// as far as drawing it needs (gen::DeriveGeometry).
std::unique_ptr<ModelHandle> Open(const std::string& model, const std::string& spec, bool geometry_only = false);
/// The --model NAME | --spec SPEC pair every command that opens a model takes (see Open).
void AddModelOptions(CLI::App* command, std::string& model, std::string& spec);
/// The repeatable --param NAME=VALUE option (see Params).
void AddParamOption(CLI::App* command, std::vector<std::string>& assignments);
/// The gait of simulate and report: --gait 'alpha1 = EXPR; ...' or --gait-file FILE, over
/// --periods periods.
void AddGaitOptions(CLI::App* command, std::string& gait, std::string& gait_file, int& periods);
/// The parameter vector: defaults, overridden by NAME=VALUE assignments, checked.
std::vector<double> Params(const ModelHandle& m, const std::vector<std::string>& assignments);
/// A quantity's value: a number (1 x 1), a flat array (column vectors) or an array of rows.
Json Value(const QuantityDesc& q, const std::vector<double>& row_major);

// ---- the commands ----------------------------------------------------------------------------

int RunModels();

struct EvalArgs {
  std::string model, spec, quantity, shape, theta, tolerance, shape_velocity, shape_acceleration, torque;
  std::vector<std::string> params;
  std::string momentum;         ///< p, comma separated (systems with momentum)
  std::string shapes_file;      ///< batch evaluation: one configuration per CSV row (eval_batch.cpp)
  std::string format = "json";  ///< batch output: json (one object a line) or csv
};
CLI::App* AddEvalCommand(CLI::App& app, EvalArgs& args);
int RunEval(const EvalArgs& args);

struct SimulateArgs {
  std::string model, spec, gait, gait_file, out;
  std::string torque, initial_shape, initial_shape_velocity, initial_momentum, initial_body_velocity;
  std::string max_evaluations;  ///< empty: runtime::kDefaultMaxEvaluations
  double duration = 0;
  std::vector<std::string> params;
  int periods = 1, steps = 1000;
};
CLI::App* AddSimulateCommand(CLI::App& app, SimulateArgs& args);
int RunSimulate(const SimulateArgs& args);

struct ReportArgs {
  std::string model, spec, gait, gait_file, out;
  std::string optimization;  ///< an optimize-gait result (JSON) to plot
  std::vector<std::string> params;
  int periods = 1, steps = 1000, grid = 41;
  bool force = false;  ///< overwrite files of the user's that have an output's name
};
CLI::App* AddReportCommand(CLI::App& app, ReportArgs& args);
int RunReport(const ReportArgs& args);

struct DrawArgs {
  std::string model, spec, shape, out;
  std::vector<std::string> params;
};
CLI::App* AddDrawCommand(CLI::App& app, DrawArgs& args);
int RunDraw(const DrawArgs& args);

struct OptimizeGaitArgs {
  std::string model, spec, objective, direction, metric = "mass", bound = "2.5", min_det = "0.05";
  std::string initial, initial_file, sweep_bound, out;
  std::vector<std::string> params;
  std::string seed = "0";  ///< parsed exactly (a 64-bit unsigned number)
  int order = 2, starts = 8, steps = 1000, max_evaluations = 1000;
  bool force = false;  ///< a sweep may overwrite existing FILE-k.yaml
};
CLI::App* AddOptimizeGaitCommand(CLI::App& app, OptimizeGaitArgs& args);
int RunOptimizeGait(const OptimizeGaitArgs& args);

struct LatexArgs {
  std::string model, spec, quantity, entry;
};
CLI::App* AddLatexCommand(CLI::App& app, LatexArgs& args);
int RunLatex(const LatexArgs& args);

/// What a model is, from its quantities (the catalogue's SystemFacts: k the rows of
/// constraint-matrix, m the columns of momentum-basis, a Lagrangian): the numbers `locogen models`
/// lists and the reasons `eval` gives for a quantity the model does not have.
struct ModelFacts : gen::SystemFacts {
  /// "principally kinematic" (m = 0), "mixed" (0 < m < 3) or "purely mechanical" (no rows).
  std::string system() const;
};
ModelFacts FactsOf(const ModelHandle& m);

/// Throws UsageError if `dir` cannot be an output directory (a file, an empty path, not creatable
/// or not writable); `option` names the option in the message. Creates nothing.
void CheckOutputDirectory(const std::string& dir, const std::string& option);

/// A validator for options whose value must not be empty (`--out ''`): CLI11 reports it as
/// "--out: ..." and the CLI exits 2.
const CLI::Validator& NonEmpty();

/// The argument parser's error in locogen's words (printed after "locogen: error: "): stray
/// arguments summarised, an unknown or missing command named, conversion failures and missing
/// values saying what was expected.
std::string ParseErrorMessage(const CLI::App& app, const CLI::ParseError& e);

/// A gait from --gait TEXT or --gait-file FILE (exactly one).
std::unique_ptr<runtime::Gait> OpenGait(const ModelHandle& m, const std::string& text, const std::string& file);
/// The most steps a simulation accepts (periods x steps per period; a report: kMaxReportSteps).
constexpr long long kMaxTotalSteps = 100000000;

}  // namespace locogen::cli
