// The controller's model and data, in the pattern of MuJoCo's mjModel / mjData:
//
//   ControllerModel  everything fixed at construction: the settings, the gait library and
//                    what is derived from it (output indices, H-LIP gains per gait), the IK
//                    task layout per stance side, the actuators' coordinates, gains, bounds.
//   ControllerData   everything a tick reads and writes: the status, the walking state that
//                    carries over from tick to tick, and scratch sized once at construction.
//
// The stages of a tick (controller_stages.hpp) are free functions of (model, data, inputs).
// Internal to the controller: users construct a Controller (controller.hpp).
#pragma once

#include <Eigen/Dense>
#include <memory>
#include <string>
#include <vector>

#include "hzdhlip/control/controller.hpp"
#include "hzdhlip/control/controller_config.hpp"
#include "hzdhlip/control/ik.hpp"
#include "hzdhlip/control/swing_foot.hpp"
#include "hzdhlip/dynamics/algorithms.hpp"
#include "hzdhlip/gait/gait.hpp"

namespace hzdhlip::control {

// The task-space outputs every gait has (gait.hpp), in this order.
enum Out { kComZ, kRoll, kPitch, kYaw, kSwingX, kSwingY, kSwingZ, kNumStd };
inline const char* const kStdNames[kNumStd] = {"com_z", "torso_roll", "torso_pitch", "torso_yaw",
                                               "swing_x", "swing_y", "swing_z"};
inline const bool kRequired[kNumStd] = {true, false, false, false, true, true, true};

struct ControllerModel {
  ControllerModel(const dyn::Model& model, const RobotConfig& robot, const GaitLibrary& library,
                  const ControllerConfig& config);

  const dyn::Model& model;
  RobotConfig robot;
  GaitLibrary lib;
  ControllerConfig cfg;
  int n = 0, nu = 0, base = 0;  // coordinates, actuators, q index of the floating base's x
  bool retime_gain = false;     // deadbeat gain recomputed for the adapted step time

  // Per library gait: index of each output (−1: absent), and the H-LIP gains.
  struct GaitInfo {
    int std_out[kNumStd];
    std::vector<int> joint_out;  // per joint output slot
    Eigen::RowVector2d K;        // same gain for both planes (same T_S and z0)
  };
  std::vector<GaitInfo> info;
  // Joint outputs: the coordinate they drive in left and right stance, and the sign for
  // the right (mirrored) stance.
  struct JointOut {
    int coord[2];
    double sign_right;
  };
  std::vector<JointOut> joint_outs;
  // IK joint tasks per stance side: coordinate, the joint-output slot that feeds it (−1:
  // none), and its role (0 other, 1 stance hip yaw, 2 swing hip yaw).
  struct JointTask {
    int coord;
    int slot;
    int role;
    double arm_sign = 0;  // +1 left arm, −1 right arm joint of arm_yaw_joint, else 0
  };
  std::vector<JointTask> tasks[2];
  int hip_yaw[2] = {-1, -1};
  const dyn::Frame* foot[2];
  // Each leg's top link (its first below the floating base) and its length: the distance from
  // that link's origin to the foot at the model's reference configuration (straight legs on ADAM).
  int leg_top[2] = {-1, -1};
  double leg_length[2] = {0, 0};

  // Actuators: coordinate, gear, gains [stance side], torque bound.
  std::vector<int> act_coord;
  std::vector<double> act_gear;
  std::vector<JointGain> act_gain[2];
  Eigen::VectorXd tau_max;

  // Swing-leg re-solve from the measured base (swing.leg_ik: measured_base): per stance
  // side, the swing leg's coordinates that are not joint tasks of their own.
  bool swing_from_base = false;
  std::vector<int> swing_leg[2];
};

// A jump carried over at τ = 0 and faded out by smoothstep over τ ∈ [0, phase]: its value
// and its time rate (step period T).
struct Fade {
  double value, rate;
};

struct ControllerData {
  explicit ControllerData(const ControllerModel& m);

  ControllerStatus st;

