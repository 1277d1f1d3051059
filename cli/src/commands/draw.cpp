// `locogen draw (--model NAME | --spec SPEC) --shape v1,... [--param NAME=VALUE]... --out FILE`:
// the robot at one shape, in its body frame, as an SVG or PNG (gnuplot): links, joints, each wheel
// at its contact point with a segment along its rolling direction, rotors, the body frame and the
// centre of mass (report/robot_drawing.h). Prints the same geometry as JSON, so that a new spec
// can be checked by eye and by number before its kernels are trusted.
#include <stdlib.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <system_error>

#include <CLI/CLI.hpp>

#include "eval.h"
#include "report/gnuplot.h"
#include "report/process.h"
#include "report/robot_drawing.h"
#include "report/text.h"

namespace locogen::cli {
namespace {

namespace fs = std::filesystem;

/// A temporary directory, removed with everything in it when the object goes.
class TempDir {
 public:
  TempDir() {
    std::string pattern = (fs::temp_directory_path() / "locogen-draw-XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr) throw ToolError("draw: cannot create a temporary directory");
    path_ = pattern;
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

std::string Block(const std::string& name, const std::string& rows) {
  return "$" + name + " << EOD\n" + rows + "EOD\n";
}

Json Point(double x, double y) { return std::vector<double>{x, y}; }

/// The gnuplot script drawing `p` into `output` (`png`: pngcairo, else svg).
std::string Script(const report::RobotPicture& p, const report::RobotGeometry& geo, const std::string& title,
                   const fs::path& output, bool png) {
  const double mark = report::WheelMark(p), radius = 0.15 * p.scale, axis = 0.6 * p.scale;
  double x0 = p.body[0], x1 = p.body[0], y0 = p.body[1], y1 = p.body[1];
  const auto add = [&](double x, double y, double pad) {
    x0 = std::min(x0, x - pad), x1 = std::max(x1, x + pad), y0 = std::min(y0, y - pad), y1 = std::max(y1, y + pad);
  };
  std::string links = report::LinkRows(p, 0), joints, rotors, names, com;
  for (std::size_t l = 0; l < p.links.size(); ++l) {
    const auto& s = p.links[l];
    add(s[0], s[1], 0);
    add(s[2], s[3], 0);
    std::string label = report::DataLine({0.5 * (s[0] + s[2]), 0.5 * (s[1] + s[3])});
    label.back() = ' ';  // the link's name as the third column
    names += label + geo.links[l] + "\n";
  }
  for (const auto& j : p.joints) joints += report::DataLine({j[0], j[1]});
  for (const auto& w : p.wheels) add(w[0], w[1], mark);
  for (const auto& r : p.rotors) {
    rotors += report::DataLine({r[0], r[1], radius, radius * std::cos(r[2]), radius * std::sin(r[2])});
    add(r[0], r[1], radius);
  }
  const double c = std::cos(p.body[2]), s = std::sin(p.body[2]);
  const std::string body = report::DataLine({p.body[0], p.body[1], axis * c, axis * s}) +
                           report::DataLine({p.body[0], p.body[1], -axis * s, axis * c});
  add(p.body[0], p.body[1], axis);
  if (p.com) {
    com = report::DataLine({(*p.com)[0], (*p.com)[1]});
    add((*p.com)[0], (*p.com)[1], 0);
  }
  const double big = std::max({x1 - x0, y1 - y0, 1e-9});
  const double pad = 0.12 * big;
  std::string t = "# locogen draw: " + title + "\nset encoding utf8\n";
  t += png ? "set terminal pngcairo size 1000,700 enhanced font \"Sans,12\" background rgb \"white\"\n"
           : "set terminal svg size 1000,700 dynamic enhanced font \"Sans,12\" background rgb \"white\"\n";
  t += "set output " + report::GpString(output.string()) + "\n";
  t += Block("links", links) + Block("joints", joints) + Block("wheels", report::WheelRows(p, 0, mark)) +
       Block("rotors", rotors) + Block("body", body) + Block("com", com) + Block("names", names);
  t += "set size ratio -1\nset grid\n";
  t += "set xrange [" + FormatNumber(x0 - pad) + ":" + FormatNumber(x1 + pad) + "]\n";
  t += "set yrange [" + FormatNumber(y0 - pad) + ":" + FormatNumber(y1 + pad) + "]\n";
  t += "set xlabel \"x (body frame)\"\nset ylabel \"y (body frame)\"\n";
  t += "set title " + report::GpString(title) + " noenhanced\n";
  t += "set bmargin 7\nset key at screen 0.5, screen 0.02 center bottom horizontal maxrows 3 noenhanced\n";
  std::vector<std::string> layers = {"$links using 1:2 with lines lw 3 lc rgb '#4d4d4d' title \"links\""};
  if (!p.joints.empty()) layers.push_back("$joints using 1:2 with points pt 7 ps 1.4 lc rgb 'black' title \"joints\"");
  if (!p.wheels.empty())
    layers.push_back(report::WheelLayers("$wheels", "wheels (contact point, rolling direction)", 8));
  if (!p.rotors.empty()) {
    layers.push_back("$rotors using 1:2:3 with circles lw 2 lc rgb '#9467bd' title \"rotors (mark: rotor angle)\"");
    layers.push_back("$rotors using 1:2:4:5 with vectors nohead lw 2 lc rgb '#9467bd' notitle");
  }
  layers.push_back(
      "$body every ::0::0 using 1:2:3:4 with vectors head filled lw 2 lc rgb '#d62728' "
      "title \"body frame x\"");
  layers.push_back(
      "$body every ::1::1 using 1:2:3:4 with vectors head filled lw 2 lc rgb '#1f77b4' "
      "title \"body frame y\"");
  if (p.com)
    layers.push_back("$com using 1:2 with points pt 2 ps 2.5 lw 2.5 lc rgb '#ff7f0e' title \"centre of mass\"");
  layers.push_back("$names using 1:2:3 with labels offset 0,1.2 font \",10\" textcolor rgb '#4d4d4d' notitle");
  std::string plot = "plot ";
  for (std::size_t k = 0; k < layers.size(); ++k) plot += (k ? ", \\\n     " : "") + layers[k];
  return t + plot + "\nunset output\n";
}

}  // namespace

int RunDraw(const DrawArgs& a) {
  // The output first: before a --spec model is derived.
  if (a.out.empty()) throw UsageError("--out: give FILE.svg or FILE.png");
  const fs::path out = a.out;
  std::string ext = out.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
  if (ext != ".svg" && ext != ".png") {
    throw UsageError("--out: '" + a.out + "' must end in .svg or .png (the picture's format)");
  }
  std::error_code ec;
  if (fs::is_directory(out, ec)) throw UsageError("--out: '" + a.out + "' is a directory");
  const fs::path parent = fs::absolute(out, ec).parent_path();
  // The picture goes into an existing directory (as optimize-gait's and simulate's files do).
  if (!fs::is_directory(parent, ec)) throw UsageError("--out: directory '" + parent.string() + "' does not exist");
  CheckOutputDirectory(parent.string(), "--out");
  const std::string gnuplot = [] {
    try {
      return report::FindGnuplot();
    } catch (const std::runtime_error& e) {
      throw ToolError(e.what());
    }
  }();

  auto m = Open(a.model, a.spec, /*geometry_only=*/true);  // a spec: its geometry only, not the whole model
  const std::vector<double> params = Params(*m, a.params);
  const std::vector<std::string> names = m->shape_names();
  const std::vector<double> shape =
      RequireLength(a.shape.empty() ? std::vector<double>() : ParseList(a.shape, "--shape"), names.size(), "--shape",
                    m->name(), "shape variable", names.empty() ? "" : " (" + Join(names) + ")");
  if (!m->FindQuantity(report::kLinkPoses)) throw UsageError("model " + m->name() + " has no link-poses quantity");
  report::RobotGeometry geo;
  try {
    geo = report::GeometryOf(report::ModelSpecOf(m->name(), a.spec), params);
  } catch (const std::runtime_error& e) {
    throw UsageError(std::string("the robot's geometry: ") + e.what());
  }
  report::Sampler sampler(*m, params, shape);
  const auto picture = report::Picture(sampler, geo, shape, Eigen::Vector3d::Zero());
  if (!picture) {
    throw SingularError(
        "link-poses cannot be evaluated at this shape (singular configuration or values that "
        "overflow): nothing to draw");
  }
  std::string title = m->name() + " at ";
  for (std::size_t j = 0; j < names.size(); ++j) title += (j ? ", " : "") + names[j] + " = " + report::Short(shape[j]);
  if (names.empty()) title += "its only shape";

  const TempDir tmp;
  const fs::path drawn = tmp.path() / ("robot" + ext);
  {
    std::ofstream f(tmp.path() / "robot.gp", std::ios::binary);
    f << Script(*picture, geo, title, drawn, ext == ".png");
    if (!f) throw ToolError("draw: cannot write the gnuplot script in " + tmp.path().string());
  }
  const fs::path log = tmp.path() / "gnuplot.log";
  const report::JobResult rc =
      report::RunAll({report::Job{{gnuplot, "robot.gp"}, log.string()}}, tmp.path().string(), 1)[0];
  if (rc.exit_code != 0 || !fs::is_regular_file(drawn, ec) || fs::file_size(drawn, ec) == 0) {
    throw ToolError("gnuplot failed drawing the robot (exit code " + std::to_string(rc.exit_code) + "):\n" +
                    report::FirstLines(report::ReadText(log), 8));
  }
  fs::copy_file(drawn, out, fs::copy_options::overwrite_existing, ec);
  if (ec) throw UsageError("--out: cannot write '" + a.out + "': " + ec.message());

  Json links = Json::array(), wheels = Json::array(), rotors = Json::array();
  for (std::size_t l = 0; l < picture->links.size(); ++l) {
    const auto& s = picture->links[l];
    links.push_back(Json{{"name", geo.links[l]}, {"rear", Point(s[0], s[1])}, {"front", Point(s[2], s[3])}});
  }
  for (std::size_t k = 0; k < picture->wheels.size(); ++k) {
    const auto& w = picture->wheels[k];
    wheels.push_back(Json{{"link", geo.links[static_cast<std::size_t>(geo.wheel_links[k])]},
                          {"contact", Point(w[0], w[1])},
                          {"rolling_direction", w[2]}});
  }
  for (std::size_t k = 0; k < picture->rotors.size(); ++k) {
    const auto& r = picture->rotors[k];
    rotors.push_back(Json{{"link", geo.links[static_cast<std::size_t>(geo.rotors[k].link)]},
                          {"centre", Point(r[0], r[1])},
                          {"angle", r[2]}});
  }
  Json result{{"model", m->name()}, {"shape", shape},   {"out", a.out},
              {"links", links},     {"wheels", wheels}, {"rotors", rotors}};
  if (picture->com) result["center_of_mass"] = Point((*picture->com)[0], (*picture->com)[1]);
  Print(result);
  return 0;
}

CLI::App* AddDrawCommand(CLI::App& app, DrawArgs& d) {
  CLI::App* draw = app.add_subcommand("draw", "draw the robot at one shape (SVG or PNG) and print its geometry");
  AddModelOptions(draw, d.model, d.spec);
  draw->add_option("--shape", d.shape, "shape values, comma separated")->allow_extra_args(false);
  AddParamOption(draw, d.params);
  draw->add_option("--out", d.out, "the picture: FILE.svg or FILE.png")->required();
  return draw;
}

}  // namespace locogen::cli
