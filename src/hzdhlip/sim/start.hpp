// Starting posture for walking: the robot standing with both feet on the floor and its COM
// above the midpoint of the feet at the gait's height, torso upright. The robot file's
// standing posture (or the model's `stand` keyframe) puts ADAM's COM about 5 cm behind its
// feet, from where a point-foot robot falls backwards before it takes a step.
#pragma once

#include <mujoco/mujoco.h>

#include "hzdhlip/dynamics/model.hpp"
#include "hzdhlip/model/robot_config.hpp"

namespace hzdhlip::sim {

// Sets d's qpos/qvel (and runs mj_forward): the `stand` keyframe if the model has one, else
// the robot file's standing posture; lowered onto the floor; then the legs re-solved by task
// IK for a COM at height z0 above the feet's midpoint. Falls back to the plain standing
// posture (with a warning) when the IK does not converge. Throws InputError for foot sites or
// geoms the model does not have.
void startStanding(const mjModel* m, mjData* d, const dyn::Model& model, const RobotConfig& robot, double z0);

}  // namespace hzdhlip::sim
