#include "report/motion_plots.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <memory>
#include <numbers>

#include "json_output.h"
#include "report/gnuplot.h"
#include "report/robot_drawing.h"
#include "report/text.h"

namespace locogen::cli::report {
namespace {

/// Rows of trajectory.dat at most (longer runs are written every k-th sample).
constexpr int kMaxTrajectoryRows = 20001;
/// Samples of the dynamics along the run, at most.
constexpr int kDynamicsSamples = 400;
/// Line colours of the per-shape-variable curves, in order.
constexpr const char* kLineColours[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b"};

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

/// The snake's pose at one instant.
struct Pose {
  double t;
  Eigen::Vector3d g;
  std::vector<double> r;
};

/// The instants the snake is drawn at: t = k T / 8 (k = 0..7, up to where the run ended) and the
/// final pose (the last one).
std::vector<Pose> Snapshots(const ReportData& r) {
  const runtime::SimulationResult& sim = *r.sim;
  const std::vector<runtime::TrajectorySample>& tr = sim.trajectory;
  std::vector<Pose> poses;
  if (tr.empty()) {  // stopped at t = 0: the initial pose only
    std::vector<double> shape(static_cast<std::size_t>(r.s));
    r.gait->Evaluate(0, shape.data(), nullptr, nullptr);
    poses.push_back({0, Eigen::Vector3d::Zero(), shape});
    return poses;
  }
  const double t_end = tr.back().t;
  const double t_run = sim.singular ? t_end : static_cast<double>(sim.periods) * runtime::kGaitPeriod;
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
  return poses;
}

/// The settings of a plot against t over the run: title, axis labels, grid, x range, key.
std::string TimeAxes(const std::string& title, const std::string& xlabel, const std::string& ylabel, double t_run) {
  return "set title " + GpString(title) + " noenhanced\nset xlabel " + GpString(xlabel) + "\nset ylabel " +
         GpString(ylabel) + "\nset grid\nset xrange [0:" + FormatNumber(t_run) + "]\n" + kKeyBelow;
}

}  // namespace

std::vector<std::array<double, 3>> CenterOfMassPath(const runtime::KinematicModel& km,
                                                    const runtime::SimulationResult& sim) {
  std::vector<std::array<double, 3>> path;
  if (!km.center_of_mass) return path;
  double c[2];
  for (const runtime::TrajectorySample& p : sim.trajectory) {
    if (km.center_of_mass(p.r.data(), c) != runtime::Status::kOk || !std::isfinite(c[0]) || !std::isfinite(c[1]) ||
        !p.g.allFinite()) {
      continue;
    }
    const auto w = Compose(p.g, c[0], c[1], 0);
    path.push_back({p.t, w[0], w[1]});
  }
  return path;
}

void WriteGaitData(OutDir& out, const ReportData& r) {
  const GaitData& g = *r.gait_samples;
  std::string t = "# locogen report: the gait r(t) over the run (" + std::to_string(r.periods) +
                  " period(s) of 2 pi), sampled; columns: t";
  for (const std::string& n : r.names) t += " " + n;
  t += "\n";
  for (std::size_t k = 0; k < g.t.size(); ++k) {
    std::vector<double> row{g.t[k]};
    row.insert(row.end(), g.r[k].begin(), g.r[k].end());
    t += DataLine(row);
  }
  out.Write("gait.dat", t);
}

Plot GaitPlot(OutDir& out, const ReportData& r) {
  const double t_run = static_cast<double>(r.periods) * runtime::kGaitPeriod;
  std::string body = TimeAxes(
      r.model + ": gait r(t) over the run\n" + (r.gait_description.empty() ? r.gait->Describe() : r.gait_description),
      "t (one period = 2π)", "r_j(t)", t_run);
  if (r.periods <= 4) {
    std::string tics = "set xtics (";
    for (int k = 0; k <= 2 * r.periods; ++k) {
      const std::string label = k == 0 ? "0" : k == 1 ? "π" : std::to_string(k) + "π";
      tics += (k ? ", " : "") + GpString(label) + " " + FormatNumber(k * std::numbers::pi);
    }
    body += tics + ")\n";
  }
  const auto& stop = r.sim->singular;
  if (stop && std::isfinite(stop->t)) {
    body += "set arrow 1 from " + FormatNumber(stop->t) + ", graph 0 to " + FormatNumber(stop->t) +
            ", graph 1 nohead dt 2 lw 2 lc rgb 'black' front\n";
    body += "set label 1 \"simulation stopped (singular)\" at " + FormatNumber(stop->t) +
            ", graph 0.95 offset 0.5,0 front\n";
  }
  std::string plot = "plot ";
  for (int j = 0; j < r.s; ++j) {
    plot += std::string(j ? ", \\\n     " : "") + "\"gait.dat\" using 1:" + std::to_string(j + 2) +
            " with lines lw 2.5 lc rgb '" + kLineColours[j % 6] + "' title " +
            GpString(r.names[static_cast<std::size_t>(j)]);
  }
  if (r.gait_samples->t.empty()) plot = "plot NaN notitle";
  out.Write("gait.gp", GnuplotScript("gait r(t)", "gait", body + plot + "\n"));
  Plot pl;
  pl.stem = "gait";
  pl.title = "Gait";
  pl.caption = "The shape variables r<sub>j</sub>(t) of the gait over the simulated run (" + std::to_string(r.periods) +
               " period(s) of length 2&pi;): " + Html(r.gait->Describe()) + ".";
  if (stop) {
    pl.caption += " The dashed line marks where the simulation stopped at the singular set.";
  }
  pl.data = {"gait.dat"};
  return pl;
}

Plot MomentumPlot(OutDir& out, const ReportData& r) {
  const double t_run = static_cast<double>(r.periods) * runtime::kGaitPeriod;
  std::string body = TimeAxes(r.model + ": momentum p(t) along the run (from rest)", "t", "p", t_run);
  std::string plot = "plot ";
  const int first = 4 + r.s + 3 + 1;  // trajectory.dat: t, g, r, xi, then p
  for (int i = 0; i < r.m; ++i) {
    plot += std::string(i ? ", \\\n     " : "") + "\"trajectory.dat\" using 1:" + std::to_string(first + i) +
            " with lines lw 2.5 lc rgb '" + kLineColours[i % 6] + "' title " + GpString("p" + std::to_string(i + 1));
  }
  out.Write("momentum.gp", GnuplotScript("momentum along the run", "momentum", body + plot + "\n"));
  Plot pl;
  pl.stem = "momentum";
  pl.title = "Momentum";
  pl.caption = "The nonholonomic momentum p = E(r)<sup>T</sup> &part;l/&part;&xi; (" + std::to_string(r.m) +
               " component" + (r.m == 1 ? "" : "s") +
               ", in the basis E of the group motions the wheels allow; its scale depends on that choice, "
               "docs/mixed-systems.md) along the simulated run, from rest: it is what the gait builds up through "
               "the momentum equation, and it moves the body by &Gamma;(r)&nbsp;p on top of &minus;A(r)&nbsp;ṙ.";
  pl.data = {"trajectory.dat"};
  return pl;
}

Plot TrajectoryPlot(OutDir& out, ModelHandle& model, const ReportData& r, std::vector<std::string>& notes) {
  const runtime::SimulationResult& sim = *r.sim;
  const std::vector<runtime::TrajectorySample>& tr = sim.trajectory;
  const std::size_t every = tr.size() > static_cast<std::size_t>(kMaxTrajectoryRows)
                                ? (tr.size() + kMaxTrajectoryRows - 2) / (kMaxTrajectoryRows - 1)
                                : 1;
  if (every > 1) {
    notes.push_back("trajectory.dat holds every " + std::to_string(every) +
                    "th sample of the simulated trajectory (and the last).");
  }
  std::string t = "# locogen report: the simulated trajectory of " + r.model + " (RKMK4, " + std::to_string(sim.steps) +
                  " steps per period, " + std::to_string(sim.periods) +
                  " period(s)); world = initial body frame\n"
                  "# columns: t x y theta";
  for (const std::string& n : r.names) t += " " + n;
  t += " xi_x xi_y xi_theta";
  for (int i = 1; i <= r.m; ++i) t += " p" + std::to_string(i);
  t += "\n";
  for (std::size_t k = 0; k < tr.size(); ++k) {
    if (k % every != 0 && k + 1 != tr.size()) continue;
    const runtime::TrajectorySample& p = tr[k];
    std::vector<double> row{p.t, p.g[0], p.g[1], p.g[2]};
    row.insert(row.end(), p.r.begin(), p.r.end());
    row.insert(row.end(), {p.xi[0], p.xi[1], p.xi[2]});
    row.insert(row.end(), p.p.begin(), p.p.end());
    if (AllFinite(row)) t += DataLine(row);
  }
  out.Write("trajectory.dat", t);
  std::string c =
      "# locogen report: the centre of mass in the world (= initial body frame) along "
      "the trajectory: g * c(r)\n# columns: t x y\n";
  for (std::size_t k = 0; k < r.com_path.size(); ++k) {
    if (k % every != 0 && k + 1 != r.com_path.size()) continue;
    c += DataLine({r.com_path[k].begin(), r.com_path[k].end()});
  }
  out.Write("com_path.dat", c);

  // Snapshots of the robot (robot_drawing.h): one line segment per link at each instant, and
  // every wheel at its contact point with a mark along its rolling direction.
  Sampler sampler(model, r.params, r.base);
  std::string snake =
      "# locogen report: the snake at 8 instants of the run: one line segment per "
      "link (world pose = g * link pose, centred, length of the link)\n"
      "# columns: x y t; blocks of two rows per link\n";
  std::string final_snake = "# locogen report: the snake's final pose (same format as snake.dat)\n";
  std::string wheels =
      "# locogen report: the wheels at their contact points (from the spec's wheel positions), all "
      "snapshots\n# columns: x y t dx dy; (dx, dy): the wheel's mark along its rolling direction, "
      "centred on the contact point\n";
  const std::vector<Pose> poses = Snapshots(r);
  Box box;
  for (const runtime::TrajectorySample& p : tr) {
    if (p.g.allFinite()) box.Add(p.g[0], p.g[1]);
  }
  for (const auto& q : r.com_path) box.Add(q[1], q[2]);
  int drawn = 0, wheel_rows = 0;
  RobotGeometry geometry;  // without the spec: the links only
  if (r.geometry) {
    geometry = *r.geometry;
  } else if (const auto q = model.FindQuantity(kLinkPoses)) {
    geometry.links.resize(static_cast<std::size_t>(q->rows));
  }
  if (sampler.Has(kLinkPoses) && !geometry.links.empty()) {
    for (std::size_t k = 0; k < poses.size(); ++k) {
      const Pose& p = poses[k];
      const std::optional<RobotPicture> pic = Picture(sampler, geometry, p.r, p.g);
      if (!pic) continue;
      (k + 1 == poses.size() ? final_snake : snake) += LinkRows(*pic, p.t);
      const double mark = 0.8 * WheelMark(*pic);
      wheels += WheelRows(*pic, p.t, mark);
      wheel_rows += static_cast<int>(pic->wheels.size());
      for (const auto& w : pic->wheels) {
        box.Add(w[0] - 0.5 * mark * std::cos(w[2]), w[1] - 0.5 * mark * std::sin(w[2]));
        box.Add(w[0] + 0.5 * mark * std::cos(w[2]), w[1] + 0.5 * mark * std::sin(w[2]));
      }
      for (const auto& l : pic->links) {
        box.Add(l[0], l[1]);
        box.Add(l[2], l[3]);
      }
      ++drawn;
    }
  } else {
    notes.push_back("The model has no link-poses quantity (or its spec is not available): the snake is not drawn.");
  }
  out.Write("snake.dat", snake);
  out.Write("snake_final.dat", final_snake);
  out.Write("wheels.dat", wheels);

  const double t_run = static_cast<double>(sim.periods) * runtime::kGaitPeriod;
  std::string body = "set size ratio -1\n";
  if (box.Valid()) {
    // Everything drawn, padded by 8%, the shorter side at least 45% of the longer one.
    const double big = std::max({box.x1 - box.x0, box.y1 - box.y0, 1e-3});
    const double ex = std::max(box.x1 - box.x0, 0.45 * big) + 0.16 * big;
    const double ey = std::max(box.y1 - box.y0, 0.45 * big) + 0.16 * big;
    const double cx = 0.5 * (box.x0 + box.x1), cy = 0.5 * (box.y0 + box.y1);
    body += "set xrange [" + FormatNumber(cx - 0.5 * ex) + ":" + FormatNumber(cx + 0.5 * ex) + "]\n";
    body += "set yrange [" + FormatNumber(cy - 0.5 * ey) + ":" + FormatNumber(cy + 0.5 * ey) + "]\n";
  }
  std::string title = r.model + ": motion in the plane over " + std::to_string(sim.periods) +
                      " period(s) (world frame = initial body frame)";
  if (sim.singular) {
    title += "\nstopped at the singular set at t = " + Short(sim.singular->t, 6);
  }
  body += "set title " + GpString(title) + " noenhanced\n";
  body += "set xlabel \"x\"\nset ylabel \"y\"\nset grid\n";
  body += kKeyBelow;
  body += "set cblabel \"t (snapshots)\"\nset cbrange [0:" + FormatNumber(t_run) + "]\n";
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
    if (wheel_rows > 0)
      layers.push_back(WheelLayers("\"wheels.dat\"", "wheels (contact points, rolling direction)", 3));
  }
  if (!r.com_path.empty()) {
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
  out.Write("trajectory.gp", GnuplotScript("trajectory in the plane", "trajectory", body + plot));
  Plot pl;
  pl.stem = "trajectory";
  pl.title = "Trajectory";
  pl.caption = "The simulated motion (RKMK4 integration of ġ = g&xi;, &xi; = &minus;A(r)&nbsp;ṙ" +
               std::string(r.m > 0 ? " + &Gamma;(r)&nbsp;p with the momentum equation for p, from rest" : "") + ", " +
               std::to_string(sim.steps) + " steps per period, " + std::to_string(sim.periods) +
               " period(s)) in the world frame, which is the initial body frame; equal scaling on both "
               "axes. Red: the path of the body-frame origin (circle: start); orange dashed: the path of "
               "the centre of mass. The snake is drawn as one line segment per link (world pose = g "
               "&middot; link pose, with the link's heading and length) at t = kT/8, k = 0..7 (blue, "
               "darker = later) and in its final pose (black). Green: each wheel at its contact point (where "
               "the spec puts it on its link), with a short segment along its rolling direction.";
  if (sim.singular) {
    pl.caption += " The simulation stopped at the singular set at t = " + Html(Short(sim.singular->t)) +
                  ": nothing is drawn beyond that instant.";
  }
  pl.data = {"trajectory.dat", "com_path.dat", "snake.dat", "snake_final.dat", "wheels.dat"};
  return pl;
}

// Along the run, at (at most kDynamicsSamples) samples of the recorded trajectory:
//  - the kinetic energy l_c(r_d, rdot_d, p) of the model and, for three_link_snake, that of the
//    paper's simplified Lagrangian (20) (model three_link_snake_paper, its default m and J);
//  - the joint torques tau = inverse-dynamics(r_d, rdot_d, rddot_d, p) that realise the gait, and
//    the shape accelerations they would produce with the mass matrix alone, Mt^{-1} tau
//    (forward-dynamics at rdot = 0 and p = 0, where C and N vanish), next to the true rddot_d.
// For a system with momentum, p is the simulated momentum at the sample (the run starts at rest).
std::vector<Plot> DynamicsPlots(OutDir& out, ModelHandle& model, const ReportData& r, std::vector<std::string>& notes) {
  const bool paper = r.model == "three_link_snake";
  std::unique_ptr<ModelHandle> simplified = paper ? OpenBuiltin("three_link_snake_paper") : nullptr;
  std::vector<double> simplified_params;
  if (simplified) {
    for (const ParamDesc& p : simplified->params()) simplified_params.push_back(p.default_value);
  }
  const double t_run = static_cast<double>(r.periods) * runtime::kGaitPeriod;
  std::string text = "# locogen report: dynamics along the run (at samples of trajectory.dat); columns: t T";
  if (simplified) text += " T_paper20";
  for (const std::string& n : r.names) text += " " + n + "_ddot " + n + "_ddot_M_only tau_" + n;
  text += "\n";
  const std::size_t us = static_cast<std::size_t>(r.s);
  const std::vector<runtime::TrajectorySample>& tr = r.sim->trajectory;
  const std::size_t every = std::max<std::size_t>(1, (tr.size() + kDynamicsSamples - 1) / kDynamicsSamples);
  std::vector<double> q(us), v(us), a(us);
  int rows = 0;
  for (std::size_t k = 0; k < tr.size(); k += every) {
    const runtime::TrajectorySample& sample = tr[k];
    r.gait->Evaluate(sample.t, q.data(), v.data(), a.data());
    runtime::EvalInputs in;
    in.shape = q;
    in.params = r.params;
    in.shape_velocity = v;
    in.shape_acceleration = a;
    in.momentum = sample.p;
    const runtime::EvalResult T = model.Evaluate("kinetic-energy", in);
    const runtime::EvalResult tau = model.Evaluate("inverse-dynamics", in);
    if (T.status != runtime::Status::kOk || tau.status != runtime::Status::kOk) continue;
    runtime::EvalInputs at_rest = in;
    at_rest.shape_velocity.assign(us, 0.0);
    at_rest.momentum.assign(in.momentum.size(), 0.0);
    at_rest.torque = tau.values;
    const runtime::EvalResult aM = model.Evaluate("forward-dynamics", at_rest);
    if (aM.status != runtime::Status::kOk) continue;
    std::vector<double> row{sample.t, T.values[0]};
    if (simplified) {
      runtime::EvalInputs ps = in;
      ps.params = simplified_params;
      const runtime::EvalResult Tp = simplified->Evaluate("kinetic-energy", ps);
      if (Tp.status != runtime::Status::kOk) continue;
      row.push_back(Tp.values[0]);
    }
    for (std::size_t j = 0; j < us; ++j) {
      row.push_back(a[j]);
      row.push_back(aM.values[j]);
      row.push_back(tau.values[j]);
    }
    if (!AllFinite(row)) continue;
    text += DataLine(row);
    ++rows;
  }
  if (rows == 0) {  // e.g. a run that stopped at t = 0: nothing to draw (gnuplot refuses empty plots)
    notes.push_back("The dynamics could not be evaluated along the run: no Lagrangian and acceleration plots.");
    return {};
  }
  out.Write("dynamics.dat", text);
  std::vector<Plot> plots;
  {
    const std::string body = TimeAxes(r.model + ": kinetic energy along the gait", "t", "kinetic energy [J]", t_run);
    std::string plot =
        "plot \"dynamics.dat\" using 1:2 with lines lw 2.5 lc rgb '#1f77b4' "
        "title \"exact: links' masses and inertias\"";
    if (simplified) {
      plot +=
          ", \\\n     \"dynamics.dat\" using 1:3 with lines lw 2 dt 2 lc rgb '#d62728' title "
          "\"paper's simplified Lagrangian (20), as printed\"";
    }
    out.Write("lagrangian.gp", GnuplotScript("kinetic energy along the gait", "lagrangian", body + plot + "\n"));
    Plot pl;
    pl.stem = "lagrangian";
    pl.title = "Lagrangian along the gait (cf. the paper's Fig. 8)";
    pl.caption =
        "The kinetic energy of the constrained motion, l<sub>c</sub> = &frac12; ṙ<sup>T</sup> "
        "M&#771;(r) ṙ, along the gait" +
        std::string(r.m > 0 ? " (with the momentum: l = &frac12; v<sup>T</sup> M v, v = (&xi;, ṙ), "
                              "&xi; = &minus;A(r)&nbsp;ṙ + &Gamma;(r)&nbsp;p at the simulated p(t))"
                            : "") +
        std::string(simplified ? ", for the exact Lagrangian (link masses and inertias) and for "
                                 "the paper's simplified Lagrangian (20) as printed (model "
                                 "three_link_snake_paper, m and J at their defaults). The paper "
                                 "compares them along its gait (16), which its text does not give."
                               : ".");
    pl.data = {"dynamics.dat"};
    plots.push_back(pl);
  }
  {
    const std::string body =
        TimeAxes(r.model + ": shape accelerations along the gait", "t", "shape acceleration [rad/s^2]", t_run);
    const int base = simplified ? 4 : 3;  // first acceleration column
    std::string plot = "plot ";
    for (int j = 0; j < r.s; ++j) {
      const std::string c = kLineColours[j % 6];
      const int col = base + 3 * j;
      const std::string& name = r.names[static_cast<std::size_t>(j)];
      plot += std::string(j ? ", \\\n     " : "") + "\"dynamics.dat\" using 1:" + std::to_string(col) +
              " with lines lw 2.5 lc rgb '" + c + "' title " + GpString(name + ": all terms M, C, N") +
              ", \\\n     \"dynamics.dat\" using 1:" + std::to_string(col + 1) + " with lines lw 2 dt 2 lc rgb '" + c +
              "' title " + GpString(name + ": M only");
    }
    out.Write("accelerations.gp",
              GnuplotScript("shape accelerations along the gait", "accelerations", body + plot + "\n"));
    Plot pl;
    pl.stem = "accelerations";
    pl.title = "Accelerations with all terms and with M only (cf. the paper's Fig. 9)";
    pl.caption =
        "Along the gait, the torques that realise it are &tau; = M&#771; r&#776; + C + N "
        "(inverse-dynamics). Solid: the gait's own shape accelerations (all terms). Dashed: the "
        "accelerations the same torques would give with the mass matrix alone, "
        "M&#771;<sup>-1</sup>&tau; (forward-dynamics at zero shape velocity" +
        std::string(r.m > 0 ? " and zero momentum" : "") +
        ", where C and N vanish). The difference is the effect of the Coriolis and nonholonomic terms" +
        (r.m > 0 ? " (for this system with momentum, N holds the terms in the simulated momentum p(t))." : ".");
    pl.data = {"dynamics.dat"};
    plots.push_back(pl);
  }
  return plots;
}

}  // namespace locogen::cli::report
