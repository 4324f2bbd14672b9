// The controller's pieces on the bundled ADAM: task-space IK against forward kinematics
// (MuJoCo's), the H-LIP step law on the predicted pre-impact state, gait blending, the
// safe stop, and no heap allocation per tick.
#include <gtest/gtest.h>

#include <mujoco/mujoco.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <new>

#include "hzdhlip/control/controller.hpp"
#include "hzdhlip/control/controller_config.hpp"
#include "hzdhlip/control/gait_synth.hpp"
#include "hzdhlip/control/ik.hpp"
#include "hzdhlip/dynamics/algorithms.hpp"
#include "hzdhlip/hlip/hlip.hpp"
#include "hzdhlip/model/mujoco_model.hpp"
#include "hzdhlip/sim/simulator.hpp"
#include "hzdhlip/util/error.hpp"
#include "support/expect_input_error.hpp"

// Counting global operator new (this test binary only): lets a test assert that a block of
// code does not touch the heap.
namespace {
std::atomic<bool> g_count_allocs{false};
std::atomic<long> g_allocs{0};
}  // namespace
void* operator new(std::size_t n) {
  if (g_count_allocs.load(std::memory_order_relaxed)) g_allocs.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
// The nothrow form too: std::stable_sort's buffer comes from it and goes back through the
// plain delete above, so both must use malloc (AddressSanitizer reported the mismatch).
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  if (g_count_allocs.load(std::memory_order_relaxed)) g_allocs.fetch_add(1, std::memory_order_relaxed);
  return std::malloc(n ? n : 1);
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }

