// `locogen report`: the model's LaTeX (and PDF), gnuplot plots of the local connection, the height
// functions, the singular set and (with a gait) the simulated motion, summary.json and index.html.
// Every plot is made by a gnuplot script written next to its data files, so the .gp and .dat
// files document exactly what is drawn (docs/report.md).
#include "report.h"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <numbers>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

#include "locogen/runtime/simulate.h"

namespace locogen::cli {
namespace {

namespace fs = std::filesystem;

constexpr double kPi = std::numbers::pi;
constexpr const char* kRowNames[3] = {"x", "y", "theta"};
constexpr const char* kRowSymbols[3] = {"x", "y", "θ"};
constexpr const char* kConnection = "local-connection";
constexpr const char* kHeight = "height-function";
constexpr const char* kDeterminant = "constraint-determinant";
constexpr const char* kLinkPoses = "link-poses";
constexpr const char* kCenterOfMass = "center-of-mass";
/// Gait samples per period for the gait plots and overlays, and the cap over a whole run.
constexpr int kGaitSamplesPerPeriod = 400;
constexpr int kMaxGaitSamples = 40001;
/// Rows of trajectory.dat at most (longer runs are written every k-th sample).
constexpr int kMaxTrajectoryRows = 20001;
/// Samples of one period for the gait's mean shape (the slice for s > 2).
constexpr int kMeanSamples = 512;
/// The longest run the report records (samples of the trajectory kept in memory).
constexpr long long kMaxRecordedSteps = 2000000;
/// The key in one row under the x label.
constexpr const char* kKeyBelow =
    "set bmargin 6\nset key at screen 0.5, screen 0.02 center bottom horizontal noenhanced\n";

// ---- text helpers -------------------------------------------------------------------------------

/// Shortest round-trip decimal of a finite double (the data files are exact).
std::string Num(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

/// A readable number for scripts, labels and captions.
std::string Short(double v, int digits = 6) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

/// A gnuplot double-quoted string (no escapes are interpreted in what we put there).
std::string GpString(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') {
      out += '\'';
    } else if (c == '\\') {
      out += '/';
    } else if (c == '\n') {
      out += "\\n";
    } else {
      out += c;
    }
  }
  return out + "\"";
}

std::string Html(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

/// A file-name-safe version of the model name.
std::string FileStem(const std::string& name) {
  std::string out;
  for (char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '_' || c == '-';
    out += ok ? c : '_';
  }
  return out.empty() ? std::string("model") : out;
}

bool AllFinite(const std::vector<double>& v) {
  return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
}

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

std::string ReadText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// The first `max_lines` non-empty lines of `text`.
std::string FirstLines(const std::string& text, int max_lines) {
  std::istringstream in(text);
  std::string line, out;
  int n = 0;
  while (n < max_lines && std::getline(in, line)) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    out += (n ? "\n" : "") + line;
    ++n;
  }
  return out;
}

// ---- output directory ---------------------------------------------------------------------------

class OutDir {
 public:
  explicit OutDir(const std::string& dir) : dir_(dir) {
    if (dir.empty()) throw std::runtime_error("report: no output directory given");
    std::error_code ec;
    fs::create_directories(dir_, ec);
    if (ec || !fs::is_directory(dir_)) {
      throw std::runtime_error("report: cannot create output directory " + dir + ": " +
                               (ec ? ec.message() : std::string("not a directory")));
    }
    // Absolute, so that paths stay valid in the tools' working directory (the output directory).
    dir_ = fs::absolute(dir_, ec);
    if (ec) throw std::runtime_error("report: cannot resolve " + dir + ": " + ec.message());
  }

  fs::path Path(const std::string& name) const { return dir_ / name; }
  const fs::path& dir() const { return dir_; }

  void Write(const std::string& name, const std::string& content) {
    std::ofstream f(Path(name), std::ios::binary | std::ios::trunc);
    f << content;
    f.close();
    if (!f) throw std::runtime_error("report: cannot write " + Path(name).string());
    Add(name);
  }

  /// Records a file a tool wrote; throws if it is missing or empty.
  void AddProduced(const std::string& name, const std::string& tool) {
    std::error_code ec;
    if (!fs::is_regular_file(Path(name), ec) || fs::file_size(Path(name), ec) == 0) {
      throw std::runtime_error("report: " + tool + " did not produce " + Path(name).string());
    }
    Add(name);
  }

  const std::vector<std::string>& files() const { return files_; }

 private:
  void Add(const std::string& name) {
    if (std::find(files_.begin(), files_.end(), name) == files_.end()) files_.push_back(name);
  }

