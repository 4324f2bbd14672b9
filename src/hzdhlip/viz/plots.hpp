// The paper's figures, drawn with gnuplot from in-memory series.
//
// Every plot function writes one PNG (gnuplot's pngcairo terminal): the data go to
// temporary files, gnuplot runs as a child process (HZDHLIP_GNUPLOT overrides the program),
// and the PNG is written under a temporary name beside `file`, renamed onto `file` only when
// gnuplot succeeded. Errors are InputError: a series whose x and y differ in length, no
// samples, a missing directory, gnuplot missing ("gnuplot: 'gnuplot' not found on PATH
// (install gnuplot-nox, or set HZDHLIP_GNUPLOT)") or failing (its last lines of stderr).
// After an error an existing `file` is left as it was.
//
// Units: time [s], positions [m], velocities [m/s], angles [rad], torques [N m]. Non-finite
// samples are drawn as gaps.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "hzdhlip/gait/gait.hpp"

namespace hzdhlip::viz {

// A named curve y(x); `name` is its legend entry (empty: no entry).
struct Series {
  std::string name;
  std::vector<double> x, y;
};

// Moving statistics of y(t) over a centred window of `window` seconds:
//   mean_i = (1/|W_i|) Σ_{j ∈ W_i} y_j,   std_i = sqrt((1/|W_i|) Σ_{j ∈ W_i} (y_j − mean_i)²),
//   W_i = { j : |t_j − t_i| ≤ window / 2 }  (population standard deviation),
// so that the window holds one step period of samples around each instant and the mean has
// no lag. Near the ends the window is cut short. Non-finite y_j are left out of the sums
// (mean_i and std_i are NaN if W_i has none). t must be non-decreasing.
// Throws InputError for t and y of different lengths, a decreasing t, or window ≤ 0.
struct MovingStats {
  std::vector<double> mean, stddev;  // one per sample
};
MovingStats movingStats(const std::vector<double>& t, const std::vector<double>& y, double window);

// ---------------------------------------------------------------------------------------
// Phase portraits (the paper's phase-portrait figure).

// One horizontal plane (x sagittal or y frontal): the COM position p [m] relative to the
// stance foot (Series::x) against its velocity v [m/s] (Series::y).
struct PhasePlane {
  std::vector<Series> steps;    // measured, one Series per step (drawn as one legend entry)
  std::vector<Series> nominal;  // nominal orbit(s), e.g. the HZD gait's; one legend entry each
};

// Two panels, x and y, each with the measured steps (thin blue, a dot at each step's last
// sample: the pre-impact state) and the nominal orbit over them (thick red). Either plane
// may have no steps (nominal only) but each needs at least one curve.
void plotPhasePortrait(const std::filesystem::path& file, const std::string& title,
                       const PhasePlane& x, const PhasePlane& y);

// Splits per-tick samples (p_i, v_i) into one Series per step: a new Series starts where
// step_index changes. With drop_unfinished the last step (still under way when the samples
// end, so its last sample is no pre-impact state) is left out. Then, with last_steps > 0,
// only the last `last_steps` steps are kept. Throws InputError when the three vectors
// differ in length.
std::vector<Series> splitSteps(const std::vector<double>& p, const std::vector<double>& v,
                               const std::vector<int>& step_index, std::size_t last_steps = 0,
                               bool drop_unfinished = true);

// What made a gait, from its solver.status: "synthetic" (the H-LIP-built stand-in of
// control/gait_synth, status "synthetic"), "blended" (interpolate(), status "interpolated"),
// "" (no status), else "HZD" (an optimiser's status: "Solve_Succeeded", ...).
std::string gaitOrigin(const Gait& gait);
// The origin common to a library's gaits (gaitOrigin); "mixed" when they differ, "" for an
// empty library.
std::string libraryOrigin(const GaitLibrary& library);

// The nominal orbit of a gait from its node trajectories com and com_vel (relative to the
// stance foot): x is one curve; y is the period-2 orbit, the step and its mirror image
// (p, v) → (−p, −v) for the other stance foot. The legend entries name the gait's origin:
// "<origin> gait" and "<origin>, left stance" / "<origin>, right stance", with `origin`
// (e.g. libraryOrigin of the library a blended gait came from) or, when empty,
// gaitOrigin(gait); "nominal" when neither says. Throws InputError when the gait has no
// com / com_vel trajectories.
struct NominalOrbit {
  std::vector<Series> x, y;
};
NominalOrbit nominalOrbit(const Gait& gait, const std::string& origin = "");

// ---------------------------------------------------------------------------------------
// Velocity tracking (the paper's velocity-tracking and rough-terrain figures).

// The command (red), the moving average of the measured velocity over `window` seconds
// (black) and its ±1σ band (shaded blue), against time. Sizes: t, command, measured equal.
void plotVelocityTracking(const std::filesystem::path& file, const std::string& title,
                          const std::vector<double>& t, const std::vector<double>& command,
                          const std::vector<double>& measured, double window);

// Stacked panels sharing the time axis t, each as in plotVelocityTracking (command, moving
// average over `window` seconds, ±1σ band), e.g. forward velocity, lateral velocity and yaw
// rate. Sizes: command and measured of every panel as t; at least one panel.
struct TrackingPanel {
  std::string title;   // e.g. "a) forward velocity"
  std::string ylabel;  // e.g. "COM velocity x [m/s]"
  std::vector<double> command, measured;
};
void plotTrackingPanels(const std::filesystem::path& file, const std::string& title,
                        const std::vector<double>& t, const std::vector<TrackingPanel>& panels,
                        double window);

// Two panels, x and y velocity tracking, each as in plotVelocityTracking; with
// foot_height (one sample per t) a third panel: the world height of the stance foot [m]
// against time, i.e. the terrain under the robot (mats, steps) as it walks over it.
void plotTerrainTracking(const std::filesystem::path& file, const std::string& title,
                         const std::vector<double>& t, const std::vector<double>& cmd_vx,
                         const std::vector<double>& vx, const std::vector<double>& cmd_vy,
                         const std::vector<double>& vy, double window,
                         const std::vector<double>& foot_height = {});

// ---------------------------------------------------------------------------------------
// Push recovery (the paper's push-recovery figure).

// A push: the interval during which the external force acts [s].
struct PushWindow {
  double t_start = 0, t_end = 0;
};

// Two panels sharing the time axis: the lateral velocity against time, and the step width
// at each touchdown (step_times, step_widths: one entry per step), with every push interval
// shaded in both. Sizes: t and lateral_velocity equal, step_times and step_widths equal.
void plotPushRecovery(const std::filesystem::path& file, const std::string& title,
                      const std::vector<double>& t, const std::vector<double>& lateral_velocity,
                      const std::vector<double>& step_times, const std::vector<double>& step_widths,
                      const std::vector<PushWindow>& pushes);

// ---------------------------------------------------------------------------------------
// A gait (hzdhlip plot).

// Writes into the existing directory `dir`:
//   outputs.png  every Bézier output over τ ∈ [0, 1] with its control points;
//   joints.png   the joint angles over the step (node trajectory q), if the gait has q;
//   torques.png  the joint torques over the step (node trajectory torque), if it has them;
//   com.png      the nominal COM phase portrait (x and y), if it has com and com_vel.
// Joint coordinates are the last nu coordinates (after the floating base), named by
// Gait::coordinates. Returns the files written, in that order. All or none: the figures are
// drawn into a staging directory inside `dir` and moved into place only when every one of
// them is a complete PNG, so on any error `dir` holds what it held before.
std::vector<std::filesystem::path> plotGait(const std::filesystem::path& dir, const Gait& gait);

// ---------------------------------------------------------------------------------------
// Grids and counts (the figures of a sweep, viz/sweep_figures.hpp).

// A heat map of values[row][col] over categorical axes: one coloured square per cell
// (colour scale from zmin to zmax, red to green, or green to red with low_is_good;
// `zlabel` on the colour bar), the cell's `text` printed in it, `x` labels along the
// bottom, `y` labels up the side. NaN values are drawn grey (e.g. no runs in that cell). Sizes: values has y.size() rows of x.size() entries, text
// likewise; at least one cell; zmin < zmax.
struct HeatMap {
  std::string xlabel, ylabel, zlabel;
  std::vector<std::string> x, y;
  std::vector<std::vector<double>> values;
  std::vector<std::vector<std::string>> text;
  double zmin = 0, zmax = 1;
  bool low_is_good = false;
};
void plotHeatMap(const std::filesystem::path& file, const std::string& title, const HeatMap& map);

// A bar chart of counts per category (e.g. runs per fall reason), the count written above
// each bar. Sizes: labels and counts equal, at least one.
void plotBarChart(const std::filesystem::path& file, const std::string& title, const std::string& ylabel,
                  const std::vector<std::string>& labels, const std::vector<double>& counts);

}  // namespace hzdhlip::viz