namespace hzdhlip::control {
namespace {

struct Adam {
  RobotConfig robot = loadRobotConfig(defaultRobotConfigPath());
  MjModelPtr mj = loadMujocoModel(robot.model);
  dyn::Model model = dyn::buildModel(mj.get());
  GaitLibrary lib = loadGaitLibrary(sim::defaultLibraryPath());
};

const Adam& adam() {
  static const Adam a;
  return a;
}

// Standing, left foot at the origin, with a forward velocity.
RobotState standingState(double vx = 0.0) {
  const auto& a = adam();
  RobotState s;
  s.q = standingPosture(a.model, a.robot);
  s.qd = Eigen::VectorXd::Zero(a.model.n);
  s.qd[0] = vx;
  s.contact_known = true;
  s.contact[0] = s.contact[1] = true;
  return s;
}

// `c` reset standing; the state to feed it, with the right foot's switch off (the swing foot
// of the first, left stance does not land).
RobotState resetWithSwingFootInTheAir(Controller& c) {
  RobotState s = standingState();
  c.reset(s);
  s.contact[1] = false;
  return s;
}

TEST(ControlIk, SolveThenMujocoForwardKinematicsReproducesTheTargets) {
  const auto& a = adam();
  std::vector<int> joint_tasks = {a.model.coordinate("left_hip_yaw"), a.model.coordinate("right_hip_yaw"),
                                  a.model.coordinate("left_shoulder_pitch")};
  TaskIk ik(a.model, a.robot, joint_tasks);
  IkTargets tg = ik.makeTargets();
  tg.stance = Side::Left;
  tg.stance_foot = {0.0, 0.08, 0.0};
  tg.swing_foot = {0.12, -0.09, 0.05};
  tg.com = {0.03, 0.0, 0.57};
  tg.torso_rpy = {0.02, 0.05, 0.1};
  tg.joints << 0.05, -0.03, -0.4;
  Eigen::VectorXd q = standingPosture(a.model, a.robot);
  const IkResult r = ik.solve(tg, q, 50, 1e-6, 1e-12);
  ASSERT_LT(r.residual, 1e-10) << "after " << r.iterations << " iterations";
  // Independent check with MuJoCo's kinematics.
  auto d = makeData(a.mj.get());
  Eigen::VectorXd qd = Eigen::VectorXd::Zero(a.model.n);
  dyn::toMujoco(a.model, q, qd, d->qpos, d->qvel);
  mj_kinematics(a.mj.get(), d.get());
  mj_comPos(a.mj.get(), d.get());
  auto site = [&](const std::string& name) {
    return Eigen::Vector3d(d->site_xpos + 3 * mj_name2id(a.mj.get(), mjOBJ_SITE, name.c_str()));
  };
  EXPECT_LT((site("left_foot") - tg.stance_foot).norm(), 1e-9);
  EXPECT_LT((site("right_foot") - tg.swing_foot).norm(), 1e-9);
  EXPECT_LT((Eigen::Vector3d(d->subtree_com + 3 * 1) - tg.com).norm(), 1e-9);  // body 1 = torso: the robot
  EXPECT_NEAR(q[a.model.coordinate("left_shoulder_pitch")], -0.4, 1e-10);
}

TEST(ControlIk, VelocitiesSolveTheRateTasks) {
  const auto& a = adam();
  TaskIk ik(a.model, a.robot, {a.model.coordinate("left_hip_yaw"), a.model.coordinate("right_hip_yaw")});
  Eigen::VectorXd q = standingPosture(a.model, a.robot);
  IkRates rt = ik.makeTargets();
  rt.stance = Side::Right;
  rt.swing_foot = {0.4, 0.05, 0.2};
  rt.com = {0.1, -0.05, 0.0};
  rt.torso_rpy = {0.0, 0.0, 0.3};
  rt.joints << 0.1, 0.0;
  Eigen::VectorXd qd(a.model.n), y0, y1;
  ik.velocities(q, rt, qd, 0.0);
  // Finite differences of the task values along qd.
  const double h = 1e-7;
  ik.taskValues(q - h * qd, Side::Right, y0);
  ik.taskValues(q + h * qd, Side::Right, y1);
  const Eigen::VectorXd ydot = (y1 - y0) / (2 * h);
  EXPECT_LT(ydot.segment<3>(0).norm(), 1e-6);                              // stance foot still
  EXPECT_LT((ydot.segment<3>(3) - rt.swing_foot).norm(), 1e-6);
  EXPECT_LT((ydot.segment<3>(6) - rt.com).norm(), 1e-6);
  EXPECT_LT((ydot.segment<3>(9) - rt.torso_rpy).norm(), 1e-6);
}

TEST(ControlController, StepLawActsOnThePredictedPreImpactState) {
  const auto& a = adam();
  Controller ctl(a.model, a.robot, a.lib, defaultControllerConfig());
  RobotState s = standingState(0.2);
  ctl.reset(s);
  Eigen::VectorXd tau(a.model.nu);
  Command cmd;
  cmd.vx = 0.25;
  s.t = 0.05;  // 0.2 of the step done
  ctl.update(s, cmd, tau);
  const ControllerStatus& st = ctl.status();
  HlipParams hp;
  hp.z0 = a.lib.gaits.front().z0;
  hp.t_ssp = st.period;
  const Hlip hl(hp);
  const double t_rem = st.period - 0.05;
  const HlipOrbitState p1 = hl.orbitP1(0.25);
  const Eigen::RowVector2d K = hl.deadbeatGain();
  const double expected = hl.stepFromCurrentState(st.com_rel.x(), st.com_vel.x(), t_rem, p1, K);
  EXPECT_NEAR(st.step_raw.x(), expected, 1e-9);
  EXPECT_NEAR(st.step_nominal.x(), 0.25 * st.period, 1e-12);  // ℓ_H = v T
  // Not the gain on the current state.
  const double on_current = Hlip::stepLength(p1.u, {st.com_rel.x(), st.com_vel.x()}, {p1.p, p1.v}, K);
  EXPECT_GT(std::abs(st.step_raw.x() - on_current), 1e-3);
  // Frontal, left stance: P2 with the step width, u_L = v_y T − W.
  const HlipP2Orbit p2 = hl.orbitP2(0.0, a.lib.gaits.front().step_width);
  EXPECT_NEAR(st.step_nominal.y(), p2.left.u, 1e-12);
  // (the default frontal gain is the deadbeat gain scaled by gain_scale_y)
  const Eigen::RowVector2d Ky = K.cwiseProduct(defaultControllerConfig().gain_scale.row(1));
  EXPECT_NEAR(st.step_raw.y(), hl.stepFromCurrentState(st.com_rel.y(), st.com_vel.y(), t_rem, p2.left, Ky), 1e-9);
  // Bounded: the step is within the configured bounds.
  EXPECT_LE(std::abs(st.step.x()), defaultControllerConfig().step_x_max + 1e-12);
  // A per-plane gain scale multiplies that plane's gain entries, and only that plane's.
  ControllerConfig scaled = defaultControllerConfig();
  scaled.gain_scale.row(1) = Eigen::RowVector2d(0.9, 0.8);
  Controller ctl2(a.model, a.robot, a.lib, scaled);
  s.t = 0.0;
  ctl2.reset(s);
  s.t = 0.05;
  ctl2.update(s, cmd, tau);
  const ControllerStatus& st2 = ctl2.status();
  EXPECT_NEAR(st2.step_raw.x(), expected, 1e-9);
  EXPECT_NEAR(st2.step_raw.y(),
              hl.stepFromCurrentState(st2.com_rel.y(), st2.com_vel.y(), t_rem, p2.left,
                                      K.cwiseProduct(Eigen::RowVector2d(0.9, 0.8))),
              1e-9);
}

TEST(ControlController, BlendsTheTwoNearestGaitsAndClamps) {
  const auto& a = adam();
  Controller ctl(a.model, a.robot, a.lib, defaultControllerConfig());
  RobotState s = standingState();
  ctl.reset(s);
  Eigen::VectorXd tau(a.model.nu);
  for (double vx : {0.0, 0.13, 0.45}) {
    ctl.update(s, {vx, 0.0, 0.0}, tau);
    EXPECT_NEAR(ctl.status().gait_vx, vx, 1e-12);
    EXPECT_FALSE(ctl.status().command_clamped);
  }
  const double vmax = a.lib.gaits.back().vx, vmin = a.lib.gaits.front().vx;
  ctl.update(s, {vmax + 0.5, 0.0, 0.0}, tau);
  EXPECT_TRUE(ctl.status().command_clamped);
  EXPECT_NEAR(ctl.status().gait_vx, vmax, 1e-12);
  ctl.update(s, {vmin - 0.5, 0.0, 0.0}, tau);
  EXPECT_NEAR(ctl.status().gait_vx, vmin, 1e-12);
}

TEST(ControlController, TorquesWithinBoundsAndNoAllocationPerTick) {
  const auto& a = adam();
  auto check = [&](const ControllerConfig& cfg, const std::string& what) {
    Controller ctl(a.model, a.robot, a.lib, cfg);
    RobotState s = standingState(0.3);
    ctl.reset(s);
    Eigen::VectorXd tau(a.model.nu);
    Command cmd{0.3, 0.1, 0.2};
    ctl.update(s, cmd, tau);  // warm up
    g_allocs = 0;
    g_count_allocs = true;
    for (int k = 1; k <= 300; ++k) {
      s.t = 0.001 * k;
      s.contact[1] = k > 290;  // a late touchdown on the way (T = 0.25 s: tau = 1.16)
      ctl.update(s, cmd, tau);
    }
    g_count_allocs = false;
    EXPECT_EQ(g_allocs.load(), 0) << what << ": heap allocations in 300 update() ticks";
    EXPECT_GE(ctl.status().steps, 1) << what;
    for (int i = 0; i < a.model.nu; ++i) {
      EXPECT_TRUE(std::isfinite(tau[i])) << what;
      EXPECT_LE(std::abs(tau[i]), a.model.torque_limit[i] + 1e-12) << what;
    }
  };
  check(defaultControllerConfig(), "defaults");
  // Every option on the tick's path: the swing-height terms, heading follow, height transition.
  ControllerConfig cfg = defaultControllerConfig();
  cfg.height_transition_com_phase = 1.0;
  cfg.height_transition_swing_phase = 0.8;
  cfg.course_hold = 2.0;
  cfg.swing_z_clearance = 0.03;
  cfg.swing_z_descent_speed = 0.3;
  cfg.heading_follow = 10.0;
  cfg.heading_follow_deadband = 0.05;
  cfg.swing_leg_ik = "whole_body";  // the default is measured_base
  check(cfg, "options");
}

// With foot switches the stance changes only on contact: a swing foot that has not landed by
// τ = 1 keeps descending at swing.descent_speed (a step down), past touchdown.max_phase (the
// time fallback of a robot without switches), until its switch comes on.
TEST(ControlController, AStepDownIsFoundByDescendingUntilContact) {
  const auto& a = adam();
  const ControllerConfig cfg = defaultControllerConfig();
  const double T = a.lib.gaits.front().period;
  Eigen::VectorXd tau(a.model.nu);
  Controller c(a.model, a.robot, a.lib, cfg);
  RobotState s = resetWithSwingFootInTheAir(c);
  double z_at_1 = std::nan(""), z_last = 0;
  const int ticks = static_cast<int>(1.6 * T * 1000);
  for (int k = 1; k <= ticks; ++k) {
    s.t = 0.001 * k;
    c.update(s, {}, tau);
    ASSERT_EQ(c.status().steps, 0) << "no switch without contact, even past max_phase, at tau " << s.t / T;
    if (std::isnan(z_at_1) && s.t >= T) z_at_1 = c.status().swing_target.z();
    z_last = c.status().swing_target.z();
  }
  ASSERT_GT(s.t / T, cfg.max_phase);
  EXPECT_NEAR(z_at_1 - z_last, cfg.swing_z_descent_speed * (s.t - 0.001 * std::ceil(T * 1000)), 0.003)
      << "descending at descent_speed after tau = 1";
  s.t += 0.001;
  s.contact[1] = true;
  c.update(s, {}, tau);
  EXPECT_EQ(c.status().steps, 1) << "the switch comes on: touchdown";
}

// A step down beyond the swing leg's reach: standing, the right foot's switch off for good, so
// that past τ = 1 its target descends at swing.descent_speed. The COM target is not lowered
// up to τ = 1, nor while the target is within the leg's reach; from the tick it first is
// lowered on, with the hip and the foot's horizontal target still, it comes down at the
// descent speed (1 % over 20 ms), and the stance knee's target bends further with it.
TEST(ControlController, StepDownBeyondTheLegsReachLowersTheBody) {
  const auto& a = adam();
  const ControllerConfig cfg = defaultControllerConfig();
  const double T = a.lib.gaits.front().period;
  Eigen::VectorXd tau(a.model.nu);
  Controller c(a.model, a.robot, a.lib, cfg);
  RobotState s = resetWithSwingFootInTheAir(c);
  const int knee = a.model.coordinate("left_knee_pitch");  // the stance knee (left stance)
  double t_first = -1, drop_first = 0, knee_first = 0;
  for (int k = 1; k <= static_cast<int>(3 * T * 1000); ++k) {
    s.t = 0.001 * k;
    c.update(s, {}, tau);
    const double drop = c.status().com_drop;
    if (s.t <= T) {
      ASSERT_EQ(drop, 0.0) << "not before tau = 1, at t = " << s.t;
    } else if (drop > 0 && t_first < 0) {
      t_first = s.t;
      drop_first = drop;
      knee_first = c.targetPositions()[knee];
    } else if (t_first > 0 && s.t >= t_first + 0.02 - 1e-9) {
      EXPECT_NEAR((drop - drop_first) / (s.t - t_first), cfg.swing_z_descent_speed, 0.01 * cfg.swing_z_descent_speed);
      EXPECT_GT(c.targetPositions()[knee], knee_first + 0.01) << "the stance knee bends further";
      break;
    }
  }
  ASSERT_GT(t_first, T) << "the foot's target went beyond the leg's reach within 3 T";
}

// The stance leg's reach: the stance (left) leg straightened and swung back, so that its foot
// lies behind the hip, as after a push at speed. Taken at the gait's COM height the hip would
// lie beyond the straight leg's reach; the COM target is lowered so that the hip, moved with
// the COM to the target's height, lies the reach (stepping.reach × the leg's length) from the
// foot in the sagittal plane (hip, foot, COM and the length from MuJoCo's kinematics). Upright
// nothing is lowered, nor with the foot beside the hip by the same distance (only the sagittal
// distance counts).
TEST(ControlController, StanceHipBeyondTheLegsReachLowersTheBody) {
  const auto& a = adam();
  const ControllerConfig cfg = defaultControllerConfig();
  Eigen::VectorXd tau(a.model.nu);
  auto d = makeData(a.mj.get());
  const int hip = mj_name2id(a.mj.get(), mjOBJ_BODY, "left_hip_yaw_link");
  const int foot = mj_name2id(a.mj.get(), mjOBJ_SITE, "left_foot");
  const auto kinematics = [&](const Eigen::VectorXd& q) {
    Eigen::VectorXd qd = Eigen::VectorXd::Zero(a.model.n);
    dyn::toMujoco(a.model, q, qd, d->qpos, d->qvel);
    mj_kinematics(a.mj.get(), d.get());
    mj_comPos(a.mj.get(), d.get());
  };
  const auto xpos = [&](int body) { return Eigen::Vector3d(d->xpos + 3 * body); };
  const auto footPos = [&]() { return Eigen::Vector3d(d->site_xpos + 3 * foot); };
  mj_resetData(a.mj.get(), d.get());
  mj_kinematics(a.mj.get(), d.get());
  const double reach = cfg.step_reach * (xpos(hip) - footPos()).norm();  // the reference posture

  // One tick of a controller reset in `s` with the left foot in contact (left stance).
  const auto drop = [&](RobotState s) {
    s.contact[1] = false;
    Controller c(a.model, a.robot, a.lib, cfg);
    c.reset(s);
    s.t = 0.001;
    c.update(s, {}, tau);
    EXPECT_EQ(c.status().stance, Side::Left);
    return c.status();
  };
  EXPECT_EQ(drop(standingState()).com_drop, 0.0) << "upright, the hip is within reach";

  RobotState back = standingState();
  back.q[a.model.coordinate("left_hip_pitch")] -= 0.2;
  back.q[a.model.coordinate("left_knee_pitch")] = 0.0;
  const ControllerStatus st = drop(back);
  ASSERT_GT(st.com_drop, 0.02);
  kinematics(back.q);
  const Eigen::Vector3d com(d->subtree_com + 3 * 1);  // body 1 = torso: the robot
  const Eigen::Vector3d r = xpos(hip) + Eigen::Vector3d(0, 0, st.com_target.z() - com.z()) - footPos();
  EXPECT_NEAR(std::hypot(r.x(), r.z()), reach, 1e-6) << "the hip at the lowered target lies at the reach";

  // The same distance sideways: the straight leg under the hip, swung out by its hip roll.
  RobotState side = standingState();
  side.q[a.model.coordinate("left_hip_pitch")] = 0.0;
  side.q[a.model.coordinate("left_knee_pitch")] = 0.0;
  side.q[a.model.coordinate("left_hip_roll")] += std::asin(std::min(0.95, std::abs(r.x()) / reach));
  EXPECT_EQ(drop(side).com_drop, 0.0) << "the lateral distance is not counted";
}

// Height transition: a touchdown on a foot 2 cm higher than the last stance foot. Without it
// the swing and COM height references jump at τ = 0 (they are relative to the new stance
// foot); with it they start where they were and the jump fades out by smoothstep over
// τ ∈ [0, phase]. Two controllers see the same state: a standing robot whose right foot is
// lifted (knee bent) and lands at τ = 0.9 without moving.
TEST(ControlController, HeightTransitionCarriesTheReferencesOverATouchdown) {
  const auto& a = adam();
  ControllerConfig off = defaultControllerConfig();
  off.height_transition_com_phase = 0;
  off.height_transition_swing_phase = 0;
  ControllerConfig on = off;
  on.height_transition_com_phase = 1.0;
  on.height_transition_swing_phase = 0.5;
  Controller c0(a.model, a.robot, a.lib, off), c1(a.model, a.robot, a.lib, on);
  RobotState s = standingState();
  s.q[a.model.coordinate("right_knee_pitch")] += 0.25;
  s.q[a.model.coordinate("right_hip_pitch")] -= 0.125;
  s.contact[1] = false;
  c0.reset(s);
  c1.reset(s);
  Eigen::VectorXd tau(a.model.nu);
  dyn::Data<double> d(a.model);
  auto comZ = [&](const Controller& c) {
    dyn::forwardKinematics(a.model, d, c.targetPositions());
    return dyn::comPosition(a.model, d).z();
  };
  const double T = a.lib.gaits.front().period;
  double com_before = 0, left_z = 0;
  int k = 0;
  for (; c1.status().steps == 0 && k < 400; ++k) {
    s.t = 0.001 * k;
    s.contact[1] = s.t >= 0.9 * T;
    if (c1.status().steps == 0) {
      com_before = comZ(c1);
      left_z = c1.status().stance_foot.z();
    }
    c0.update(s, {0.0, 0.0, 0.0}, tau);
    c1.update(s, {0.0, 0.0, 0.0}, tau);
  }
  ASSERT_EQ(c1.status().steps, 1);
  ASSERT_EQ(c0.status().steps, 1);
  ASSERT_EQ(c1.status().stance, Side::Right);
  const double rise = c1.status().stance_foot.z() - left_z;
  ASSERT_GT(rise, 0.015) << "the right foot is higher";
  // At τ = 0: the swing target is where the (left) swing foot is, rise below the new stance
  // foot; without the transition it is the gait's start height.
  EXPECT_NEAR(c1.status().swing_target.z(), -rise, 1e-9);
  EXPECT_LT(std::abs(c0.status().swing_target.z()), 0.005);
  // The COM target stays at the last stance's height (through the IK); without the transition
  // it jumps up by about the rise.
  EXPECT_NEAR(comZ(c1), com_before, 2e-3);
  EXPECT_GT(comZ(c0) - com_before, 0.5 * rise);
  // The fade: jump · (1 − smoothstep(τ / phase)), gone from τ = phase on.
  const double jump = c1.status().swing_target.z() - c0.status().swing_target.z();
  const double t0 = s.t;
  s.contact[0] = false;  // the left foot is now the swing foot, in the air
  int checked = 0;
  for (int j = 1; j <= 200; ++j) {
    s.t = t0 + 0.001 * j;
    c0.update(s, {0.0, 0.0, 0.0}, tau);
    c1.update(s, {0.0, 0.0, 0.0}, tau);
    ASSERT_EQ(c1.status().steps, 1);
    const double u = std::min(1.0, c1.status().tau / on.height_transition_swing_phase);
    EXPECT_NEAR(c1.status().swing_target.z() - c0.status().swing_target.z(), jump * (1 - u * u * (3 - 2 * u)), 1e-9)
        << "tau " << c1.status().tau;
    ++checked;
  }
  EXPECT_GT(c1.status().tau, on.height_transition_swing_phase);
  EXPECT_EQ(checked, 200);
}

// Heading follow: with the torso held yawed by 0.3 rad, the heading frame converges to the
// yaw minus the deadband at the set rate (touchdown.uneven.steps 0: the ground counts as
// uneven), and stays put when the option is off, or on ground the feet have not found
// uneven (the default: the standing robot has taken no step).
TEST(ControlController, HeadingFollowsTheTorsoYawBeyondTheDeadband) {
  const auto& a = adam();
  ControllerConfig cfg = defaultControllerConfig();
  cfg.heading_follow = 10.0;
  cfg.heading_follow_deadband = 0.05;
  cfg.course_hold = 0;
  ControllerConfig flat_cfg = cfg;
  cfg.uneven_steps = 0;
  ControllerConfig none = defaultControllerConfig();
  none.heading_follow = 0;
  none.course_hold = 0;
  none.uneven_steps = 0;
  Controller on(a.model, a.robot, a.lib, cfg), off(a.model, a.robot, a.lib, none),
      flat(a.model, a.robot, a.lib, flat_cfg);
  RobotState s = standingState();
  on.reset(s);
  off.reset(s);
  flat.reset(s);
  const int base = a.model.baseQ();
  ASSERT_GE(base, 0);
  s.q[base + 5] = 0.3;  // the torso yawed by a push, held
  Eigen::VectorXd tau(a.model.nu);
  s.t = 0.001;
  on.update(s, {}, tau);
  off.update(s, {}, tau);
  flat.update(s, {}, tau);
  EXPECT_NEAR(on.status().heading, 0.01 * (0.3 - 0.05), 1e-12);  // one tick of 1 ms at 10 /s
  for (int k = 2; k <= 1000; ++k) {
    s.t = 0.001 * k;
    on.update(s, {}, tau);
    off.update(s, {}, tau);
    flat.update(s, {}, tau);
  }
  EXPECT_NEAR(on.status().heading, 0.25, 1e-3);  // e^(-10 s^-1 * 1 s) of 0.25 left: 1.1e-5
  EXPECT_EQ(off.status().heading, 0.0);
  EXPECT_EQ(flat.status().heading, 0.0);
}

// Course hold: with the heading following the torso (10 /s) and turned back to the course
// (2 /s), a torso held yawed by 0.3 rad puts the heading at the balance of the two rates,
// 0.3 * 10 / 12 = 0.25 rad (the 1 ms discretisation moves it by 4e-4); once the torso is
// back on the course, so is the heading. A commanded turn moves the course with it.
TEST(ControlController, CourseHoldTurnsTheHeadingBackToTheCommandedCourse) {
  const auto& a = adam();
  ControllerConfig cfg = defaultControllerConfig();
  cfg.heading_follow = 10.0;
  cfg.course_hold = 2.0;
  cfg.uneven_steps = 0;  // the follow acts everywhere
  Controller c(a.model, a.robot, a.lib, cfg);
  RobotState s = standingState();
  c.reset(s);
  const int base = a.model.baseQ();
  ASSERT_GE(base, 0);
  Eigen::VectorXd tau(a.model.nu);
  auto run = [&](int k0, int k1, const Command& cmd) {
    for (int k = k0; k <= k1; ++k) {
      s.t = 0.001 * k;
      c.update(s, cmd, tau);
    }
  };
  s.q[base + 5] = 0.3;
  run(1, 1000, {});
  EXPECT_NEAR(c.status().heading, 0.25, 1e-3);  // time constant 1/12 s: converged
  s.q[base + 5] = 0.0;
  run(1001, 2000, {});
  EXPECT_NEAR(c.status().heading, 0.0, 1e-3);
  // A turn at 0.2 rad/s for 1 s with the torso following it exactly: the course and the
  // heading both end at 0.2 rad.
  Command turn;
  turn.yaw_rate = 0.2;
  for (int k = 2001; k <= 3000; ++k) {
    s.q[base + 5] = 0.2 * 0.001 * (k - 2000);
    run(k, k, turn);
  }
  EXPECT_NEAR(c.status().heading, 0.2, 2e-3);
}

// swing_leg_ik: measured_base. With the torso rolled by 0.1 rad (a push, say), the swing
// leg's joint targets put the foot on its world target from the measured base and stance
// leg, and give it the planned rate relative to the stance foot; the whole-body IK's
// targets, which assume the torso at its own target, miss it by about the roll times the
// leg length.
TEST(ControlController, MeasuredBaseSwingLegReachesTheWorldTarget) {
  const auto& a = adam();
  const int base = a.model.baseQ();
  ASSERT_GE(base, 0);
  const dyn::Frame& foot = a.model.site(a.robot.foot(Side::Right).site);
  const dyn::Frame& stance_foot = a.model.site(a.robot.foot(Side::Left).site);
  std::vector<int> leg;  // the right leg's coordinates (the chain from the right foot to the base)
  for (int i = foot.link; i >= 0; i = a.model.links[i].parent) {
    const int c = a.model.links[i].q_index;
    if (c < base || c >= base + 6) leg.push_back(c);
  }
  ASSERT_EQ(leg.size(), 4u);
  dyn::Data<double> d(a.model);
  // Foot position and velocity relative to the stance foot's, with the leg's targets in the
  // given state.
  auto footWith = [&](const Controller& ctl, const RobotState& s, Eigen::Vector3d& rel_pos, Eigen::Vector3d& rel_vel) {
    Eigen::VectorXd q = s.q, qd = s.qd;
    for (int k : leg) {
      q[k] = ctl.targetPositions()[k];
      qd[k] = ctl.targetVelocities()[k];
    }
    dyn::forwardKinematics(a.model, d, q);
    dyn::forwardVelocity(a.model, d, qd);
    rel_pos = dyn::framePosition(d, foot) - dyn::framePosition(d, stance_foot);
    rel_vel = dyn::frameVelocity(d, foot) - dyn::frameVelocity(d, stance_foot);
  };
  // Both controllers reset standing, then one tick mid-swing with the torso rolled by 0.1 rad
  // (and rolling), yawed by `yaw`; returns that state.
  ControllerConfig whole_body = defaultControllerConfig();
  whole_body.heading_follow = 0;
  whole_body.course_hold = 0;
  whole_body.swing_leg_ik = "whole_body";
  Eigen::VectorXd tau(a.model.nu);
  auto tickRolled = [&](Controller& x, Controller& y, double yaw, double yaw_rate = 0.0) {
    RobotState s = standingState();
    s.contact[1] = false;
    x.reset(s);
    y.reset(s);
    s.q[base + 3] = 0.1;   // torso roll
    s.q[base + 5] = yaw;
    s.qd[base + 3] = 0.5;  // and rolling
    s.qd[base + 0] = 0.2;
    s.t = 0.08;  // mid-swing
    x.update(s, {0.2, 0.0, yaw_rate}, tau);
    y.update(s, {0.2, 0.0, yaw_rate}, tau);
    return s;
  };
  auto run = [&](const std::string& mode, double yaw, double follow, const std::string& what, double yaw_rate = 0.0) {
    ControllerConfig on_cfg = defaultControllerConfig();
    on_cfg.swing_leg_ik = mode;
    on_cfg.swing_leg_yaw_follow = follow;
    on_cfg.swing_leg_yaw_deadband = 0.2;
    on_cfg.swing_leg_measured_axes = {1, 1, 1};  // every axis on the planned target (the default's z follows the torso)
    on_cfg.heading_follow = 0;  // the heading stays where the test puts it (this is about the leg)
    on_cfg.course_hold = 0;
    on_cfg.step_filter_time = 1e9;  // the step held after the first tick (for the rate check)
    Controller on(a.model, a.robot, a.lib, on_cfg), off(a.model, a.robot, a.lib, whole_body);
    const RobotState s = tickRolled(on, off, yaw, yaw_rate);
    const auto& st = on.status();
    ASSERT_EQ(st.steps, 0) << what;
    ASSERT_EQ(st.stance, Side::Left) << what;
    const double c = std::cos(st.heading), sn = std::sin(st.heading);
    auto toWorld = [&](const Eigen::Vector3d& v) {
      return Eigen::Vector3d(c * v.x() - sn * v.y(), sn * v.x() + c * v.y(), v.z());
    };
    Eigen::Vector3d p_on, v_on, p_off, v_off;
    footWith(on, s, p_on, v_on);
    footWith(off, s, p_off, v_off);
    // Where the target is met: in the world from the measured base.
    Eigen::Vector3d target = toWorld(st.swing_target);
    // Yaw follow: the target turned about the stance foot by follow · (yaw error − deadband),
    // the deadband 0.2 rad shrunk by 1 + |yaw-rate command| / swing_leg_yaw_turn_rate.
    const double yerr = yaw - on.targetPositions()[base + 5];
    const double db = 0.2 / (1.0 + std::abs(yaw_rate) / on_cfg.swing_leg_yaw_turn_rate);
    const double turn = follow * std::copysign(std::max(0.0, std::abs(yerr) - db), yerr);
    target.head<2>() = Eigen::Rotation2Dd(turn) * target.head<2>().eval();
    // (With a yaw-rate command the IK's base yaw, used above for the yaw error, is a few
    // 0.01 rad off the controller's torso-yaw target, so the check is looser; the deadband's
    // shrinking alone moves the target by 3 cm here.)
    EXPECT_LT((p_on - target).norm(), yaw_rate != 0.0 ? 5e-3 : 1e-4)
        << what << ": " << p_on.transpose() << " vs " << target.transpose();
    EXPECT_GT((p_off - target).norm(), 0.01) << what << ": the whole-body targets should miss under a 0.1 rad roll";
    if (mode != "measured_base" || yaw_rate != 0.0) return;
    // Rate: the planned rate, finite-differenced over one tick of a third controller fed the
    // same state (the reference moves with time only; the step is held).
    Controller fd(a.model, a.robot, a.lib, on_cfg);
    RobotState s0 = standingState();
    s0.contact[1] = false;
    fd.reset(s0);
    const double h = 1e-4;
    RobotState s1 = s;
    s1.t = s.t + h;
    fd.update(s, {0.2, 0.0, 0.0}, tau);
    const Eigen::Vector3d t0 = fd.status().swing_target;
    fd.update(s1, {0.2, 0.0, 0.0}, tau);
    Eigen::Vector3d rate = toWorld((fd.status().swing_target - t0) / h);
    rate.head<2>() = Eigen::Rotation2Dd(turn) * rate.head<2>().eval();
    EXPECT_LT((v_on - rate).norm(), 2e-3) << what << ": " << v_on.transpose() << " vs " << rate.transpose();
  };
  run("measured_base", 0.0, 0.0, "measured_base");
  run("measured_base", 0.0, 1.0, "measured_base, yaw follow (no yaw error)");
  run("measured_base", 0.45, 1.0, "measured_base, torso yawed by 0.45 rad, yaw follow");
  run("measured_base", 0.15, 1.0, "measured_base, torso yawed by 0.15 rad, turning at 0.5 rad/s", 0.5);

  // swing_leg_measured_axes: with all weights 0 the whole-body targets come back.
  ControllerConfig zero = defaultControllerConfig();
  zero.swing_leg_ik = "measured_base";
  zero.swing_leg_measured_axes.setZero();
  zero.swing_leg_yaw_follow = 0.0;
  Controller c0(a.model, a.robot, a.lib, zero), c1(a.model, a.robot, a.lib, whole_body);
  tickRolled(c0, c1, 0.0);
  for (int k : leg) {
    EXPECT_NEAR(c0.targetPositions()[k], c1.targetPositions()[k], 1e-9) << a.model.coordinate_names[k];
    EXPECT_NEAR(c0.targetVelocities()[k], c1.targetVelocities()[k], 1e-3) << a.model.coordinate_names[k];  // the damping
  }
}

TEST(ControlController, NonFiniteStateGivesTheSafeStop) {
  const auto& a = adam();
  Controller ctl(a.model, a.robot, a.lib, defaultControllerConfig());
  RobotState s = standingState();
  ctl.reset(s);
  Eigen::VectorXd tau(a.model.nu);
  s.q[3] = std::numeric_limits<double>::quiet_NaN();
  s.qd[8] = 2.0;
  EXPECT_NO_THROW(ctl.update(s, {}, tau));
  EXPECT_TRUE(ctl.status().safe_stop);
  EXPECT_TRUE(tau.allFinite());
  EXPECT_LT(tau[a.model.actuator("left_hip_pitch")], 0.0);  // damping against q̇ > 0
  // Latched until reset.
  s.q[3] = 0.0;
  ctl.update(s, {}, tau);
  EXPECT_TRUE(ctl.status().safe_stop);
  ctl.reset(s);
  ctl.update(s, {}, tau);
  EXPECT_FALSE(ctl.status().safe_stop);
}

TEST(ControlConfig, BundledFileLoadsAndBadKeysAreNamed) {
  EXPECT_NO_THROW(loadControllerConfig(defaultControllerConfigPath()));
  const auto dir = std::filesystem::temp_directory_path();
  auto write = [&](const std::string& text) {
    const auto f = dir / "hzdhlip_ctl_test.yaml";
    std::ofstream(f) << text;
    return f;
  };
  // A bad key or value is an InputError naming the key.
  auto expectErrorNaming = [&](const std::string& text, const std::string& key) {
    testing::expectInputErrorNaming([&] { loadControllerConfig(write(text)); }, key, text);
  };
  expectErrorNaming("stepping: {wdth: 0.1}\n", "stepping.wdth");
  expectErrorNaming("stepping: {x_max: -1}\n", "stepping.x_max");
  expectErrorNaming("swing: {leg_ik: torso}\n", "swing.leg_ik");
  expectErrorNaming("swing: {leg_ik: measured_roll}\n", "swing.leg_ik");
  expectErrorNaming("swing: {measured_axes: [1, 1]}\n", "swing.measured_axes");
  expectErrorNaming("swing: {yaw_turn_rate: 0}\n", "swing.yaw_turn_rate");
  expectErrorNaming("stepping: {gain_scale_y: [1.0]}\n", "stepping.gain_scale_y");
  expectErrorNaming("heading: {follow: {rate: -1}}\n", "heading.follow.rate");
  expectErrorNaming("heading: {course_hold: -1}\n", "heading.course_hold");
  expectErrorNaming("touchdown: {height_transition: {com_phase: -0.1}}\n", "touchdown.height_transition.com_phase");
  expectErrorNaming("touchdown: {height_transition: {swing_phase: 2}}\n", "touchdown.height_transition.swing_phase");
  expectErrorNaming("touchdown: {height_transition: {max: -1}}\n", "touchdown.height_transition.max");
  expectErrorNaming("touchdown: 3\n", "touchdown");
  // The flat spelling of earlier versions names the new key; removed options say so.
  expectErrorNaming("step_x_max: 0.3\n", "is now 'stepping.x_max'");
  expectErrorNaming("heading_follow: 5\n", "is now 'heading.follow.rate'");
  expectErrorNaming("hlip_velocity: com\n", "'hlip_velocity' was removed");
  expectErrorNaming("gain: lqr\n", "'gain' was removed");
  expectErrorNaming("swing: {hold: {gain: 0.3}}\n", "'swing.hold' was removed");
  expectErrorNaming("stepping: {prediction: alip}\n", "'stepping.prediction' was removed");
  EXPECT_EQ(loadControllerConfig(write("stepping: {gain_scale_y: [0.9, 0.8]}\n")).gain_scale.row(1),
            Eigen::RowVector2d(0.9, 0.8));
  // The bundled file says what the built-in defaults say (the tuned settings).
  const ControllerConfig f = loadControllerConfig(defaultControllerConfigPath()), d = defaultControllerConfig();
  EXPECT_EQ(f.step_time_adaptation, d.step_time_adaptation);
  EXPECT_EQ(f.step_integral_gain, d.step_integral_gain);
  EXPECT_EQ(f.step_integral_gain_y, d.step_integral_gain_y);
  EXPECT_EQ(f.swing_z_end_offset, d.swing_z_end_offset);
  EXPECT_EQ(f.step_y_min, d.step_y_min);
  EXPECT_EQ(f.arm_yaw_gain, d.arm_yaw_gain);
  EXPECT_EQ(f.swing_leg_ik, d.swing_leg_ik);
  EXPECT_EQ(f.gain_scale, d.gain_scale);
  EXPECT_EQ(f.swing_leg_measured_axes, d.swing_leg_measured_axes);
  EXPECT_EQ(f.swing_leg_yaw_follow, d.swing_leg_yaw_follow);
  EXPECT_EQ(f.swing_leg_yaw_deadband, d.swing_leg_yaw_deadband);
  EXPECT_EQ(f.swing_leg_yaw_turn_rate, d.swing_leg_yaw_turn_rate);
}

TEST(ControlGaitSynth, NodesSatisfyTheOutputsAndTheHlipOrbit) {
  const auto& a = adam();
  const Gait g = synthesiseGait(a.model, a.robot, 0.3);
  HlipParams hp;
  hp.z0 = g.z0;
  hp.t_ssp = g.period;
  const Hlip hl(hp);
  const HlipOrbitState p1 = hl.orbitP1(0.3);
  const int N = static_cast<int>(g.time.size());
  EXPECT_NEAR(g.com(N - 1, 0), p1.p, 1e-6);  // pre-impact COM on the P1 orbit
  EXPECT_NEAR(g.com_vel(N - 1, 0), p1.v, 1e-6);
  for (int k = 0; k < N; ++k) EXPECT_NEAR(g.com(k, 2), g.z0, 1e-6);
  EXPECT_EQ(g.output("swing_x").coeffs.front(), -p1.u);
  EXPECT_EQ(g.output("swing_x").coeffs.back(), p1.u);
  EXPECT_EQ(g.solver.status, "synthetic");
}

}  // namespace
}  // namespace hzdhlip::control
