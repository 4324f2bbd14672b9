// The stages of one controller tick, in the order Controller::update calls them. Each is a
// free function of (const ControllerModel&, ControllerData&, inputs) in its own file, whose
// opening comment gives the equations (labels of the paper, Sec. III-B and IV-B):
//
//   stageHeading       stage_heading.cpp      heading frame: command bounds, course hold, heading follow, path hold
//   stageGaitBlend     stage_gait_blend.cpp   convex blend of the two nearest library gaits (IV-B)
//   stageMeasure       stage_measure.cpp      measured feet, COM and its velocity
//   stageTouchdown     stage_touchdown.cpp    stance switch: touchdown or time fallback
//   stageHlipState     stage_hlip_state.cpp   the H-LIP state z_R relative to the stance foot
//   stageStepping      stage_stepping.cpp     H-LIP step law (eq:hlip_step_controller), filter, bounds
//   stageSwingFoot     stage_swing_foot.cpp   swing-foot reference (eq:swf_x_ref_theory, eq:swf_y_ref_theory)
//   stageTaskTargets   stage_task_targets.cpp IK targets and rates: feet, COM, torso, joint tasks
//   stageJointTargets  stage_joint_targets.cpp IK, and the swing leg from the measured base
//   stageTorques       stage_torques.cpp      gravity feedforward + joint PD, clipped
//   stageSafeStop      stage_torques.cpp      damping only (bad input)
#pragma once

#include <Eigen/Dense>

#include "hzdhlip/control/controller.hpp"
#include "hzdhlip/control/controller_model.hpp"

namespace hzdhlip::control {

// Bounds the command and advances the heading frame; writes tick.cmd, tick.dt, st.heading.
void stageHeading(const ControllerModel& m, ControllerData& d, const RobotState& s, const Command& cmd);
// Blends the two gaits nearest to tick.cmd.vx; writes coeffs, tick.T/z0/width/K, st.period.
void stageGaitBlend(const ControllerModel& m, ControllerData& d);
// Forward kinematics of the measured state; writes tick.p_st/p_sw/com/com_v.
void stageMeasure(const ControllerModel& m, ControllerData& d, const RobotState& s);
// Switches the stance at a touchdown (or at max_phase); writes tick.tau, tick.side, st.stance.
void stageTouchdown(const ControllerModel& m, ControllerData& d, const RobotState& s);
// The COM state relative to the stance foot in the heading frame; writes st.com_rel/com_vel.
void stageHlipState(const ControllerModel& m, ControllerData& d);
// The H-LIP regulators' step lengths, filtered and bounded; writes st.step.
void stageStepping(const ControllerModel& m, ControllerData& d, const RobotState& s);
// The swing foot's reference in the heading frame; writes tick.sx/sy/sz, st.swing_target.
void stageSwingFoot(const ControllerModel& m, ControllerData& d);
// The IK's task targets and rates for this stance side.
void stageTaskTargets(const ControllerModel& m, ControllerData& d, const RobotState& s);
// Joint position and velocity targets (q_ik, qd_ik) from the IK.
void stageJointTargets(const ControllerModel& m, ControllerData& d, const RobotState& s);
// Joint torques (nu, actuator order) from the joint targets.
void stageTorques(const ControllerModel& m, ControllerData& d, const RobotState& s,
                  Eigen::Ref<Eigen::VectorXd> torque);
// The safe stop: latches st.safe_stop, torques damp the joint rates only.
void stageSafeStop(const ControllerModel& m, ControllerData& d, const RobotState& s,
                   Eigen::Ref<Eigen::VectorXd> torque);

// Helpers shared by the stages.
double wrapAngle(double a);
Eigen::Matrix2d rot2(double yaw);
Fade fadeOut(double jump, double tau, double phase, double T);

}  // namespace hzdhlip::control
