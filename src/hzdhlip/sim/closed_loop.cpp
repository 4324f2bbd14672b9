// The closed loop in MuJoCo (closed_loop.hpp): the world, the state the controller sees,
// the controller, the actuator delay, the pushes, the physics and the fall check.
#include "hzdhlip/sim/closed_loop.hpp"

#include <spdlog/fmt/fmt.h>

#include <chrono>
#include <cmath>

#include "hzdhlip/estimation/sim_estimation.hpp"
#include "hzdhlip/model/mujoco_messages.hpp"
#include "hzdhlip/sim/start.hpp"
#include "hzdhlip/util/error.hpp"

namespace hzdhlip::sim {
namespace {

// Physics steps per control tick: the control period must be a whole number of them.
int substepsOf(const mjModel* m, const Scenario& sc) {
  const double ratio = 1.0 / (sc.control_rate * m->opt.timestep);
  const int n_sub = static_cast<int>(std::lround(ratio));
  if (n_sub < 1 || std::abs(ratio - n_sub) > 1e-6) {
    throw InputError(sc.name + ": key 'control_rate': expected a divisor of the physics rate " +
                     std::to_string(1.0 / m->opt.timestep) + " Hz, got " + std::to_string(sc.control_rate));
  }
  return n_sub;
}

int torsoOf(const mjModel* m, const SimSetup& setup) {
  const int torso = mj_name2id(m, mjOBJ_BODY, setup.robot.torso_body.c_str());
  if (torso < 0) {
    throw InputError(setup.robot.file.string() + ": torso body '" + setup.robot.torso_body + "' not in the model");
  }
  return torso;
}

}  // namespace

ClosedLoop::ClosedLoop(const SimSetup& setup, const Scenario& scenario)
    : setup_(setup),
      scenario_(scenario),
      fall_height_(scenario.fall_height.value_or(fallHeight(setup.robot))),
      contact_force_(scenario.foot_contact_force.value_or(footContactForce(setup.robot, setup.model))),
      world_(scenarioModel(setup, scenario)),
      n_sub_(substepsOf(world_.get(), scenario)),
      torso_(torsoOf(world_.get(), setup)),
      pushes_(world_.get(), scenario, torso_),
      truth_(setup.model) {
  const dyn::Model& model = setup.model;
  if (model.base < 0) throw InputError("simulate: the model has no floating base (free joint)");
  for (int s = 0; s < 2; ++s) {
    foot_geom_[s] = mj_name2id(world_.get(), mjOBJ_GEOM, setup.robot.foot(static_cast<Side>(s)).geom.c_str());
  }
  ctl_ = std::make_unique<control::Controller>(model, setup.robot, setup.library, controllerConfigFor(setup, scenario));
  if (scenario.estimator == "kalman") {
    estimation_ = std::make_unique<est::SimulatedEstimation>(model, world_.get(), torso_, scenario.sensors,
                                                             static_cast<unsigned>(scenario.seed));
  }
  state_.q.resize(model.n);
  state_.qd.resize(model.n);
  state_.contact_known = true;
  torque_.setZero(model.nu);
  applied_.setZero(model.nu);
  q_true_.resize(model.n);
  qd_true_.resize(model.n);
}

ClosedLoop::~ClosedLoop() = default;

void ClosedLoop::reset(mjData* d) {
  const mjModel* m = world_.get();
  // Start: standing, both feet on the floor, the COM above them (startStanding).
  startStanding(m, d, setup_.model, setup_.robot, setup_.library.gaits.front().z0);
  if (estimation_) estimation_->reset(m, d);
  delay_.reset();
  if (scenario_.mismatch.actuator_delay > 0) {
    delay_ = std::make_unique<ActuatorDelay>(setup_.model.nu, scenario_.mismatch.actuator_delay, controlPeriod());
  }
  torque_.setZero();
  applied_.setZero();
  force_.setZero();
  active_push_ = -1;
  fell_ = safe_stop_ = false;
  fall_reason_.clear();
  max_foothold_ = 0;
  readState(d);
  ctl_->reset(state_);
}

// The controller's input: the true state or the estimate, and the foot switches. A foot
// switch is a simulated load sensor in the foot: it reads the normal force of the foot
// geom's contacts (mj_contactForce) and is on while that exceeds the scenario's
// foot_contact_force, so a foot that merely grazes the ground does not count.
void ClosedLoop::readState(const mjData* d) {
  state_.t = d->time;
  dyn::fromMujoco(setup_.model, d->qpos, d->qvel, state_.q, state_.qd);
  double normal[2] = {0, 0};
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    for (int s = 0; s < 2; ++s) {
      if (c.geom1 == foot_geom_[s] || c.geom2 == foot_geom_[s]) {
        mjtNum f[6];
        mj_contactForce(world_.get(), d, i, f);
        normal[s] += std::abs(f[0]);
        max_foothold_ = std::max(max_foothold_, c.pos[2]);
      }
    }
  }
  for (int s = 0; s < 2; ++s) state_.contact[s] = normal[s] > contact_force_;
  if (estimation_) estimation_->step(world_.get(), d, state_.q, state_.qd, scenario_.metrics_start);
}

