// Checks of the bundled ADAM model (data/models/adam) against PARAMETERS.md, and of the
// five-link dynamics fixture (tests/fixtures/five_link.xml).
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <Eigen/Dense>

#include <array>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

namespace {

using ModelPtr = std::unique_ptr<mjModel, decltype(&mj_deleteModel)>;
using DataPtr = std::unique_ptr<mjData, decltype(&mj_deleteData)>;

// Loads an MJCF file; fails the test with MuJoCo's message when it cannot.
ModelPtr loadModel(const std::string& file) {
  std::array<char, 1024> err{};
  mjModel* m = mj_loadXML(file.c_str(), nullptr, err.data(), static_cast<int>(err.size()));
  EXPECT_NE(m, nullptr) << file << ": " << err.data();
  return ModelPtr(m, &mj_deleteModel);
}

DataPtr makeData(const mjModel* m) { return DataPtr(mj_makeData(m), &mj_deleteData); }

int id(const mjModel* m, mjtObj type, const std::string& name) {
  const int i = mj_name2id(m, type, name.c_str());
  EXPECT_GE(i, 0) << "no object named " << name;
  return i;
}

Eigen::Vector3d sitePos(const mjModel* m, const mjData* d, const std::string& name) {
  return Eigen::Map<const Eigen::Vector3d>(d->site_xpos + 3 * id(m, mjOBJ_SITE, name));
}

Eigen::Vector3d bodyPos(const mjModel* m, const mjData* d, const std::string& name) {
  return Eigen::Map<const Eigen::Vector3d>(d->xpos + 3 * id(m, mjOBJ_BODY, name));
}

const std::string kScene = std::string(HZDHLIP_DATA_DIR) + "/models/adam/scene.xml";
const std::string kFiveLink = std::string(HZDHLIP_TEST_FIXTURES) + "/five_link.xml";

// The 14 hinges in qpos order with their limits (PARAMETERS.md; right yaw/roll mirrored).
struct JointSpec {
  const char* name;
  double lo, hi;
};
const std::vector<JointSpec> kJoints = {
    {"left_hip_yaw", -0.175, 1.571},       {"left_hip_roll", -0.175, 0.785},
    {"left_hip_pitch", -0.873, 0.873},     {"left_knee_pitch", 0.0, 1.571},
    {"right_hip_yaw", -1.571, 0.175},      {"right_hip_roll", -0.785, 0.175},
    {"right_hip_pitch", -0.873, 0.873},    {"right_knee_pitch", 0.0, 1.571},
    {"left_shoulder_yaw", -1.571, 1.571},  {"left_shoulder_pitch", -3.142, 3.142},
    {"left_elbow_pitch", -1.571, 0.0},     {"right_shoulder_yaw", -1.571, 1.571},
    {"right_shoulder_pitch", -3.142, 3.142}, {"right_elbow_pitch", -1.571, 0.0},
};

bool isFootGeom(const mjModel* m, int g) {
  return g == mj_name2id(m, mjOBJ_GEOM, "left_foot_contact") ||
         g == mj_name2id(m, mjOBJ_GEOM, "right_foot_contact");
}

class AdamModel : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_NE(model_, nullptr);
    data_ = makeData(model_.get());
    floor_ = id(model_.get(), mjOBJ_GEOM, "floor");
  }
  ModelPtr model_ = loadModel(kScene);
  DataPtr data_{nullptr, &mj_deleteData};
  int floor_ = -1;
};

TEST_F(AdamModel, Dimensions) {
  const mjModel* m = model_.get();
  EXPECT_EQ(m->nq, 21);
  EXPECT_EQ(m->nv, 20);
  EXPECT_EQ(m->nu, 14);
  EXPECT_EQ(m->njnt, 15);
  EXPECT_EQ(m->jnt_type[0], mjJNT_FREE);
  EXPECT_STREQ(mj_id2name(m, mjOBJ_JOINT, 0), "root");
  EXPECT_STREQ(mj_id2name(m, mjOBJ_BODY, m->jnt_bodyid[0]), "torso");
}

// 6 + 2 x (0.80187 + 0.79036 + 1.201702 + 0.197026 + 0.83551 + 0.3485 + 0.12898) = 14.6079 kg.
TEST_F(AdamModel, TotalMass) { EXPECT_NEAR(mj_getTotalmass(model_.get()), 14.61, 0.005); }

