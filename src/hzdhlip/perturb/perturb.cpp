#include "hzdhlip/perturb/perturb.hpp"

#include <cmath>
#include <set>
#include <tuple>

#include "hzdhlip/util/error.hpp"

namespace hzdhlip {

ModelMismatch parseMismatch(const YAML::Node& node, const std::string& where) {
  ModelMismatch mm;
  if (!node || node.IsNull()) return mm;
  const std::string w = where + ": mismatch";
  auto number = [&](const YAML::Node& n, const std::string& key, double lo, double hi) {
    double v;
    try {
      v = n.as<double>();
    } catch (const YAML::Exception&) {
      throw InputError(w + "." + key + ": expected a number, got '" + n.as<std::string>("?") + "'");
    }
    if (!std::isfinite(v) || v < lo || v > hi) {
      throw InputError(w + "." + key + ": expected a number in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                       "], got " + n.as<std::string>());
    }
    return v;
  };
  if (!node.IsMap()) throw InputError(w + ": expected a mapping");
  const std::set<std::string> keys{"mass_scale",   "link_mass_scale", "foot_friction", "foot_torsional_friction",
                                   "torque_scale", "actuator_delay"};
  for (const auto& kv : node) {
    const auto key = kv.first.as<std::string>();
    if (!keys.count(key)) throw InputError(w + ": unknown key '" + key + "'");
  }
  if (node["mass_scale"]) mm.mass_scale = number(node["mass_scale"], "mass_scale", 0.1, 10);
  if (node["link_mass_scale"]) {
    if (!node["link_mass_scale"].IsMap()) throw InputError(w + ".link_mass_scale: expected {body: scale, ...}");
    for (const auto& kv : node["link_mass_scale"]) {
      const auto body = kv.first.as<std::string>();
      mm.link_mass_scale[body] = number(kv.second, "link_mass_scale." + body, 0.1, 10);
    }
  }
  if (node["foot_friction"]) mm.foot_friction = number(node["foot_friction"], "foot_friction", 0.0, 5.0);
  if (node["foot_torsional_friction"]) {
    mm.foot_torsional_friction = number(node["foot_torsional_friction"], "foot_torsional_friction", 0.0, 0.1);
  }
  if (node["torque_scale"]) mm.torque_scale = number(node["torque_scale"], "torque_scale", 0.05, 2.0);
  if (node["actuator_delay"]) mm.actuator_delay = number(node["actuator_delay"], "actuator_delay", 0.0, 0.5);
  return mm;
}

void applyMismatch(mjModel* m, const RobotConfig& robot, const ModelMismatch& mm) {
  for (const auto& [name, scale] : mm.link_mass_scale) {
    if (mj_name2id(m, mjOBJ_BODY, name.c_str()) < 0) {
      throw InputError("mismatch.link_mass_scale: the model has no body '" + name + "'");
    }
  }
  for (int b = 1; b < m->nbody; ++b) {
    double s = mm.mass_scale;
    const char* name = mj_id2name(m, mjOBJ_BODY, b);
    if (name) {
      auto it = mm.link_mass_scale.find(name);
      if (it != mm.link_mass_scale.end()) s *= it->second;
    }
    // Scaling mass and inertia together keeps the body's density distribution.
    m->body_mass[b] *= s;
    for (int k = 0; k < 3; ++k) m->body_inertia[3 * b + k] *= s;
  }
  // geom_friction holds (sliding, torsional, rolling) per geom; the robot file's foot geoms
  // have contact priority, so their values are the contact's.
  for (const auto& [key, value, index] : {std::tuple{"foot_friction", mm.foot_friction, 0},
                                          std::tuple{"foot_torsional_friction", mm.foot_torsional_friction, 1}}) {
    if (value < 0) continue;
    for (Side side : {Side::Left, Side::Right}) {
      const int g = mj_name2id(m, mjOBJ_GEOM, robot.foot(side).geom.c_str());
      if (g < 0) throw InputError(std::string("mismatch.") + key + ": the model has no geom '" + robot.foot(side).geom + "'");
      m->geom_friction[3 * g + index] = value;
    }
  }
  if (mm.torque_scale != 1.0) {
    for (int a = 0; a < m->nu; ++a) {
      m->actuator_ctrlrange[2 * a] *= mm.torque_scale;
      m->actuator_ctrlrange[2 * a + 1] *= mm.torque_scale;
      m->actuator_forcerange[2 * a] *= mm.torque_scale;
      m->actuator_forcerange[2 * a + 1] *= mm.torque_scale;
    }
  }
}

ActuatorDelay::ActuatorDelay(int nu, double delay, double dt, int capacity)
    : delay_(delay), cap_(std::max(capacity, static_cast<int>(std::ceil(delay / dt)) + 4)),
      times_(cap_, -1e300), buf_(Eigen::MatrixXd::Zero(nu, cap_)) {}

void ActuatorDelay::step(double t, const Eigen::VectorXd& command, Eigen::Ref<Eigen::VectorXd> out) {
  // Append.
  const int tail = (head_ + size_) % cap_;
  times_[tail] = t;
  buf_.col(tail) = command;
  if (size_ < cap_) {
    ++size_;
  } else {
    head_ = (head_ + 1) % cap_;
  }
  // Drop samples older than the newest one due (t - delay), keeping that one.
  while (size_ > 1 && times_[(head_ + 1) % cap_] <= t - delay_ + 1e-12) {
    head_ = (head_ + 1) % cap_;
    --size_;
  }
  if (times_[head_] <= t - delay_ + 1e-12) {
    out = buf_.col(head_);
  } else {
    out.setZero();  // nothing has arrived yet
  }
}

}  // namespace hzdhlip
