// What the report has worked out, as the writers of the plots, summary.json and index.html read it.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "locogen/runtime/gait.h"
#include "locogen/runtime/simulate.h"
#include "model_handle.h"
#include "report/plane_sampling.h"
#include "report/robot_drawing.h"

namespace locogen::cli::report {

/// One figure of index.html: a gnuplot script, the pictures it draws and the data behind them.
struct Plot {
  std::string stem;               ///< file stem (stem.gp, stem.png, stem.svg)
  std::string title;              ///< for index.html (HTML)
  std::string caption;            ///< HTML
  std::vector<std::string> data;  ///< data files behind it
};

struct ReportData {
  std::string model;                   ///< the model's name
  std::string stem;                    ///< file stem of the LaTeX and PDF (FileStem(model))
  std::vector<std::string> names;      ///< shape variables
  int s = 0;                           ///< names.size()
  int m = 0;                           ///< momentum components (0: principally kinematic)
  std::vector<ParamDesc> param_descs;  ///< the model's parameters
  std::vector<double> params;          ///< their values (defaults if none were given)
  std::vector<std::string> singular_set;
  /// Where the wheels and rotors are (from the spec); nullopt if the spec is not available, and
  /// then the trajectory plot draws the links only (the reason is in `notes`).
  std::optional<RobotGeometry> geometry;
  int grid = 0;                         ///< samples per shape axis
  std::vector<double> base;             ///< the slice's fixed shape values (s > 2)
  const runtime::Gait* gait = nullptr;  ///< optional
  std::string gait_description;         ///< how the gait was given
  int periods = 1;
  std::optional<GaitData> gait_samples;          ///< with a gait
  std::optional<runtime::SimulationResult> sim;  ///< with a gait
  std::optional<Eigen::Vector3d> stokes;         ///< first-order prediction over the whole run
  std::vector<std::array<double, 3>> com_path;   ///< t, x, y of the centre of mass (world)
  bool pdf = false;
  std::string pdf_note;       ///< why there is no PDF
  std::string formulas_html;  ///< the main formulas as inline SVG (report/formulas.h)
  std::vector<Plot> plots;
  std::vector<std::string> notes;  ///< for index.html

  /// For s > 2: which slice the plane plots show (plain text, for captions and summary.json).
  std::string SliceNote() const;
};

}  // namespace locogen::cli::report
