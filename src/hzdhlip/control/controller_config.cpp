// The controller settings file: its schema (one entry per key, with its range, unit and
// meaning; docs/controller.md's table is checked against it), the reader that applies a
// file or a scenario's `controller:` block over a base configuration, and the checks.
#include "hzdhlip/control/controller_config.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>

#include "hzdhlip/util/error.hpp"
#include "hzdhlip/util/schema.hpp"
#include "hzdhlip/util/files.hpp"

namespace hzdhlip::control {
namespace {

using yaml::Range;
using yaml::Where;
using C = ControllerConfig;

Range nonNegative() { return Range::atLeast(0); }
Range positive() { return Range::above(0); }
Range unit() { return Range::between(0, 1); }

JointGain readGain(const YAML::Node& n, const Where& at) {
  const auto g = yaml::numbers(n, at, 2, nonNegative());
  return {g[0], g[1]};
}
std::string showGain(const JointGain& g) { return "[" + yaml::formatNumber(g.kp) + ", " + yaml::formatNumber(g.kd) + "]"; }

// `stance_gains` / `swing_gains`: {joint suffix: [kp, kd]}, over the defaults.
void gainMap(Schema<C>& c, const std::string& key, std::map<std::string, JointGain> C::*f, const std::string& doc) {
  c.custom(key, "mapping", "suffix: [kp >= 0, kd >= 0]", "N m/rad, N m s/rad", doc,
           [f](C& x, const YAML::Node& n, const Where& at) {
             if (!n.IsMap()) at.fail("expected a mapping joint-suffix: [kp, kd], got " + yaml::shown(n));
             for (const auto& e : n) (x.*f)[e.first.Scalar()] = readGain(e.second, at / e.first.Scalar());
           },
           [f](const C& x) {
             std::string s;
             for (const auto& [j, g] : x.*f) s += (s.empty() ? "" : ", ") + j + ": " + showGain(g);
             return "{" + s + "}";
           },
           [f](const C& x, const Where& at) {
             for (const auto& [j, g] : x.*f) {
               if (!(g.kp >= 0 && g.kd >= 0)) (at / j).fail("expected gains >= 0, got " + showGain(g));
             }
           });
}

// A row of gain_scale: [s_p, s_v].
void gainScale(Schema<C>& c, const std::string& key, int row, const std::string& doc) {
  c.custom(key, "[2 numbers]", "any", "", doc,
           [row](C& x, const YAML::Node& n, const Where& at) {
             const auto v = yaml::numbers(n, at, 2);
             x.gain_scale(row, 0) = v[0];
             x.gain_scale(row, 1) = v[1];
           },
           [row](const C& x) {
             return "[" + yaml::formatNumber(x.gain_scale(row, 0)) + ", " + yaml::formatNumber(x.gain_scale(row, 1)) + "]";
           });
}

// stepping: the H-LIP step law and its filter and bounds (stage_stepping.cpp).
void steppingKeys(Schema<C>& c) {
  gainScale(c, "stepping.gain_scale_x", 0, "sagittal deadbeat gain's entries scaled: K ∘ [s_p, s_v]");
  gainScale(c, "stepping.gain_scale_y", 1, "frontal deadbeat gain's entries scaled (chosen on the lateral push sweep)");
  c.number("stepping.width", &C::step_width, Range::any(), "m", "P2 orbit's step width W; < 0: the blended gait's");
  c.number("stepping.filter_time", &C::step_filter_time, nonNegative(), "s",
           "time constant of the step-length low-pass (restarted each step); 0: off");
  c.number("stepping.x_max", &C::step_x_max, positive(), "m", "bound on the sagittal step ℓ_x, either way (beyond the sagittal reach's, which moves with the hip; chosen on push_at_speed_choose.yaml)");
  c.number("stepping.reach", &C::step_reach, Range::between(0, 1.5), "", "ℓ_x within the sagittal reach of the swing hip at touchdown: sqrt((reach · L)² − h²), L the leg's length, h the hip's height (chosen on the sagittal push sweep); the COM is lowered where the swing foot in a step down, or the stance hip (sagittally), is beyond reach · L; 0: off");
  c.number("stepping.y_min", &C::step_y_min, Range::atLeast(-0.1), "m",
           "the swing foot lands at least this far to its own side (negative: a crossing step)");
  c.number("stepping.y_max", &C::step_y_max, Range::any(), "m", "... and at most this far (> y_min)");
  c.number("stepping.time_adaptation", &C::step_time_adaptation, unit(), "",
           "the H-LIP's T_S follows the measured touchdown phase by this fraction per step; 0: off");
  c.number("stepping.timing.min", &C::step_timing_min, Range::between(0.1, 1.0), "",
           "a step may end this early, as a fraction of the expected step time, when its step saturates");
  c.number("stepping.timing.max", &C::step_timing_max, Range::between(1.0, 3.0), "",
           "... or this late (min = max = 1: the step time is not chosen)");
  c.number("stepping.timing.min_remaining", &C::step_timing_min_remaining, nonNegative(), "s",
           "a chosen step end is at least this far ahead");
  c.number("stepping.capture", &C::step_capture, nonNegative(), "m/s",
           "after a step held at a lateral bound: a one-step plan (ℓ_y and the next step's end) that reaches the next orbit within this replaces the deadbeat's; 0: off");
  c.number("stepping.integral.gain_x", &C::step_integral_gain, nonNegative(), "m/(m/s)",
           "sagittal integral action per step on the pre-impact v_x error; 0: off");
  c.number("stepping.integral.error_max_x", &C::step_integral_error_max, nonNegative(), "m/s", "its error clip");
  c.number("stepping.integral.max_x", &C::step_integral_max, nonNegative(), "m", "its offset clip");
  c.number("stepping.integral.gain_y", &C::step_integral_gain_y, nonNegative(), "m/m",
           "frontal integral action per step on the outward pre-impact COM offset; 0: off");
  c.number("stepping.integral.error_max_y", &C::step_integral_error_max_y, nonNegative(), "m", "its error clip");
  c.number("stepping.integral.max_y", &C::step_integral_max_y, nonNegative(), "m", "its offset clip");
}

// touchdown: the stance switch (stage_touchdown.cpp).
void touchdownKeys(Schema<C>& c) {
  c.number("touchdown.min_phase", &C::min_phase, Range{0, 1, true, true, ""}, "", "a touchdown is accepted from this τ on");
  c.number("touchdown.max_phase", &C::max_phase, Range::atLeast(1), "",
           "without foot switches: time fallback, the stance switches at this τ");
  c.number("touchdown.height", &C::touchdown_height, nonNegative(), "m",
           "without contact flags: touchdown when the swing foot is this low above the stance foot and descending");
  c.number("touchdown.height_transition.com_phase", &C::height_transition_com_phase, Range::between(0, 1.5), "",
           "uneven ground: the COM height reference's jump at a touchdown is faded out by this τ; 0: off");
  c.number("touchdown.height_transition.swing_phase", &C::height_transition_swing_phase, unit(), "",
           "... and the swing height reference's by this τ; 0: off");
  c.number("touchdown.height_transition.max", &C::height_transition_max, nonNegative(), "m", "jumps clipped to this");
  c.number("touchdown.uneven.threshold", &C::uneven_threshold, nonNegative(), "m",
           "a stance foot this much above or below the last one marks the ground uneven (swing.clearance, "
           "heading.follow and heading.path_hold act only on uneven ground)");
  c.integer("touchdown.uneven.steps", &C::uneven_steps, Range::between(0, 1000, "steps"), "",
            "... for this many steps; 0: always uneven (clearance, heading follow and path hold everywhere)");
}

// swing: the swing foot's reference and the swing leg's joints (stage_swing_foot.cpp,
// stage_joint_targets.cpp).
void swingKeys(Schema<C>& c) {
  c.number("swing.z_offset", &C::swing_z_offset, Range::any(), "m", "added to the gait's swing_z");
  c.number("swing.z_end_offset", &C::swing_z_end_offset, Range::any(), "m",
           "added to swing_z in proportion to τ (this value at τ = 1)");
  c.number("swing.clearance", &C::swing_z_clearance, nonNegative(), "m",
           "on uneven ground (touchdown.uneven): extra swing height 16 τ² (1 − τ)² · this");
  c.number("swing.descent_speed", &C::swing_z_descent_speed, positive(), "m/s",
           "after τ = 1 without a touchdown the swing foot keeps descending at this speed until it lands (a step down)");
  c.text("swing.leg_ik", &C::swing_leg_ik, {"whole_body", "measured_base"},
         "the swing leg's joint targets: from the whole-body IK, or re-solved from the measured base");
  c.custom("swing.measured_axes", "[3 numbers]", "any", "",
           "measured_base: per heading axis, 1 the planned target, 0 where the whole-body targets put the foot",
           [](C& x, const YAML::Node& n, const Where& at) {
             const auto v = yaml::numbers(n, at, 3);
             x.swing_leg_measured_axes = {v[0], v[1], v[2]};
           },
           [](const C& x) {
             const auto& a = x.swing_leg_measured_axes;
             return "[" + yaml::formatNumber(a[0]) + ", " + yaml::formatNumber(a[1]) + ", " + yaml::formatNumber(a[2]) + "]";
           });
  c.number("swing.yaw_follow", &C::swing_leg_yaw_follow, Range::any(), "",
           "measured_base: the target turned about the stance foot by this fraction of the torso yaw error");
  c.number("swing.yaw_deadband", &C::swing_leg_yaw_deadband, Range::any(), "rad", "... beyond this");
  c.number("swing.yaw_turn_rate", &C::swing_leg_yaw_turn_rate, positive(), "rad/s",
           "... a deadband that shrinks as deadband / (1 + abs(ψ̇_cmd) / this)");
}

// heading: the heading frame and the command's bounds (stage_heading.cpp).
void headingKeys(Schema<C>& c) {
  c.number("heading.yaw_rate_max", &C::yaw_rate_max, positive(), "rad/s", "bound on the commanded yaw rate, either way");
  c.number("heading.vy_max", &C::vy_max, nonNegative(), "m/s", "bound on the commanded v_y, either way");
  c.number("heading.follow.rate", &C::heading_follow, nonNegative(), "1/s",
           "on uneven ground (touchdown.uneven): the heading frame follows the torso yaw at this rate; 0: off");
  c.number("heading.follow.deadband", &C::heading_follow_deadband, nonNegative(), "rad", "... beyond this yaw error");
  c.number("heading.course_hold", &C::course_hold, nonNegative(), "1/s",
           "a heading off the commanded course (the integral of the yaw rate command) turns back at this rate; 0: off");
  c.number("heading.path_hold", &C::path_hold, nonNegative(), "1/s",
           "on uneven ground (touchdown.uneven): a walking line off the commanded path (the integral of the "
           "commanded velocity) is walked back to at this rate times the offset, across the course; 0: off");
}

// yaw: the torso's yaw through the arms (stage_task_targets.cpp).
void yawKeys(Schema<C>& c) {
  c.number("yaw.arm_gain", &C::arm_yaw_gain, Range::any(), "rad/rad",
           "differential arm swing against the torso's yaw error (its reaction yaws the torso back)");
  c.text("yaw.arm_joint", &C::arm_yaw_joint, {}, "the arm joint (name suffix) of yaw.arm_gain");
}

// joints: the IK and the joint PD (stage_joint_targets.cpp, stage_torques.cpp).
void jointKeys(Schema<C>& c) {
  c.integer("joints.ik_iterations", &C::ik_iterations, Range::between(1, 50, "Newton iterations per tick"), "",
            "IK iterations per tick, from the measured q");
  c.number("joints.ik_damping", &C::ik_damping, nonNegative(), "", "μ of the IK's damped least squares");
  gainMap(c, "joints.stance_gains", &C::stance_gains, "joint PD gains of the stance leg, by joint-name suffix");
  gainMap(c, "joints.swing_gains", &C::swing_gains, "joint PD gains of the swing leg, by joint-name suffix");
  c.custom("joints.default_gain", "[kp, kd]", ">= 0", "N m/rad, N m s/rad", "joints not listed (arms)",
           [](C& x, const YAML::Node& n, const Where& at) { x.default_gain = readGain(n, at); },
           [](const C& x) { return showGain(x.default_gain); },
           [](const C& x, const Where& at) {
             if (!(x.default_gain.kp >= 0 && x.default_gain.kd >= 0)) at.fail("expected gains >= 0, got " + showGain(x.default_gain));
           });
  c.flag("joints.gravity_compensation", &C::gravity_compensation, "add G(q) with the stance foot carrying the weight");
  c.number("joints.torque_limit", &C::torque_limit, Range::any(), "N m", "torque bound; < 0: the model's");
  c.number("joints.safe_damping", &C::safe_damping, nonNegative(), "N m s/rad", "safe stop: τ = −safe_damping q̇");
}

// The flat keys of before: refused, naming the key that replaces them.
void oldKeys(Schema<C>& c) {
  const char* const renames[][2] = {
      {"gain_scale_x", "stepping.gain_scale_x"}, {"gain_scale_y", "stepping.gain_scale_y"},
      {"step_width", "stepping.width"}, {"step_filter_time", "stepping.filter_time"}, {"step_x_max", "stepping.x_max"},
      {"step_y_min", "stepping.y_min"}, {"step_y_max", "stepping.y_max"},
      {"step_time_adaptation", "stepping.time_adaptation"}, {"step_integral_gain", "stepping.integral.gain_x"},
      {"step_integral_error_max", "stepping.integral.error_max_x"}, {"step_integral_max", "stepping.integral.max_x"},
      {"step_integral_gain_y", "stepping.integral.gain_y"}, {"step_integral_error_max_y", "stepping.integral.error_max_y"},
      {"step_integral_max_y", "stepping.integral.max_y"}, {"min_phase", "touchdown.min_phase"},
      {"max_phase", "touchdown.max_phase"}, {"touchdown_height", "touchdown.height"},
      {"height_transition_com_phase", "touchdown.height_transition.com_phase"},
      {"height_transition_swing_phase", "touchdown.height_transition.swing_phase"},
      {"height_transition_max", "touchdown.height_transition.max"}, {"swing_z_offset", "swing.z_offset"},
      {"swing_z_end_offset", "swing.z_end_offset"}, {"swing_z_clearance", "swing.clearance"},
      {"swing_z_descent_speed", "swing.descent_speed"},
      {"swing_leg_ik", "swing.leg_ik"},
      {"swing_leg_measured_axes", "swing.measured_axes"}, {"swing_leg_yaw_follow", "swing.yaw_follow"},
      {"swing_leg_yaw_deadband", "swing.yaw_deadband"}, {"swing_leg_yaw_turn_rate", "swing.yaw_turn_rate"},
      {"yaw_rate_max", "heading.yaw_rate_max"}, {"vy_max", "heading.vy_max"}, {"heading_follow", "heading.follow.rate"},
      {"heading_follow_deadband", "heading.follow.deadband"}, {"course_hold", "heading.course_hold"},
      {"arm_yaw_gain", "yaw.arm_gain"}, {"arm_yaw_joint", "yaw.arm_joint"}, {"ik_iterations", "joints.ik_iterations"},
      {"ik_damping", "joints.ik_damping"}, {"stance_gains", "joints.stance_gains"}, {"swing_gains", "joints.swing_gains"},
      {"default_gain", "joints.default_gain"}, {"gravity_compensation", "joints.gravity_compensation"},
      {"torque_limit", "joints.torque_limit"}, {"safe_damping", "joints.safe_damping"}};
  for (const auto& r : renames) c.renamed(r[0], r[1]);
  // Options that no bundled file used and that did not help where measured (docs/results.md).
  for (const char* k : {"gain", "lqr", "hlip_velocity", "com_height_for_hlip", "step_freeze_phase", "torso_pitch_offset",
                        "stance_yaw_feedback", "swing_yaw_feedback", "swing_xy_end_phase", "swing.hold", "stepping.prediction",
                        "swing_z_hold_gain", "swing_z_hold_deadband", "swing_z_hold_start", "swing_z_hold_max"}) {
    c.removed(k);
  }
}

}  // namespace

const Schema<ControllerConfig>& controllerSchema() {
  static const Schema<C> s = [] {
    Schema<C> c("controller");
    steppingKeys(c);
    touchdownKeys(c);
    swingKeys(c);
    headingKeys(c);
    yawKeys(c);
    jointKeys(c);
    oldKeys(c);
    return c;
  }();
  return s;
}

void ControllerConfig::validate() const {
  const Where at{"controller config", ""};
  controllerSchema().check(*this, at);
  if (!(step_y_max > step_y_min)) (at / "stepping.y_max").fail("expected a number > stepping.y_min, got " + yaml::formatNumber(step_y_max));
}

ControllerConfig defaultControllerConfig() { return ControllerConfig{}; }

ControllerConfig loadControllerConfig(const std::filesystem::path& file) {
  const YAML::Node root = yaml::loadFile(file);
  return applyControllerConfig(root, defaultControllerConfig(), file.string());
}

ControllerConfig applyControllerConfig(const std::string& yaml, const ControllerConfig& base,
                                       const std::string& context) {
  return applyControllerConfig(yaml::parse(yaml, context), base, context);
}

ControllerConfig applyControllerConfig(const YAML::Node& root, const ControllerConfig& base,
                                       const std::string& f) {
  ControllerConfig c = base;
  if (!root.IsDefined() || root.IsNull()) return c;
  if (!root.IsMap()) throw InputError(f + ": expected a mapping at the top level, got " + yaml::shown(root));
  controllerSchema().read(root, c, Where{f, ""});
  try {
    c.validate();
  } catch (const InputError& e) {
    throw InputError(f + ": " + e.what());
  }
  return c;
}

std::filesystem::path defaultControllerConfigPath() { return dataDir() / "control" / "adam.yaml"; }

}  // namespace hzdhlip::control