// Joint order fixes the qpos layout: hinge k sits at qpos[7 + k], qvel[6 + k].
TEST_F(AdamModel, JointOrderAndLimits) {
  const mjModel* m = model_.get();
  for (size_t k = 0; k < kJoints.size(); ++k) {
    const int j = id(m, mjOBJ_JOINT, kJoints[k].name);
    ASSERT_GE(j, 0);
    SCOPED_TRACE(kJoints[k].name);
    EXPECT_EQ(j, static_cast<int>(k) + 1);
    EXPECT_EQ(m->jnt_type[j], mjJNT_HINGE);
    EXPECT_EQ(m->jnt_qposadr[j], 7 + static_cast<int>(k));
    EXPECT_EQ(m->jnt_dofadr[j], 6 + static_cast<int>(k));
    EXPECT_TRUE(m->jnt_limited[j]);
    EXPECT_NEAR(m->jnt_range[2 * j], kJoints[k].lo, 1e-9);
    EXPECT_NEAR(m->jnt_range[2 * j + 1], kJoints[k].hi, 1e-9);
    EXPECT_EQ(m->dof_damping[m->jnt_dofadr[j]], 0.0);
    EXPECT_LE(m->dof_armature[m->jnt_dofadr[j]], 0.01);
  }
}

// One motor per joint, same name and order, gear 1, |u| <= 33.5 N m.
TEST_F(AdamModel, Actuators) {
  const mjModel* m = model_.get();
  for (size_t k = 0; k < kJoints.size(); ++k) {
    SCOPED_TRACE(kJoints[k].name);
    const int a = static_cast<int>(k);
    EXPECT_STREQ(mj_id2name(m, mjOBJ_ACTUATOR, a), kJoints[k].name);
    EXPECT_EQ(m->actuator_trntype[a], mjTRN_JOINT);
    EXPECT_EQ(m->actuator_trnid[2 * a], id(m, mjOBJ_JOINT, kJoints[k].name));
    EXPECT_DOUBLE_EQ(m->actuator_gear[6 * a], 1.0);
    EXPECT_TRUE(m->actuator_ctrllimited[a]);
    EXPECT_DOUBLE_EQ(m->actuator_ctrlrange[2 * a], -33.5);
    EXPECT_DOUBLE_EQ(m->actuator_ctrlrange[2 * a + 1], 33.5);
  }
}

TEST_F(AdamModel, SitesAndSensors) {
  const mjModel* m = model_.get();
  for (const char* s : {"left_foot", "right_foot", "left_hand", "right_hand", "imu"}) {
    EXPECT_GE(mj_name2id(m, mjOBJ_SITE, s), 0) << s;
  }
  for (const char* s : {"imu_acc", "imu_gyro", "imu_quat", "torso_pos", "torso_vel"}) {
    EXPECT_GE(mj_name2id(m, mjOBJ_SENSOR, s), 0) << s;
  }
  // The IMU sits at the torso origin.
  const int imu = id(m, mjOBJ_SITE, "imu");
  EXPECT_EQ(m->site_bodyid[imu], id(m, mjOBJ_BODY, "torso"));
  EXPECT_NEAR(Eigen::Map<const Eigen::Vector3d>(m->site_pos + 3 * imu).norm(), 0.0, 1e-12);
}

// Foot spheres: radius 0.02, centred 0.02 m above the foot site in the shin; condim 4.
TEST_F(AdamModel, FootContactGeometry) {
  const mjModel* m = model_.get();
  for (const std::string side : {"left", "right"}) {
    SCOPED_TRACE(side);
    const int g = id(m, mjOBJ_GEOM, side + "_foot_contact");
    const int s = id(m, mjOBJ_SITE, side + "_foot");
    const int shin = id(m, mjOBJ_BODY, side + "_shin");
    EXPECT_EQ(m->geom_type[g], mjGEOM_SPHERE);
    EXPECT_DOUBLE_EQ(m->geom_size[3 * g], 0.02);
    EXPECT_EQ(m->geom_bodyid[g], shin);
    EXPECT_EQ(m->site_bodyid[s], shin);
    EXPECT_EQ(m->geom_condim[g], 4);
    EXPECT_GT(m->geom_priority[g], m->geom_priority[floor_]);
    const Eigen::Vector3d d = Eigen::Map<const Eigen::Vector3d>(m->geom_pos + 3 * g) -
                              Eigen::Map<const Eigen::Vector3d>(m->site_pos + 3 * s);
    EXPECT_NEAR((d - Eigen::Vector3d(0, 0, 0.02)).norm(), 0.0, 1e-12);
  }
}

