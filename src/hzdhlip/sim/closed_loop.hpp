// The closed loop in MuJoCo, in the pattern of mj_step1 / mj_step2: the scenario's world
// (terrain, model mismatch), the state the controller sees (the truth, or simulated sensors
// + ESKF), the controller, the actuator delay and the pushes. One control tick is
//
//   loop.control(d, command);   // state → Controller::update → delay → d->ctrl; pushes → xfrc_applied
//   loop.physics(d);            // the physics steps of one control period, then the fall check
//
// (or loop.step(d, command) for both). What the tick did (state, torques, push force, fall)
// is readable between the two, for metrics and logs. Used by `hzdhlip sim` (simulate) and
// `hzdhlip view`. The controller keeps the nominal model (setup.model).
//
//   sim::ClosedLoop loop(setup, scenario);
//   MjDataPtr d = makeData(loop.model());
//   loop.reset(d.get());
//   while (d->time < T && !loop.fell()) loop.step(d.get(), scenario.commandAt(d->time));
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Dense>
#include <memory>
#include <string>

#include "hzdhlip/control/controller.hpp"
#include "hzdhlip/dynamics/algorithms.hpp"
#include "hzdhlip/perturb/perturb.hpp"
#include "hzdhlip/sim/scenario.hpp"
#include "hzdhlip/sim/scene_setup.hpp"
#include "hzdhlip/sim/simulator.hpp"

namespace hzdhlip::est {
class SimulatedEstimation;
}

namespace hzdhlip::sim {

class ClosedLoop {
 public:
  // Throws InputError naming the scenario for a control rate that does not divide the
  // physics rate, a torso or foot the model lacks, or bad controller settings.
  ClosedLoop(const SimSetup& setup, const Scenario& scenario);
  ~ClosedLoop();

  const mjModel* model() const { return world_.get(); }
  const Scenario& scenario() const { return scenario_; }
  const SimSetup& setup() const { return setup_; }

  // Stands the robot up on d (startStanding), starts the estimator and the controller there.
  void reset(mjData* d);
  // The control half of a tick at d->time.
  void control(mjData* d, const control::Command& command);
  // `steps` physics steps (default: one control period), then the fall check; returns fell().
  bool physics(mjData* d, int steps = -1);
  bool step(mjData* d, const control::Command& command) {
    control(d, command);
    return physics(d);
  }

  // The last tick: the controller's input, its torques (before the delay), the pushes'
  // total force [N] and the index of the acting push (-1: none), update()'s wall time [µs].
  const control::RobotState& state() const { return state_; }
  const Eigen::VectorXd& torque() const { return torque_; }
  const Eigen::Vector3d& pushForce() const { return force_; }
  int activePush() const { return active_push_; }
  double controlMicros() const { return control_us_; }
  const control::Controller& controller() const { return *ctl_; }
  const control::ControllerStatus& status() const { return ctl_->status(); }

  bool fell() const { return fell_; }
  const std::string& fallReason() const { return fall_reason_; }
  bool safeStopped() const { return safe_stop_; }  // the controller's safe state, at any tick
  double maxFootholdHeight() const { return max_foothold_; }  // highest foot contact point [m]

  int substeps() const { return n_sub_; }  // physics steps per control tick
  double controlPeriod() const { return n_sub_ * world_->opt.timestep; }
  int torso() const { return torso_; }
  int footGeom(int side) const { return foot_geom_[side]; }
  const est::SimulatedEstimation* estimation() const { return estimation_.get(); }

  // The true state's kinematics on d (for metrics and logs under the estimator).
  void updateTruth(const mjData* d);
  const dyn::Data<double>& truth() const { return truth_; }

 private:
  void readState(const mjData* d);
  bool checkFall(const mjData* d);

  const SimSetup& setup_;
  Scenario scenario_;
  double fall_height_ = 0, contact_force_ = 0;  // the scenario's, else the robot file's
  MjModelPtr world_;
  int n_sub_ = 1;
  int torso_ = -1;
  int foot_geom_[2] = {-1, -1};
  ScenarioPushes pushes_;
  std::unique_ptr<control::Controller> ctl_;
  std::unique_ptr<est::SimulatedEstimation> estimation_;
  std::unique_ptr<ActuatorDelay> delay_;
  control::RobotState state_;
  Eigen::VectorXd torque_, applied_;
  Eigen::Vector3d force_ = Eigen::Vector3d::Zero();
  int active_push_ = -1;
  double control_us_ = 0;
  bool fell_ = false, safe_stop_ = false;
  std::string fall_reason_;
  double max_foothold_ = 0;
  dyn::Data<double> truth_;
  Eigen::VectorXd q_true_, qd_true_;
};

}  // namespace hzdhlip::sim
