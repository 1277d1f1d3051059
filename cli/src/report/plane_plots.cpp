#include "report/plane_plots.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "json_output.h"
#include "report/gnuplot.h"
#include "report/text.h"

namespace locogen::cli::report {
namespace {

/// "41 x 41 grid over [-3.14159, 3.14159] x [-3.14159, 3.14159]".
std::string GridText(const Grid& g) {
  const std::string range =
      "[" + Short(g.rect.x0) + ", " + Short(g.rect.x1) + "] x [" + Short(g.rect.y0) + ", " + Short(g.rect.y1) + "]";
  return std::to_string(g.n) + " x " + std::to_string(g.n) + " grid over " + range;
}

/// Which plane the plot shows, for titles and captions ("" for the full plane).
std::string Where(const PlaneData& d) {
  return d.suffix.empty() ? "" : " (zoom on the gait's bounding box, padded 30%)";
}

/// The gait drawn in `colour` over the plane, with a cross where the simulation stopped.
GaitOverlay Overlay(const ReportData& r, const PlaneData& d, const std::string& colour) {
  return MakeGaitOverlay(r.gait, d.grid.rect, colour, r.sim ? r.sim->singular : std::nullopt);
}

}  // namespace

void WriteSingularSetData(OutDir& out, const ReportData& r, const PlaneData& d) {
  std::string t = "# locogen report: constraint determinant of " + r.model + " on a grid offset from the plot grid (" +
                  std::to_string(d.det_x.size()) + " x " + std::to_string(d.det_y.size()) +
                  " nodes; offset by 0.37 and 0.61 cells, extending past the plot range)\n"
                  "# columns: r1 r2 det (nodes where it could not be evaluated are omitted)\n";
  for (std::size_t j = 0; j < d.det_y.size(); ++j) {
    for (std::size_t i = 0; i < d.det_x.size(); ++i) {
      const double v = d.det[j * d.det_x.size() + i];
      if (std::isfinite(v)) t += DataLine({d.det_x[i], d.det_y[j], v});
    }
    t += "\n";
  }
  out.Write("det" + d.suffix + ".dat", t);
  std::string c = "# locogen report: the singular set of " + r.model +
                  " = zero contour of the constraint determinant, by marching squares on det" + d.suffix +
                  ".dat with every edge crossing refined on det itself (Illinois)\n"
                  "# one line segment per block: r1 r2 of its two ends, blocks separated by a "
                  "blank line\n";
  for (const Segment& sgm : d.contour) {
    c += DataLine({sgm.x0, sgm.y0}) + DataLine({sgm.x1, sgm.y1}) + "\n";
  }
  if (!d.touching.empty()) {
    c += "# the zeros where the determinant does not change sign (no contour passes them), each a cross\n";
    const double hx = 0.015 * d.grid.rect.Width(), hy = 0.015 * d.grid.rect.Height();
    for (const auto& [x, y] : d.touching) {
      c += DataLine({x - hx, y - hy}) + DataLine({x + hx, y + hy}) + "\n";
      c += DataLine({x - hx, y + hy}) + DataLine({x + hx, y - hy}) + "\n";
    }
  }
  out.Write("singular_set" + d.suffix + ".dat", c);
}

namespace {

// The caption's sentence on the singular set as drawn.
std::string SingularSetCaption(const PlaneData& d) {
  if (!d.has_det) return "";
  if (d.contour.empty() && d.touching.empty()) return " The constraint determinant has no zero on this plane.";
  std::string s = " Black: the singular set (";
  if (!d.contour.empty()) s += "zero contour of the constraint determinant";
  if (!d.contour.empty() && !d.touching.empty()) s += "; ";
  if (!d.touching.empty()) s += "crosses: zeros where the determinant does not change sign";
  return s + ").";
}

}  // namespace

Plot ConnectionPlot(OutDir& out, const ReportData& r, const PlaneData& d, int row) {
  const Grid& g = d.grid;
  const double len = 0.8 * std::min(g.Hx(), g.Hy());  // of every arrow
  const std::string red = "#e41a1c";
  const GaitOverlay gait_red = Overlay(r, d, red);
  const std::string stem = std::string("connection_") + kRowNames[row] + d.suffix;
  const std::string sym = kRowSymbols[row];
  const std::string comp = std::string("(A_") + sym + "1, A_" + sym + "2)";
  std::string t = "# locogen report: row " + std::string(kRowNames[row]) + " of the local connection A = -K of " +
                  r.model + " on the " + GridText(g) +
                  "\n# columns: r1 r2 A(row,0) A(row,1) |A_row| log10|A_row| "
                  "tail_r1 tail_r2 arrow_dr1 arrow_dr2\n"
                  "# arrow: direction (A(row,0), A(row,1)), display length " +
                  FormatNumber(len) +
                  " (normalised), centred on the grid point\n# omitted: " + std::to_string(d.singular_points) +
                  " grid points where the kernel reports a singular configuration, and "
                  "points where the vector is exactly 0\n";
  std::vector<double> logs;
  for (const auto& p : d.connection[row]) {
    const double mag = std::hypot(p[2], p[3]);
    const double ux = p[2] / mag, uy = p[3] / mag;
    logs.push_back(std::log10(mag));
    t += DataLine({p[0], p[1], p[2], p[3], mag, std::log10(mag), p[0] - 0.5 * len * ux, p[1] - 0.5 * len * uy, len * ux,
                   len * uy});
  }
  out.Write(stem + ".dat", t);
  const ColourRange range = FencedRange(logs);
  std::string body = PlaneAxes(d, r.names);
  body += "set title " +
          GpString(r.model + ": local connection A = -K, row " + sym + Where(d) + "\narrows: direction of " + comp +
                   " (length normalised); colour: log10 |" + comp + "|") +
          " noenhanced\n";
  body += "set cblabel " + GpString("log10 |" + comp + "|") + " noenhanced\n";
  body += "set cbrange [" + FormatNumber(range.lo) + ":" + FormatNumber(range.hi) + "]\n";
  body +=
      "set palette defined (0 '#440154', 1 '#3b528b', 2 '#21918c', 3 '#5ec962', "
      "4 '#fde725')\n";
  body += gait_red.arrows;
  std::string plot = "plot ";
  if (!d.connection[row].empty()) {
    plot += "\"" + stem +
            ".dat\" using 7:8:9:10:6 with vectors head filled size screen "
            "0.008,25 lw 1.3 lc palette notitle";
  } else {
    body += "set label 10 " + GpString("A_" + sym + " = 0 on this grid: no arrows") +
            " at graph 0.5,0.93 center front noenhanced\n";
    plot += "NaN notitle";
  }
  plot += PlaneLayers(d, gait_red, red) + "\n";
  const std::string what = "local connection row " + std::string(kRowNames[row]);
  out.Write(stem + ".gp", GnuplotScript(what, stem, body + plot));
  Plot pl;
  pl.stem = stem;
  pl.title = std::string("Local connection, row ") + sym + (d.suffix.empty() ? "" : " (zoom)");
  pl.caption = "The vector field " + Html(comp) + " = (A(" + kRowNames[row] + ",0), A(" + kRowNames[row] +
               ",1)) of row " + sym + " of the local connection A = &minus;K over the (r1, r2) = (" + Html(r.names[0]) +
               ", " + Html(r.names[1]) + ") plane" + Html(Where(d)) + ", " + Html(GridText(g)) +
               ". Each arrow points exactly along the kernel's vector at its grid "
               "point (it is centred there); arrow lengths are normalised for display and the colour "
               "gives log<sub>10</sub> of the magnitude (colour range: Tukey's fences of the values, "
               "within their 2nd to 98th percentile; larger values show in the top colour). The "
               "body velocity is &xi; = &minus;A(r)&nbsp;ṙ, so &xi;<sub>" +
               sym + "</sub> = &minus;(A<sub>" + sym + "1</sub>&nbsp;ṙ<sub>1</sub> + A<sub>" + sym +
               "2</sub>&nbsp;ṙ<sub>2</sub>): moving the shape along the arrows drives the body "
               "in the negative " +
               sym +
               " direction, fastest where the colour is bright. "
               "Grid points on or next to the singular set have no arrow (" +
               std::to_string(d.singular_points) + " of " + std::to_string(g.n * g.n) + ")." + SingularSetCaption(d) +
               (r.gait ? " Red: the gait r(t), arrows at t = 0 and t = &pi; show its direction." : "") +
               Html(r.SliceNote());
  if (d.connection[row].empty()) pl.caption += " This row vanishes identically on the grid.";
  pl.data = {stem + ".dat"};
  if (d.has_det) pl.data.push_back("singular_set" + d.suffix + ".dat");
  return pl;
}

namespace {

/// A three-component field on the plane shown as three signed colour maps: the height functions of
/// the first pair, or the momentum connection of a one-component momentum.
struct FieldMaps {
  std::string file;     ///< data file stem ("height"): FILE<suffix>.dat, FILE_<component><suffix>.gp
  std::string symbol;   ///< "H" or "Γ" (plot titles)
  std::string html;     ///< the symbol in HTML
  std::string title;    ///< what it is, for plot titles
  std::string heading;  ///< the figure's heading in index.html
  const std::vector<std::array<double, 5>>& values;  ///< r1, r2 and the three components
};

FieldMaps HeightMaps(const PlaneData& d) {
  return {"height", "H", "H", "height function", "Height function", d.height};
}

FieldMaps GammaMaps(const PlaneData& d) {
  return {"momentum_connection", "Γ", "&Gamma;", "momentum connection", "Momentum connection", d.gamma};
}

void WriteFieldData(OutDir& out, const ReportData& r, const PlaneData& d, const FieldMaps& f, const std::string& what) {
  std::string t = "# locogen report: " + what + " of " + r.model + " on the " + GridText(d.grid) +
                  " (unclipped values)\n# columns: r1 r2 " + f.symbol + "_x " + f.symbol + "_y " + f.symbol +
                  "_theta\n# omitted: grid points where the kernel reports a singular configuration\n";
  for (const auto& p : f.values) t += DataLine({p.begin(), p.end()});
  out.Write(f.file + d.suffix + ".dat", t);
}

/// The colour map of component `c` of `f`; `head` opens the caption (HTML), the rest says how the
/// colours are made and what else is drawn.
Plot FieldMapPlot(OutDir& out, const ReportData& r, const PlaneData& d, const FieldMaps& f, int c,
                  const std::string& head) {
  const Grid& g = d.grid;
  const std::string green = "#00a651";
  const GaitOverlay gait_green = Overlay(r, d, green);
  const int missing = g.n * g.n - static_cast<int>(f.values.size());
  const std::string stem = f.file + "_" + kRowNames[c] + d.suffix;
  const std::string sym = f.symbol + "_" + kRowSymbols[c];
  const std::string html = f.html + "<sub>" + kRowSymbols[c] + "</sub>";
  std::vector<double> mags;
  for (const auto& p : f.values) mags.push_back(std::abs(p[static_cast<std::size_t>(2 + c)]));
  const ColourScale cs = SignedLogScale(mags);
  std::string body = PlaneAxes(d, r.names);
  body += "set title " +
          GpString(r.model + ": " + f.title + " " + sym + " of (" + r.names[0] + ", " + r.names[1] + ")" + Where(d) +
                   "\ncolour: signed log scale, clipped at +-" + Short(cs.clip, 3) + " (95th percentile of |" + sym +
                   "|); grey: no value") +
          " noenhanced\n";
  body += "set cblabel " + GpString(sym + " (clipped)") + " noenhanced\n";
  body +=
      "# colour = asinh(v / s), s = median |v| (linear for |v| < s, logarithmic beyond);\n"
      "# symmetric, clipped at the 95th percentile of |v| (the data file is unclipped)\n";
  body += "s = " + FormatNumber(cs.scale) + "\n";
  body += "set cbrange [" + FormatNumber(-cs.limit) + ":" + FormatNumber(cs.limit) + "]\n";
  body += "set cbtics (" + cs.tics + ")\n";
  body +=
      "set palette defined (-1 '#2166ac', -0.5 '#92c5de', 0 '#f7f7f7', 0.5 '#f4a582', "
      "1 '#b2182b')\n";
  body +=
      "set object 1 rectangle from graph 0,0 to graph 1,1 behind fillcolor rgb '#c8c8c8' "
      "fillstyle solid 1.0 noborder\n";
  body += gait_green.arrows;
  const double hx = 0.51 * g.Hx(), hy = 0.51 * g.Hy();
  std::string plot = "plot ";
  if (!f.values.empty()) {
    plot += "\"" + f.file + d.suffix + ".dat\" using 1:2:(" + FormatNumber(hx) + "):(" + FormatNumber(hy) +
            "):(asinh($" + std::to_string(3 + c) + " / s))" +
            " with boxxyerror fillstyle solid 1.0 noborder lc palette notitle";
  } else {
    plot += "NaN notitle";
  }
  plot += PlaneLayers(d, gait_green, green) + "\n";
  out.Write(stem + ".gp", GnuplotScript(f.title + " " + f.symbol + "_" + kRowNames[c], stem, body + plot));
  Plot pl;
  pl.stem = stem;
  pl.title = f.heading + " " + html + (d.suffix.empty() ? "" : " (zoom)");
  pl.caption =
      head + " Diverging colour scale, symmetric about 0 and clipped at &plusmn;" + Html(Short(cs.clip, 3)) +
      " (the 95th percentile of |" + html +
      "|; the data file holds the unclipped values); the colour is asinh(v/s) "
      "with s = " +
      Html(Short(cs.scale, 3)) + " the median of |" + html +
      "|, i.e. linear for |v| &lt; s and logarithmic beyond, so that the large values next to the singular set do "
      "not wash out the rest (the colour bar is labelled in units of " +
      f.html +
      "). Grey cells have no value "
      "(singular, " +
      std::to_string(missing) + " of " + std::to_string(g.n * g.n) + " grid points)." + SingularSetCaption(d) +
      (r.gait ? " Green: the gait r(t), arrows at t = 0 and t = &pi; show its direction." : "") + Html(r.SliceNote());
  pl.data = {f.file + d.suffix + ".dat"};
  if (d.has_det) pl.data.push_back("singular_set" + d.suffix + ".dat");
  return pl;
}

}  // namespace

void WriteHeightFunctionData(OutDir& out, const ReportData& r, const PlaneData& d) {
  WriteFieldData(
      out, r, d, HeightMaps(d),
      "height functions H = (H_x, H_y, H_theta) of the first pair (r1, r2) = (" + r.names[0] + ", " + r.names[1] + ")");
}

Plot HeightFunctionPlot(OutDir& out, const ReportData& r, const PlaneData& d, int component) {
  const std::string sym = kRowSymbols[component];
  return FieldMapPlot(
      out, r, d, HeightMaps(d), component,
      "H<sub>" + sym + "</sub> of the first pair (r1, r2) = (" + Html(r.names[0]) + ", " + Html(r.names[1]) +
          ") over the plane" + Html(Where(d)) + ", " + Html(GridText(d.grid)) +
          ": H<sub>12</sub> = dK(1,2) + [K<sub>1</sub>, K<sub>2</sub>] = &minus;(dA &minus; "
          "[A<sub>1</sub>, A<sub>2</sub>]). A small counter-clockwise loop of area S in this plane displaces the body "
          "by H&nbsp;S to first order (body frame at the start of the loop); a clockwise loop by &minus;H&nbsp;S. So "
          "the " +
          sym + "-displacement of a gait is about the integral of H<sub>" + sym +
          "</sub> over the region it encloses (counter-clockwise positive).");
}

void WriteMomentumConnectionData(OutDir& out, const ReportData& r, const PlaneData& d) {
  WriteFieldData(out, r, d, GammaMaps(d), "the momentum connection Gamma(r) (3 x 1: one momentum component)");
}

Plot MomentumConnectionPlot(OutDir& out, const ReportData& r, const PlaneData& d, int component) {
  const std::string sym = kRowSymbols[component];
  return FieldMapPlot(
      out, r, d, GammaMaps(d), component,
      "Component " + sym +
          " of the momentum connection &Gamma;(r) = E (E<sup>T</sup> M<sub>&xi;&xi;</sub> "
          "E)<sup>&minus;1</sup> over the plane" +
          Html(Where(d)) + ", " + Html(GridText(d.grid)) +
          ": the body velocity the momentum adds, &xi; = &minus;A(r)&nbsp;ṙ + &Gamma;(r)&nbsp;p, so &xi;<sub>" + sym +
          "</sub> grows by &Gamma;<sub>" + sym +
          "</sub>&nbsp;p. Its scale depends on the basis E of the free group motions (docs/mixed-systems.md).");
}

}  // namespace locogen::cli::report
