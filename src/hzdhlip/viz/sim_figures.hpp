// The figures of a walking run (`hzdhlip sim ... --plots DIR`), made from the run's CSV log
// (sim::SimOptions::log; columns in docs/scenario-format.md) with the gnuplot figures of
// plots.hpp.
//
//   const auto files = viz::writeSimFigures("out/plots", "out/log.csv", setup.library,
//                                           "data/scenarios/push_lateral.yaml");
//
// Only the log's columns are used (by header name; further columns are ignored), so the
// figures can be redrawn from any saved log without running the simulation again.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "hzdhlip/gait/gait.hpp"
#include "hzdhlip/viz/plots.hpp"

namespace hzdhlip::viz {

// The columns of a run's CSV log that the figures use, one entry per control tick.
struct SimLog {
  std::vector<double> t;                             // [s]
  std::vector<double> cmd_vx, cmd_vy, cmd_yaw_rate;  // command, heading frame
  std::vector<int> steps;                            // completed steps
  std::vector<double> stance_foot_x, stance_foot_y;  // world [m]
  std::vector<double> heading;                       // [rad]
  std::vector<double> com_x, com_y, com_vx, com_vy;  // rel. the stance foot, heading frame
  std::vector<double> torso_yaw;                     // [rad]
  std::vector<double> fx, fy, fz;                    // push force [N]
  std::vector<double> stance_foot_z;                 // world [m]; empty when the log has no such column
  std::size_t size() const { return t.size(); }
};

// Reads a CSV log. Throws InputError naming the file (and the column or line) when it is
// missing, lacks one of the columns above (stance_foot_z is optional), or has a row that is
// not numbers where they are expected.
SimLog readSimLog(const std::filesystem::path& csv);

// The torso's yaw rate [rad/s] per tick: the unwrapped torso_yaw differentiated by central
// differences (one-sided at the ends); zeros for fewer than two samples.
std::vector<double> yawRate(const SimLog& log);

// The touchdowns: at every tick where `steps` changes, the time and the step width, the
// lateral (heading-frame y) distance between the new and the old stance foot [m].
struct Touchdowns {
  std::vector<double> t, width;
};
Touchdowns touchdowns(const SimLog& log);

// The intervals in which a push force acts (|f| > 0 on consecutive ticks); each ends one
// control tick after its last tick.
std::vector<PushWindow> pushWindows(const SimLog& log);

// The scenario's terrain.type ("flat" when the file has no terrain key), read as every
// scenario is (sim::loadScenario). Throws InputError naming the file for a missing or
// invalid scenario.
std::string scenarioTerrainType(const std::filesystem::path& scenario_yaml);

struct SimFigureOptions {
  std::size_t phase_steps = 10;  // the phase portrait shows the last this many finished steps
  double window = 0;             // moving-average window [s]; 0: the library's first gait period
};

// Writes into `dir` (created if missing) and returns the files written, in this order:
//   phase_portrait.png     COM x and y relative to the stance foot against their velocities
//                          over the last options.phase_steps finished steps, with the nominal
//                          orbit (nominalOrbit) of the library gait blended at the mean
//                          commanded vx over those steps (interpolate) drawn over them,
//                          labelled by the library's origin (libraryOrigin: HZD, synthetic);
//   velocity_tracking.png  three panels against time: forward velocity, lateral velocity and
//                          yaw rate, each the command, the moving average over one step
//                          period and its ±1σ band (plotTrackingPanels);
//   push_recovery.png      only when the log has push forces: the lateral COM velocity and
//                          the step width at each touchdown from 2 s before the first push to
//                          4 s after the last, the pushes shaded (plotPushRecovery);
//   terrain_tracking.png   only when scenarioTerrainType is not "flat": x and y velocity
//                          tracking and, when the log has stance_foot_z, the height of the
//                          stance foot, i.e. of the terrain the robot stands on
//                          (plotTerrainTracking).
// `title` prefixes the figure titles (default: the scenario file's stem). Each file is
// written atomically; an error (InputError) stops at the figure that failed.
std::vector<std::filesystem::path> writeSimFigures(const std::filesystem::path& dir,
                                                   const std::filesystem::path& csv,
                                                   const GaitLibrary& library,
                                                   const std::filesystem::path& scenario_yaml,
                                                   const SimFigureOptions& options = {},
                                                   const std::string& title = "");

}  // namespace hzdhlip::viz
