// `locogen report`: the model's LaTeX (and PDF), gnuplot plots of the local connection, the height
// functions, the singular set and (with a gait) the simulated motion, summary.json and index.html.
// Every plot is made by a gnuplot script written next to its data files, so the .gp and .dat
// files document exactly what is drawn (docs/report.md).
//
// This file checks the options and runs the steps in order. The parts, one file each here:
//   plane_sampling  the shape planes sampled (and the gait: samples, mean shape, zoom box)
//   contour         the singular set as the zero contour of the determinant (marching squares)
//   plane_plots     the singular-set data, the connection plots, the height-function plots
//   motion_plots    the gait, trajectory and dynamics plots
//   gnuplot         what the scripts share: frame, plane axes, gait overlay, colour scales
//   summary, html   summary.json, index.html
//   process         running pdflatex and gnuplot
//   report_data     what the report has worked out, as the writers above read it
//   robot_drawing   the robot at one shape (links, wheels at their contact points, rotors)
//   out_dir, text   the output directory (and the manifest of the files a report owns);
//                   escaping and short numbers
#include "report.h"

#include <algorithm>
#include <filesystem>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

#include "locogen/runtime/simulate.h"
#include "report/formulas.h"
#include "report/html.h"
#include "report/motion_plots.h"
#include "report/optimization_plots.h"
#include "report/out_dir.h"
#include "report/plane_plots.h"
#include "report/plane_sampling.h"
#include "report/process.h"
#include "report/report_data.h"
#include "report/summary.h"
#include "report/text.h"

namespace locogen::cli {
namespace {

namespace fs = std::filesystem;
using report::OutDir;
using report::ReportData;

constexpr double kPi = std::numbers::pi;

class Report {
 public:
  Report(ModelHandle& model, const ReportOptions& options) : model_(model), o_(options), out_(options.out_dir) {}

  std::vector<std::string> Run();

 private:
  void Check();
  std::vector<std::string> PlannedFiles() const;
  void Steps();
  void Latex();
  void Simulate();
  void WritePlane(const report::PlaneData& d);
  void RunGnuplot();