// Zero configuration (PARAMETERS.md, "derived figures"), tolerance 1e-6 m:
//   foot 0.13 + 0.056 + 0.02325 + 0.25 + 0.25 = 0.70925 m below the torso origin;
//   foot lateral offset 0.047 + 0.04175 - 0.0275 + 0.021 = 0.08225 m from the torso's
//   mid-plane (the sum starts at the torso, so it is 0.03525 m outboard of the hip-yaw axis),
//   feet 0.1645 m apart; thigh and shin 0.25 m long along the leg (z); the thigh's 0.021 m
//   sideways step at the knee is not part of its length.
TEST_F(AdamModel, ZeroConfigurationKinematics) {
  const mjModel* m = model_.get();
  mjData* d = data_.get();
  mj_resetData(m, d);
  mj_forward(m, d);
  const Eigen::Vector3d torso = bodyPos(m, d, "torso");
  const Eigen::Vector3d lf = sitePos(m, d, "left_foot") - torso;
  const Eigen::Vector3d rf = sitePos(m, d, "right_foot") - torso;
  const double tol = 1e-6;
  EXPECT_NEAR(lf.z(), -0.70925, tol);
  EXPECT_NEAR(rf.z(), -0.70925, tol);
  EXPECT_NEAR(lf.y(), 0.08225, tol);
  EXPECT_NEAR(rf.y(), -0.08225, tol);
  EXPECT_NEAR(lf.y() - rf.y(), 0.1645, tol);
  EXPECT_NEAR(lf.x(), rf.x(), tol);
  // Relative to the hip-yaw axis (vertical, through the hip_yaw_link origin).
  EXPECT_NEAR(lf.y() - (bodyPos(m, d, "left_hip_yaw_link") - torso).y(), 0.03525, tol);
  EXPECT_NEAR(rf.y() - (bodyPos(m, d, "right_hip_yaw_link") - torso).y(), -0.03525, tol);

  for (const std::string side : {"left", "right"}) {
    SCOPED_TRACE(side);
    const Eigen::Vector3d hip = bodyPos(m, d, side + "_thigh");
    const Eigen::Vector3d knee = bodyPos(m, d, side + "_shin");
    const Eigen::Vector3d foot = sitePos(m, d, side + "_foot");
    EXPECT_NEAR(hip.z() - knee.z(), 0.25, tol);
    EXPECT_NEAR((knee - foot).norm(), 0.25, tol);
    EXPECT_NEAR(std::abs(knee.y() - hip.y()), 0.021, tol);
    // The hand point is 0.18 m below the elbow axis.
    EXPECT_NEAR((bodyPos(m, d, side + "_forearm") - sitePos(m, d, side + "_hand")).norm(), 0.18,
                tol);
  }
}

// Mirror property: every left body has a right twin with the same mass, the COM mirrored in
// y, and the same principal inertias (tolerance 1e-12, the numbers are typed identically).
TEST_F(AdamModel, LeftRightMirror) {
  const mjModel* m = model_.get();
  int pairs = 0;
  for (int b = 0; b < m->nbody; ++b) {
    const std::string name = mj_id2name(m, mjOBJ_BODY, b);
    if (name.rfind("left_", 0) != 0) continue;
    const std::string twin = "right_" + name.substr(5);
    const int r = id(m, mjOBJ_BODY, twin);
    ASSERT_GE(r, 0);
    SCOPED_TRACE(name);
    ++pairs;
    EXPECT_DOUBLE_EQ(m->body_mass[b], m->body_mass[r]);
    EXPECT_NEAR(m->body_ipos[3 * b + 0], m->body_ipos[3 * r + 0], 1e-12);
    EXPECT_NEAR(m->body_ipos[3 * b + 1], -m->body_ipos[3 * r + 1], 1e-12);
    EXPECT_NEAR(m->body_ipos[3 * b + 2], m->body_ipos[3 * r + 2], 1e-12);
    EXPECT_NEAR(m->body_pos[3 * b + 1], -m->body_pos[3 * r + 1], 1e-12);
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(m->body_inertia[3 * b + k], m->body_inertia[3 * r + k], 1e-12);
    }
  }
  EXPECT_EQ(pairs, 7);
}

// The stand keyframe: feet within 1 cm of the ground, and no contact other than foot-floor.
TEST_F(AdamModel, StandKeyframe) {
  const mjModel* m = model_.get();
  mjData* d = data_.get();
  const int key = id(m, mjOBJ_KEY, "stand");
  ASSERT_GE(key, 0);
  mj_resetDataKeyframe(m, d, key);
  mj_forward(m, d);
  EXPECT_NEAR(d->qpos[2], 0.6844, 1e-12);
  for (const char* foot : {"left_foot", "right_foot"}) {
    const double z = sitePos(m, d, foot).z();
    EXPECT_GE(z, -1e-3) << foot;
    EXPECT_LE(z, 0.01) << foot;
  }
  for (int c = 0; c < d->ncon; ++c) {
    const mjContact& con = d->contact[c];
    const int other = con.geom1 == floor_ ? con.geom2 : con.geom1;
    EXPECT_TRUE(con.geom1 == floor_ || con.geom2 == floor_);
    EXPECT_TRUE(isFootGeom(m, other)) << mj_id2name(m, mjOBJ_GEOM, other);
  }
}

