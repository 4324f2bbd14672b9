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

void steppingKeys(Schema<C>& c) {
  c.text("gain", &C::gain, {"deadbeat", "lqr"}, "H-LIP step gain K (eq:hlip_step_controller)");
  c.custom("lqr", "mapping", "{Q: [q_p, q_v], R > 0}", "", "LQR weights (gain: lqr); Q diagonal",
           [](C& x, const YAML::Node& n, const Where& at) {
             if (!n.IsMap()) at.fail("expected {Q: [q_p, q_v], R: r}, got " + yaml::shown(n));
             for (const auto& e : n) {
               const std::string k = e.first.Scalar();
               if (k == "Q") {
                 const auto q = yaml::numbers(e.second, at / "Q", 2);
                 x.lqr_Q.setZero();
                 x.lqr_Q(0, 0) = q[0];
                 x.lqr_Q(1, 1) = q[1];
               } else if (k == "R") {
                 x.lqr_R = yaml::number(e.second, at / "R");
               } else {
                 throw InputError(at.file + ": unknown key '" + at.key + "." + k + "' (lqr keys: Q, R)");
               }
             }
           },
           {}, [](const C& x, const Where& at) { yaml::checkNumber(x.lqr_R, at / "R", Range::above(0)); });
  gainScale(c, "gain_scale_x", 0, "sagittal gain entries scaled: K ∘ [s_p, s_v]");
  gainScale(c, "gain_scale_y", 1, "frontal gain entries scaled: K ∘ [s_p, s_v]");
  c.number("step_width", &C::step_width, Range::any(), "m", "P2 orbit's step width W; < 0: the gait's");
  c.number("step_filter_time", &C::step_filter_time, nonNegative(), "s", "time constant of the step-length low-pass; 0: off");
  c.number("step_x_max", &C::step_x_max, positive(), "m", "|ℓ_x| bound");
  c.number("step_y_min", &C::step_y_min, Range::atLeast(-0.1), "m", "the swing foot lands at least this far to its own side");
  c.number("step_y_max", &C::step_y_max, Range::any(), "m", "... and at most this far (> step_y_min)");
  c.number("step_freeze_phase", &C::step_freeze_phase, positive(), "", "the step length is held from this τ on (1: never)");
  c.number("com_height_for_hlip", &C::com_height_for_hlip, Range::any(), "m", "z0 of the H-LIP; < 0: the gait's");
  c.text("hlip_velocity", &C::hlip_velocity, {"com", "angular_momentum"},
         "the velocity in z_R: the COM's, or L / (m H) about the stance foot");
  c.number("step_integral_gain", &C::step_integral_gain, nonNegative(), "m/(m/s)",
           "sagittal integral action per step on the pre-impact v_x error; 0: off");
  c.number("step_integral_error_max", &C::step_integral_error_max, nonNegative(), "m/s", "its error clip");
  c.number("step_integral_max", &C::step_integral_max, nonNegative(), "m", "its offset clip");
  c.number("step_integral_gain_y", &C::step_integral_gain_y, nonNegative(), "m/m",
           "frontal integral action per step on the outward pre-impact COM offset; 0: off");
  c.number("step_integral_error_max_y", &C::step_integral_error_max_y, nonNegative(), "m", "its error clip");
  c.number("step_integral_max_y", &C::step_integral_max_y, nonNegative(), "m", "its offset clip");
}

void timingKeys(Schema<C>& c) {
  c.number("min_phase", &C::min_phase, Range{0, 1, true, true, ""}, "", "touchdown accepted from this τ on");
  c.number("max_phase", &C::max_phase, Range::atLeast(1), "", "time fallback: stance switch at this τ");
  c.number("step_time_adaptation", &C::step_time_adaptation, unit(), "",
           "the H-LIP's T_S follows the measured touchdown phase by this fraction per step; 0: off");
  c.number("touchdown_height", &C::touchdown_height, nonNegative(), "m",
           "without contact flags: touchdown when the swing foot is this low and descending");
}

void swingKeys(Schema<C>& c) {
  c.number("swing_xy_end_phase", &C::swing_xy_end_phase, Range{0, 1, true, false, ""}, "",
           "swing x/y reach the step at this τ");
  c.number("swing_z_offset", &C::swing_z_offset, Range::any(), "m", "added to the gait's swing_z");
  c.number("swing_z_end_offset", &C::swing_z_end_offset, Range::any(), "m", "added to swing_z in proportion to τ");
  c.number("swing_z_clearance", &C::swing_z_clearance, nonNegative(), "m", "extra swing height 16 τ² (1 − τ)² · this");
  c.number("swing_z_descent_speed", &C::swing_z_descent_speed, nonNegative(), "m/s",
           "after τ = 1 without touchdown the swing foot keeps descending at this speed");
  c.number("swing_z_hold_gain", &C::swing_z_hold_gain, nonNegative(), "m/m",
           "touchdown hold: raise a foot still far from its step by this times the distance; 0: off");
  c.number("swing_z_hold_deadband", &C::swing_z_hold_deadband, nonNegative(), "m", "its deadband");
  c.number("swing_z_hold_start", &C::swing_z_hold_start, Range{0, 1, false, true, ""}, "", "τ from which it ramps in");
  c.number("swing_z_hold_max", &C::swing_z_hold_max, nonNegative(), "m", "its largest lift");
  c.number("torso_pitch_offset", &C::torso_pitch_offset, Range::any(), "rad", "added to the gait's torso_pitch");
  c.number("height_transition_com_phase", &C::height_transition_com_phase, Range::between(0, 1.5), "",
           "a change of stance level: the COM height jump is faded out by this τ; 0: off");
  c.number("height_transition_swing_phase", &C::height_transition_swing_phase, unit(), "",
           "... and the swing height's by this τ; 0: off");
  c.number("height_transition_max", &C::height_transition_max, nonNegative(), "m", "jumps clipped to this");
}

