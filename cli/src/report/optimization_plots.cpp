#include "report/optimization_plots.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "json_output.h"
#include "report/gnuplot.h"
#include "report/text.h"

namespace locogen::cli::report {
namespace {

using Json = nlohmann::json;

[[noreturn]] void Bad(const std::string& path, const std::string& what) {
  throw std::invalid_argument(path + ": not a locogen optimize-gait result: " + what);
}

double Number(const Json& j, const char* key, const std::string& path) {
  if (!j.contains(key) || !j[key].is_number()) Bad(path, std::string("no number '") + key + "'");
  const double v = j[key].get<double>();
  if (!std::isfinite(v)) Bad(path, std::string("'") + key + "' is not finite");
  return v;
}

std::string Text(const Json& j, const char* key, const std::string& path) {
  if (!j.contains(key) || !j[key].is_string()) Bad(path, std::string("no string '") + key + "'");
  return j[key].get<std::string>();
}

// One optimum of the JSON (the top level, or a member of "family").
OptimizationData::Run ParseRun(const Json& j, const std::string& path, int direction, double sign) {
  OptimizationData::Run run;
  run.bound = Number(j, "bound", path);
  run.value = Number(j, "value", path);
  run.cost = Number(j, "cost", path);
  if (!j.contains("net_displacement_world") || !j["net_displacement_world"].is_array() ||
      j["net_displacement_world"].size() != 3) {
    Bad(path, "no net_displacement_world (3 numbers)");
  }
  run.displacement = sign * j["net_displacement_world"][static_cast<std::size_t>(direction)].get<double>();
  run.converged = j.contains("converged") && j["converged"].is_boolean() && j["converged"].get<bool>();
  run.best = static_cast<int>(Number(j, "best_start", path));
  if (!j.contains("per_start") || !j["per_start"].is_array()) Bad(path, "no per_start array");
  for (const Json& st : j["per_start"]) {
    std::vector<double> h;
    if (st.contains("history") && st["history"].is_array()) {
      for (const Json& v : st["history"]) {
        if (v.is_number() && std::isfinite(v.get<double>())) h.push_back(v.get<double>());
      }
    }
    run.histories.push_back(h);
  }
  if (run.best < 0 || run.best >= static_cast<int>(run.histories.size())) Bad(path, "best_start out of range");
  return run;
}

std::string HistoryPlotBody(const OptimizationData& d, std::size_t series, std::size_t highlight) {
  std::string body = "set title " +
                     GpString(d.model + ": " + d.objective + " along " + d.direction + " per iteration") +
                     " noenhanced\nset xlabel \"SLSQP iteration\"\nset ylabel " +
                     GpString(d.objective + " (objective)") + " noenhanced\nset grid\n" + kKeyBelow;
  body += "plot for [i=0:" + std::to_string(series - 1) +
          "] \"optimization_history.dat\" index i using 1:2 with lines lw 1 lc rgb '#9a9a9a' notitle, \\\n"
          "     \"optimization_history.dat\" index " +
          std::to_string(highlight) + " using 1:2 with linespoints lw 2.5 pt 7 ps 0.6 lc rgb '#d62728' title " +
          GpString(d.sweep ? "optimum of the last bound" : "the optimum's start") +
          ", \\\n"
          "     NaN with lines lw 1 lc rgb '#9a9a9a' title " +
          GpString(d.sweep ? "optimum's start, per bound" : "other starts") + "\n";
  return body;
}

Plot HistoryPlot(OutDir& out, const OptimizationData& d) {
  // One data block (gnuplot index) per series: every start of a single run; the optimum's start of
  // every bound of a sweep.
  std::vector<const std::vector<double>*> series;
  std::size_t highlight = 0;
  if (d.sweep) {
    for (const OptimizationData::Run& r : d.runs) series.push_back(&r.histories[static_cast<std::size_t>(r.best)]);
    highlight = series.size() - 1;
  } else {
    const OptimizationData::Run& r = d.runs.front();
    for (const std::vector<double>& h : r.histories) series.push_back(&h);
    highlight = static_cast<std::size_t>(r.best);
  }
  std::string dat = "# iteration objective; one block per " + std::string(d.sweep ? "bound" : "start") + "\n";
  for (const std::vector<double>* h : series) {
    for (std::size_t k = 0; k < h->size(); ++k) dat += DataLine({static_cast<double>(k), (*h)[k]});
    if (h->empty()) dat += "0 NaN\n";
    dat += "\n\n";
  }
  out.Write("optimization_history.dat", dat);
  out.Write("optimization_history.gp", GnuplotScript("objective per iteration", "optimization_history",
                                                     HistoryPlotBody(d, series.size(), highlight)));
  Plot p;
  p.stem = "optimization_history";
  p.title = "Gait optimisation: objective per iteration";
  const OptimizationData::Run& last = d.runs.back();
  p.caption = "The objective (" + Html(d.objective) + " along " + Html(d.direction) + ", metric " + Html(d.metric) +
              ") at the start and after every SLSQP iteration, " +
              (d.sweep ? std::string("of the optimum's start for each bound of the sweep")
                       : "of every start (the optimum's start in red)") +
              ", from " + Html(d.path) + ". Optimum: " + Short(last.value) +
              (last.converged ? " (converged)." : " (not converged).");
  p.data = {"optimization_history.dat"};
  return p;
}

Plot TradeoffPlot(OutDir& out, const OptimizationData& d) {
  std::string dat = "# bound value displacement cost\n";
  for (const OptimizationData::Run& r : d.runs) dat += DataLine({r.bound, r.value, r.displacement, r.cost});
  out.Write("tradeoff.dat", dat);
  std::string body = "set title " + GpString(d.model + ": optimal gaits against the bound") +
                     " noenhanced\nset xlabel \"bound B [rad]\"\nset ylabel " +
                     GpString("displacement along " + d.direction) + " noenhanced\nset y2label " +
                     GpString("cost (" + d.metric + " metric)") +
                     " noenhanced\nset ytics nomirror\nset y2tics\n"
                     "set grid\n" +
                     kKeyBelow;
  body +=
      "plot \"tradeoff.dat\" using 1:3 with linespoints lw 2.5 pt 7 lc rgb '#1f77b4' title "
      "\"displacement\", \\\n     \"tradeoff.dat\" using 1:4 axes x1y2 with linespoints lw 2 pt 5 dt 2 "
      "lc rgb '#d62728' title \"cost\"\n";
  out.Write("tradeoff.gp", GnuplotScript("trade-off against the bound", "tradeoff", body));
  Plot p;
  p.stem = "tradeoff";
  p.title = "Gait optimisation: trade-off against the bound";
  p.caption = "The optimal gait's displacement along " + Html(d.direction) +
              " (left axis) and its cost (right axis) "
              "for every bound B of the sweep (|r<sub>i</sub>| &le; B), objective " +
              Html(d.objective) + ", from " + Html(d.path) + ".";
  p.data = {"tradeoff.dat"};
  return p;
}

}  // namespace

OptimizationData ParseOptimization(const std::string& text, const std::string& path) {
  const Json j = Json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded() || !j.is_object()) Bad(path, "not a JSON object");
  OptimizationData d;
  d.path = path;
  d.model = Text(j, "model", path);
  d.objective = Text(j, "objective", path);
  d.direction = Text(j, "direction", path);
  d.metric = Text(j, "metric", path);
  std::string dir = d.direction;
  const double sign = !dir.empty() && dir[0] == '-' ? -1.0 : 1.0;
  if (!dir.empty() && (dir[0] == '-' || dir[0] == '+')) dir = dir.substr(1);
  const int direction = dir == "x" ? 0 : dir == "y" ? 1 : dir == "theta" ? 2 : -1;
  if (direction < 0) Bad(path, "unknown direction '" + d.direction + "'");
  d.sweep = j.contains("family");
  if (d.sweep) {
    if (!j["family"].is_array()) Bad(path, "'family' is not an array");
    for (const Json& member : j["family"]) {
      if (member.contains("found") && member["found"].is_boolean() && !member["found"].get<bool>()) continue;
      d.runs.push_back(ParseRun(member, path, direction, sign));
    }
  } else {
    d.runs.push_back(ParseRun(j, path, direction, sign));
  }
  if (d.runs.empty()) Bad(path, "no optimum (every bound of the sweep was infeasible)");
  return d;
}

std::vector<std::string> OptimizationFiles(const OptimizationData& d) {
  std::vector<std::string> f;
  std::vector<std::string> stems = {"optimization_history"};
  if (d.sweep) stems.push_back("tradeoff");
  for (const std::string& stem : stems) {
    for (const char* ext : {".dat", ".gp", ".png", ".svg", ".gnuplot.log"}) f.push_back(stem + ext);
  }
  return f;
}

std::vector<Plot> OptimizationPlots(OutDir& out, const OptimizationData& d) {
  std::vector<Plot> plots = {HistoryPlot(out, d)};
  if (d.sweep) plots.push_back(TradeoffPlot(out, d));
  return plots;
}

}  // namespace locogen::cli::report