// Dropped from "stand" with zero torques, the robot collapses: during the first 0.3 s every
// contact is with the floor (robot geoms never touch each other) and the torso goes down; within
// 3 s a non-foot geom touches the floor, which is how a fall is detected.
TEST_F(AdamModel, DropWithZeroTorqueFallsAndHitsFloor) {
  const mjModel* m = model_.get();
  mjData* d = data_.get();
  mj_resetDataKeyframe(m, d, id(m, mjOBJ_KEY, "stand"));
  mju_zero(d->ctrl, m->nu);
  const double z0 = d->qpos[2];
  const int steps03 = static_cast<int>(std::lround(0.3 / m->opt.timestep));
  const int steps3 = static_cast<int>(std::lround(3.0 / m->opt.timestep));
  bool allWithFloor = true;
  double fallTime = -1.0;
  for (int i = 0; i < steps3 && fallTime < 0; ++i) {
    mj_step(m, d);
    for (int c = 0; c < d->ncon; ++c) {
      const mjContact& con = d->contact[c];
      if (con.geom1 != floor_ && con.geom2 != floor_) allWithFloor = false;
      const int other = con.geom1 == floor_ ? con.geom2 : con.geom1;
      if (!isFootGeom(m, other) && fallTime < 0) fallTime = d->time;
    }
    if (i + 1 == steps03) {
      EXPECT_LT(d->qpos[2], z0 - 0.01) << "torso did not fall in 0.3 s";
      EXPECT_LT(fallTime, 0.0) << "non-foot contact already at t = " << fallTime;
    }
    ASSERT_TRUE(std::isfinite(d->qpos[2]));
  }
  EXPECT_TRUE(allWithFloor);
  EXPECT_GT(fallTime, 0.0) << "no non-foot geom touched the floor within 3 s";
}

class FiveLinkFixture : public ::testing::Test {
 protected:
  ModelPtr model_ = loadModel(kFiveLink);
};

TEST_F(FiveLinkFixture, Dimensions) {
  const mjModel* m = model_.get();
  ASSERT_NE(m, nullptr);
  EXPECT_EQ(m->nq, 7);
  EXPECT_EQ(m->nv, 7);
  EXPECT_EQ(m->nu, 4);
  const char* joints[] = {"base_x",    "base_z",   "base_pitch", "left_hip",
                          "left_knee", "right_hip", "right_knee"};
  for (int j = 0; j < 7; ++j) EXPECT_EQ(mj_name2id(m, mjOBJ_JOINT, joints[j]), j) << joints[j];
  for (const char* s : {"left_foot", "right_foot"}) EXPECT_GE(mj_name2id(m, mjOBJ_SITE, s), 0);
  for (int b = 1; b < m->nbody; ++b) EXPECT_GT(m->body_mass[b], 0.1) << b;
}

// The awkward features the dynamics tests rely on are really there.
TEST_F(FiveLinkFixture, AwkwardFeatures) {
  const mjModel* m = model_.get();
  ASSERT_NE(m, nullptr);
  // Welded, massive child body of the torso.
  const int battery = mj_name2id(m, mjOBJ_BODY, "battery");
  const int torso = mj_name2id(m, mjOBJ_BODY, "torso");
  ASSERT_GE(battery, 0);
  EXPECT_EQ(m->body_jntnum[battery], 0);
  EXPECT_EQ(m->body_parentid[battery], torso);
  EXPECT_EQ(m->body_weldid[battery], torso);
  EXPECT_GT(m->body_mass[battery], 0.1);
  // Non-zero reference angle, off-origin anchor, armature, rotated site.
  EXPECT_NE(m->qpos0[m->jnt_qposadr[mj_name2id(m, mjOBJ_JOINT, "left_knee")]], 0.0);
  const int rhip = mj_name2id(m, mjOBJ_JOINT, "right_hip");
  EXPECT_GT(Eigen::Map<const Eigen::Vector3d>(m->jnt_pos + 3 * rhip).norm(), 0.0);
  EXPECT_GT(m->dof_armature[m->jnt_dofadr[mj_name2id(m, mjOBJ_JOINT, "left_hip")]], 0.0);
  const int rfoot = mj_name2id(m, mjOBJ_SITE, "right_foot");
  EXPECT_LT(std::abs(m->site_quat[4 * rfoot]), 1.0 - 1e-6);
}

}  // namespace
