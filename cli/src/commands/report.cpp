#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <stdexcept>

#include <CLI/CLI.hpp>

#include "commands.h"
#include "report.h"
#include "report/optimization_plots.h"
#include "report/out_dir.h"
#include "report/text.h"

namespace locogen::cli {

int RunReport(const ReportArgs& a) {
  CheckOutputDirectory(a.out, "--out");  // before the work (a --spec model is derived first)
  auto m = Open(a.model, a.spec);
  if (a.grid < 5 || a.grid > 401) throw UsageError("--grid must be in 5..401");
  if (a.periods < 1 || a.periods > 1000) throw UsageError("--periods must be in 1..1000");
  if (a.steps < 10 || a.steps > 1000000) throw UsageError("--steps must be in 10..1000000");
  if (static_cast<long long>(a.periods) * a.steps > kMaxReportSteps) {
    throw UsageError("--periods x --steps is " + std::to_string(static_cast<long long>(a.periods) * a.steps) +
                     " steps; a report records at most " + std::to_string(kMaxReportSteps) +
                     " (it keeps the whole trajectory): lower --steps or --periods");
  }
  std::unique_ptr<runtime::Gait> gait;
  if ((!a.gait.empty() || !a.gait_file.empty()) && m->shape_names().empty()) {
    throw UsageError("model " + m->name() +
                     " has no shape variables: a gait does not apply (report it without --gait)");
  }
  if (!a.gait.empty() || !a.gait_file.empty()) gait = OpenGait(*m, a.gait, a.gait_file);
  ReportOptions o;
  o.out_dir = a.out;
  o.force = a.force;
  o.spec_path = a.spec;
  o.params = Params(*m, a.params);
  // The plots would be empty or NaN (and gnuplot fails): refuse an undefined gait and parameters
  // that overflow the kernels before writing anything.
  if (gait) {
    constexpr int kSamples = 256;
    for (int k = 0; k <= kSamples; ++k) {
      const double t = 2 * std::numbers::pi * a.periods * k / kSamples;
      if (const std::string problem = runtime::GaitUndefinedAt(*gait, t, m->shape_names()); !problem.empty()) {
        throw UsageError(problem);
      }
    }
  }
  {
    runtime::EvalInputs in;
    in.params = o.params;
    for (std::size_t j = 0; j < m->shape_names().size(); ++j) {
      in.shape.push_back(j % 2 == 0 ? 0.3 + 0.1 * static_cast<double>(j) : -0.7 + 0.1 * static_cast<double>(j));
    }
    in.shape_velocity.assign(in.shape.size(), 0.1);
    in.shape_acceleration.assign(in.shape.size(), 0.1);
    in.torque.assign(in.shape.size(), 0.0);
    for (const auto& q : m->quantities()) {
      const runtime::EvalResult r = m->Evaluate(q.name, in);
      const bool finite = std::all_of(r.values.begin(), r.values.end(), [](double v) { return std::isfinite(v); });
      if ((r.status == runtime::Status::kOk && !finite) || !std::isfinite(r.determinant)) {
        throw UsageError("the parameters are too large for double precision: " + q.name +
                         " is not finite at a generic shape");
      }
    }
  }
  std::optional<report::OptimizationData> optimization;
  if (!a.optimization.empty()) {
    const std::string text = report::ReadText(a.optimization);
    if (text.empty()) throw UsageError("--optimization: cannot read " + a.optimization);
    try {
      optimization = report::ParseOptimization(text, a.optimization);
    } catch (const std::invalid_argument& e) {
      throw UsageError(std::string("--optimization: ") + e.what());
    }
    if (optimization->model != m->name()) {
      throw UsageError("--optimization: " + a.optimization + " optimizes model " + optimization->model + ", not " +
                       m->name());
    }
    o.optimization = &*optimization;
  }
  o.gait = gait.get();
  o.gait_description = !a.gait_file.empty() ? a.gait_file : a.gait;
  o.periods = a.periods;
  o.steps = a.steps;
  o.grid = a.grid;
  std::vector<std::string> files;
  try {
    files = WriteReport(*m, o);
  } catch (const report::OutDirError& e) {  // e.g. files of the user's that it would overwrite
    throw UsageError(e.what());
  } catch (const std::runtime_error& e) {  // a tool (gnuplot, pdflatex) missing or failing
    throw ToolError(e.what());
  }
  Print(Json{{"model", m->name()}, {"out", a.out}, {"files", files}});
  return 0;
}

CLI::App* AddReportCommand(CLI::App& app, ReportArgs& rep) {
  CLI::App* report = app.add_subcommand("report", "LaTeX/PDF of every formula, plots and index.html in DIR");
  AddModelOptions(report, rep.model, rep.spec);
  AddGaitOptions(report, rep.gait, rep.gait_file, rep.periods);  // simulated and drawn over the plots
  report->add_option("--steps", rep.steps, "RKMK4 steps per period (default 1000)");
  report->add_option("--grid", rep.grid, "samples per shape axis for field plots (default 41)");
  AddParamOption(report, rep.params);
  report->add_option("--optimization", rep.optimization,
                     "an optimize-gait result (its JSON): plot the objective per iteration (and a sweep's trade-off)");
  report->add_option("--out", rep.out, "output directory")->required();
  report->add_flag("--force", rep.force,
                   "overwrite files in DIR that have an output's name although no earlier report wrote them");
  return report;
}

}  // namespace locogen::cli