void yawKeys(Schema<C>& c) {
  c.number("stance_yaw_feedback", &C::stance_yaw_feedback, unit(), "",
           "0: the stance hip yaw holds its touchdown angle; 1: it servos the torso yaw");
  c.number("swing_yaw_feedback", &C::swing_yaw_feedback, unit(), "", "0: swing hip yaw relative to the torso; 1: world");
  c.number("arm_yaw_gain", &C::arm_yaw_gain, Range::any(), "rad/rad", "differential arm swing against the torso yaw error");
  c.text("arm_yaw_joint", &C::arm_yaw_joint, {}, "the arm joint (suffix) of arm_yaw_gain");
  c.number("heading_follow", &C::heading_follow, nonNegative(), "1/s", "the heading frame follows the torso yaw at this rate; 0: off");
  c.number("heading_follow_deadband", &C::heading_follow_deadband, nonNegative(), "rad", "only the yaw error beyond this");
  c.number("course_hold", &C::course_hold, nonNegative(), "1/s", "a heading off the commanded course turns back at this rate; 0: off");
  c.number("yaw_rate_max", &C::yaw_rate_max, positive(), "rad/s", "|commanded yaw rate| bound");
  c.number("vy_max", &C::vy_max, nonNegative(), "m/s", "|commanded v_y| bound");
}

void jointKeys(Schema<C>& c) {
  c.integer("ik_iterations", &C::ik_iterations, Range::between(1, 50, "Newton iterations per tick"), "",
            "IK iterations per tick (from the measured q)");
  c.number("ik_damping", &C::ik_damping, nonNegative(), "", "μ of the IK's damped least squares");
  c.text("swing_leg_ik", &C::swing_leg_ik, {"whole_body", "measured_base", "measured_tilt", "measured_roll"},
         "swing leg joints from the whole-body IK, or re-solved from the measured base");
  c.custom("swing_leg_measured_axes", "[3 numbers]", "any", "", "per heading axis: 1 the planned target, 0 the whole-body one",
           [](C& x, const YAML::Node& n, const Where& at) {
             const auto v = yaml::numbers(n, at, 3);
             x.swing_leg_measured_axes = {v[0], v[1], v[2]};
           },
           [](const C& x) {
             const auto& a = x.swing_leg_measured_axes;
             return "[" + yaml::formatNumber(a[0]) + ", " + yaml::formatNumber(a[1]) + ", " + yaml::formatNumber(a[2]) + "]";
           });
  c.number("swing_leg_yaw_follow", &C::swing_leg_yaw_follow, Range::any(), "",
           "the swing target turned about the stance foot by this fraction of the torso yaw error");
  c.number("swing_leg_yaw_deadband", &C::swing_leg_yaw_deadband, Range::any(), "rad", "only the yaw error beyond this");
  c.number("swing_leg_yaw_turn_rate", &C::swing_leg_yaw_turn_rate, positive(), "rad/s",
           "the deadband shrinks as deadband / (1 + |ψ̇_cmd| / this)");
  gainMap(c, "stance_gains", &C::stance_gains, "joint PD gains of the stance leg, by joint suffix");
  gainMap(c, "swing_gains", &C::swing_gains, "joint PD gains of the swing leg, by joint suffix");
  c.custom("default_gain", "[kp, kd]", ">= 0", "N m/rad, N m s/rad", "joints not listed",
           [](C& x, const YAML::Node& n, const Where& at) { x.default_gain = readGain(n, at); },
           [](const C& x) { return showGain(x.default_gain); },
           [](const C& x, const Where& at) {
             if (!(x.default_gain.kp >= 0 && x.default_gain.kd >= 0)) at.fail("expected gains >= 0, got " + showGain(x.default_gain));
           });
  c.flag("gravity_compensation", &C::gravity_compensation, "add G(q) with the stance foot carrying the weight");
  c.number("torque_limit", &C::torque_limit, Range::any(), "N m", "torque bound; < 0: the model's");
  c.number("safe_damping", &C::safe_damping, nonNegative(), "N m s/rad", "safe stop: τ = −safe_damping q̇");
}

}  // namespace

const Schema<ControllerConfig>& controllerSchema() {
  static const Schema<C> s = [] {
    Schema<C> c("controller");
    steppingKeys(c);
    timingKeys(c);
    swingKeys(c);
    yawKeys(c);
    jointKeys(c);
    return c;
  }();
  return s;
}

void ControllerConfig::validate() const {
  const Where at{"controller config", ""};
  controllerSchema().check(*this, at);
  if (!(step_y_max > step_y_min)) (at / "step_y_max").fail("expected a number > step_y_min, got " + yaml::formatNumber(step_y_max));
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
