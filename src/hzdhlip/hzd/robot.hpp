// The biped as the gait optimiser sees it: the full-order model, the stance (left) and
// swing (right) feet of the optimised step, the mirror, joint limits, and the outputs
// y_a of eq:trajopt_outputs.
//
// Outputs (paper eq:trajopt_outputs), left stance, all relative to the stance foot in the
// world frame (the stance foot frame has the world's orientation: a point foot has none):
//   com_z                  COM height above the stance foot [m]
//   torso_roll/pitch/yaw   the floating base's roll-pitch-yaw [rad] (the base is the torso)
//   swing_x/y/z            swing-foot position minus stance-foot position [m]
//   further outputs        the swing leg's first joint below the torso (ADAM: right_hip_yaw),
//                          then every actuated coordinate in neither leg (ADAM: the 6 arm
//                          joints), in coordinate order [rad]
// so that there are as many outputs as actuators (14 for ADAM; InputError otherwise).
// That is for legs of four joints. A leg of three (abduction, hip, knee: no hip yaw) cannot
// hold the torso's yaw nor turn the swing foot, so those two outputs are left out: com_z,
// torso_roll, torso_pitch, swing_x/y/z, then the joints in neither leg.
#pragma once

#include <Eigen/Dense>
#include <filesystem>
#include <string>
#include <vector>

#include "hzdhlip/dynamics/algorithms.hpp"
#include "hzdhlip/dynamics/model.hpp"
#include "hzdhlip/model/robot_config.hpp"

namespace hzdhlip::hzd {

// What one output y_a[i] measures.
struct OutputSpec {
  enum class Kind { ComHeight, TorsoAngle, SwingFoot, Joint };
  Kind kind;
  int index;  // TorsoAngle: 0 roll, 1 pitch, 2 yaw; SwingFoot: 0 x, 1 y, 2 z; Joint: its coordinate
};

struct Biped {
  std::string name;                  // MuJoCo model name ("adam")
  std::filesystem::path model_file;
  dyn::Model model;
  RobotConfig config;
  Eigen::MatrixXd mirror;            // P (n x n), q_mirror = P q
  dyn::Frame stance_foot, swing_foot;  // left, right foot sites
  int base = 0;                      // q index of the floating base's x (then y z roll pitch yaw)
  std::vector<int> stance_chain, swing_chain;  // leg coordinates, torso to foot
  std::vector<OutputSpec> output_specs;   // all outputs, in order (size nu)
  std::vector<std::string> output_names;  //   and their names
  Eigen::VectorXd q_lower, q_upper;  // joint limits (n); the base's entries are ±inf
  Eigen::VectorXd standing;          // standing posture (n)
  // The shins (the capsule geoms of the feet's bodies besides the foot's contact geom): the
  // knee (the body's origin, on the knee axis) and the capsule's axis end nearer the foot.
  // has_shins false: the model has no such capsule (shin options are then refused).
  struct Shin {
    dyn::Frame knee, end;
  };
  Shin stance_shin, swing_shin;
  double shin_radius = 0;            // capsule radius [m]
  bool has_shins = false;

  int n() const { return model.n; }
  int nu() const { return model.nu; }
  int outputs() const { return static_cast<int>(output_names.size()); }
};

// Loads the robot file (robot.yaml) and its MuJoCo model (or `model_override` when not
// empty). Throws InputError for a model without a free joint, missing feet, or outputs
// that do not match the actuators in number.
Biped loadBiped(const std::filesystem::path& robot_file, const std::filesystem::path& model_override = {});

// y_a(q) and ẏ_a(q, q̇) (sizes nu) after forwardKinematics and forwardVelocity on `d`.
template <typename S, typename Q, typename QD>
void actualOutputs(const Biped& b, const dyn::Data<S>& d, const Q& q, const QD& qd,
                   dyn::VecX<S>& y, dyn::VecX<S>& yd) {
  const int m = b.outputs();
  y.resize(m);
  yd.resize(m);
  const dyn::Vec3<S> pst = dyn::framePosition(d, b.stance_foot);
  const dyn::Vec3<S> vst = dyn::frameVelocity(d, b.stance_foot);
  const dyn::Vec3<S> c = dyn::comPosition(b.model, d);
  const dyn::Vec3<S> cd = dyn::comVelocity(b.model, d);
  const dyn::Vec3<S> psw = dyn::framePosition(d, b.swing_foot) - pst;
  const dyn::Vec3<S> vsw = dyn::frameVelocity(d, b.swing_foot) - vst;
  for (int i = 0; i < m; ++i) {
    const int k = b.output_specs[i].index;
    switch (b.output_specs[i].kind) {
      case OutputSpec::Kind::ComHeight:
        y[i] = c[2] - pst[2];
        yd[i] = cd[2] - vst[2];
        break;
      case OutputSpec::Kind::TorsoAngle:
        y[i] = S(q[b.base + 3 + k]);
        yd[i] = S(qd[b.base + 3 + k]);
        break;
      case OutputSpec::Kind::SwingFoot:
        y[i] = psw[k];
        yd[i] = vsw[k];
        break;
      case OutputSpec::Kind::Joint:
        y[i] = S(q[k]);
        yd[i] = S(qd[k]);
        break;
    }
  }
}

// ÿ_a(q, q̇, q̈) (size nu) after forwardKinematics, forwardVelocity and
// forwardAcceleration WITHOUT gravity on `d` (classical accelerations).
template <typename S, typename QDD>
void actualOutputAccelerations(const Biped& b, const dyn::Data<S>& d, const QDD& qdd, dyn::VecX<S>& ydd) {
  ydd.resize(b.outputs());
  const dyn::Vec3<S> ast = dyn::frameAcceleration(d, b.stance_foot);
  const dyn::Vec3<S> asw = dyn::frameAcceleration(d, b.swing_foot) - ast;
  for (int i = 0; i < b.outputs(); ++i) {
    const int k = b.output_specs[i].index;
    switch (b.output_specs[i].kind) {
      case OutputSpec::Kind::ComHeight: ydd[i] = dyn::comAcceleration(b.model, d)[2] - ast[2]; break;
      case OutputSpec::Kind::TorsoAngle: ydd[i] = S(qdd[b.base + 3 + k]); break;
      case OutputSpec::Kind::SwingFoot: ydd[i] = asw[k]; break;
      case OutputSpec::Kind::Joint: ydd[i] = S(qdd[k]); break;
    }
  }
}

}  // namespace hzdhlip::hzd
