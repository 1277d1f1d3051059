// The pieces every gnuplot script of the report shares: the script frame (PNG and SVG output), the
// shape-plane axes and overlays, and the colour scales. The plots themselves are in
// plane_plots.cpp and motion_plots.cpp.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "locogen/runtime/gait.h"
#include "locogen/runtime/simulate.h"
#include "report/plane_sampling.h"

namespace locogen::cli::report {

/// The key in one row under the x label.
constexpr const char* kKeyBelow =
    "set bmargin 6\nset key at screen 0.5, screen 0.02 center bottom horizontal noenhanced\n";

/// One line of a data file: the values in runtime::FormatNumber's exact form, separated by spaces.
std::string DataLine(const std::vector<double>& values);

/// The whole script for `stem`.gp: a header comment naming `what`, then `body` (the settings and
/// the plot command) drawn to `stem`.png (900 x 800, pngcairo) and replotted to `stem`.svg.
std::string GnuplotScript(const std::string& what, const std::string& stem, const std::string& body);

/// x/y ranges (the grid padded by half a cell), equal scaling, axis labels r1 = names[0] and
/// r2 = names[1], pi tics on the full plane, the key below.
std::string PlaneAxes(const PlaneData& d, const std::vector<std::string>& names);

struct GaitOverlay {
  bool present = false;
  std::string arrows;  ///< set arrow/label commands
};

/// Direction arrows on the gait curve (at t = 0 and at half a period) and the start marker, sized
/// for the plane `rect`; a cross where the simulation stopped. Not present without a gait.
GaitOverlay MakeGaitOverlay(const runtime::Gait* gait, const Rect& rect, const std::string& colour,
                            const std::optional<runtime::SingularEvent>& stop);

/// The layers drawn over every plane plot (", \" continuations of its plot command): the singular
/// set in black and the gait curve in `colour`.
std::string PlaneLayers(const PlaneData& d, const GaitOverlay& gait, const std::string& colour);

/// A colour range for `values`: Tukey's fences kept within their 2nd..98th percentiles (so the
/// few huge values next to the singular set do not flatten the rest), at least 1e-6 wide.
struct ColourRange {
  double lo, hi;
};
ColourRange FencedRange(const std::vector<double>& values);

/// A diverging colour scale for signed values with magnitudes `magnitudes`: colour units
/// asinh(H / scale), scale = the median magnitude (linear below it, logarithmic beyond), clipped
/// at clip = the 95th percentile.
struct ColourScale {
  double clip;       ///< |H| beyond this gets the end colours
  double scale;      ///< s in asinh(H / s)
  double limit;      ///< cbrange is [-limit, limit] in colour units
  std::string tics;  ///< gnuplot cbtics list, labelled in units of H
};
ColourScale SignedLogScale(const std::vector<double>& magnitudes);

}  // namespace locogen::cli::report
