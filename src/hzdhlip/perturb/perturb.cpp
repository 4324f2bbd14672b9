// Model mismatch and faults of the simulated robot: the `mismatch:` schema and reader, its
// application to the MuJoCo model, and the actuator delay line.
#include "hzdhlip/perturb/perturb.hpp"

#include <cmath>
#include <tuple>

#include "hzdhlip/util/error.hpp"

namespace hzdhlip {

const Schema<ModelMismatch>& mismatchSchema() {
  using yaml::Range;
  static const Schema<ModelMismatch> s = [] {
    Schema<ModelMismatch> c("mismatch");
    c.number("mass_scale", &ModelMismatch::mass_scale, Range::between(0.1, 10), "", "every link's mass and inertia");
    c.custom("link_mass_scale", "mapping", "body: [0.1, 10]", "", "per body, multiplies mass_scale",
             [](ModelMismatch& m, const YAML::Node& n, const yaml::Where& at) {
               if (!n.IsMap()) at.fail("expected {body: scale, ...}, got " + yaml::shown(n));
               for (const auto& kv : n) {
                 const std::string body = kv.first.Scalar();
                 m.link_mass_scale[body] = yaml::number(kv.second, at / body, Range::between(0.1, 10));
               }
             });
    c.number("foot_friction", &ModelMismatch::foot_friction, Range::between(0, 5), "",
             "sliding friction of the foot contact geoms (absent: the model's)");
    c.number("foot_torsional_friction", &ModelMismatch::foot_torsional_friction, Range::between(0, 0.1), "m",
             "their torsional friction: yaw torque limit / normal force (absent: the model's)");
    c.number("torque_scale", &ModelMismatch::torque_scale, Range::between(0.05, 2), "",
             "actuator torque bounds, fraction of nominal");
    c.number("actuator_delay", &ModelMismatch::actuator_delay,
             Range::between(0, 0.5, "the delay line holds delay / timestep commands"), "s",
             "transport delay of the torque commands");
    return c;
  }();
  return s;
}

ModelMismatch parseMismatch(const YAML::Node& node, const std::string& where) {
  ModelMismatch mm;
  mismatchSchema().read(node, mm, yaml::Where{where, "mismatch"});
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
