// The online controller (paper Sec. III-B, IV-B): library gaits stabilised by H-LIP
// stepping, tracked by inverse kinematics and joint PD.
//
// Usable in any control loop: construct once (all memory is allocated here), then call
// update() every tick with the time, the robot state and the command; it writes the joint
// torques and allocates nothing.
//
//   Controller ctl(model, robot, library, config);
//   ctl.reset(state);                       // picks the stance foot from the state
//   for (;;) { ctl.update(state, cmd, tau); apply(tau); }
#pragma once

#include <Eigen/Dense>
#include <filesystem>
#include <memory>
#include <string>

#include "hzdhlip/dynamics/model.hpp"
#include "hzdhlip/gait/gait.hpp"
#include "hzdhlip/model/robot_config.hpp"

namespace hzdhlip::control {

// The robot's state in the dynamics layer's coordinates (dyn::Model, n entries each):
// base [x y z roll pitch yaw] and joint angles, and their rates.
struct RobotState {
  double t = 0;              // time [s]
  Eigen::VectorXd q, qd;     // n each
  // Foot contact flags if the caller has them (touch sensors, simulation); otherwise
  // leave contact_known false and the controller uses swing-foot height and time.
  bool contact_known = false;
  bool contact[2] = {false, false};  // indexed by Side
};

// Velocity command in the heading frame.
struct Command {
  double vx = 0;        // forward [m/s]
  double vy = 0;        // lateral, positive to the left [m/s]
  double yaw_rate = 0;  // [rad/s]
};

// Everything the controller decided this tick, for logging and plots.
struct ControllerStatus {
  Side stance = Side::Left;
  int steps = 0;                         // completed steps since reset
  double tau = 0;                        // gait phase in [0, 1]
  double t_step_start = 0;               // time of the last touchdown [s]
  Eigen::Vector3d stance_foot = Eigen::Vector3d::Zero();  // world position of the stance foot
  double heading = 0;                    // yaw of the heading frame [rad]
  // H-LIP, per horizontal direction (0 = x sagittal, 1 = y frontal), heading frame:
  Eigen::Vector2d com_rel = Eigen::Vector2d::Zero();      // COM position relative to the stance foot
  Eigen::Vector2d com_vel = Eigen::Vector2d::Zero();      // COM velocity
  // The angular momentum L about the stance foot as a velocity (ALIP): (L_y, −L_x) / (m h),
  // h the COM's height above the stance foot.
  Eigen::Vector2d com_vel_alip = Eigen::Vector2d::Zero();
  double hlip_z0 = 0;                                     // the blended gait's H-LIP z0 [m]
  Eigen::Vector2d pre_impact_p = Eigen::Vector2d::Zero(); // predicted pre-impact state z_R (p)
  Eigen::Vector2d pre_impact_v = Eigen::Vector2d::Zero(); //   (v: sagittal COM velocity, lateral com_vel_alip)
  Eigen::Vector2d nominal_p = Eigen::Vector2d::Zero();    // H-LIP orbit z_H (p)
  Eigen::Vector2d nominal_v = Eigen::Vector2d::Zero();    //                 (v)
  Eigen::Vector2d step_nominal = Eigen::Vector2d::Zero(); // l_H
  Eigen::Vector2d step_raw = Eigen::Vector2d::Zero();     // l_R before filter and bounds
  Eigen::Vector2d step = Eigen::Vector2d::Zero();         // l_R after filter and bounds
  double gait_vx = 0;                    // speed of the blended gait actually used
  // The command this tick acted on: the given one within the heading stage's bounds, with
  // the course hold's yaw rate and the path hold's lateral correction (heading frame).
  Command command;
  bool command_clamped = false;          // the command was outside the library's range
  bool uneven = false;                   // this step counts the ground as uneven (touchdown.uneven)
  bool safe_stop = false;                // bad input (NaN state): torques are damping only
  // Added for logging and the simulator's metrics:
  double period = 0;                     // T_S of the blended gait [s]
  double hlip_period = 0;                // the step's expected duration (period × touchdown_phase) or chosen one [s]
  double touchdown_phase = 1;            // estimated τ of the next touchdown (step-time adaptation)
  Eigen::Vector3d swing_target = Eigen::Vector3d::Zero();  // swing foot reference, rel. stance foot, heading frame
  double com_drop = 0;  // COM target lowered where a leg would not reach (step down, stance) [m]
  Eigen::Vector3d com_target = Eigen::Vector3d::Zero();   // the IK's COM target (world), com_drop included
  Eigen::Vector3d swing_foot = Eigen::Vector3d::Zero();    // measured swing foot, same frame
  double ik_residual = 0;                // largest IK task residual [m or rad]
  // The robot's actual pre-impact state at the last touchdown (rel. the old stance foot,
  // heading frame) and the H-LIP orbit it was regulated to; valid once steps > 0.
  Eigen::Vector2d impact_p = Eigen::Vector2d::Zero();
  Eigen::Vector2d impact_v = Eigen::Vector2d::Zero();
  Eigen::Vector2d impact_nominal_p = Eigen::Vector2d::Zero();
  Eigen::Vector2d impact_nominal_v = Eigen::Vector2d::Zero();
};

struct ControllerConfig;  // controller_config.hpp: gains, filters, bounds (YAML)

class Controller {
 public:
  Controller(const dyn::Model& model, const RobotConfig& robot, const GaitLibrary& library,
             const ControllerConfig& config);
  ~Controller();

  // Starts walking from `state`: the stance foot is the lower foot (or the one in contact).
  void reset(const RobotState& state);
  // One control tick. torque: nu entries (actuator order), within the torque bounds.
  void update(const RobotState& state, const Command& command, Eigen::Ref<Eigen::VectorXd> torque);

  const ControllerStatus& status() const;
  // Joint position / velocity targets of the last tick (n entries, dyn coordinates).
  const Eigen::VectorXd& targetPositions() const;
  const Eigen::VectorXd& targetVelocities() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hzdhlip::control
