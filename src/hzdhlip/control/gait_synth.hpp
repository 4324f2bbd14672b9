// Synthetic gaits: a DEVELOPMENT STAND-IN for the HZD library, in the same file format.
//
// NOT an HZD gait: nothing is optimised and the full-order dynamics are not enforced. The
// gait is built from the H-LIP alone, so that the controller and the simulation can be
// developed and tested before the HZD optimiser (src/hzdhlip/hzd) delivers real gaits:
//   - COM height z0 constant, torso roll, pitch and yaw 0;
//   - swing foot x from −ℓ to +ℓ with ℓ = v_x T_S (the period-1 step, eq. of hlip.hpp) on
//     the Bézier [−ℓ, −ℓ, ℓ, ℓ, ℓ, ℓ] (early arrival: the foot is over its target before it
//     lands); swing foot y at −W (the period-2 step of left stance at v_y = 0); swing foot z
//     a clearance bump [0, 0, c, c, c, −d] with height `clearance` at τ = 1/2, kept high
//     late in the step so that the foot does not land early, and end −d
//     (`touchdown_depth`: the foot aims slightly below the ground so that it lands by τ = 1);
//   - every other joint (hip yaws, arms) an output held at its standing value, except the
//     shoulder pitches, which counter-swing against the swing leg (`arm_swing`);
//   - node trajectories: the H-LIP orbit for the horizontal COM (P1 sagittal, P2 frontal,
//     flowed back from the pre-impact state), q by the task-space IK at each node, q̇ by the
//     IK's least-squares rates, torque = gravity compensation with the weight on the stance
//     foot (no acceleration terms).
// solver.status is "synthetic".
#pragma once

#include <vector>

#include "hzdhlip/dynamics/model.hpp"
#include "hzdhlip/gait/gait.hpp"
#include "hzdhlip/model/robot_config.hpp"

namespace hzdhlip::control {

struct SynthParams {
  double period = 0.25;          // T_S [s]
  double z0 = 0.58;              // COM height above the stance foot [m]
  double step_width = 0.16;      // W [m]
  double clearance = 0.06;       // swing-foot apex height [m]
  double touchdown_depth = 0.01; // swing_z(1) = −touchdown_depth [m]
  int nodes = 11;                // node count of the trajectories
  std::string model_name = "adam";
  // Arm counter-swing: shoulder pitch = ∓ arm_swing · swing_x (stance-side arm forward as
  // the swing foot moves forward), cancelling part of the swing leg's yaw momentum [rad/m].
  double arm_swing = 3.0;
  std::string arm_joint = "shoulder_pitch";
  // Leg joints left to the IK (no output of their own), by suffix.
  std::vector<std::string> ik_joints = {"hip_roll", "hip_pitch", "knee_pitch"};
};

// One left-stance gait at forward speed vx. Throws SolveError if the IK fails at a node.
Gait synthesiseGait(const dyn::Model& model, const RobotConfig& robot, double vx,
                    const SynthParams& params = {});

// Gaits at each vx (ascending), as a library.
GaitLibrary synthesiseLibrary(const dyn::Model& model, const RobotConfig& robot,
                              const std::vector<double>& vx, const SynthParams& params = {});

}  // namespace hzdhlip::control
