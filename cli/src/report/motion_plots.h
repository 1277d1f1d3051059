// The plots of the simulated run (with a gait): the gait r(t), the motion in the plane (trajectory,
// centre of mass, snapshots of the snake) and, for models with dynamics, the kinetic energy and
// the shape accelerations along the gait. Each function writes its files into `out`.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "locogen/runtime/simulate.h"
#include "model_handle.h"
#include "report/out_dir.h"
#include "report/plane_sampling.h"
#include "report/report_data.h"

namespace locogen::cli::report {

/// The centre of mass in the world frame along the recorded trajectory (t, x, y); empty if the
/// model has no centre of mass.
std::vector<std::array<double, 3>> CenterOfMassPath(const runtime::KinematicModel& km,
                                                    const runtime::SimulationResult& sim);

/// gait.dat: the sampled gait over the run (r.gait_samples).
void WriteGaitData(OutDir& out, const ReportData& r);

/// gait.gp: r_j(t) over the run (reads gait.dat).
Plot GaitPlot(OutDir& out, const ReportData& r);

/// momentum.gp: the momentum p(t) along the run (reads trajectory.dat), for a system with
/// momentum (r.m > 0).
Plot MomentumPlot(OutDir& out, const ReportData& r);

/// trajectory.{dat,gp}, com_path.dat, snake.dat, snake_final.dat, wheels.dat: the motion in the
/// world frame (= the initial body frame). Appends to `notes` what index.html should say about it.
Plot TrajectoryPlot(OutDir& out, ModelHandle& model, const ReportData& r, std::vector<std::string>& notes);

/// dynamics.dat, lagrangian.gp and accelerations.gp, for a model with inverse dynamics: the
/// kinematic stand-in for the paper's Fig. 8 and 9, along the recorded run (with the simulated
/// momentum for a system with momentum). None, and a note, if no sample can be evaluated.
std::vector<Plot> DynamicsPlots(OutDir& out, ModelHandle& model, const ReportData& r, std::vector<std::string>& notes);

}  // namespace locogen::cli::report
