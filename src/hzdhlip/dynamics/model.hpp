// The full-order rigid-body model, built at run time from any MuJoCo model whose
// tree is made of free, slide and hinge joints.
//
// Coordinates. Every degree of freedom is one scalar coordinate, so the model is a
// tree of one-degree-of-freedom "links":
//   - a slide or hinge joint of MuJoCo is one link, and its coordinate equals MuJoCo's qpos;
//   - a free joint becomes six links: slides along the world x, y, z axes, then hinges
//     about z (yaw), y (pitch), x (roll), so that the body's orientation is
//     R = Rz(yaw) Ry(pitch) Rx(roll) (the roll-pitch-yaw coordinates FROST uses).
//     Their coordinates are stored in the order [x, y, z, roll, pitch, yaw].
// q and q̇ (n = nv entries each) are ordered like MuJoCo's qvel; the free joint's six
// entries are its position and its roll-pitch-yaw and their rates (MuJoCo stores a
// quaternion in qpos and the body-frame angular velocity in qvel: see toMujoco / fromMujoco).
//
// Each link's frame is its body's frame after the joints up to and including its own
// (MuJoCo's convention: joints of a body are applied in order, hinges rotate about their
// anchor). A body without joints is welded to the link of its parent body: its mass is
// lumped into that link and its frame kept as a fixed offset.
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Dense>
#include <string>
#include <vector>

namespace hzdhlip::dyn {

enum class JointType { Slide, Hinge };

// One degree of freedom and the rigid body it moves (all in the link's own frame).
struct Link {
  int parent = -1;                   // parent link, -1 = world
  int q_index = 0;                   // index of its coordinate in q
  JointType type = JointType::Hinge;
  Eigen::Vector3d tree_pos = Eigen::Vector3d::Zero();   // pre-joint frame in the parent link's frame
  Eigen::Matrix3d tree_rot = Eigen::Matrix3d::Identity();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();      // joint axis (unit)
  Eigen::Vector3d anchor = Eigen::Vector3d::Zero();     // a point on a hinge's axis
  double q_ref = 0;                  // coordinate value at which the joint is at its reference (MuJoCo qpos0)
  double armature = 0;               // rotor inertia added to D(q) on the diagonal [kg m^2 or kg]
  double mass = 0;                   // [kg]
  Eigen::Vector3d com = Eigen::Vector3d::Zero();        // centre of mass [m]
  Eigen::Matrix3d inertia_origin = Eigen::Matrix3d::Zero();  // rotational inertia about the link origin
};

// A frame rigidly attached to a link (a MuJoCo site or body frame).
struct Frame {
  std::string name;
  int link = -1;                     // -1: the world
  Eigen::Vector3d pos = Eigen::Vector3d::Zero();
  Eigen::Matrix3d rot = Eigen::Matrix3d::Identity();
};

struct Model {
  int n = 0;                         // number of coordinates (= MuJoCo nv)
  int nu = 0;                        // number of actuators
  int nq_mujoco = 0;                 // MuJoCo nq
  std::vector<Link> links;           // in topological order (parents before children)
  std::vector<std::string> coordinate_names;  // n names; a free joint "J" gives J_x ... J_yaw
  std::vector<std::string> actuator_names;
  Eigen::MatrixXd actuation;         // B: n x nu, generalized force = B u
  Eigen::VectorXd torque_limit;      // nu; +inf when the actuator is unbounded
  Eigen::Vector3d gravity{0, 0, -9.81};
  double total_mass = 0;

  // Mapping of MuJoCo joints to coordinates.
  struct JointMap {
    int mj_joint;
    int qpos_adr, dof_adr;           // in MuJoCo's qpos / qvel
    int q_index;                     // first coordinate
    bool free;
  };
  std::vector<JointMap> joints;
  int base = -1;                     // the floating base: index in `joints` of the free joint
                                     //   (its coordinates: baseQ() .. baseQ() + 5); -1: none
  const JointMap& baseJoint() const { return joints[base]; }  // needs base >= 0
  int baseQ() const { return base >= 0 ? joints[base].q_index : -1; }
  std::vector<Frame> body_frames;    // one per MuJoCo body (world: link -1)
  std::vector<Frame> site_frames;    // one per MuJoCo site

  // Frames by MuJoCo name; throws InputError naming what was asked for.
  const Frame& site(const std::string& name) const;
  const Frame& body(const std::string& name) const;
  // Index of a coordinate by name ("left_knee_pitch", "root_yaw"); throws InputError.
  int coordinate(const std::string& name) const;
  int actuator(const std::string& name) const;
};

// Builds the model. Throws InputError for ball joints, non-joint transmissions or an
// actuator with no joint.
Model buildModel(const mjModel* m);

// qpos (nq_mujoco), qvel (n) <-> q, qd (n each). fromMujoco takes the roll-pitch-yaw
// of a free joint's quaternion in (-pi, pi]; its pitch must stay inside (-pi/2, pi/2).
void toMujoco(const Model& model, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
              double* qpos, double* qvel);
void fromMujoco(const Model& model, const double* qpos, const double* qvel,
                Eigen::VectorXd& q, Eigen::VectorXd& qd);

// The Jacobian of MuJoCo's qvel with respect to our qd at q (qvel = T(q) qd), and
// T'(q, qd) qd, the extra term in qacc = T qdd + T' qd. Used to compare with MuJoCo.
Eigen::MatrixXd velocityMap(const Model& model, const Eigen::VectorXd& q);
Eigen::VectorXd velocityMapDotTimesQd(const Model& model, const Eigen::VectorXd& q,
                                      const Eigen::VectorXd& qd);

}  // namespace hzdhlip::dyn
