#include "hzdhlip/control/controller_config.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <set>
#include <sstream>

#include "hzdhlip/util/error.hpp"
#include "hzdhlip/util/files.hpp"

namespace hzdhlip::control {
namespace {

std::string num(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

void require(bool ok, const std::string& key, const std::string& what, double got) {
  if (!ok) throw InputError("controller config: key '" + key + "': expected " + what + ", got " + num(got));
}

void require(bool ok, const std::string& key, const std::string& what, const std::string& got) {
  if (!ok) throw InputError("controller config: key '" + key + "': expected " + what + ", got '" + got + "'");
}

double readDouble(const YAML::Node& n, const std::string& where) {
  try {
    const double x = n.as<double>();
    if (!std::isfinite(x)) throw InputError(where + ": expected a finite number");
    return x;
  } catch (const YAML::Exception&) {
    throw InputError(where + ": expected a number");
  }
}

JointGain readGain(const YAML::Node& n, const std::string& where) {
  if (!n.IsSequence() || n.size() != 2) throw InputError(where + ": expected [kp, kd]");
  return {readDouble(n[0], where), readDouble(n[1], where)};
}

}  // namespace

void ControllerConfig::validate() const {
  require(gain == "deadbeat" || gain == "lqr", "gain", "'deadbeat' or 'lqr'", gain);
  require(hlip_velocity == "com" || hlip_velocity == "angular_momentum", "hlip_velocity",
          "'com' or 'angular_momentum'", hlip_velocity);
  require(swing_leg_yaw_turn_rate > 0, "swing_leg_yaw_turn_rate", "a positive number", swing_leg_yaw_turn_rate);
  require(swing_leg_ik == "whole_body" || swing_leg_ik == "measured_base" || swing_leg_ik == "measured_tilt" ||
              swing_leg_ik == "measured_roll",
          "swing_leg_ik", "'whole_body', 'measured_base', 'measured_tilt' or 'measured_roll'", swing_leg_ik);
  require(lqr_R > 0, "lqr.R", "a positive number", lqr_R);
  require(step_filter_time >= 0, "step_filter_time", "a number >= 0", step_filter_time);
  require(step_x_max > 0, "step_x_max", "a positive number", step_x_max);
  require(step_y_min >= -0.1, "step_y_min", "a number >= -0.1", step_y_min);
  require(step_integral_gain >= 0, "step_integral_gain", "a number >= 0", step_integral_gain);
  require(step_integral_error_max >= 0, "step_integral_error_max", "a number >= 0", step_integral_error_max);
  require(step_integral_max >= 0, "step_integral_max", "a number >= 0", step_integral_max);
  require(step_integral_gain_y >= 0, "step_integral_gain_y", "a number >= 0", step_integral_gain_y);
  require(step_integral_error_max_y >= 0, "step_integral_error_max_y", "a number >= 0", step_integral_error_max_y);
  require(step_integral_max_y >= 0, "step_integral_max_y", "a number >= 0", step_integral_max_y);
  require(step_y_max > step_y_min, "step_y_max", "a number > step_y_min", step_y_max);
  require(stance_yaw_feedback >= 0 && stance_yaw_feedback <= 1, "stance_yaw_feedback", "a number in [0, 1]", stance_yaw_feedback);
  require(swing_yaw_feedback >= 0 && swing_yaw_feedback <= 1, "swing_yaw_feedback", "a number in [0, 1]", swing_yaw_feedback);
  require(step_freeze_phase > 0, "step_freeze_phase", "a positive number", step_freeze_phase);
  require(swing_xy_end_phase > 0 && swing_xy_end_phase <= 1, "swing_xy_end_phase", "a number in (0, 1]", swing_xy_end_phase);
  require(min_phase > 0 && min_phase < 1, "min_phase", "a number in (0, 1)", min_phase);
  require(max_phase >= 1, "max_phase", "a number >= 1", max_phase);
  require(swing_z_descent_speed >= 0, "swing_z_descent_speed", "a number >= 0", swing_z_descent_speed);
  require(height_transition_com_phase >= 0 && height_transition_com_phase <= 1.5, "height_transition_com_phase",
          "a number in [0, 1.5]", height_transition_com_phase);
  require(height_transition_swing_phase >= 0 && height_transition_swing_phase <= 1, "height_transition_swing_phase",
          "a number in [0, 1]", height_transition_swing_phase);
  require(height_transition_max >= 0, "height_transition_max", "a number >= 0", height_transition_max);
  require(swing_z_clearance >= 0, "swing_z_clearance", "a number >= 0", swing_z_clearance);
  require(heading_follow >= 0, "heading_follow", "a number >= 0", heading_follow);
  require(heading_follow_deadband >= 0, "heading_follow_deadband", "a number >= 0", heading_follow_deadband);
  require(course_hold >= 0, "course_hold", "a number >= 0", course_hold);
  require(swing_z_hold_gain >= 0, "swing_z_hold_gain", "a number >= 0", swing_z_hold_gain);
  require(swing_z_hold_deadband >= 0, "swing_z_hold_deadband", "a number >= 0", swing_z_hold_deadband);
  require(swing_z_hold_start >= 0 && swing_z_hold_start < 1, "swing_z_hold_start", "a number in [0, 1)",
          swing_z_hold_start);
  require(swing_z_hold_max >= 0, "swing_z_hold_max", "a number >= 0", swing_z_hold_max);
  require(step_time_adaptation >= 0 && step_time_adaptation <= 1, "step_time_adaptation", "a number in [0, 1]",
          step_time_adaptation);
  require(touchdown_height >= 0, "touchdown_height", "a number >= 0", touchdown_height);
  require(ik_iterations >= 1 && ik_iterations <= 50, "ik_iterations", "an integer in 1..50", ik_iterations);
  require(ik_damping >= 0, "ik_damping", "a number >= 0", ik_damping);
  require(safe_damping >= 0, "safe_damping", "a number >= 0", safe_damping);
  require(yaw_rate_max > 0, "yaw_rate_max", "a positive number", yaw_rate_max);
  require(vy_max >= 0, "vy_max", "a number >= 0", vy_max);
  require(default_gain.kp >= 0 && default_gain.kd >= 0, "default_gain", "gains >= 0", default_gain.kp);
  for (const auto* gains : {&stance_gains, &swing_gains}) {
    for (const auto& [name, g] : *gains) {
      require(g.kp >= 0 && g.kd >= 0, (gains == &stance_gains ? "stance_gains." : "swing_gains.") + name,
              "gains >= 0", g.kp < 0 ? g.kp : g.kd);
    }
  }
}

ControllerConfig defaultControllerConfig() {
  ControllerConfig c;
  c.stance_gains = {{"hip_yaw", {60, 1.5}}, {"hip_roll", {400, 6}}, {"hip_pitch", {400, 6}}, {"knee_pitch", {400, 6}}};
  c.swing_gains = {{"hip_yaw", {60, 1.5}}, {"hip_roll", {150, 3}}, {"hip_pitch", {150, 3}}, {"knee_pitch", {150, 3}}};
  c.default_gain = {40, 1.0};
  c.step_y_min = 0.03;
  c.step_y_max = 0.45;
  c.arm_yaw_gain = 3.0;
  c.step_time_adaptation = 0.3;
  c.swing_z_end_offset = -0.004;
  c.step_integral_gain = 0.1;
  c.step_integral_gain_y = 0.1;
  c.swing_leg_ik = "measured_base";
  c.gain_scale(1, 0) = 1.15;  // frontal deadbeat gain scaled (docs/controller.md, "Push recovery")
  c.gain_scale(1, 1) = 0.75;
  c.swing_leg_yaw_follow = 1.0;
  c.swing_leg_yaw_deadband = 0.2;
  c.swing_leg_yaw_turn_rate = 0.02;
  return c;
}

ControllerConfig loadControllerConfig(const std::filesystem::path& file) {
  const std::string f = file.string();
  YAML::Node root;
  try {
    root = YAML::LoadFile(f);
  } catch (const YAML::BadFile&) {
    throw InputError(f + ": cannot open controller config");
  } catch (const YAML::Exception& e) {
    throw InputError(f + ": " + e.what());
  }
  return applyControllerConfig(root, defaultControllerConfig(), f);
}

ControllerConfig applyControllerConfig(const std::string& yaml, const ControllerConfig& base,
                                       const std::string& context) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml);
  } catch (const YAML::Exception& e) {
    throw InputError(context + ": " + e.what());
  }
  return applyControllerConfig(root, base, context);
}

