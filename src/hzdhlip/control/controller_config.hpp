// Controller settings, one field per key of the settings file. In the file the keys are
// nested by the stage they configure (stepping, touchdown, swing, heading, yaw, joints: the
// schema in controller_config.cpp, the table in docs/controller.md). The initialisers are
// the defaults, tuned for ADAM. Units: m, s, rad, N m.
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <map>
#include <string>

namespace YAML {
class Node;
}
namespace hzdhlip {
template <class S>
class Schema;  // util/schema.hpp
}

namespace hzdhlip::control {

struct JointGain {
  double kp = 0;  // [N m / rad]
  double kd = 0;  // [N m s / rad]
};

struct ControllerConfig {
  // --- stepping: the H-LIP step law (eq:hlip_step_controller), deadbeat gain ------------
  // Per plane (row 0 sagittal, row 1 frontal), the gain's entries are scaled: K ∘ [s_p, s_v].
  Eigen::Matrix2d gain_scale = (Eigen::Matrix2d() << 1.0, 1.0, 1.15, 0.75).finished();  // frontal: fitted to the lateral push sweep
  double step_width = -1;             // W [m]; < 0: the gait's step_width
  double step_filter_time = 0.01;     // time constant of the step-length low-pass [s]; 0 = off
  double step_x_max = 0.3;            // |ℓ_x| bound [m]
  double step_reach = 0.98;           // ℓ_x within this fraction of the swing leg's length of its hip at touchdown; 0: off
  double step_y_min = 0.03;           // lateral foot distance bounds: the swing foot lands at
  double step_y_max = 0.45;           //   least / at most this far to its own side [m]
  // Integral action on the sagittal step law: at every touchdown the step offset grows by
  // step_integral_gain · (actual − nominal pre-impact velocity), the error clipped to ±step_integral_error_max and
  // the offset to ±step_integral_max; ℓ_R gets the offset added. It removes the steady
  // pre-impact velocity bias of the real robot against the H-LIP (0: off).
  double step_integral_gain = 0.1;    // [m per m/s, per step]
  double step_integral_error_max = 0.1;  // [m/s]
  double step_integral_max = 0.03;    // [m]
  // Frontal integral action: at every touchdown the lateral step offset (mirrored between
  // the stances) moves the foot outwards by step_integral_gain_y · (nominal − actual)
  // outward pre-impact COM offset from the stance foot, the error clipped to ±step_integral_error_max_y and the
  // offset to ±step_integral_max_y. It removes a steady width bias of the P2 orbit (0: off).
  double step_integral_gain_y = 0.1;      // [m per m, per step]
  double step_integral_error_max_y = 0.03;  // [m]
  double step_integral_max_y = 0.03;      // [m]
  // --- touchdown -----------------------------------------------------------------------
  double min_phase = 0.6;             // touchdown accepted only for τ ≥ min_phase (an early one on a higher mat too)
  double max_phase = 1.25;            // without foot switches: time fallback, switch stance at τ ≥ max_phase
  // Step-time adaptation: the H-LIP's T_S is the blended gait's period times a running
  // estimate of the phase τ at which the swing foot actually lands (updated at every
  // contact touchdown by this fraction of the difference; 0: off, T_S = the gait's period).
  // The swing x/y then end at that phase too (if earlier than τ = 1).
  double step_time_adaptation = 0.3;  // filter gain per step, in [0, 1]
  // Step timing (stage_stepping.cpp): each tick the step's end is chosen within
  // [timing_min, timing_max] × the expected step time, and at least timing_min_remaining
  // ahead: the nominal time unless the step law's lateral ℓ_R,y exceeds its bounds, else the
  // time that brings it nearest to them. timing_min = timing_max = 1: off.
  double step_timing_min = 0.7;
  double step_timing_max = 1.6;
  double step_timing_min_remaining = 0.1;   // [s]
  // Capture plan: after a step whose ℓ_y was held at a bound (or whose end was moved), the
  // lateral step that brings the next touchdown's state within step_capture (in (λ Δp, Δv))
  // of the next stance's orbit in one step, the next step's end free in the timing range,
  // replaces the two-step deadbeat's; the next step then ends where it does. 0: off.
  double step_capture = 0.1;                // [m/s]
  double touchdown_height = 0.003;    // without contact flags: touchdown when the swing foot
                                      //   is this low above the stance foot and descending [m]
  // --- swing ---------------------------------------------------------------------------
  double swing_z_offset = 0.0;        // added to the gait's swing_z (negative: land earlier) [m]
  double swing_z_end_offset = -0.004; // added to swing_z in proportion to τ (the value at τ = 1) [m]
  double swing_z_clearance = 0.03;    // on uneven ground: extra swing height 16 τ² (1 − τ)² · this (peak at τ = ½) [m]
  double swing_z_descent_speed = 0.5; // after τ = 1 without touchdown the swing foot keeps going
                                      //   down at this speed until it lands (a step down) [m/s]
  // Height transition at touchdown (uneven ground): the gait's COM height and swing height
  // are relative to the stance foot, so a touchdown on a foot higher or lower than the last
  // one makes both references jump. With these > 0 the jump is carried over and blended out
  // smoothly (smoothstep) by the given phase τ; 0: off (the references jump).
  double height_transition_com_phase = 1.0;    // COM height reference, blended out by this τ
  double height_transition_swing_phase = 0.8;  // swing foot height reference, by this τ
  double height_transition_max = 0.15;         // jumps larger than this are clipped [m]
  // Uneven ground, sensed by the feet: a touchdown whose stance foot is more than
  // uneven_threshold above or below the last one marks the ground uneven for the next
  // uneven_steps steps; swing.clearance and heading.follow act only then (flat ground keeps
  // the gait's swing and the commanded heading).
  double uneven_threshold = 0.005;             // [m]
  int uneven_steps = 8;
  // --- yaw (point feet: the stance foot barely resists yaw) ----------------------------
  double arm_yaw_gain = 3.0;          // differential arm swing against the torso yaw error:
                                      //   left/right `arm_yaw_joint` target ± gain · yaw error [rad/rad]
  std::string arm_yaw_joint = "shoulder_pitch";
  // --- joints: inverse kinematics -------------------------------------------------------
  int ik_iterations = 2;              // Newton iterations per tick (from the measured q)
  double ik_damping = 1e-3;           // μ of the damped least squares
  // Swing-leg joint targets: "whole_body" (from the whole-body IK, which assumes the torso
  // at its target orientation) or "measured_base" (the swing leg's joints re-solved so that
  // the foot reaches its world target from the measured base pose and stance leg, and its
  // world velocity target from the measured base velocity): a torso tilted by a push then
  // does not carry the swing foot off its path.
  std::string swing_leg_ik = "measured_base";
  // Per axis of the heading frame (x, y, z): 1 puts the swing foot on its planned target from
  // the measured base, 0 where the whole-body targets would put it (following the torso).
  Eigen::Vector3d swing_leg_measured_axes{1.0, 1.0, 1.0};
  double swing_leg_yaw_deadband = 0.2;  // [rad]: only the yaw error beyond it is followed;
  double swing_leg_yaw_turn_rate = 0.02;  // [rad/s]: the deadband shrinks as deadband / (1 + |ψ̇_cmd| / this)
  double swing_leg_yaw_follow = 1.0;  // the swing target turned about the stance foot by this
                                      //   fraction of the torso's yaw error (measured_base)
  // --- joints: PD + feedforward -----------------------------------------------------------
  // Gains by joint-name suffix (the part after left_/right_), separately for the stance
  // and the swing leg where that matters; joints not listed use `default_gain`.
  std::map<std::string, JointGain> stance_gains{
      {"hip_yaw", {60, 1.5}}, {"hip_roll", {400, 6}}, {"hip_pitch", {400, 6}}, {"knee_pitch", {400, 6}}};
  std::map<std::string, JointGain> swing_gains{
      {"hip_yaw", {60, 1.5}}, {"hip_roll", {150, 3}}, {"hip_pitch", {150, 3}}, {"knee_pitch", {150, 3}}};
  JointGain default_gain{40.0, 1.0};
  bool gravity_compensation = true;   // add G(q) with the stance foot carrying the weight
  double torque_limit = -1;           // [N m]; < 0: the model's actuator bounds
  double safe_damping = 1.0;          // safe stop: τ = −safe_damping q̇ [N m s / rad]
  // --- heading: the heading frame and the command's bounds -------------------------------
  double heading_follow = 5.0;        // rate at which the heading frame follows the torso yaw [1/s]; 0: off
  double heading_follow_deadband = 0.0;  // only the torso yaw error beyond this is followed [rad]
  double course_hold = 2.0;           // a heading that drifted off the course (the integral of the
                                      //   commanded yaw rate) turns back at this rate [1/s]; 0: off
  double path_hold = 0.5;             // on uneven ground, a walking line off the commanded path (the integral of the
                                      //   commanded velocity) is walked back to at this rate [1/s]; 0: off
  double yaw_rate_max = 1.0;          // |commanded yaw rate| bound [rad/s]
  double vy_max = 0.4;                // |commanded v_y| bound [m/s]

  // Throws InputError naming the key for a value out of range.
  void validate() const;
};

// The defaults: the struct's own initialisers, tuned for ADAM (data/control/adam.yaml holds
// only what differs from them).
ControllerConfig defaultControllerConfig();

// The controller settings' keys (docs/controller.md's table is checked against it).
const Schema<ControllerConfig>& controllerSchema();

// Reads a YAML file; unknown keys and bad values are InputErrors naming the file and key.
// Keys that are absent keep their defaultControllerConfig() value.
ControllerConfig loadControllerConfig(const std::filesystem::path& file);

// `base` with the keys of a YAML mapping (text) applied on top, e.g. a scenario's
// `controller:` overrides; errors name `context` and the key.
ControllerConfig applyControllerConfig(const std::string& yaml, const ControllerConfig& base,
                                       const std::string& context);

// The bundled default file.
std::filesystem::path defaultControllerConfigPath();

// The same with a parsed node (yaml-cpp).
ControllerConfig applyControllerConfig(const YAML::Node& root, const ControllerConfig& base,
                                       const std::string& context);

}  // namespace hzdhlip::control
