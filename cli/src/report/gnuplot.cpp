#include "report/gnuplot.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "json_output.h"
#include "report/text.h"

namespace locogen::cli::report {
namespace {

/// The p-quantile (0 <= p <= 1) of `v` (copied); 0 for an empty list.
double Quantile(std::vector<double> v, double p) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const double pos = p * static_cast<double>(v.size() - 1);
  const std::size_t k = static_cast<std::size_t>(pos);
  if (k + 1 >= v.size()) return v.back();
  const double f = pos - static_cast<double>(k);
  return v[k] + f * (v[k + 1] - v[k]);
}

}  // namespace

std::string DataLine(const std::vector<double>& values) {
  std::string line;
  for (std::size_t k = 0; k < values.size(); ++k) line += (k ? " " : "") + FormatNumber(values[k]);
  return line + "\n";
}

std::string GnuplotScript(const std::string& what, const std::string& stem, const std::string& body) {
  return "# locogen report: " + what + "\n# Run from this directory: gnuplot " + "<this file>" +
         " (writes the .png and the .svg next to it).\nset encoding utf8\n"
         "set terminal pngcairo size 900,800 enhanced font \"Sans,12\" background rgb \"white\"\n"
         "set output " +
         GpString(stem + ".png") + "\n" + body +
         "set terminal svg size 900,800 dynamic enhanced font \"Sans,12\" background rgb "
         "\"white\"\n"
         "set output " +
         GpString(stem + ".svg") + "\nreplot\nunset output\n";
}

std::string PlaneAxes(const PlaneData& d, const std::vector<std::string>& names) {
  // The grid rectangle padded by half a cell: the cells of the colour maps fit exactly, and
  // singular lines on the rectangle's border (r = +-pi) stay visible.
  const Rect& r = d.grid.rect;
  const double px = 0.5 * d.grid.Hx(), py = 0.5 * d.grid.Hy();
  std::string s = "set size ratio -1\n";
  s += "set xrange [" + FormatNumber(r.x0 - px) + ":" + FormatNumber(r.x1 + px) + "]\n";
  s += "set yrange [" + FormatNumber(r.y0 - py) + ":" + FormatNumber(r.y1 + py) + "]\n";
  s += "set xlabel " + GpString("r1 = " + names[0]) + " noenhanced\n";
  s += "set ylabel " + GpString("r2 = " + names[1]) + " noenhanced\n";
  if (d.suffix.empty()) {
    const std::string tics = "(\"-π\" -pi, \"-π/2\" -pi/2, \"0\" 0, \"π/2\" pi/2, \"π\" pi)";
    s += "set xtics " + tics + "\nset ytics " + tics + "\n";
  }
  s += kKeyBelow;
  s += "set style textbox opaque noborder\n";
  return s;
}

GaitOverlay MakeGaitOverlay(const runtime::Gait* gait, const Rect& rect, const std::string& colour,
                            const std::optional<runtime::SingularEvent>& stop) {
  GaitOverlay o;
  if (gait == nullptr) return o;
  o.present = true;
  const int s = gait->shape_dim();
  std::vector<double> r(static_cast<std::size_t>(s)), rdot(static_cast<std::size_t>(s));
  const double len = 0.07 * std::max(rect.Width(), rect.Height());
  int tag = 1;
  for (double t : {0.0, 0.5 * runtime::kGaitPeriod}) {
    gait->Evaluate(t, r.data(), rdot.data(), nullptr);
    double dx = rdot[0], dy = rdot[1];
    if (!AllFinite(r) || !std::isfinite(dx) || !std::isfinite(dy)) continue;
    if (std::hypot(dx, dy) == 0) {  // fall back on a finite difference
      std::vector<double> r2(static_cast<std::size_t>(s));
      gait->Evaluate(t + 1e-3, r2.data(), nullptr, nullptr);
      dx = r2[0] - r[0];
      dy = r2[1] - r[1];
    }
    const double norm = std::hypot(dx, dy);
    if (!(norm > 0) || !std::isfinite(norm)) continue;
    o.arrows += "set arrow " + std::to_string(tag++) + " from " + FormatNumber(r[0]) + "," + FormatNumber(r[1]) +
                " to " + FormatNumber(r[0] + len * dx / norm) + "," + FormatNumber(r[1] + len * dy / norm) +
                " head filled size screen 0.022,25 lw 3 lc rgb " + GpString(colour) + " front\n";
    if (t == 0) {  // the label on the side away from the arrow
      const bool right = dx / norm > 0;
      o.arrows += "set label 1 \"t = 0\" at " + FormatNumber(r[0]) + "," + FormatNumber(r[1]) +
                  (right ? " right" : " left") + " point pt 7 ps 1.3 lc rgb " + GpString(colour) + " offset " +
                  (right ? "-1" : "1") + "," + (dy / norm > 0 ? "-1" : "1") + " front boxed textcolor rgb " +
                  GpString(colour) + "\n";
    }
  }
  if (stop && stop->r.size() >= 2 && std::isfinite(stop->r[0]) && std::isfinite(stop->r[1])) {
    o.arrows += "set label 2 \"simulation stopped (singular)\" at " + FormatNumber(stop->r[0]) + "," +
                FormatNumber(stop->r[1]) + " point pt 2 ps 2.5 lw 3 lc rgb \"#000000\" offset 1,1 front boxed\n";
  }
  return o;
}

