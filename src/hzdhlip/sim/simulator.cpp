// `hzdhlip sim`'s run: the closed loop over a scenario's duration with its metrics and
// log (simulator.hpp), and the loading of the files a run needs.
#include "hzdhlip/sim/simulator.hpp"

#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>

#include <optional>

#include "hzdhlip/control/controller_config.hpp"
#include "hzdhlip/estimation/sim_estimation.hpp"
#include "hzdhlip/sim/closed_loop.hpp"
#include "hzdhlip/sim/metrics.hpp"
#include "hzdhlip/sim/sim_log.hpp"
#include "hzdhlip/util/error.hpp"
#include "hzdhlip/util/files.hpp"

namespace hzdhlip::sim {

std::filesystem::path defaultLibraryPath() { return dataDir() / "gaits" / "adam_library.yaml"; }

control::ControllerConfig controllerConfigFor(const SimSetup& setup, const Scenario& sc) {
  if (!sc.controller_overrides.IsMap()) return setup.controller;
  return control::applyControllerConfig(sc.controller_overrides, setup.controller, sc.name + ": controller");
}

SimSetup loadSimSetup(const std::filesystem::path& model_file, const std::filesystem::path& robot_file,
                      const std::filesystem::path& library_file, const std::filesystem::path& controller_file) {
  SimSetup s;
  s.robot = loadRobotConfig(robot_file.empty() ? defaultRobotConfigPath() : robot_file);
  s.scene_file = model_file.empty() ? s.robot.model : model_file;
  s.mj = loadMujocoModel(s.scene_file);
  s.model = dyn::buildModel(s.mj.get());
  // Defaults: the robot file's library and controller, else the bundled ADAM ones.
  const std::filesystem::path lib = !library_file.empty()  ? library_file
                                    : !s.robot.library.empty() ? s.robot.library
                                                               : defaultLibraryPath();
  const std::filesystem::path ctl = !controller_file.empty()  ? controller_file
                                    : !s.robot.controller.empty() ? s.robot.controller
                                                                  : control::defaultControllerConfigPath();
  s.library = loadGaitLibrary(lib);
  s.controller = control::loadControllerConfig(ctl);
  return s;
}

namespace {

// Progress on stderr every 5 s of simulated time.
struct Progress {
  bool on;
  double next = 5.0;
  void report(const Scenario& sc, const mjData* d, int steps) {
    if (!on || d->time < next) return;
    spdlog::info("sim {}: t = {:.1f} / {:.1f} s, {} steps", sc.name, d->time, sc.duration, steps);
    next += 5.0;
  }
};

// The run's end state and timing into r.
void finishResult(const ClosedLoop& loop, const mjData* d, double wall, double ctl_sum, double ctl_max, long ticks,
                  SimResult& r) {
  const int torso = loop.torso();
  r.fell = loop.fell();
  r.fall_reason = loop.fallReason();
  r.safe_stop = loop.safeStopped();
  r.max_foothold_height = loop.maxFootholdHeight();
  r.sim_time = d->time;
  r.final_position = Eigen::Vector3d(d->xpos[3 * torso], d->xpos[3 * torso + 1], d->xpos[3 * torso + 2]);
  r.steps = loop.status().steps;
  r.realtime_factor = wall > 0 ? r.sim_time / wall : 0.0;
  r.control_us_mean = ticks ? ctl_sum / ticks : 0.0;
  r.control_us_max = ctl_max;
  if (const est::SimulatedEstimation* e = loop.estimation()) {
    const auto err = e->errors();
    r.est_position_rms = err.position_rms;
    r.est_velocity_rms = err.velocity_rms;
    r.est_orientation_rms = err.orientation_rms;
    r.est_position_max = err.position_max;
    spdlog::debug("sim {}: estimate RMS errors: position {:.4f} m, velocity {:.4f} m/s, orientation {:.4f} rad",
                  loop.scenario().name, err.position_rms, err.velocity_rms, err.orientation_rms);
  }
}

}  // namespace

SimResult simulate(const SimSetup& setup, const Scenario& sc, const SimOptions& opt) {
  // The simulated robot in the scenario's world; the controller keeps the nominal model.
  ClosedLoop loop(setup, sc);
  const mjModel* m = loop.model();
  MjDataPtr dptr = makeData(m);
  mjData* d = dptr.get();
  loop.reset(d);
  RunMetrics metrics(loop, setup.library.gaits.front().period);
  std::optional<SimLog> log;
  if (!opt.log.empty()) log.emplace(m, sc.duration * sc.control_rate);
  // The true state's kinematics, once per tick where needed: for the metrics under the
  // estimator and for the log's true columns.
  const bool need_truth = loop.estimation() || log;
  Progress progress{opt.progress};
  double ctl_sum = 0, ctl_max = 0;
  long ticks = 0;
  const auto wall0 = std::chrono::steady_clock::now();
  while (d->time < sc.duration - 1e-9) {
    const control::Command cmd = sc.commandAt(d->time);
    loop.control(d, cmd);
    ctl_sum += loop.controlMicros();
    ctl_max = std::max(ctl_max, loop.controlMicros());
    ++ticks;
    if (need_truth) loop.updateTruth(d);
    metrics.observe(loop, d);
    if (log) log->row(loop, d, cmd, RunMetrics::yawRate(loop, d));
    const bool fell = loop.physics(d);
    if (opt.on_tick) opt.on_tick(m, d);
    if (fell) break;
    progress.report(sc, d, loop.status().steps);
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  SimResult res;
  metrics.finish(res);
  finishResult(loop, d, wall, ctl_sum, ctl_max, ticks, res);
  if (log) writeFileAtomic(opt.log, [&](std::ostream& os) { os << log->text(); });
  return res;
}

}  // namespace hzdhlip::sim
