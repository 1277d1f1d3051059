// The shape-plane plots: the singular set (determinant grid and its zero contour), the local
// connection (one arrow plot per row of A), the height functions and, for a system with one
// momentum component, the momentum connection Gamma (one colour map per component). Each function writes its files into
// `out` and returns the figure for index.html.
#pragma once

#include "report/out_dir.h"
#include "report/plane_sampling.h"
#include "report/report_data.h"

namespace locogen::cli::report {

/// The rows of A and the components of H: file-name part and symbol.
constexpr const char* kRowNames[3] = {"x", "y", "theta"};
constexpr const char* kRowSymbols[3] = {"x", "y", "θ"};

/// det<suffix>.dat (the determinant grid) and singular_set<suffix>.dat (its zero contour).
void WriteSingularSetData(OutDir& out, const ReportData& r, const PlaneData& d);

/// connection_<row><suffix>.{dat,gp}: row `row` of the local connection as a vector field.
Plot ConnectionPlot(OutDir& out, const ReportData& r, const PlaneData& d, int row);

/// height<suffix>.dat: the height functions of the first pair, all three components.
void WriteHeightFunctionData(OutDir& out, const ReportData& r, const PlaneData& d);

/// height_<component><suffix>.gp: component `component` of the height function of the first pair
/// as a colour map (reads height<suffix>.dat).
Plot HeightFunctionPlot(OutDir& out, const ReportData& r, const PlaneData& d, int component);

/// momentum_connection<suffix>.dat: the momentum connection Gamma (3 x 1), all three components.
void WriteMomentumConnectionData(OutDir& out, const ReportData& r, const PlaneData& d);

/// momentum_connection_<component><suffix>.gp: component `component` of Gamma as a colour map.
Plot MomentumConnectionPlot(OutDir& out, const ReportData& r, const PlaneData& d, int component);

}  // namespace locogen::cli::report