std::string PlaneLayers(const PlaneData& d, const GaitOverlay& gait, const std::string& colour) {
  std::string layers;
  if (d.has_det) {
    layers += ", \\\n     \"singular_set" + d.suffix +
              ".dat\" using 1:2 with lines lw 2.5 lc rgb \"black\" title \"singular set (det = 0)\"";
  }
  if (gait.present) {
    layers += ", \\\n     \"gait.dat\" using 2:3 with lines lw 3 lc rgb " + GpString(colour) +
              " title \"gait r(t) (arrows: direction)\"";
  }
  return layers;
}

ColourRange FencedRange(const std::vector<double>& values) {
  const double q1 = Quantile(values, 0.25), q3 = Quantile(values, 0.75);
  ColourRange range{std::max(Quantile(values, 0.02), q1 - 1.5 * (q3 - q1)),
                    std::min(Quantile(values, 0.98), q3 + 1.5 * (q3 - q1))};
  if (!(range.hi - range.lo > 1e-6)) {
    range.lo -= 0.5;
    range.hi += 0.5;
  }
  return range;
}

ColourScale SignedLogScale(const std::vector<double>& magnitudes) {
  ColourScale cs;
  cs.clip = Quantile(magnitudes, 0.95);
  if (!(cs.clip > 0) || !std::isfinite(cs.clip)) cs.clip = 1;
  cs.scale = Quantile(magnitudes, 0.5);
  if (!(cs.scale > 0) || cs.scale > cs.clip) cs.scale = cs.clip;
  const double s = cs.scale, clip = cs.clip;
  cs.limit = std::asinh(clip / s);
  // Tics at 0, +-clip and round values in between that are at least 12% of the range apart.
  std::vector<double> values = {clip};
  for (int e = static_cast<int>(std::floor(std::log10(clip))); e >= -300; --e) {
    const double p = std::pow(10.0, e);
    if (std::asinh(p / s) < 0.12 * cs.limit) break;
    for (double m : {5.0, 2.0, 1.0}) {
      const double v = m * p;
      if (v < clip) values.push_back(v);
    }
  }
  std::vector<double> chosen;  // descending, spaced in colour units
  for (double v : values) {
    const double u = std::asinh(v / s);
    const bool spaced = std::all_of(chosen.begin(), chosen.end(),
                                    [&](double c) { return std::abs(std::asinh(c / s) - u) >= 0.12 * cs.limit; });
    if (spaced && u >= 0.12 * cs.limit) chosen.push_back(v);
  }
  cs.tics = "\"0\" 0";
  for (double v : chosen) {
    const double u = std::asinh(v / s);
    cs.tics +=
        ", " + GpString(Short(v, 2)) + " " + FormatNumber(u) + ", " + GpString(Short(-v, 2)) + " " + FormatNumber(-u);
  }
  return cs;
}

}  // namespace locogen::cli::report
