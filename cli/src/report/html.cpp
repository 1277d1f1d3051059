#include "report/html.h"

#include "report/text.h"

namespace locogen::cli::report {
namespace {

constexpr const char* kStyle =
    "body { font-family: sans-serif; max-width: 1000px; margin: 2em auto; padding: 0 1em; "
    "line-height: 1.45; color: #222; }\n"
    "table { border-collapse: collapse; margin: 0.5em 0; }\n"
    "td, th { border: 1px solid #ccc; padding: 0.2em 0.6em; text-align: left; }\n"
    "pre, code { background: #f4f4f4; }\n"
    "pre { padding: 0.5em; white-space: pre-wrap; word-break: break-all; }\n"
    "figure { margin: 2em 0; }\nfigure img { max-width: 100%; border: 1px solid #ddd; }\n"
    "figcaption { font-size: 0.95em; }\n.note { color: #8a4b00; }\n";

/// The model: name, shape variables, LaTeX and PDF, parameters, singular set.
std::string ModelSection(const ReportData& r) {
  const std::string name = Html(r.model);
  std::string h = "<h2>Model</h2>\n<table>\n<tr><th>model</th><td>" + name + "</td></tr>\n";
  std::string shape;
  for (std::size_t j = 0; j < r.names.size(); ++j) shape += (j ? ", " : "") + Html(r.names[j]);
  h += "<tr><th>shape variables</th><td>r = (" + shape + ")</td></tr>\n";
  h += "<tr><th>LaTeX</th><td><a href=\"" + Html(r.stem) + ".tex\">" + Html(r.stem) + ".tex</a>";
  if (r.pdf) {
    h += " &middot; <a href=\"" + Html(r.stem) + ".pdf\">" + Html(r.stem) + ".pdf</a>";
  } else {
    h += " &middot; <span class=\"note\">" + Html(r.pdf_note) + "</span>";
  }
  h += "</td></tr>\n<tr><th>summary</th><td><a href=\"summary.json\">summary.json</a></td></tr>\n"
       "</table>\n";
  h += "<h3>Parameters</h3>\n<table>\n<tr><th>name</th><th>value</th><th>unit</th>"
       "<th>description</th></tr>\n";
  for (std::size_t k = 0; k < r.param_descs.size(); ++k) {
    const ParamDesc& p = r.param_descs[k];
    h += "<tr><td>" + Html(p.name) + "</td><td>" + Html(Short(r.params[k], 10)) + "</td><td>" + Html(p.unit) +
         "</td><td>" + Html(p.description) + "</td></tr>\n";
  }
  h += "</table>\n<h3>Singular set</h3>\n<p>The configurations where the constraint determinant "
       "vanishes and the reconstruction equation does not exist (one condition per factor):</p>\n"
       "<ul>\n";
  for (const std::string& c : r.singular_set) h += "<li><pre>" + Html(c) + "</pre></li>\n";
  return h + "</ul>\n";
}

/// The gait and the results of the simulation.
std::string GaitSection(const ReportData& r) {
  const runtime::SimulationResult& sim = *r.sim;
  auto vec = [](const double* v, int n) {
    std::string s = "(";
    for (int i = 0; i < n; ++i) s += (i ? ", " : "") + Short(v[i], 8);
    return s + ")";
  };
  std::string h = "<h2>Gait and simulation</h2>\n<table>\n";
  h += "<tr><th>gait</th><td><code>" + Html(r.gait->Describe()) + "</code>";
  if (!r.gait_description.empty() && r.gait_description != r.gait->Describe()) {
    h += " (from <code>" + Html(r.gait_description) + "</code>)";
  }
  h += "</td></tr>\n<tr><th>run</th><td>" + std::to_string(sim.periods) + " period(s), " + std::to_string(sim.steps) +
       " RKMK4 steps per period</td></tr>\n";
  h += "<tr><th>net displacement (body frame)</th><td>(x, y, &theta;) = " + vec(sim.net_displacement_body.data(), 3) +
       "</td></tr>\n";
  h += "<tr><th>net displacement (world)</th><td>" + vec(sim.net_displacement_world.data(), 3) + "</td></tr>\n";
  h += "<tr><th>centre-of-mass displacement</th><td>" + vec(sim.com_displacement.data(), 2) + "</td></tr>\n";
  h += "<tr><th>path length of the origin</th><td>" + Short(sim.path_length, 8) + "</td></tr>\n";
  h += "<tr><th>min |det| along the run</th><td>" + Short(sim.min_abs_determinant, 4) + "</td></tr>\n";
  h += "<tr><th>removable crossings</th><td>" + std::to_string(sim.removable_crossings) + "</td></tr>\n";
  if (!sim.momentum_final.empty()) {
    h += "<tr><th>momentum at the end (from rest)</th><td>p = " +
         vec(sim.momentum_final.data(), static_cast<int>(sim.momentum_final.size())) + "</td></tr>\n";
  }
  if (r.stokes) {
    h += "<tr><th>Stokes (first-order) prediction, body frame</th><td>" + vec(r.stokes->data(), 3) +
         " (first order in the enclosed area, for the whole run; not meaningful when the loop "
         "encloses part of the singular set)</td></tr>\n";
  }
  if (sim.singular) {
    h += "<tr><th>stopped</th><td class=\"note\">" + Html(sim.singular->message) + "</td></tr>\n";
  }
  return h + "</table>\n";
}

std::string ConventionsSection(const ReportData& r) {
  return "<h2>Conventions</h2>\n<ul>\n"
         "<li>Local connection A = &minus;K, where &xi; = K(r)&nbsp;ṙ is the reconstruction "
         "equation; so &xi; = &minus;A(r)&nbsp;ṙ (sign of Ostrowski and of Hatton and Choset)."
         "</li>\n"
         "<li>Body velocity &xi; = (&xi;<sub>x</sub>, &xi;<sub>y</sub>, &xi;<sub>&theta;</sub>); "
         "world frame = the initial body frame.</li>\n"
         "<li>Lie bracket of vector fields [X, Y] = (DY)&nbsp;X &minus; (DX)&nbsp;Y.</li>\n"
         "<li>Height functions H<sub>ij</sub> = dK(i,j) + [K<sub>i</sub>, K<sub>j</sub>]: a small "
         "counter-clockwise loop of area S in the (r<sub>i</sub>, r<sub>j</sub>) plane displaces "
         "the body by H<sub>ij</sub>&nbsp;S to first order (body frame at the start).</li>\n"
         "<li>Shape plane: r1 = " +
         Html(r.names.empty() ? "" : r.names[0]) + " (horizontal), r2 = " + Html(r.names.size() > 1 ? r.names[1] : "") +
         " (vertical), equal scaling; the full plots cover [&minus;&pi;, &pi;]<sup>2</sup> with " +
         std::to_string(r.grid) + " samples per axis" +
         (r.gait ? "; the zoomed ones the gait's bounding box padded by 30%" : "") + "." + Html(r.SliceNote()) +
         "</li>\n"
         "<li>Grid points where a kernel reports a singular configuration have no value: no "
         "arrow, grey cell. The singular set is drawn as the zero contour of the constraint "
         "determinant (marching squares, crossings refined on the determinant itself).</li>\n"
         "</ul>\n";
}

/// One figure: the PNG, its caption and links to the SVG, the script and the data files.
std::string Figure(const Plot& p) {
  std::string h = "<figure id=\"" + Html(p.stem) + "\">\n<h3>" + p.title + "</h3>\n<img src=\"" + Html(p.stem) +
                  ".png\" width=\"900\" height=\"800\" alt=\"" + Html(p.stem) + "\">\n" + "<figcaption>" + p.caption +
                  "<br>Files: <a href=\"" + Html(p.stem) + ".svg\">SVG</a> &middot; <a href=\"" + Html(p.stem) +
                  ".gp\">gnuplot script</a>";
  for (const std::string& d : p.data) {
    h += " &middot; <a href=\"" + Html(d) + "\">" + Html(d) + "</a>";
  }
  return h + "</figcaption>\n</figure>\n";
}

}  // namespace

std::string IndexHtml(const ReportData& r) {
  const std::string name = Html(r.model);
  std::string h =
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
      "<title>locogen report: " +
      name + "</title>\n<style>\n" + kStyle + "</style>\n</head>\n<body>\n";
  h += "<h1>locogen report: " + name + "</h1>\n";
  h += ModelSection(r);
  h += r.formulas_html;
  if (r.gait) h += GaitSection(r);
  h += ConventionsSection(r);
  for (const std::string& n : r.notes) h += "<p class=\"note\">" + Html(n) + "</p>\n";
  h += "<h2>Plots</h2>\n";
  for (const Plot& p : r.plots) h += Figure(p);
  h += "<p>Generated by <code>locogen report</code>; see docs/report.md for how to read each "
       "plot.</p>\n</body>\n</html>\n";
  return h;
}

}  // namespace locogen::cli::report