ControllerConfig applyControllerConfig(const YAML::Node& root, const ControllerConfig& base,
                                       const std::string& f) {
  ControllerConfig c = base;
  if (root.IsNull()) return c;
  if (!root.IsMap()) throw InputError(f + ": expected a mapping at the top level");
  auto key = [&](const std::string& k) { return f + ": key '" + k + "'"; };
  auto dbl = [&](const YAML::Node& n, const std::string& k) { return readDouble(n, key(k)); };
  try {
    for (const auto& kv : root) {
      const std::string k = kv.first.as<std::string>();
      const YAML::Node& v = kv.second;
      if (k == "gain") {
        c.gain = v.as<std::string>();
      } else if (k == "gain_scale_x" || k == "gain_scale_y") {
        if (!v.IsSequence() || v.size() != 2) throw InputError(key(k) + ": expected [s_p, s_v]");
        const int row = k == "gain_scale_x" ? 0 : 1;
        c.gain_scale(row, 0) = dbl(v[0], k);
        c.gain_scale(row, 1) = dbl(v[1], k);
      } else if (k == "hlip_velocity") {
        c.hlip_velocity = v.as<std::string>();
      } else if (k == "swing_leg_ik") {
        c.swing_leg_ik = v.as<std::string>();
      } else if (k == "swing_leg_yaw_turn_rate") {
        c.swing_leg_yaw_turn_rate = dbl(v, k);
      } else if (k == "swing_leg_yaw_deadband") {
        c.swing_leg_yaw_deadband = dbl(v, k);
      } else if (k == "swing_leg_yaw_follow") {
        c.swing_leg_yaw_follow = dbl(v, k);
      } else if (k == "swing_leg_measured_axes") {
        if (!v.IsSequence() || v.size() != 3) throw InputError(key(k) + ": expected [w_x, w_y, w_z]");
        for (int i = 0; i < 3; ++i) c.swing_leg_measured_axes[i] = dbl(v[i], k);
      } else if (k == "lqr") {
        for (const auto& e : v) {
          const std::string sk = e.first.as<std::string>();
          if (sk == "Q") {
            if (!v["Q"].IsSequence() || v["Q"].size() != 2) throw InputError(key("lqr.Q") + ": expected [q_p, q_v] (diagonal)");
            c.lqr_Q.setZero();
            c.lqr_Q(0, 0) = dbl(v["Q"][0], "lqr.Q");
            c.lqr_Q(1, 1) = dbl(v["Q"][1], "lqr.Q");
          } else if (sk == "R") {
            c.lqr_R = dbl(e.second, "lqr.R");
          } else {
            throw InputError(f + ": unknown key 'lqr." + sk + "'");
          }
        }
      } else if (k == "step_width") c.step_width = dbl(v, k);
      else if (k == "step_filter_time") c.step_filter_time = dbl(v, k);
      else if (k == "step_x_max") c.step_x_max = dbl(v, k);
      else if (k == "step_y_min") c.step_y_min = dbl(v, k);
      else if (k == "step_y_max") c.step_y_max = dbl(v, k);
      else if (k == "step_integral_gain") c.step_integral_gain = dbl(v, k);
      else if (k == "step_integral_error_max") c.step_integral_error_max = dbl(v, k);
      else if (k == "step_integral_max") c.step_integral_max = dbl(v, k);
      else if (k == "step_integral_gain_y") c.step_integral_gain_y = dbl(v, k);
      else if (k == "step_integral_error_max_y") c.step_integral_error_max_y = dbl(v, k);
      else if (k == "step_integral_max_y") c.step_integral_max_y = dbl(v, k);
      else if (k == "com_height_for_hlip") c.com_height_for_hlip = dbl(v, k);
      else if (k == "stance_yaw_feedback") c.stance_yaw_feedback = dbl(v, k);
      else if (k == "swing_yaw_feedback") c.swing_yaw_feedback = dbl(v, k);
      else if (k == "step_freeze_phase") c.step_freeze_phase = dbl(v, k);
      else if (k == "swing_xy_end_phase") c.swing_xy_end_phase = dbl(v, k);
      else if (k == "arm_yaw_gain") c.arm_yaw_gain = dbl(v, k);
      else if (k == "arm_yaw_joint") c.arm_yaw_joint = v.as<std::string>();
      else if (k == "min_phase") c.min_phase = dbl(v, k);
      else if (k == "max_phase") c.max_phase = dbl(v, k);
      else if (k == "touchdown_height") c.touchdown_height = dbl(v, k);
      else if (k == "swing_z_offset") c.swing_z_offset = dbl(v, k);
      else if (k == "swing_z_end_offset") c.swing_z_end_offset = dbl(v, k);
      else if (k == "swing_z_clearance") c.swing_z_clearance = dbl(v, k);
      else if (k == "swing_z_descent_speed") c.swing_z_descent_speed = dbl(v, k);
      else if (k == "height_transition_com_phase") c.height_transition_com_phase = dbl(v, k);
      else if (k == "height_transition_swing_phase") c.height_transition_swing_phase = dbl(v, k);
      else if (k == "height_transition_max") c.height_transition_max = dbl(v, k);
      else if (k == "heading_follow") c.heading_follow = dbl(v, k);
      else if (k == "heading_follow_deadband") c.heading_follow_deadband = dbl(v, k);
      else if (k == "course_hold") c.course_hold = dbl(v, k);
      else if (k == "swing_z_hold_gain") c.swing_z_hold_gain = dbl(v, k);
      else if (k == "swing_z_hold_deadband") c.swing_z_hold_deadband = dbl(v, k);
      else if (k == "swing_z_hold_start") c.swing_z_hold_start = dbl(v, k);
      else if (k == "swing_z_hold_max") c.swing_z_hold_max = dbl(v, k);
      else if (k == "step_time_adaptation") c.step_time_adaptation = dbl(v, k);
      else if (k == "torso_pitch_offset") c.torso_pitch_offset = dbl(v, k);
      else if (k == "ik_iterations") {
        const double x = dbl(v, k);
        if (x != std::floor(x)) throw InputError(key(k) + ": expected an integer, got " + num(x));
        c.ik_iterations = static_cast<int>(x);
      } else if (k == "ik_damping") c.ik_damping = dbl(v, k);
      else if (k == "gravity_compensation") c.gravity_compensation = v.as<bool>();
      else if (k == "torque_limit") c.torque_limit = dbl(v, k);
      else if (k == "safe_damping") c.safe_damping = dbl(v, k);
      else if (k == "yaw_rate_max") c.yaw_rate_max = dbl(v, k);
      else if (k == "vy_max") c.vy_max = dbl(v, k);
      else if (k == "default_gain") c.default_gain = readGain(v, key(k));
      else if (k == "stance_gains" || k == "swing_gains") {
        auto& m = k == "stance_gains" ? c.stance_gains : c.swing_gains;
        if (!v.IsMap()) throw InputError(key(k) + ": expected a mapping joint-suffix: [kp, kd]");
        for (const auto& e : v) {
          const std::string j = e.first.as<std::string>();
          m[j] = readGain(e.second, key(k + "." + j));
        }
      } else {
        throw InputError(f + ": unknown key '" + k + "'");
      }
    }
  } catch (const YAML::Exception& e) {
    throw InputError(f + ": " + e.what());
  }
  try {
    c.validate();
  } catch (const InputError& e) {
    throw InputError(f + ": " + e.what());
  }
  return c;
}

std::filesystem::path defaultControllerConfigPath() { return dataDir() / "control" / "adam.yaml"; }

}  // namespace hzdhlip::control