  ModelHandle& model_;
  const ReportOptions& o_;
  OutDir out_;
  ReportData r_;
  std::string gnuplot_;
};

/// Finds gnuplot and checks the options against the model; fills in what the report is about.
void Report::Check() {
  gnuplot_ = report::FindGnuplot();
  r_.model = model_.name();
  r_.stem = report::FileStem(r_.model);
  r_.names = model_.shape_names();
  r_.s = static_cast<int>(r_.names.size());
  if (const auto basis = model_.FindQuantity("momentum-basis")) r_.m = basis->cols;
  r_.param_descs = model_.params();
  r_.params = o_.params;
  if (r_.params.empty()) {
    for (const ParamDesc& p : r_.param_descs) r_.params.push_back(p.default_value);
  }
  if (r_.params.size() != r_.param_descs.size()) {
    throw std::runtime_error("report: " + std::to_string(r_.params.size()) + " parameter values given, model " +
                             r_.model + " has " + std::to_string(r_.param_descs.size()));
  }
  if (!report::AllFinite(r_.params)) {
    throw std::runtime_error("report: parameter values must be finite");
  }
  if (o_.grid < 5 || o_.grid > 401) throw std::runtime_error("report: grid must be in 5..401");
  if (o_.gait) {
    if (o_.gait->shape_dim() != r_.s) {
      throw std::runtime_error("report: the gait has " + std::to_string(o_.gait->shape_dim()) +
                               " shape variables, model " + r_.model + " has " + std::to_string(r_.s));
    }
    if (o_.periods < 1 || o_.steps < 1) {
      throw std::runtime_error("report: periods and steps must be >= 1");
    }
    if (static_cast<long long>(o_.periods) * o_.steps > kMaxReportSteps) {
      throw std::runtime_error(
          "report: periods * steps = " + std::to_string(static_cast<long long>(o_.periods) * o_.steps) +
          " is too long a run to record (at most " + std::to_string(kMaxReportSteps) + ")");
    }
  }
  r_.singular_set = model_.singular_set();
  try {
    r_.geometry = report::GeometryOf(report::ModelSpecOf(r_.model, o_.spec_path), r_.params);
  } catch (const std::exception& e) {
    r_.notes.push_back(std::string("The wheels are not drawn (the spec's geometry is not available: ") + e.what() +
                       ").");
  }
  r_.grid = o_.grid;
  r_.gait = o_.gait;
  r_.gait_description = o_.gait_description;
  r_.periods = o_.periods;
}

/// Every file the report may write (its tools' output and logs included), for OutDir::Claim.
std::vector<std::string> Report::PlannedFiles() const {
  std::vector<std::string> f = {r_.stem + ".tex", r_.stem + ".pdf", r_.stem + ".pdflatex.out",
                                r_.stem + ".aux", r_.stem + ".log", r_.stem + ".out",
                                "summary.json",   "index.html"};
  const auto plot = [&f](const std::string& stem) {
    for (const char* ext : {".gp", ".png", ".svg", ".gnuplot.log"}) f.push_back(stem + ext);
  };
  if (r_.s >= 2) {
    std::vector<std::string> suffixes = {""};
    if (o_.gait) suffixes.push_back("_zoom");
    for (const std::string& sfx : suffixes) {
      f.insert(f.end(), {"det" + sfx + ".dat", "singular_set" + sfx + ".dat", "height" + sfx + ".dat"});
      if (r_.m == 1) f.push_back("momentum_connection" + sfx + ".dat");
      for (const char* row : report::kRowNames) {
        f.push_back(std::string("connection_") + row + sfx + ".dat");
        plot(std::string("connection_") + row + sfx);
        plot(std::string("height_") + row + sfx);
        if (r_.m == 1) plot(std::string("momentum_connection_") + row + sfx);
      }
    }
  }
  if (o_.gait) {
    f.insert(f.end(), {"gait.dat", "trajectory.dat", "com_path.dat", "snake.dat", "snake_final.dat", "wheels.dat",
                       "dynamics.dat"});
    for (const char* stem : {"gait", "trajectory", "lagrangian", "accelerations"}) plot(stem);
    if (r_.m > 0) plot("momentum");
  }
  if (o_.optimization) {
    for (const std::string& file : report::OptimizationFiles(*o_.optimization)) f.push_back(file);
  }
  return f;
}

std::vector<std::string> Report::Run() {
  Check();
  out_.Claim(PlannedFiles(), o_.force);
  try {
    Steps();
  } catch (...) {
    out_.SaveManifest();  // what was written is the report's: the next report removes it
    throw;
  }
  out_.SaveManifest();
  return out_.files();
}

/// The steps of the report, in order (into the claimed directory).
void Report::Steps() {
  Latex();
  if (o_.gait) r_.gait_samples = report::SampleGait(*o_.gait, o_.periods);
  r_.base.assign(static_cast<std::size_t>(r_.s), 0.0);
  if (r_.gait_samples) {
    r_.base = r_.gait_samples->mean;
    report::WriteGaitData(out_, r_);
  }
  if (o_.gait) Simulate();

  if (r_.s >= 2) {
    report::Sampler sampler(model_, r_.params, r_.base);
    const report::Grid full{report::Rect{-kPi, kPi, -kPi, kPi}, o_.grid};
    WritePlane(report::ComputePlane(sampler, full, "", r_.s));
    if (r_.gait_samples) {
      if (const auto zoom = report::ZoomRect(*r_.gait_samples)) {
        WritePlane(report::ComputePlane(sampler, report::Grid{*zoom, o_.grid}, "_zoom", r_.s));
      }
    }
  } else {
    r_.notes.push_back("The model has fewer than two shape variables: no shape-plane plots.");
  }
  if (o_.gait) {
    r_.plots.push_back(report::TrajectoryPlot(out_, model_, r_, r_.notes));
    r_.plots.push_back(report::GaitPlot(out_, r_));
    if (r_.m > 0) r_.plots.push_back(report::MomentumPlot(out_, r_));
    if (model_.FindQuantity("inverse-dynamics")) {
      for (report::Plot& p : report::DynamicsPlots(out_, model_, r_, r_.notes)) r_.plots.push_back(p);
    }
  }
  if (o_.optimization) {
    for (report::Plot& p : report::OptimizationPlots(out_, *o_.optimization)) r_.plots.push_back(p);
  }
  RunGnuplot();
  out_.Write("summary.json", report::SummaryJson(r_));
  out_.Write("index.html", report::IndexHtml(r_));
}

/// MODEL.tex, compiled to MODEL.pdf when pdflatex is on PATH.
void Report::Latex() {
  const std::string tex = r_.stem + ".tex";
  const std::string document = model_.Latex();
  out_.Write(tex, document);
  r_.formulas_html = report::FormulasHtml(document);
  const fs::path log = out_.Path(r_.stem + ".pdflatex.out");
  const report::JobResult rc =
      report::RunAll({report::Job{{"pdflatex", "-interaction=nonstopmode", "-halt-on-error", tex}, log.string()}},
                     out_.dir().string(), 1)[0];
  std::error_code ec;
  if (!rc.found) {
    fs::remove(log, ec);
    r_.pdf_note =
        "pdflatex was not found on PATH: the PDF was not built (install texlive-latex-base "
        "and run pdflatex " +
        tex + " here).";
    return;
  }
  if (rc.exit_code != 0) {
    std::string text = report::ReadText(out_.Path(r_.stem + ".log"));
    if (text.empty()) text = report::ReadText(log);
    throw std::runtime_error("pdflatex failed on " + out_.Path(tex).string() + " (exit code " +
                             std::to_string(rc.exit_code) + "):\n" + report::TexErrors(text));
  }
  fs::remove(log, ec);
  fs::remove(out_.Path(r_.stem + ".aux"), ec);
  fs::remove(out_.Path(r_.stem + ".log"), ec);
  fs::remove(out_.Path(r_.stem + ".out"), ec);
  out_.AddProduced(r_.stem + ".pdf", "pdflatex");
  r_.pdf = true;
}

/// Simulates the gait (recording the trajectory), with the first-order prediction and the path of
/// the centre of mass.
void Report::Simulate() {
  const runtime::KinematicModel km = model_.Kinematic(r_.params);
  runtime::SimulationOptions opt;
  opt.periods = o_.periods;
  opt.steps_per_period = o_.steps;
  opt.record = true;
  opt.estimate_error = true;  // against a run at half the steps: a warning if --steps is too coarse
  r_.sim = runtime::SimulateKinematic(km, *o_.gait, opt);
  if (!r_.sim->accuracy_warning.empty()) r_.notes.push_back("Accuracy: " + r_.sim->accuracy_warning + ".");
  r_.stokes = runtime::StokesPrediction(km, *o_.gait);
  if (r_.stokes && !r_.stokes->allFinite()) r_.stokes.reset();
  if (r_.stokes) *r_.stokes *= static_cast<double>(r_.sim->periods);
  r_.com_path = report::CenterOfMassPath(km, *r_.sim);
}

/// The plots of one shape plane (the full one, or the zoom on the gait).
void Report::WritePlane(const report::PlaneData& d) {
  if (d.has_det) {
    report::WriteSingularSetData(out_, r_, d);
  } else {
    r_.notes.push_back("The constraint determinant could not be evaluated: no singular-set contour.");
  }
  if (d.has_connection) {
    for (int row = 0; row < 3; ++row) r_.plots.push_back(report::ConnectionPlot(out_, r_, d, row));
  } else {
    r_.notes.push_back("The model has no local-connection quantity: no connection plots.");
  }
  if (d.has_height) {
    report::WriteHeightFunctionData(out_, r_, d);
    for (int c = 0; c < 3; ++c) r_.plots.push_back(report::HeightFunctionPlot(out_, r_, d, c));
  } else if (d.suffix.empty()) {
    r_.notes.push_back("The model has no height-function quantity: no height plots.");
  }
  if (d.has_gamma) {
    report::WriteMomentumConnectionData(out_, r_, d);
    for (int c = 0; c < 3; ++c) r_.plots.push_back(report::MomentumConnectionPlot(out_, r_, d, c));
  } else if (d.suffix.empty() && r_.m > 1) {
    r_.notes.push_back("The momentum connection has " + std::to_string(r_.m) +
                       " columns (one per momentum component): it is plotted for one-component momentum only.");
  }
}

/// Runs every plot's script (a few at a time); each must produce its .png and .svg.
void Report::RunGnuplot() {
  std::vector<report::Job> jobs;
  for (const report::Plot& p : r_.plots) {
    jobs.push_back(report::Job{{gnuplot_, p.stem + ".gp"}, out_.Path(p.stem + ".gnuplot.log").string()});
  }
  const unsigned hw = std::thread::hardware_concurrency();
  const std::vector<report::JobResult> rc =
      report::RunAll(jobs, out_.dir().string(), std::clamp(hw ? static_cast<int>(hw) : 2, 1, 4));
  std::error_code ec;
  for (std::size_t k = 0; k < r_.plots.size(); ++k) {
    const fs::path log = jobs[k].log;
    if (rc[k].exit_code != 0) {
      const std::string text = report::ReadText(log);
      fs::remove(log, ec);
      throw std::runtime_error("gnuplot failed on " + out_.Path(r_.plots[k].stem + ".gp").string() + " (exit code " +
                               std::to_string(rc[k].exit_code) + "):\n" + report::FirstLines(text, 8));
    }
    fs::remove(log, ec);
    out_.AddProduced(r_.plots[k].stem + ".png", "gnuplot");
    out_.AddProduced(r_.plots[k].stem + ".svg", "gnuplot");
  }
}

}  // namespace

std::vector<std::string> WriteReport(ModelHandle& model, const ReportOptions& options) {
  Report report(model, options);
  return report.Run();
}

}  // namespace locogen::cli