void ClosedLoop::control(mjData* d, const control::Command& command) {
  readState(d);
  const auto c0 = std::chrono::steady_clock::now();
  ctl_->update(state_, command, torque_);
  control_us_ = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - c0).count();
  if (ctl_->status().safe_stop) safe_stop_ = true;
  // Actuator delay (mismatch.actuator_delay), then the torques held over the tick.
  if (delay_) {
    delay_->step(d->time, torque_, applied_);
  } else {
    applied_ = torque_;
  }
  for (int a = 0; a < world_->nu; ++a) d->ctrl[a] = applied_[a];
  // Pushes (world-frame force at the body's COM).
  force_ = pushes_.apply(world_.get(), d, d->time);
  active_push_ = pushes_.activeAt(d->time);
}

bool ClosedLoop::physics(mjData* d, int steps) {
  const int n = steps < 0 ? n_sub_ : steps;
  for (int k = 0; k < n; ++k) mj_step(world_.get(), d);
  throwIfSimulationReset(d);  // a run MuJoCo reset (huge push) is a failed run, not a fall
  return checkFall(d);
}

// Fall: a robot geom other than the feet touches anything, or the torso is too low.
bool ClosedLoop::checkFall(const mjData* d) {
  if (fell_) return true;
  const mjModel* m = world_.get();
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    for (int g : {c.geom1, c.geom2}) {
      if (m->geom_bodyid[g] == 0 || g == foot_geom_[0] || g == foot_geom_[1]) continue;
      const int other = g == c.geom1 ? c.geom2 : c.geom1;
      const char* nm = mj_id2name(m, mjOBJ_GEOM, g);
      const char* on = mj_id2name(m, mjOBJ_GEOM, other);
      fall_reason_ = fmt::format("geom '{}' touched {} '{}' at t = {:.3f} s, at ({:.3f}, {:.3f}, {:.3f}) m",
                                 nm ? nm : "?", m->geom_bodyid[other] == 0 ? "the ground" : "the robot's",
                                 on ? on : "?", d->time, c.pos[0], c.pos[1], c.pos[2]);
      return fell_ = true;
    }
  }
  if (d->xpos[3 * torso_ + 2] < fall_height_) {
    fall_reason_ = fmt::format("torso below {:.2f} m at t = {:.3f} s", fall_height_, d->time);
    return fell_ = true;
  }
  return false;
}

void ClosedLoop::updateTruth(const mjData* d) {
  dyn::fromMujoco(setup_.model, d->qpos, d->qvel, q_true_, qd_true_);
  dyn::forwardKinematics(setup_.model, truth_, q_true_);
  dyn::forwardVelocity(setup_.model, truth_, qd_true_);
}

}  // namespace hzdhlip::sim
