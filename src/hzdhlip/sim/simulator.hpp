// The closed loop in MuJoCo: physics at the model's timestep, the controller at the
// scenario's control rate (zero-order hold), pushes via xfrc_applied, fall detection,
// metrics and a per-tick CSV log. Metric definitions: docs/scenario-format.md.
#pragma once

#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "hzdhlip/control/controller_config.hpp"
#include "hzdhlip/dynamics/model.hpp"
#include "hzdhlip/gait/gait.hpp"
#include "hzdhlip/model/mujoco_model.hpp"
#include "hzdhlip/model/robot_config.hpp"
#include "hzdhlip/sim/scenario.hpp"

namespace hzdhlip::sim {

// Everything a run needs, loaded once (a run does not modify it).
struct SimSetup {
  std::filesystem::path scene_file;  // the MuJoCo scene (terrain is added to it per scenario)
  MjModelPtr mj;
  dyn::Model model;
  RobotConfig robot;
  GaitLibrary library;
  control::ControllerConfig controller;
};

// Loads the files; empty paths mean the defaults: the robot file's scene, its `library` and
// `controller` (else defaultLibraryPath() and data/control/adam.yaml).
SimSetup loadSimSetup(const std::filesystem::path& model_file, const std::filesystem::path& robot_file,
                      const std::filesystem::path& library_file, const std::filesystem::path& controller_file);

// The controller settings for a scenario: the setup's, with the scenario's `controller:`
// overrides applied.
control::ControllerConfig controllerConfigFor(const SimSetup& setup, const Scenario& scenario);

// The bundled HZD gait library of ADAM (data/gaits/adam_library.yaml).
std::filesystem::path defaultLibraryPath();

struct PushResult {
  double t = 0;
  bool recovered = false;
  int recovery_steps = -1;  // -1 when not recovered
  // The largest pre-impact H-LIP error over the touchdowns from the push until it was
  // recovered (both planes) [m], [m/s]: how far the push threw the robot off its orbit.
  double peak_error_p = 0, peak_error_v = 0;
};

struct SimResult {
  bool fell = false;
  std::string fall_reason;  // e.g. "geom 'left_shin' touched the floor at t = 3.2 s"
  bool safe_stop = false;   // the controller went to its safe state
  double sim_time = 0;      // [s]
  int steps = 0;
  double vx_rmse = 0, vy_rmse = 0, yaw_rate_rmse = 0;  // [m/s], [m/s], [rad/s]
  double distance = 0;      // [m]
  Eigen::Vector3d final_position = Eigen::Vector3d::Zero();  // the torso's, at the end (world) [m]
  double max_foothold_height = 0;  // highest contact point of a foot over the run (world z) [m]
  std::vector<PushResult> pushes;
  double realtime_factor = 0;
  double control_us_mean = 0, control_us_max = 0;
  // With estimator: kalman, the estimate's RMS errors from metrics_start on (else < 0).
  double est_position_rms = -1, est_velocity_rms = -1, est_orientation_rms = -1;
  double est_position_max = -1;  //   and its largest position error [m]
};

struct SimOptions {
  std::filesystem::path log;  // CSV per control tick; empty: none
  bool progress = false;      // progress lines on stderr
  // Called after the physics of every control tick (e.g. to record video frames); the
  // model is the simulated one (with terrain and mismatch).
  std::function<void(const mjModel*, mjData*)> on_tick;
};

SimResult simulate(const SimSetup& setup, const Scenario& scenario, const SimOptions& options = {});

}  // namespace hzdhlip::sim