  fs::path dir_;
  std::vector<std::string> files_;
};

// ---- external tools -----------------------------------------------------------------------------

std::optional<std::string> FindProgram(const std::string& name) {
  const char* path = std::getenv("PATH");
  std::string dirs = path ? path : "";
  std::size_t start = 0;
  while (start <= dirs.size()) {
    std::size_t end = dirs.find(':', start);
    if (end == std::string::npos) end = dirs.size();
    const std::string dir = dirs.substr(start, end - start);
    if (!dir.empty()) {
      const std::string candidate = dir + "/" + name;
      std::error_code ec;
      if (fs::is_regular_file(candidate, ec) && ::access(candidate.c_str(), X_OK) == 0) {
        return candidate;
      }
    }
    start = end + 1;
  }
  return std::nullopt;
}

struct Job {
  std::vector<std::string> argv;  ///< argv[0] is the program's path
  std::string log;                ///< stdout and stderr go here (absolute path)
};

/// Starts `job` in `cwd` (stdin from /dev/null). Returns the child's pid.
pid_t Spawn(const Job& job, const std::string& cwd) {
  std::vector<char*> argv;
  for (const std::string& a : job.argv) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error("report: cannot start " + job.argv[0] + " (fork failed)");
  if (pid == 0) {  // child: only async-signal-safe calls
    if (::chdir(cwd.c_str()) != 0) ::_exit(126);
    const int in = ::open("/dev/null", O_RDONLY);
    const int out = ::open(job.log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (in < 0 || out < 0) ::_exit(126);
    ::dup2(in, 0);
    ::dup2(out, 1);
    ::dup2(out, 2);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  return pid;
}

int WaitFor(pid_t pid) {
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return -1;
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

/// Runs the jobs in `cwd`, at most `parallel` at a time; returns their exit codes.
std::vector<int> RunAll(const std::vector<Job>& jobs, const std::string& cwd, int parallel) {
  std::vector<int> rc(jobs.size(), -1);
  std::vector<std::pair<pid_t, std::size_t>> running;
  std::size_t next = 0;
  while (next < jobs.size() || !running.empty()) {
    while (next < jobs.size() && static_cast<int>(running.size()) < parallel) {
      running.emplace_back(Spawn(jobs[next], cwd), next);
      ++next;
    }
    const auto [pid, index] = running.front();
    running.erase(running.begin());
    rc[index] = WaitFor(pid);
  }
  return rc;
}

// ---- evaluation ---------------------------------------------------------------------------------

/// Evaluates quantities on the (r1, r2) slice through `base` (the other shape variables fixed).
class Sampler {
 public:
  Sampler(ModelHandle& model, std::vector<double> params, std::vector<double> base)
      : model_(model), params_(std::move(params)), base_(std::move(base)) {
    for (const QuantityDesc& q : model_.quantities()) names_.push_back(q.name);
  }

  bool Has(const std::string& quantity) const {
    return std::find(names_.begin(), names_.end(), quantity) != names_.end();
  }

  /// The values, or nullopt on a singular configuration (or non-finite values).
  std::optional<std::vector<double>> Shape(const std::string& quantity,
                                           const std::vector<double>& r, double* det = nullptr) {
    Inputs in;
    in.shape = r;
    in.params = params_;
    const Result res = model_.Evaluate(quantity, in);
    if (det) *det = res.determinant;
    if (res.status != runtime::Status::kOk || !AllFinite(res.values)) return std::nullopt;
    return res.values;
  }

  std::optional<std::vector<double>> Plane(const std::string& quantity, double r1, double r2) {
    std::vector<double> r = base_;
    r[0] = r1;
    r[1] = r2;
    return Shape(quantity, r);
  }

  /// The constraint determinant on the slice (nullopt if it cannot be evaluated).
  std::optional<double> Determinant(double r1, double r2) {
    std::vector<double> r = base_;
    r[0] = r1;
    r[1] = r2;
    if (Has(kDeterminant)) {
      const auto v = Shape(kDeterminant, r);
      if (v && !v->empty()) return (*v)[0];
      return std::nullopt;
    }
    double det = NAN;
    Shape(kConnection, r, &det);
    if (std::isfinite(det)) return det;
    return std::nullopt;
  }

 private:
  ModelHandle& model_;
  std::vector<double> params_;
  std::vector<double> base_;
  std::vector<std::string> names_;
};

// ---- shape-plane data ---------------------------------------------------------------------------

struct Rect {
  double x0, x1, y0, y1;
  double Width() const { return x1 - x0; }
  double Height() const { return y1 - y0; }
};

/// An n x n grid of nodes over a rectangle, including its corners.
struct Grid {
  Rect rect;
  int n;
  double X(int i) const { return rect.x0 + rect.Width() * i / (n - 1); }
  double Y(int j) const { return rect.y0 + rect.Height() * j / (n - 1); }
  double Hx() const { return rect.Width() / (n - 1); }
  double Hy() const { return rect.Height() / (n - 1); }
};

struct Segment {
  double x0, y0, x1, y1;
};

struct PlaneData {
  std::string suffix;  ///< "" (full plane) or "_zoom"
  Grid grid;
  int singular_points = 0;                           ///< grid nodes without a local connection
  std::vector<std::array<double, 4>> connection[3];  ///< r1, r2, A(row,0), A(row,1); |A| > 0
  bool has_connection = false;
  std::vector<std::array<double, 5>> height;  ///< r1, r2, H of the first pair
  bool has_height = false;
  std::vector<double> det_x, det_y, det;  ///< offset grid (det NaN where unknown; not written)
  std::vector<Segment> contour;
  bool has_det = false;
};

/// The zero of f on the segment a -> b, where fa and fb differ in sign (fa > 0 != fb > 0), by
/// the Illinois method on f itself (so the point lies on f = 0 up to rounding, not just on the
/// linear interpolant).
std::array<double, 2> EdgeZero(const std::function<std::optional<double>(double, double)>& f,
                               std::array<double, 2> a, double fa, std::array<double, 2> b,
                               double fb, double scale) {
  double lo = 0, hi = 1, flo = fa, fhi = fb;
  int side = 0;
  double s = flo / (flo - fhi);
  for (int it = 0; it < 30; ++it) {
    s = (lo * fhi - hi * flo) / (fhi - flo);
    if (!(s > lo && s < hi)) s = 0.5 * (lo + hi);
    const auto fs = f(a[0] + s * (b[0] - a[0]), a[1] + s * (b[1] - a[1]));
    if (!fs) break;
    if (std::abs(*fs) <= 1e-15 * scale || hi - lo < 1e-15) break;
    if ((*fs > 0) == (fhi > 0)) {
      hi = s;
      fhi = *fs;
      if (side == -1) flo *= 0.5;
      side = -1;
    } else {
      lo = s;
      flo = *fs;
      if (side == 1) fhi *= 0.5;
      side = 1;
    }
  }
  return {a[0] + s * (b[0] - a[0]), a[1] + s * (b[1] - a[1])};
}

/// Marching squares for the zero level of v (v[j * nx + i] at (xs[i], ys[j]); NaN = unknown: cells
/// touching an unknown node are skipped). Edge crossings are refined on f.
std::vector<Segment> ZeroContour(const std::vector<double>& xs, const std::vector<double>& ys,
                                 const std::vector<double>& v,
                                 const std::function<std::optional<double>(double, double)>& f) {
  const int nx = static_cast<int>(xs.size()), ny = static_cast<int>(ys.size());
  double scale = 0;
  for (double x : v) {
    if (std::isfinite(x)) scale = std::max(scale, std::abs(x));
  }
  auto at = [&](int i, int j) { return v[static_cast<std::size_t>(j * nx + i)]; };
  using Point = std::array<double, 2>;
  // Crossings cached per edge: horizontal edge (i,j)-(i+1,j), vertical edge (i,j)-(i,j+1).
  std::vector<std::optional<Point>> horizontal(static_cast<std::size_t>(nx * ny));
  std::vector<std::optional<Point>> vertical(static_cast<std::size_t>(nx * ny));
  auto crossing = [&](int i0, int j0, int i1, int j1) {
    auto& cache = (j0 == j1 ? horizontal : vertical)[static_cast<std::size_t>(j0 * nx + i0)];
    if (!cache) {
      cache = EdgeZero(
          f, {xs[static_cast<std::size_t>(i0)], ys[static_cast<std::size_t>(j0)]}, at(i0, j0),
          {xs[static_cast<std::size_t>(i1)], ys[static_cast<std::size_t>(j1)]}, at(i1, j1), scale);
    }
    return *cache;
  };
  std::vector<Segment> out;
  for (int j = 0; j + 1 < ny; ++j) {
    for (int i = 0; i + 1 < nx; ++i) {
      const double v00 = at(i, j), v10 = at(i + 1, j), v11 = at(i + 1, j + 1), v01 = at(i, j + 1);
      if (!std::isfinite(v00) || !std::isfinite(v10) || !std::isfinite(v11) ||
          !std::isfinite(v01)) {
        continue;
      }
      const bool p00 = v00 > 0, p10 = v10 > 0, p11 = v11 > 0, p01 = v01 > 0;
      // Edges: 0 bottom (00-10), 1 right (10-11), 2 top (01-11), 3 left (00-01).
      std::optional<Point> e[4];
      if (p00 != p10) e[0] = crossing(i, j, i + 1, j);
      if (p10 != p11) e[1] = crossing(i + 1, j, i + 1, j + 1);
      if (p01 != p11) e[2] = crossing(i, j + 1, i + 1, j + 1);
      if (p00 != p01) e[3] = crossing(i, j, i, j + 1);
      auto add = [&](int a, int b) {
        out.push_back({(*e[a])[0], (*e[a])[1], (*e[b])[0], (*e[b])[1]});
      };
      const int count = (e[0] ? 1 : 0) + (e[1] ? 1 : 0) + (e[2] ? 1 : 0) + (e[3] ? 1 : 0);
      if (count == 2) {
        int a = -1, b = -1;
        for (int k = 0; k < 4; ++k) {
          if (e[k]) (a < 0 ? a : b) = k;
        }
        add(a, b);
      } else if (count == 4) {  // saddle: decide by the value at the centre
        const double cx =
            0.5 * (xs[static_cast<std::size_t>(i)] + xs[static_cast<std::size_t>(i + 1)]);
        const double cy =
            0.5 * (ys[static_cast<std::size_t>(j)] + ys[static_cast<std::size_t>(j + 1)]);
        const auto fc = f(cx, cy);
        const double centre = fc ? *fc : 0.25 * (v00 + v10 + v11 + v01);
        if ((centre > 0) == p00) {
          add(0, 1);
          add(2, 3);
        } else {
          add(0, 3);
          add(1, 2);
        }
      }
    }
  }
  return out;
}

PlaneData ComputePlane(Sampler& sampler, const Grid& grid, const std::string& suffix, int s) {
  PlaneData d;
  d.suffix = suffix;
  d.grid = grid;
  d.has_connection = sampler.Has(kConnection);
  d.has_height = sampler.Has(kHeight);
  for (int j = 0; j < grid.n; ++j) {
    for (int i = 0; i < grid.n; ++i) {
      const double x = grid.X(i), y = grid.Y(j);
      if (d.has_connection) {
        const auto a = sampler.Plane(kConnection, x, y);
        if (!a) {
          ++d.singular_points;
        } else {
          for (int row = 0; row < 3; ++row) {
            const double a0 = (*a)[static_cast<std::size_t>(row * s)];
            const double a1 = (*a)[static_cast<std::size_t>(row * s + 1)];
            if (std::hypot(a0, a1) > 0) d.connection[row].push_back({x, y, a0, a1});
          }
        }
      }
      if (d.has_height) {
        if (const auto h = sampler.Plane(kHeight, x, y)) {
          d.height.push_back({x, y, (*h)[0], (*h)[1], (*h)[2]});
        } else if (!d.has_connection) {
          ++d.singular_points;
        }
      }
    }
  }
  // The determinant on a grid offset from the plot grid by fractions of a cell in each direction
  // (so no node lies exactly on the symmetric singular lines r1 = r2, r = +-pi) and extending past
  // the plot rectangle (so singular lines on its border are found too).
  const int m = grid.n + 1;
  for (int i = 0; i < m; ++i) d.det_x.push_back(grid.rect.x0 + (i - 0.37) * grid.Hx());
  for (int j = 0; j < m; ++j) d.det_y.push_back(grid.rect.y0 + (j - 0.61) * grid.Hy());
  for (int j = 0; j < m; ++j) {
    for (int i = 0; i < m; ++i) {
      const auto v = sampler.Determinant(d.det_x[static_cast<std::size_t>(i)],
                                         d.det_y[static_cast<std::size_t>(j)]);
      d.det.push_back(v ? *v : NAN);
      if (v) d.has_det = true;
    }
  }
  if (d.has_det) {
    d.contour = ZeroContour(d.det_x, d.det_y, d.det,
                            [&sampler](double x, double y) { return sampler.Determinant(x, y); });
  }
  return d;
}

// ---- the gait and the simulation ----------------------------------------------------------------

struct GaitData {
  std::vector<double> t;
  std::vector<std::vector<double>> r;  ///< finite samples only
  std::vector<double> mean;            ///< mean shape over one period
  double run_time = 0;
};

GaitData SampleGait(const runtime::Gait& gait, int periods) {
  GaitData g;
  const int s = gait.shape_dim();
  g.run_time = periods * runtime::kGaitPeriod;
  const int n = std::min(kGaitSamplesPerPeriod * periods + 1, kMaxGaitSamples);
  std::vector<double> r(static_cast<std::size_t>(s));
  for (int k = 0; k < n; ++k) {
    const double t = g.run_time * k / (n - 1);
    gait.Evaluate(t, r.data(), nullptr, nullptr);
    if (!AllFinite(r)) continue;
    g.t.push_back(t);
    g.r.push_back(r);
  }
  g.mean.assign(static_cast<std::size_t>(s), 0.0);
  int count = 0;
  for (int k = 0; k < kMeanSamples; ++k) {
    gait.Evaluate(runtime::kGaitPeriod * k / kMeanSamples, r.data(), nullptr, nullptr);
    if (!AllFinite(r)) continue;
    for (int j = 0; j < s; ++j)
      g.mean[static_cast<std::size_t>(j)] += r[static_cast<std::size_t>(j)];
    ++count;
  }
  for (double& v : g.mean) v = count ? v / count : 0.0;
  return g;
}

/// The gait's bounding box in the (r1, r2) plane, padded by 30% of its extent on every side (each
/// extent at least 0.2 and at least 40% of the other, so the box is never degenerate).
std::optional<Rect> ZoomRect(const GaitData& g) {
  if (g.r.empty()) return std::nullopt;
  double x0 = g.r[0][0], x1 = x0, y0 = g.r[0][1], y1 = y0;
  for (const auto& r : g.r) {
    x0 = std::min(x0, r[0]);
    x1 = std::max(x1, r[0]);
    y0 = std::min(y0, r[1]);
    y1 = std::max(y1, r[1]);
  }
  const double big = std::max(x1 - x0, y1 - y0);
  const double ex = std::max({x1 - x0, 0.4 * big, 0.2});
  const double ey = std::max({y1 - y0, 0.4 * big, 0.2});
  const double cx = 0.5 * (x0 + x1), cy = 0.5 * (y0 + y1);
  return Rect{cx - 0.8 * ex, cx + 0.8 * ex, cy - 0.8 * ey, cy + 0.8 * ey};
}

/// A bounding box of points in the plane.
struct Box {
  double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
  void Add(double x, double y) {
    if (!std::isfinite(x) || !std::isfinite(y)) return;
    x0 = std::min(x0, x);
    x1 = std::max(x1, x);
    y0 = std::min(y0, y);
    y1 = std::max(y1, y);
  }
  bool Valid() const { return x0 <= x1 && y0 <= y1; }
};

/// (x, y, theta) of the composition g * p on SE(2).
std::array<double, 3> Compose(const Eigen::Vector3d& g, double px, double py, double ph) {
  const double c = std::cos(g[2]), s = std::sin(g[2]);
  return {g[0] + c * px - s * py, g[1] + s * px + c * py, g[2] + ph};
}

// ---- gnuplot scripts ----------------------------------------------------------------------------

std::string ScriptHead(const std::string& what) {
  return "# locogen report: " + what + "\n# Run from this directory: gnuplot " + "<this file>" +
         " (writes the .png and the .svg next to it).\nset encoding utf8\n";
}

std::string ScriptOutputs(const std::string& body, const std::string& stem) {
  return "set terminal pngcairo size 900,800 enhanced font \"Sans,12\" background rgb \"white\"\n"
         "set output " +
         GpString(stem + ".png") + "\n" + body +
         "set terminal svg size 900,800 dynamic enhanced font \"Sans,12\" background rgb "
         "\"white\"\n"
         "set output " +
         GpString(stem + ".svg") + "\nreplot\nunset output\n";
}

/// x/y ranges, equal scaling, axis labels, pi tics on the full plane.
std::string PlaneAxes(const PlaneData& d, const std::vector<std::string>& names) {
  // The grid rectangle padded by half a cell: the cells of the colour maps fit exactly, and
  // singular lines on the rectangle's border (r = +-pi) stay visible.
  const Rect& r = d.grid.rect;
  const double px = 0.5 * d.grid.Hx(), py = 0.5 * d.grid.Hy();
  std::string s = "set size ratio -1\n";
  s += "set xrange [" + Num(r.x0 - px) + ":" + Num(r.x1 + px) + "]\n";
  s += "set yrange [" + Num(r.y0 - py) + ":" + Num(r.y1 + py) + "]\n";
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

struct ColourScale {
  double limit;      ///< cbrange is [-limit, limit] in colour units asinh(H / s)
  std::string tics;  ///< gnuplot cbtics list, labelled in units of H
};

/// The signed-log colour scale asinh(H / s) clipped at |H| = clip, with tics at 0, +-clip and
/// round values in between that are at least 12% of the range apart.
ColourScale SignedLogScale(double s, double clip) {
  ColourScale cs;
  cs.limit = std::asinh(clip / s);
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
    const bool spaced = std::all_of(chosen.begin(), chosen.end(), [&](double c) {
      return std::abs(std::asinh(c / s) - u) >= 0.12 * cs.limit;
    });
    if (spaced && u >= 0.12 * cs.limit) chosen.push_back(v);
  }
  cs.tics = "\"0\" 0";
  for (double v : chosen) {
    const double u = std::asinh(v / s);
    cs.tics +=
        ", " + GpString(Short(v, 2)) + " " + Num(u) + ", " + GpString(Short(-v, 2)) + " " + Num(-u);
  }
  return cs;
}

struct GaitOverlay {
  bool present = false;
  std::string arrows;  ///< set arrow/label commands
};

/// Direction arrows on the gait curve (at t = 0 and at half a period) and the start marker, sized
/// for the plane `rect`; a cross where the simulation stopped.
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
    o.arrows += "set arrow " + std::to_string(tag++) + " from " + Num(r[0]) + "," + Num(r[1]) +
                " to " + Num(r[0] + len * dx / norm) + "," + Num(r[1] + len * dy / norm) +
                " head filled size screen 0.022,25 lw 3 lc rgb " + GpString(colour) + " front\n";
    if (t == 0) {  // the label on the side away from the arrow
      const bool right = dx / norm > 0;
      o.arrows += "set label 1 \"t = 0\" at " + Num(r[0]) + "," + Num(r[1]) +
                  (right ? " right" : " left") + " point pt 7 ps 1.3 lc rgb " + GpString(colour) +
                  " offset " + (right ? "-1" : "1") + "," + (dy / norm > 0 ? "-1" : "1") +
                  " front boxed textcolor rgb " + GpString(colour) + "\n";
    }
  }
  if (stop && stop->r.size() >= 2 && std::isfinite(stop->r[0]) && std::isfinite(stop->r[1])) {
    o.arrows += "set label 2 \"simulation stopped (singular)\" at " + Num(stop->r[0]) + "," +
                Num(stop->r[1]) +
                " point pt 2 ps 2.5 lw 3 lc rgb \"#000000\" offset 1,1 front boxed\n";
  }
  return o;
}

std::string PlaneLayers(const PlaneData& d, const GaitOverlay& gait, const std::string& colour) {
  std::string layers;
  if (d.has_det) {
    layers +=
        ", \\\n     \"singular_set" + d.suffix +
        ".dat\" using 1:2 with lines lw 2.5 lc rgb \"black\" title \"singular set (det = 0)\"";
  }
  if (gait.present) {
    layers += ", \\\n     \"gait.dat\" using 2:3 with lines lw 3 lc rgb " + GpString(colour) +
              " title \"gait r(t) (arrows: direction)\"";
  }
  return layers;
}

// ---- the report ---------------------------------------------------------------------------------

struct Plot {
  std::string stem;               ///< file stem (stem.gp, stem.png, stem.svg)
  std::string title;              ///< for index.html
  std::string caption;            ///< HTML
  std::vector<std::string> data;  ///< data files behind it
};

class Report {
 public:
  Report(ModelHandle& model, const ReportOptions& options)
      : model_(model), o_(options), out_(options.out_dir) {}

  std::vector<std::string> Run();

 private:
  void Latex();
  void Simulate();
  void WritePlane(const PlaneData& d);
  void WriteTrajectory();
  void WriteGaitPlot();
  void WriteDynamicsPlots();
  void RunGnuplot();
  void WriteSummary();
  void WriteIndex();
  std::string SliceNote() const;

  ModelHandle& model_;
  const ReportOptions& o_;
  OutDir out_;
  std::string stem_;
  std::vector<std::string> names_;
  int s_ = 0;
  std::vector<double> params_;
  std::vector<double> base_;  ///< the slice's fixed shape values
  std::optional<GaitData> gait_;
  std::optional<runtime::SimulationResult> sim_;
  std::optional<Eigen::Vector3d> stokes_;
  std::vector<std::array<double, 3>> com_path_;  ///< t, x, y
  bool pdf_ = false;
  std::string pdf_note_;
  std::vector<Plot> plots_;
  std::vector<std::string> notes_;
  std::string gnuplot_;
};

std::string Report::SliceNote() const {
  if (s_ <= 2) return "";
  std::string held;
  for (int j = 2; j < s_; ++j) {
    held += (j > 2 ? ", " : "") + names_[static_cast<std::size_t>(j)] + " = " +
            Short(base_[static_cast<std::size_t>(j)]);
  }
  return " The model has " + std::to_string(s_) +
         " shape variables: this is the slice through the first two with " + held +
         (o_.gait ? " (the gait's mean shape)" : " (no gait given: held at 0)") +
         "; the gait curve is its projection.";
}

std::vector<std::string> Report::Run() {
  const auto gnuplot = FindProgram("gnuplot");
  if (gnuplot) {
    gnuplot_ = *gnuplot;
  } else if (::access("/usr/bin/gnuplot", X_OK) == 0) {
    gnuplot_ = "/usr/bin/gnuplot";
  } else {
    throw std::runtime_error("gnuplot not found: install gnuplot-nox");
  }
  stem_ = FileStem(model_.name());
  names_ = model_.shape_names();
  s_ = static_cast<int>(names_.size());
  params_ = o_.params;
  const std::vector<ParamDesc> pd = model_.params();
  if (params_.empty()) {
    for (const ParamDesc& p : pd) params_.push_back(p.default_value);
  }
  if (params_.size() != pd.size()) {
    throw std::runtime_error("report: " + std::to_string(params_.size()) +
                             " parameter values given, model " + model_.name() + " has " +
                             std::to_string(pd.size()));
  }
  if (!AllFinite(params_)) throw std::runtime_error("report: parameter values must be finite");
  if (o_.grid < 5 || o_.grid > 401) throw std::runtime_error("report: grid must be in 5..401");
  if (o_.gait) {
    if (o_.gait->shape_dim() != s_) {
      throw std::runtime_error("report: the gait has " + std::to_string(o_.gait->shape_dim()) +
                               " shape variables, model " + model_.name() + " has " +
                               std::to_string(s_));
    }
    if (o_.periods < 1 || o_.steps < 1) {
      throw std::runtime_error("report: periods and steps must be >= 1");
    }
    if (static_cast<long long>(o_.periods) * o_.steps > kMaxRecordedSteps) {
      throw std::runtime_error("report: periods * steps = " +
                               std::to_string(static_cast<long long>(o_.periods) * o_.steps) +
                               " is too long a run to record (at most " +
                               std::to_string(kMaxRecordedSteps) + ")");
    }
  }

  Latex();
  if (o_.gait) gait_ = SampleGait(*o_.gait, o_.periods);
  base_.assign(static_cast<std::size_t>(s_), 0.0);
  if (gait_) {
    base_ = gait_->mean;
    std::string t = "# locogen report: the gait r(t) over the run (" + std::to_string(o_.periods) +
                    " period(s) of 2 pi), sampled; columns: t";
    for (const std::string& n : names_) t += " " + n;
    t += "\n";
    for (std::size_t k = 0; k < gait_->t.size(); ++k) {
      t += Num(gait_->t[k]);
      for (double v : gait_->r[k]) t += " " + Num(v);
      t += "\n";
    }
    out_.Write("gait.dat", t);
  }
  if (o_.gait) Simulate();

  if (s_ >= 2) {
    Sampler sampler(model_, params_, base_);
    const Grid full{Rect{-kPi, kPi, -kPi, kPi}, o_.grid};
    WritePlane(ComputePlane(sampler, full, "", s_));
    if (gait_) {
      if (const auto zoom = ZoomRect(*gait_)) {
        WritePlane(ComputePlane(sampler, Grid{*zoom, o_.grid}, "_zoom", s_));
      }
    }
  } else {
    notes_.push_back("The model has fewer than two shape variables: no shape-plane plots.");
  }
  if (o_.gait) {
    WriteTrajectory();
    WriteGaitPlot();
    if (model_.FindQuantity("inverse-dynamics")) WriteDynamicsPlots();
  }
  RunGnuplot();
  WriteSummary();
  WriteIndex();
  return out_.files();
}

void Report::Latex() {
  const std::string tex = stem_ + ".tex";
  out_.Write(tex, model_.Latex());
  const auto pdflatex = FindProgram("pdflatex");
  if (!pdflatex) {
    pdf_note_ =
        "pdflatex was not found on PATH: the PDF was not built (install texlive-latex-base "
        "and run pdflatex " +
        tex + " here).";
    return;
  }
  const fs::path log = out_.Path(stem_ + ".pdflatex.out");
  const std::vector<int> rc =
      RunAll({Job{{*pdflatex, "-interaction=nonstopmode", "-halt-on-error", tex}, log.string()}},
             out_.dir().string(), 1);
  std::error_code ec;
  if (rc[0] != 0) {
    // pdflatex reports errors as lines starting with "!" in its log.
    std::string text = ReadText(out_.Path(stem_ + ".log"));
    if (text.empty()) text = ReadText(log);
    std::istringstream in(text);
    std::string line, errors;
    int keep = 0;
    while (std::getline(in, line)) {
      if (!line.empty() && line[0] == '!') keep = 4;
      if (keep > 0) {
        errors += line + "\n";
        --keep;
      }
    }
    if (errors.empty()) errors = FirstLines(text, 8);
    throw std::runtime_error("pdflatex failed on " + out_.Path(tex).string() + " (exit code " +
                             std::to_string(rc[0]) + "):\n" + FirstLines(errors, 8));
  }
  fs::remove(log, ec);
  fs::remove(out_.Path(stem_ + ".aux"), ec);
  fs::remove(out_.Path(stem_ + ".log"), ec);
  fs::remove(out_.Path(stem_ + ".out"), ec);
  out_.AddProduced(stem_ + ".pdf", "pdflatex");
  pdf_ = true;
}

void Report::Simulate() {
  const runtime::KinematicModel km = model_.Kinematic(params_);
  runtime::SimulationOptions opt;
  opt.periods = o_.periods;
  opt.steps_per_period = o_.steps;
  opt.record = true;
  sim_ = runtime::SimulateKinematic(km, *o_.gait, opt);
  stokes_ = runtime::StokesPrediction(km, *o_.gait);
  if (stokes_ && !stokes_->allFinite()) stokes_.reset();
  if (stokes_) *stokes_ *= static_cast<double>(sim_->periods);
  // The centre of mass in the world frame along the recorded trajectory.
  if (km.center_of_mass) {
    double c[2];
    for (const runtime::TrajectorySample& p : sim_->trajectory) {
      if (km.center_of_mass(p.r.data(), c) != runtime::Status::kOk || !std::isfinite(c[0]) ||
          !std::isfinite(c[1]) || !p.g.allFinite()) {
        continue;
      }
      const auto w = Compose(p.g, c[0], c[1], 0);
      com_path_.push_back({p.t, w[0], w[1]});
    }
  }
}

void Report::WritePlane(const PlaneData& d) {
  const Grid& g = d.grid;
  const std::string range = "[" + Short(g.rect.x0) + ", " + Short(g.rect.x1) + "] x [" +
                            Short(g.rect.y0) + ", " + Short(g.rect.y1) + "]";
  const std::string grid_text =
      std::to_string(g.n) + " x " + std::to_string(g.n) + " grid over " + range;
  const bool zoom = !d.suffix.empty();
  const std::string where = zoom ? " (zoom on the gait's bounding box, padded 30%)" : "";
  const std::string slice = SliceNote();
  const auto stop = sim_ ? sim_->singular : std::nullopt;
  // Singular set: the determinant grid and the zero contour.
  if (d.has_det) {
    std::string t = "# locogen report: constraint determinant of " + model_.name() +
                    " on a grid offset from the plot grid (" + std::to_string(d.det_x.size()) +
                    " x " + std::to_string(d.det_y.size()) +
                    " nodes; offset by 0.37 and 0.61 cells, extending past the plot range)\n"
                    "# columns: r1 r2 det (nodes where it could not be evaluated are omitted)\n";
    for (std::size_t j = 0; j < d.det_y.size(); ++j) {
      for (std::size_t i = 0; i < d.det_x.size(); ++i) {
        const double v = d.det[j * d.det_x.size() + i];
        if (std::isfinite(v)) t += Num(d.det_x[i]) + " " + Num(d.det_y[j]) + " " + Num(v) + "\n";
      }
      t += "\n";
    }
    out_.Write("det" + d.suffix + ".dat", t);
    std::string c = "# locogen report: the singular set of " + model_.name() +
                    " = zero contour of the constraint determinant, by marching squares on det" +
                    d.suffix +
                    ".dat with every edge crossing refined on det itself (Illinois)\n"
                    "# one line segment per block: r1 r2 of its two ends, blocks separated by a "
                    "blank line\n";
    for (const Segment& sgm : d.contour) {
      c += Num(sgm.x0) + " " + Num(sgm.y0) + "\n" + Num(sgm.x1) + " " + Num(sgm.y1) + "\n\n";
    }
    out_.Write("singular_set" + d.suffix + ".dat", c);
  } else {
    notes_.push_back("The constraint determinant could not be evaluated: no singular-set contour.");
  }

  // Local connection: one arrow plot per row.
  const std::string red = "#e41a1c";
  const GaitOverlay gait_red = MakeGaitOverlay(o_.gait, g.rect, red, stop);
  if (d.has_connection) {
    const double len = 0.8 * std::min(g.Hx(), g.Hy());
    for (int row = 0; row < 3; ++row) {
      const std::string stem = std::string("connection_") + kRowNames[row] + d.suffix;
      const std::string sym = kRowSymbols[row];
      const std::string comp = std::string("(A_") + sym + "1, A_" + sym + "2)";
      std::string t = "# locogen report: row " + std::string(kRowNames[row]) +
                      " of the local connection A = -K of " + model_.name() + " on the " +
                      grid_text +
                      "\n# columns: r1 r2 A(row,0) A(row,1) |A_row| log10|A_row| "
                      "tail_r1 tail_r2 arrow_dr1 arrow_dr2\n"
                      "# arrow: direction (A(row,0), A(row,1)), display length " +
                      Num(len) + " (normalised), centred on the grid point\n# omitted: " +
                      std::to_string(d.singular_points) +
                      " grid points where the kernel reports a singular configuration, and "
                      "points where the vector is exactly 0\n";
      std::vector<double> logs;
      for (const auto& p : d.connection[row]) {
        const double mag = std::hypot(p[2], p[3]);
        const double ux = p[2] / mag, uy = p[3] / mag;
        logs.push_back(std::log10(mag));
        t += Num(p[0]) + " " + Num(p[1]) + " " + Num(p[2]) + " " + Num(p[3]) + " " + Num(mag) +
             " " + Num(std::log10(mag)) + " " + Num(p[0] - 0.5 * len * ux) + " " +
             Num(p[1] - 0.5 * len * uy) + " " + Num(len * ux) + " " + Num(len * uy) + "\n";
      }
      out_.Write(stem + ".dat", t);
      // Colour range: Tukey's fences of log10 |A| within the 2nd..98th percentiles, so the few
      // huge values next to the singular set do not flatten the rest.
      const double q1 = Quantile(logs, 0.25), q3 = Quantile(logs, 0.75);
      double lo = std::max(Quantile(logs, 0.02), q1 - 1.5 * (q3 - q1));
      double hi = std::min(Quantile(logs, 0.98), q3 + 1.5 * (q3 - q1));
      if (!(hi - lo > 1e-6)) {
        lo -= 0.5;
        hi += 0.5;
      }
      std::string body = PlaneAxes(d, names_);
      body += "set title " +
              GpString(model_.name() + ": local connection A = -K, row " + sym + where +
                       "\narrows: direction of " + comp + " (length normalised); colour: log10 |" +
                       comp + "|") +
              " noenhanced\n";
      body += "set cblabel " + GpString("log10 |" + comp + "|") + " noenhanced\n";
      body += "set cbrange [" + Num(lo) + ":" + Num(hi) + "]\n";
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
      out_.Write(stem + ".gp", ScriptHead("local connection row " + std::string(kRowNames[row])) +
                                   ScriptOutputs(body + plot, stem));
      Plot pl;
      pl.stem = stem;
      pl.title = std::string("Local connection, row ") + sym + (zoom ? " (zoom)" : "");
      pl.caption =
          "The vector field " + Html(comp) + " = (A(" + kRowNames[row] + ",0), A(" +
          kRowNames[row] + ",1)) of row " + sym +
          " of the local connection A = &minus;K over the (r1, r2) = (" + Html(names_[0]) + ", " +
          Html(names_[1]) + ") plane" + Html(where) + ", " + Html(grid_text) +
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
          std::to_string(d.singular_points) + " of " + std::to_string(g.n * g.n) +
          "). Black: the singular set (zero contour of the constraint determinant)." +
          (o_.gait ? " Red: the gait r(t), arrows at t = 0 and t = &pi; show its direction." : "") +
          Html(slice);
      if (d.connection[row].empty()) pl.caption += " This row vanishes identically on the grid.";
      pl.data = {stem + ".dat"};
      if (d.has_det) pl.data.push_back("singular_set" + d.suffix + ".dat");
      plots_.push_back(pl);
    }
  } else {
    notes_.push_back("The model has no local-connection quantity: no connection plots.");
  }

  // Height functions of the first pair.
  if (d.has_height) {
    std::string t =
        "# locogen report: height functions H = (H_x, H_y, H_theta) of the first pair "
        "(r1, r2) = (" +
        names_[0] + ", " + names_[1] + ") of " + model_.name() + " on the " + grid_text +
        " (unclipped values)\n# columns: r1 r2 H_x H_y "
        "H_theta\n# omitted: grid points where the kernel reports a singular "
        "configuration\n";
    for (const auto& p : d.height) {
      t += Num(p[0]) + " " + Num(p[1]) + " " + Num(p[2]) + " " + Num(p[3]) + " " + Num(p[4]) + "\n";
    }
    out_.Write("height" + d.suffix + ".dat", t);
    const std::string green = "#00a651";
    const GaitOverlay gait_green = MakeGaitOverlay(o_.gait, g.rect, green, stop);
    const int missing = g.n * g.n - static_cast<int>(d.height.size());
    for (int c = 0; c < 3; ++c) {
      const std::string stem = std::string("height_") + kRowNames[c] + d.suffix;
      const std::string sym = kRowSymbols[c];
      std::vector<double> mags;
      for (const auto& p : d.height) mags.push_back(std::abs(p[static_cast<std::size_t>(2 + c)]));
      double clip = Quantile(mags, 0.95);
      if (!(clip > 0) || !std::isfinite(clip)) clip = 1;
      double scale = Quantile(mags, 0.5);
      if (!(scale > 0) || scale > clip) scale = clip;
      const ColourScale cs = SignedLogScale(scale, clip);
      std::string body = PlaneAxes(d, names_);
      body += "set title " +
              GpString(model_.name() + ": height function H_" + sym + " of (" + names_[0] + ", " +
                       names_[1] + ")" + where + "\ncolour: signed log scale, clipped at +-" +
                       Short(clip, 3) + " (95th percentile of |H_" + sym + "|); grey: no value") +
              " noenhanced\n";
      body += "set cblabel " + GpString("H_" + sym + " (clipped)") + " noenhanced\n";
      body +=
          "# colour = asinh(H / s), s = median |H| (linear for |H| < s, logarithmic beyond);\n"
          "# symmetric, clipped at the 95th percentile of |H| (the data file is unclipped)\n";
      body += "s = " + Num(scale) + "\n";
      body += "set cbrange [" + Num(-cs.limit) + ":" + Num(cs.limit) + "]\n";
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
      if (!d.height.empty()) {
        plot += "\"height" + d.suffix + ".dat\" using 1:2:(" + Num(hx) + "):(" + Num(hy) +
                "):(asinh($" + std::to_string(3 + c) + " / s))" +
                " with boxxyerror fillstyle solid 1.0 noborder lc palette notitle";
      } else {
        plot += "NaN notitle";
      }
      plot += PlaneLayers(d, gait_green, green) + "\n";
      out_.Write(stem + ".gp", ScriptHead("height function H_" + std::string(kRowNames[c])) +
                                   ScriptOutputs(body + plot, stem));
      Plot pl;
      pl.stem = stem;
      pl.title = "Height function H<sub>" + sym + "</sub>" + (zoom ? " (zoom)" : "");
      pl.caption =
          "H<sub>" + sym + "</sub> of the first pair (r1, r2) = (" + Html(names_[0]) + ", " +
          Html(names_[1]) + ") over the plane" + Html(where) + ", " + Html(grid_text) +
          ": H<sub>12</sub> = dK(1,2) + [K<sub>1</sub>, K<sub>2</sub>] = &minus;(dA &minus; "
          "[A<sub>1</sub>, A<sub>2</sub>]). A small counter-clockwise loop of area S in this "
          "plane displaces the body by H&nbsp;S to first order (body frame at the start of the "
          "loop); a clockwise loop by &minus;H&nbsp;S. So the " +
          sym +
          "-displacement of a gait "
          "is about the integral of H<sub>" +
          sym +
          "</sub> over the region it encloses "
          "(counter-clockwise positive). Diverging colour scale, symmetric about 0 and clipped at "
          "&plusmn;" +
          Html(Short(clip, 3)) + " (the 95th percentile of |H<sub>" + sym +
          "</sub>|; the data file holds the unclipped values); the colour is asinh(H/s) with s = " +
          Html(Short(scale, 3)) + " the median of |H<sub>" + sym +
          "</sub>|, i.e. linear for "
          "|H| &lt; s and logarithmic beyond, so that the large values next to the singular set "
          "do not wash out the rest (the colour bar is labelled in units of H). Grey cells have no "
          "value "
          "(singular, " +
          std::to_string(missing) + " of " + std::to_string(g.n * g.n) +
          " grid points). Black: the singular set (zero contour of the constraint determinant)." +
          (o_.gait ? " Green: the gait r(t), arrows at t = 0 and t = &pi; show its direction."
                   : "") +
          Html(slice);
      pl.data = {"height" + d.suffix + ".dat"};
      if (d.has_det) pl.data.push_back("singular_set" + d.suffix + ".dat");
      plots_.push_back(pl);
    }
  } else if (!zoom) {
    notes_.push_back("The model has no height-function quantity: no height plots.");
  }
}

void Report::WriteTrajectory() {
  const runtime::SimulationResult& sim = *sim_;
  const std::vector<runtime::TrajectorySample>& tr = sim.trajectory;
  const std::size_t every = tr.size() > static_cast<std::size_t>(kMaxTrajectoryRows)
                                ? (tr.size() + kMaxTrajectoryRows - 2) / (kMaxTrajectoryRows - 1)
                                : 1;
  if (every > 1) {
    notes_.push_back("trajectory.dat holds every " + std::to_string(every) +
                     "th sample of the simulated trajectory (and the last).");
  }
  std::string t = "# locogen report: the simulated trajectory of " + model_.name() + " (RKMK4, " +
                  std::to_string(sim.steps) + " steps per period, " + std::to_string(sim.periods) +
                  " period(s)); world = initial body frame\n"
                  "# columns: t x y theta";
  for (const std::string& n : names_) t += " " + n;
  t += " xi_x xi_y xi_theta\n";
  for (std::size_t k = 0; k < tr.size(); ++k) {
    if (k % every != 0 && k + 1 != tr.size()) continue;
    const runtime::TrajectorySample& p = tr[k];
    std::string line = Num(p.t) + " " + Num(p.g[0]) + " " + Num(p.g[1]) + " " + Num(p.g[2]);
    bool finite = std::isfinite(p.t) && p.g.allFinite() && p.xi.allFinite() && AllFinite(p.r);
    for (double v : p.r) line += " " + Num(v);
    line += " " + Num(p.xi[0]) + " " + Num(p.xi[1]) + " " + Num(p.xi[2]) + "\n";
    if (finite) t += line;
  }
  out_.Write("trajectory.dat", t);
  std::string c =
      "# locogen report: the centre of mass in the world (= initial body frame) along "
      "the trajectory: g * c(r)\n# columns: t x y\n";
  for (std::size_t k = 0; k < com_path_.size(); ++k) {
    if (k % every != 0 && k + 1 != com_path_.size()) continue;
    c += Num(com_path_[k][0]) + " " + Num(com_path_[k][1]) + " " + Num(com_path_[k][2]) + "\n";
  }
  out_.Write("com_path.dat", c);

  // Snapshots of the snake: t = k T / 8 (k = 0..7) and the final pose.
  Sampler sampler(model_, params_, base_);
  const bool has_links = sampler.Has(kLinkPoses);
  std::string snake =
      "# locogen report: the snake at 8 instants of the run: one line segment per "
      "link (world pose = g * link pose, centred, length of the link)\n"
      "# columns: x y t; blocks of two rows per link\n";
  std::string final_snake = "# locogen report: the snake's final pose (same format as snake.dat)\n";
  std::string wheels =
      "# locogen report: wheel markers (at the link centres), all snapshots\n"
      "# columns: x y t\n";
  struct Pose {
    double t;
    Eigen::Vector3d g;
    std::vector<double> r;
  };
  std::vector<Pose> poses;
  if (!tr.empty()) {
    const double t_end = tr.back().t;
    const double t_run =
        sim.singular ? t_end : static_cast<double>(sim.periods) * runtime::kGaitPeriod;
    for (int k = 0; k < 8; ++k) {
      const double want = t_run * k / 8;
      if (want > t_end + 1e-12) break;
      std::size_t best = 0;
      for (std::size_t i = 0; i < tr.size(); ++i) {
        if (std::abs(tr[i].t - want) < std::abs(tr[best].t - want)) best = i;
      }
      poses.push_back({tr[best].t, tr[best].g, tr[best].r});
    }
    poses.push_back({tr.back().t, tr.back().g, tr.back().r});
  } else {  // stopped at t = 0: the initial pose only
    std::vector<double> r(static_cast<std::size_t>(s_));
    o_.gait->Evaluate(0, r.data(), nullptr, nullptr);
    poses.push_back({0, Eigen::Vector3d::Zero(), r});
  }
  Box box;
  for (const runtime::TrajectorySample& p : tr) {
    if (p.g.allFinite()) box.Add(p.g[0], p.g[1]);
  }
  for (const auto& q : com_path_) box.Add(q[1], q[2]);
  int drawn = 0;
  if (has_links) {
    for (std::size_t k = 0; k < poses.size(); ++k) {
      const Pose& p = poses[k];
      const auto links = sampler.Shape(kLinkPoses, p.r);
      if (!links || !p.g.allFinite()) continue;
      const bool last = k + 1 == poses.size();
      std::string& dst = last ? final_snake : snake;
      for (std::size_t l = 0; l + 3 < links->size(); l += 4) {
        const auto w = Compose(p.g, (*links)[l], (*links)[l + 1], (*links)[l + 2]);
        const double half = 0.5 * (*links)[l + 3];
        const double ux = std::cos(w[2]) * half, uy = std::sin(w[2]) * half;
        dst += Num(w[0] - ux) + " " + Num(w[1] - uy) + " " + Num(p.t) + "\n" + Num(w[0] + ux) +
               " " + Num(w[1] + uy) + " " + Num(p.t) + "\n\n";
        wheels += Num(w[0]) + " " + Num(w[1]) + " " + Num(p.t) + "\n";
        box.Add(w[0] - ux, w[1] - uy);
        box.Add(w[0] + ux, w[1] + uy);
      }
      ++drawn;
    }
  } else {
    notes_.push_back("The model has no link-poses quantity: the snake is not drawn.");
  }
  out_.Write("snake.dat", snake);
  out_.Write("snake_final.dat", final_snake);
  out_.Write("wheels.dat", wheels);

  const double t_run = static_cast<double>(sim.periods) * runtime::kGaitPeriod;
  std::string body = "set size ratio -1\n";
  if (box.Valid()) {
    // Everything drawn, padded by 8%, the shorter side at least 45% of the longer one.
    const double big = std::max({box.x1 - box.x0, box.y1 - box.y0, 1e-3});
    const double ex = std::max(box.x1 - box.x0, 0.45 * big) + 0.16 * big;
    const double ey = std::max(box.y1 - box.y0, 0.45 * big) + 0.16 * big;
    const double cx = 0.5 * (box.x0 + box.x1), cy = 0.5 * (box.y0 + box.y1);
    body += "set xrange [" + Num(cx - 0.5 * ex) + ":" + Num(cx + 0.5 * ex) + "]\n";
    body += "set yrange [" + Num(cy - 0.5 * ey) + ":" + Num(cy + 0.5 * ey) + "]\n";
  }
  std::string title = model_.name() + ": motion in the plane over " + std::to_string(sim.periods) +
                      " period(s) (world frame = initial body frame)";
  if (sim.singular) {
    title += "\nstopped at the singular set at t = " + Short(sim.singular->t, 6);
  }
  body += "set title " + GpString(title) + " noenhanced\n";
  body += "set xlabel \"x\"\nset ylabel \"y\"\nset grid\n";
  body += kKeyBelow;
  body += "set cblabel \"t (snapshots)\"\nset cbrange [0:" + Num(t_run) + "]\n";
  body += "set palette defined (0 '#c6dbef', 1 '#6baed6', 2 '#2171b5', 3 '#08306b')\n";
  std::vector<std::string> layers;
  if (drawn > 1) {
    layers.push_back(
        "\"snake.dat\" using 1:2:3 with lines lw 2 lc palette "
        "title \"snake at t = kT/8\"");
  }
  if (drawn > 0) {
    layers.push_back(std::string("\"snake_final.dat\" using 1:2 with lines lw 4 lc rgb 'black' "
                                 "title ") +
                     (sim.singular ? "\"pose at the stop\"" : "\"final pose\""));
    layers.push_back(
        "\"wheels.dat\" using 1:2 with points pt 7 ps 0.9 lc rgb '#2ca02c' "
        "title \"wheels (link centres)\"");
  }
  if (!com_path_.empty()) {
    layers.push_back(
        "\"com_path.dat\" using 2:3 with lines lw 2.5 dt 2 lc rgb '#ff7f0e' "
        "title \"centre of mass\"");
  }
  layers.push_back(
      "\"trajectory.dat\" using 2:3 with lines lw 3 lc rgb '#d62728' "
      "title \"body-frame origin\"");
  if (!tr.empty()) {
    layers.push_back(
        "\"trajectory.dat\" every ::0::0 using 2:3 with points pt 6 ps 2 lw 2 "
        "lc rgb '#d62728' title \"start\"");
  }
  std::string plot = "plot ";
  for (std::size_t k = 0; k < layers.size(); ++k) plot += (k ? ", \\\n     " : "") + layers[k];
  plot += "\n";
  out_.Write("trajectory.gp",
             ScriptHead("trajectory in the plane") + ScriptOutputs(body + plot, "trajectory"));
  Plot pl;
  pl.stem = "trajectory";
  pl.title = "Trajectory";
  pl.caption =
      "The simulated motion (RKMK4 integration of ġ = g&xi;, &xi; = &minus;A(r)&nbsp;ṙ, " +
      std::to_string(sim.steps) + " steps per period, " + std::to_string(sim.periods) +
      " period(s)) in the world frame, which is the initial body frame; equal scaling on both "
      "axes. Red: the path of the body-frame origin (circle: start); orange dashed: the path of "
      "the centre of mass. The snake is drawn as one line segment per link (world pose = g "
      "&middot; link pose, with the link's heading and length) at t = kT/8, k = 0..7 (blue, "
      "darker = later) and in its final pose (black); dots mark the wheels, at the link centres.";
  if (sim.singular) {
    pl.caption +=
        " The simulation stopped at the singular set at t = " + Html(Short(sim.singular->t)) +
        ": nothing is drawn beyond that instant.";
  }
  pl.data = {"trajectory.dat", "com_path.dat", "snake.dat", "snake_final.dat", "wheels.dat"};
  plots_.push_back(pl);
}

void Report::WriteGaitPlot() {
  const double t_run = static_cast<double>(o_.periods) * runtime::kGaitPeriod;
  std::string body =
      "set title " +
      GpString(model_.name() + ": gait r(t) over the run\n" +
               (o_.gait_description.empty() ? o_.gait->Describe() : o_.gait_description)) +
      " noenhanced\n";
  body += "set xlabel \"t (one period = 2π)\"\nset ylabel \"r_j(t)\"\nset grid\n";
  body += "set xrange [0:" + Num(t_run) + "]\n";
  body += kKeyBelow;
  if (o_.periods <= 4) {
    std::string tics = "set xtics (";
    for (int k = 0; k <= 2 * o_.periods; ++k) {
      const std::string label = k == 0 ? "0" : k == 1 ? "π" : std::to_string(k) + "π";
      tics += (k ? ", " : "") + GpString(label) + " " + Num(k * kPi);
    }
    body += tics + ")\n";
  }
  if (sim_ && sim_->singular && std::isfinite(sim_->singular->t)) {
    body += "set arrow 1 from " + Num(sim_->singular->t) + ", graph 0 to " +
            Num(sim_->singular->t) + ", graph 1 nohead dt 2 lw 2 lc rgb 'black' front\n";
    body += "set label 1 \"simulation stopped (singular)\" at " + Num(sim_->singular->t) +
            ", graph 0.95 offset 0.5,0 front\n";
  }
  const char* colours[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b"};
  std::string plot = "plot ";
  for (int j = 0; j < s_; ++j) {
    plot += std::string(j ? ", \\\n     " : "") + "\"gait.dat\" using 1:" + std::to_string(j + 2) +
            " with lines lw 2.5 lc rgb '" + colours[j % 6] + "' title " +
            GpString(names_[static_cast<std::size_t>(j)]);
  }
  if (gait_->t.empty()) plot = "plot NaN notitle";
  out_.Write("gait.gp", ScriptHead("gait r(t)") + ScriptOutputs(body + plot + "\n", "gait"));
  Plot pl;
  pl.stem = "gait";
  pl.title = "Gait";
  pl.caption = "The shape variables r<sub>j</sub>(t) of the gait over the simulated run (" +
               std::to_string(o_.periods) +
               " period(s) of length 2&pi;): " + Html(o_.gait->Describe()) + ".";
  if (sim_ && sim_->singular) {
    pl.caption += " The dashed line marks where the simulation stopped at the singular set.";
  }
  pl.data = {"gait.dat"};
  plots_.push_back(pl);
}

// Along the gait r_d(t) (the kinematic stand-in for the paper's Fig. 8 and 9):
//  - the kinetic energy l_c(r_d, rdot_d) of the model and, for three_link_snake, that of the
//    paper's simplified Lagrangian (20) (model three_link_snake_paper, its default m and J);
//  - the joint torques tau = inverse-dynamics(r_d, rdot_d, rddot_d) that realise the gait, and the
//    shape accelerations they would produce with the mass matrix alone, Mt^{-1} tau
//    (forward-dynamics at rdot = 0, where C and N vanish), next to the true rddot_d.
void Report::WriteDynamicsPlots() {
  const bool paper = model_.name() == "three_link_snake";
  std::unique_ptr<ModelHandle> simplified = paper ? OpenBuiltin("three_link_snake_paper") : nullptr;
  std::vector<double> simplified_params;
  if (simplified) {
    for (const ParamDesc& p : simplified->params()) simplified_params.push_back(p.default_value);
  }
  const int samples = 400;
  const double t_run = static_cast<double>(o_.periods) * runtime::kGaitPeriod;
  std::string text = "# locogen report: dynamics along the gait; columns: t T";
  if (simplified) text += " T_paper20";
  for (const std::string& n : names_) text += " " + n + "_ddot " + n + "_ddot_M_only tau_" + n;
  text += "\n";
  const std::size_t us = static_cast<std::size_t>(s_);
  std::vector<double> r(us), v(us), a(us);
  int rows = 0;
  for (int k = 0; k <= samples; ++k) {
    const double t = t_run * k / samples;
    o_.gait->Evaluate(t, r.data(), v.data(), a.data());
    Inputs in;
    in.shape = r;
    in.params = params_;
    in.shape_velocity = v;
    in.shape_acceleration = a;
    const Result T = model_.Evaluate("kinetic-energy", in);
    const Result tau = model_.Evaluate("inverse-dynamics", in);
    if (T.status != runtime::Status::kOk || tau.status != runtime::Status::kOk) continue;
    Inputs at_rest = in;
    at_rest.shape_velocity.assign(us, 0.0);
    at_rest.torque = tau.values;
    const Result aM = model_.Evaluate("forward-dynamics", at_rest);
    if (aM.status != runtime::Status::kOk) continue;
    std::vector<double> row{t, T.values[0]};
    if (simplified) {
      Inputs ps = in;
      ps.params = simplified_params;
      const Result Tp = simplified->Evaluate("kinetic-energy", ps);
      if (Tp.status != runtime::Status::kOk) continue;
      row.push_back(Tp.values[0]);
    }
    for (std::size_t j = 0; j < us; ++j) {
      row.push_back(a[j]);
      row.push_back(aM.values[j]);
      row.push_back(tau.values[j]);
    }
    if (!AllFinite(row)) continue;
    for (std::size_t c = 0; c < row.size(); ++c) text += (c ? " " : "") + Num(row[c]);
    text += "\n";
    ++rows;
  }
  out_.Write("dynamics.dat", text);
  const char* colours[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b"};
  const int base = simplified ? 4 : 3;  // first acceleration column
  {
    std::string body = "set title " + GpString(model_.name() + ": kinetic energy along the gait") + " noenhanced\n";
    body += "set xlabel \"t\"\nset ylabel \"kinetic energy [J]\"\nset grid\nset xrange [0:" + Num(t_run) + "]\n";
    body += kKeyBelow;
    std::string plot = rows ? "plot \"dynamics.dat\" using 1:2 with lines lw 2.5 lc rgb '#1f77b4' title "
                              "\"exact: links' masses and inertias\"" : "plot NaN notitle";
    if (rows && simplified) {
      plot += ", \\\n     \"dynamics.dat\" using 1:3 with lines lw 2 dt 2 lc rgb '#d62728' title "
              "\"paper's simplified Lagrangian (20), as printed\"";
    }
    out_.Write("lagrangian.gp", ScriptHead("kinetic energy along the gait") + ScriptOutputs(body + plot + "\n", "lagrangian"));
    Plot pl;
    pl.stem = "lagrangian";
    pl.title = "Lagrangian along the gait (cf. the paper's Fig. 8)";
    pl.caption = "The kinetic energy of the constrained motion, l<sub>c</sub> = &frac12; &rdot;<sup>T</sup> M&#771;(r) &rdot;, "
                 "along the gait" + std::string(simplified ? ", for the exact Lagrangian (link masses and inertias) and "
                 "for the paper's simplified Lagrangian (20) as printed (model three_link_snake_paper, m and J at their "
                 "defaults). The paper compares them along its gait (16), which its text does not give." : ".");
    pl.data = {"dynamics.dat"};
    plots_.push_back(pl);
  }
  {
    std::string body = "set title " + GpString(model_.name() + ": shape accelerations along the gait") + " noenhanced\n";
    body += "set xlabel \"t\"\nset ylabel \"shape acceleration [rad/s^2]\"\nset grid\nset xrange [0:" + Num(t_run) + "]\n";
    body += kKeyBelow;
    std::string plot = rows ? "plot " : "plot NaN notitle";
    for (int j = 0; rows && j < s_; ++j) {
      const std::string c = colours[j % 6];
      const int col = base + 3 * j;
      plot += std::string(j ? ", \\\n     " : "") + "\"dynamics.dat\" using 1:" + std::to_string(col) +
              " with lines lw 2.5 lc rgb '" + c + "' title " + GpString(names_[static_cast<std::size_t>(j)] + ": all terms M, C, N") +
              ", \\\n     \"dynamics.dat\" using 1:" + std::to_string(col + 1) + " with lines lw 2 dt 2 lc rgb '" + c +
              "' title " + GpString(names_[static_cast<std::size_t>(j)] + ": M only");
    }
    out_.Write("accelerations.gp", ScriptHead("shape accelerations along the gait") +
                                       ScriptOutputs(body + plot + "\n", "accelerations"));
    Plot pl;
    pl.stem = "accelerations";
    pl.title = "Accelerations with all terms and with M only (cf. the paper's Fig. 9)";
    pl.caption = "Along the gait, the torques that realise it are &tau; = M&#771; r&#776; + C + N (inverse-dynamics). "
                 "Solid: the gait's own shape accelerations (all terms). Dashed: the accelerations the same torques would "
                 "give with the mass matrix alone, M&#771;<sup>-1</sup>&tau; (forward-dynamics at zero shape velocity, "
                 "where C and N vanish). The difference is the effect of the Coriolis and nonholonomic terms.";
    pl.data = {"dynamics.dat"};
    plots_.push_back(pl);
  }
}

void Report::RunGnuplot() {
  std::vector<Job> jobs;
  for (const Plot& p : plots_) {
    jobs.push_back(Job{{gnuplot_, p.stem + ".gp"}, out_.Path(p.stem + ".gnuplot.log").string()});
  }
  const unsigned hw = std::thread::hardware_concurrency();
  const std::vector<int> rc =
      RunAll(jobs, out_.dir().string(), std::clamp(hw ? static_cast<int>(hw) : 2, 1, 4));
  std::error_code ec;
  for (std::size_t k = 0; k < plots_.size(); ++k) {
    const fs::path log = jobs[k].log;
    if (rc[k] != 0) {
      const std::string text = ReadText(log);
      fs::remove(log, ec);
      throw std::runtime_error("gnuplot failed on " + out_.Path(plots_[k].stem + ".gp").string() +
                               " (exit code " + std::to_string(rc[k]) + "):\n" +
                               FirstLines(text, 8));
    }
    fs::remove(log, ec);
    out_.AddProduced(plots_[k].stem + ".png", "gnuplot");
    out_.AddProduced(plots_[k].stem + ".svg", "gnuplot");
  }
}

nlohmann::ordered_json JsonNumber(double v) {
  return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr);
}

template <typename Vec>
nlohmann::ordered_json JsonArray(const Vec& v, int n) {
  nlohmann::ordered_json a = nlohmann::ordered_json::array();
  for (int i = 0; i < n; ++i) a.push_back(JsonNumber(v[static_cast<std::size_t>(i)]));
  return a;
}

void Report::WriteSummary() {
  nlohmann::ordered_json j;
  j["model"] = model_.name();
  j["shape"] = names_;
  nlohmann::ordered_json params = nlohmann::ordered_json::array();
  const std::vector<ParamDesc> pd = model_.params();
  for (std::size_t k = 0; k < pd.size(); ++k) {
    params.push_back(
        {{"name", pd[k].name}, {"value", JsonNumber(params_[k])}, {"unit", pd[k].unit}});
  }
  j["parameters"] = params;
  j["singular_set"] = model_.singular_set();
  j["grid"] = o_.grid;
  if (s_ > 2) j["slice"] = {{"held", JsonArray(base_, s_)}, {"note", SliceNote()}};
  j["pdf"] = pdf_;
  if (o_.gait) {
    const runtime::SimulationResult& r = *sim_;
    j["gait"] = o_.gait->Describe();
    if (!o_.gait_description.empty()) j["gait_source"] = o_.gait_description;
    j["periods"] = r.periods;
    j["steps"] = r.steps;
    j["net_displacement_body"] = JsonArray(r.net_displacement_body, 3);
    j["net_displacement_world"] = JsonArray(r.net_displacement_world, 3);
    j["com_displacement"] = JsonArray(r.com_displacement, 2);
    j["path_length"] = JsonNumber(r.path_length);
    j["min_abs_determinant"] = JsonNumber(r.min_abs_determinant);
    j["removable_crossings"] = r.removable_crossings;
    if (stokes_) j["stokes_prediction_body"] = JsonArray(*stokes_, 3);
    if (r.singular) {
      j["singular"] = {{"t", JsonNumber(r.singular->t)},
                       {"r", JsonArray(r.singular->r, static_cast<int>(r.singular->r.size()))},
                       {"message", r.singular->message}};
    }
  }
  out_.Write("summary.json", j.dump(2) + "\n");
}

void Report::WriteIndex() {
  const std::string name = Html(model_.name());
  std::string h =
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
      "<title>locogen report: " +
      name +
      "</title>\n<style>\n"
      "body { font-family: sans-serif; max-width: 1000px; margin: 2em auto; padding: 0 1em; "
      "line-height: 1.45; color: #222; }\n"
      "table { border-collapse: collapse; margin: 0.5em 0; }\n"
      "td, th { border: 1px solid #ccc; padding: 0.2em 0.6em; text-align: left; }\n"
      "pre, code { background: #f4f4f4; }\n"
      "pre { padding: 0.5em; white-space: pre-wrap; word-break: break-all; }\n"
      "figure { margin: 2em 0; }\nfigure img { max-width: 100%; border: 1px solid #ddd; }\n"
      "figcaption { font-size: 0.95em; }\n.note { color: #8a4b00; }\n"
      "</style>\n</head>\n<body>\n";
  h += "<h1>locogen report: " + name + "</h1>\n";
  h += "<h2>Model</h2>\n<table>\n<tr><th>model</th><td>" + name + "</td></tr>\n";
  std::string shape;
  for (std::size_t j = 0; j < names_.size(); ++j) {
    shape += (j ? ", " : "") + Html(names_[j]);
  }
  h += "<tr><th>shape variables</th><td>r = (" + shape + ")</td></tr>\n";
  h += "<tr><th>LaTeX</th><td><a href=\"" + Html(stem_) + ".tex\">" + Html(stem_) + ".tex</a>";
  if (pdf_) {
    h += " &middot; <a href=\"" + Html(stem_) + ".pdf\">" + Html(stem_) + ".pdf</a>";
  } else {
    h += " &middot; <span class=\"note\">" + Html(pdf_note_) + "</span>";
  }
  h += "</td></tr>\n<tr><th>summary</th><td><a href=\"summary.json\">summary.json</a></td></tr>\n"
       "</table>\n";
  h += "<h3>Parameters</h3>\n<table>\n<tr><th>name</th><th>value</th><th>unit</th>"
       "<th>description</th></tr>\n";
  const std::vector<ParamDesc> pd = model_.params();
  for (std::size_t k = 0; k < pd.size(); ++k) {
    h += "<tr><td>" + Html(pd[k].name) + "</td><td>" + Html(Short(params_[k], 10)) + "</td><td>" +
         Html(pd[k].unit) + "</td><td>" + Html(pd[k].description) + "</td></tr>\n";
  }
  h += "</table>\n<h3>Singular set</h3>\n<p>The configurations where the constraint determinant "
       "vanishes and the reconstruction equation does not exist (one condition per factor):</p>\n"
       "<ul>\n";
  for (const std::string& c : model_.singular_set()) h += "<li><pre>" + Html(c) + "</pre></li>\n";
  h += "</ul>\n";
  if (o_.gait) {
    const runtime::SimulationResult& r = *sim_;
    auto vec = [](const double* v, int n) {
      std::string s = "(";
      for (int i = 0; i < n; ++i) s += (i ? ", " : "") + Short(v[i], 8);
      return s + ")";
    };
    h += "<h2>Gait and simulation</h2>\n<table>\n";
    h += "<tr><th>gait</th><td><code>" + Html(o_.gait->Describe()) + "</code>";
    if (!o_.gait_description.empty() && o_.gait_description != o_.gait->Describe()) {
      h += " (from <code>" + Html(o_.gait_description) + "</code>)";
    }
    h += "</td></tr>\n<tr><th>run</th><td>" + std::to_string(r.periods) + " period(s), " +
         std::to_string(r.steps) + " RKMK4 steps per period</td></tr>\n";
    h += "<tr><th>net displacement (body frame)</th><td>(x, y, &theta;) = " +
         vec(r.net_displacement_body.data(), 3) + "</td></tr>\n";
    h += "<tr><th>net displacement (world)</th><td>" + vec(r.net_displacement_world.data(), 3) +
         "</td></tr>\n";
    h += "<tr><th>centre-of-mass displacement</th><td>" + vec(r.com_displacement.data(), 2) +
         "</td></tr>\n";
    h += "<tr><th>path length of the origin</th><td>" + Short(r.path_length, 8) + "</td></tr>\n";
    h += "<tr><th>min |det| along the run</th><td>" + Short(r.min_abs_determinant, 4) +
         "</td></tr>\n";
    h += "<tr><th>removable crossings</th><td>" + std::to_string(r.removable_crossings) +
         "</td></tr>\n";
    if (stokes_) {
      h += "<tr><th>Stokes (first-order) prediction, body frame</th><td>" +
           vec(stokes_->data(), 3) +
           " (first order in the enclosed area, for the whole run; not meaningful when the loop "
           "encloses part of the singular set)</td></tr>\n";
    }
    if (r.singular) {
      h += "<tr><th>stopped</th><td class=\"note\">" + Html(r.singular->message) + "</td></tr>\n";
    }
    h += "</table>\n";
  }
  h += "<h2>Conventions</h2>\n<ul>\n"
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
       Html(names_.empty() ? "" : names_[0]) +
       " (horizontal), r2 = " + Html(names_.size() > 1 ? names_[1] : "") +
       " (vertical), equal scaling; the full plots cover [&minus;&pi;, &pi;]<sup>2</sup> with " +
       std::to_string(o_.grid) + " samples per axis" +
       (o_.gait ? "; the zoomed ones the gait's bounding box padded by 30%" : "") + "." +
       Html(SliceNote()) +
       "</li>\n"
       "<li>Grid points where a kernel reports a singular configuration have no value: no arrow, "
       "grey cell. The singular set is drawn as the zero contour of the constraint determinant "
       "(marching squares, crossings refined on the determinant itself).</li>\n</ul>\n";
  for (const std::string& n : notes_) h += "<p class=\"note\">" + Html(n) + "</p>\n";
  h += "<h2>Plots</h2>\n";
  for (const Plot& p : plots_) {
    h += "<figure id=\"" + Html(p.stem) + "\">\n<h3>" + p.title + "</h3>\n<img src=\"" +
         Html(p.stem) + ".png\" width=\"900\" height=\"800\" alt=\"" + Html(p.stem) + "\">\n" +
         "<figcaption>" + p.caption + "<br>Files: <a href=\"" + Html(p.stem) +
         ".svg\">SVG</a>"
         " &middot; <a href=\"" +
         Html(p.stem) + ".gp\">gnuplot script</a>";
    for (const std::string& d : p.data) {
      h += " &middot; <a href=\"" + Html(d) + "\">" + Html(d) + "</a>";
    }
    h += "</figcaption>\n</figure>\n";
  }
  h += "<p>Generated by <code>locogen report</code>; see docs/report.md for how to read each "
       "plot.</p>\n</body>\n</html>\n";
  out_.Write("index.html", h);
}

}  // namespace

std::vector<std::string> WriteReport(ModelHandle& model, const ReportOptions& options) {
  Report report(model, options);
  return report.Run();
}

}  // namespace locogen::cli