  // Walking state, carried from tick to tick (reset() starts it).
  double t_prev = 0;
  bool started = false;
  bool new_step = true;
  bool warned_clamp = false;
  Eigen::Vector2d swing_start = Eigen::Vector2d::Zero();  // swing foot at step start, heading frame
  double stance_yaw_td = 0;      // stance hip yaw measured at touchdown
  double com_z_jump = 0;         // height transition: COM height reference carried over [m]
  double swing_z_jump = 0;       //   and the swing foot's start height off its reference [m]
  double com_z_ref = 0;          // last COM height reference (world) [m]
  bool have_com_z_ref = false;
  double heading_td = 0;         // heading at touchdown
  double course = 0;             // the integral of the commanded yaw rate (course_hold)
  Eigen::Vector2d path = Eigen::Vector2d::Zero();  // the integral of the commanded velocity (path_hold), world [m]
  double cross_track = 0;        // the walking line's offset from the path, left of the course [m]
  int uneven_left = 0;           // steps the ground still counts as uneven (touchdown.uneven)
  bool uneven() const { return uneven_left > 0; }
  Eigen::Vector2d step_bias = Eigen::Vector2d::Zero();  // integral step offsets (x; y in left-stance sign, mirrored)
  // Step timing: once this step's end has been moved, τ = anchor_tau + (t − anchor_t) · phase_rate.
  bool retimed = false;
  double anchor_tau = 0, anchor_t = 0, phase_rate = 0;
  double step_end = 0;  // the chosen end of this step, from its start [s]
  bool capture_next = false, capture_now = false;  // capture plan (stage_stepping.cpp)
  bool saturated = false, saturated_prev = false;  // this / the last step's ℓ_y held at a bound

  // This tick's intermediate results, written by one stage and read by the later ones.
  struct Tick {
    Command cmd;                 // the command after the heading stage's bounds
    double dt = 0;               // time since the last tick [s]
    double T = 0, z0 = 0, width = 0;  // blended gait period [s], H-LIP z0 and step width [m]
    Eigen::RowVector2d K = Eigen::RowVector2d::Zero();  // blended H-LIP gain
    Eigen::Vector3d p_st = Eigen::Vector3d::Zero(), p_sw = Eigen::Vector3d::Zero();  // feet (world)
    Eigen::Vector3d com = Eigen::Vector3d::Zero(), com_v = Eigen::Vector3d::Zero();  // COM (world)
    Eigen::Vector3d L_st = Eigen::Vector3d::Zero();  // angular momentum about the stance foot (world)
    Eigen::Vector3d hip_sw = Eigen::Vector3d::Zero();  // the swing leg's top link origin (world)
    Eigen::Vector3d hip_st = Eigen::Vector3d::Zero();  // the stance leg's (world)
    double com_drop_rate = 0;                          // the COM target's rate while lowered [m/s]
    double tau = 0, tc = 0;      // phase, and the phase clamped to [0, 1]
    double Tp = 0;               // time per unit of phase: T, or 1 / phase_rate once retimed [s]
    int side = 0;                // stance side (Side as int)
    bool right = false;
    double mir = 1;              // sign of lateral quantities in this stance
    Eigen::Matrix2d R = Eigen::Matrix2d::Identity();  // heading frame → world (x, y)
    double step_rate_y = 0;      // ℓ̇_y this tick [m/s] (the swing reference's rate)
    double xy_end = 1, txy = 0, txy_rate = 0;         // the horizontal swing's phase
    SwingRef sx, sy;             // swing x/y reference, heading frame rel. the stance foot
    double sz = 0, sz_d = 0;     // swing height reference and rate
    Fade sw_fade{0, 0}, com_fade{0, 0};
    double yaw_meas = 0;         // measured torso yaw [rad]
  } tick;

  // Blended Bézier coefficients: standard outputs, then joint outputs.
  std::vector<std::vector<double>> coeffs;
  double out(int k, double tau) const;
  double outDot(int k, double tau) const;

  // IK per stance side, its targets and rates, and the joint targets it gives.
  std::unique_ptr<TaskIk> ik[2];
  IkTargets targets[2], rates[2];
  Eigen::VectorXd q_ik, qd_ik;

  // Scratch (sized once).
  dyn::Data<double> kin;
  Eigen::VectorXd G, zeros, tau_coord;
  Eigen::MatrixXd Jst, Jr;
  Eigen::VectorXd q_sw, qd_sw;
  Eigen::MatrixXd J_leg[2], J_st2;          // 3 x (leg joints), per stance side
  Eigen::Matrix3d leg_normal;
  Eigen::VectorXd leg_step[2], leg_rate_wb[2];  // per stance side, one entry per leg joint
  Eigen::Vector3d p_sw_d, v_sw_d;
};

}  // namespace hzdhlip::control
