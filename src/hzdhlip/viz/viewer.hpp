// The interactive viewer: a GLFW window with MuJoCo's rendering, keys that set a velocity
// command and push the robot, and an overlay of the command and the measured velocity.
//
// The viewer owns no controller: it calls ViewerCallbacks to advance, reset and push the
// simulation, and to add lines to its overlay. standingCallbacks() runs the model without a
// controller (joint PD to a keyframe, optionally held by a harness); a walking controller
// supplies its own step/reset/overlay.
//
// Keys: ↑/↓ vx ± vx_step, ←/→ vy ± vy_step (← is +y, to the robot's left), Q/E yaw rate
// ± yaw_step (Q turns left), 0 or Backspace zero command, P push to the left (+y), Shift+P
// push to the right, Space pause, N one step while paused, R reset, Esc quit.
// Mouse: left drag rotates the camera, right drag moves it, wheel zooms.
#pragma once

#include <mujoco/mujoco.h>

#include <array>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "hzdhlip/viz/render.hpp"

namespace hzdhlip::viz {

// The velocity command the keys set, in the heading frame.
struct ViewerCommand {
  double vx = 0;        // forward [m/s]
  double vy = 0;        // lateral, positive to the left [m/s]
  double yaw_rate = 0;  // [rad/s]
};

// One overlay line: a label and its value ("H-LIP step x", "0.123 m").
using OverlayLines = std::vector<std::pair<std::string, std::string>>;

struct ViewerCallbacks {
  // Advances the simulation by one physics step (it calls mj_step or its own loop) under
  // `command`. Required.
  std::function<void(const mjModel* m, mjData* d, const ViewerCommand& command)> step;
  // Back to the initial state (R). Default: mj_resetData.
  std::function<void(const mjModel* m, mjData* d)> reset;
  // A push of `force` [N] (world frame) on the torso (P). Default: the viewer applies it
  // through d->xfrc_applied of the torso body for ViewerOptions::push_duration seconds.
  std::function<void(const mjModel* m, mjData* d, const std::array<double, 3>& force)> push;
  // Extra overlay lines after the viewer's own (e.g. the H-LIP step lengths). Optional.
  std::function<OverlayLines(const mjModel* m, const mjData* d)> overlay;
  // The command actually applied, from the keys' command and whether a command key (arrows,
  // Q/E, 0, Backspace) was pressed since the viewer started — e.g. a scenario's command
  // table until the first key. Passed to step and shown in the overlay. Optional (default:
  // the keys' command).
  std::function<ViewerCommand(const mjModel* m, const mjData* d, const ViewerCommand& keys,
                              bool keys_used)>
      command;
};

struct ViewerOptions {
  std::string title = "hzdhlip";
  int width = 1280, height = 800;     // window size [px]
  std::string torso_body = "torso";   // measured velocity, pushes, camera target
  double vx_step = 0.1, vy_step = 0.05, yaw_step = 0.1;  // per key press [m/s], [rad/s]
  double vx_max = 1.0, vy_max = 0.5, yaw_max = 1.0;      // command bounds (±)
  double push_force = 60;      // [N], as in the paper's push experiment
  double push_duration = 0.1;  // [s]
  double max_time = 0;         // quit at this simulation time [s] (after the step that reaches it); 0: when the window closes
  bool start_paused = false;
};

// Runs the viewer until the window is closed, Esc, or max_time. The simulation runs in real
// time (slower when stepping cannot keep up). Throws InputError "no display: run under
// xvfb-run (...)" without a display, or when callbacks.step is empty.
void runViewer(const mjModel* m, mjData* d, const ViewerCallbacks& callbacks,
               const ViewerOptions& options = {});

// The measured torso velocity in the heading frame (the torso's yaw): linear x, y [m/s]
// and yaw rate [rad/s] from mj_objectVelocity. Needs mj_forward (or a step) on d.
ViewerCommand measuredVelocity(const mjModel* m, const mjData* d, int torso_body);

// Callbacks that run a model with no controller: every joint motor holds the keyframe
// `keyframe` (qpos0 if the model has none) by PD, τ = kp (q_ref − q) − kd q̇ within the
// actuator's control range, and with `harness` a spring-damper on the floating base holds
// its keyframe pose (a point-foot robot cannot stand by itself). Reset restores the
// keyframe; the command is ignored.
struct StandingOptions {
  std::string keyframe = "stand";
  double kp = 100, kd = 4;                        // joint PD [N m/rad], [N m s/rad]
  bool harness = true;
  double harness_kp = 1500, harness_kd = 150;     // base position [N/m], [N s/m]
  double harness_kr = 200, harness_dr = 20;       // base orientation [N m/rad], [N m s/rad]
};
ViewerCallbacks standingCallbacks(const mjModel* m, const StandingOptions& options = {});

}  // namespace hzdhlip::viz
