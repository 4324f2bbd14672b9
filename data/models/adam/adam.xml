<!--
  ADAM, a point-foot humanoid (Caltech): the robot alone, to be included by a scene file
  (<include file="adam.xml"/>). Written for this project from the numbers in
  shared/robots/adam/PARAMETERS.md (offsets, axes, limits, masses, COMs, inertia tensors);
  no public model was copied. Units: m, kg, kg m^2, rad. Frames: x forward, y left, z up; at
  the zero configuration every body frame is aligned with the torso frame, and a body's
  frame origin is its joint axis origin.

  Degrees of freedom (qpos order, fixed by the order of the joints in this file):
    qpos[0:3]  root position, qpos[3:7] root quaternion (w x y z)    free joint "root"
    qpos[7:11]  left_hip_yaw  left_hip_roll  left_hip_pitch  left_knee_pitch
    qpos[11:15] right_hip_yaw right_hip_roll right_hip_pitch right_knee_pitch
    qpos[15:18] left_shoulder_yaw  left_shoulder_pitch  left_elbow_pitch
    qpos[18:21] right_shoulder_yaw right_shoulder_pitch right_elbow_pitch
  nq = 21, nv = 20, nu = 14 (one motor per hinge, same name and order as the joints).

  Right side: mirror image of the left in y (y of offsets and COMs negated, ixy and iyz
  negated); right hip yaw / hip roll limits mirrored as PARAMETERS.md lists them.

  Mass: every body carries an explicit <inertial>, and with the compiler's default
  inertiafromgeom="auto" MuJoCo then ignores that body's geoms for mass and inertia: the geoms
  below are shape only. Total mass 14.6079 kg (PARAMETERS.md: 14.61).

  Armature: every hinge has armature 0.005 kg m^2 (class "adam"), a small stand-in for rotor
  inertia. It is not in PARAMETERS.md; it is there for integration stability of the light
  arm links (elbow inertia about its axis is only ~0.0017 kg m^2) under stiff PD gains at a
  1 ms step. Joint damping and friction loss are 0. Anyone writing an independent dynamics
  model must add m->dof_armature to the diagonal of the mass matrix.

  Collision scheme (terrain files must follow it):
    robot geoms   contype="1" conaffinity="0"   (all of them, feet and body shapes)
    floor/terrain contype="1" conaffinity="1"
  MuJoCo makes a contact when (contype1 & conaffinity2) || (contype2 & conaffinity1), so every
  robot geom collides with the terrain, and no two robot geoms ever collide with each other.
  In normal walking only the two foot spheres touch the terrain; a contact of any other robot
  geom with the terrain means the robot fell.

  Feet: point feet. Site "<side>_foot" is the foot point, 0.25 m below the knee axis in the
  shin frame. The contact sphere "<side>_foot_contact" has radius 0.02 and is centred 0.02 m
  above the foot point, so its lowest point is the foot point on flat ground.
  Friction: condim="4" (sliding + torsional, no rolling friction), friction="1.0 0.003 0.0001":
    - sliding 1.0: the usual dry-contact value of the simulation, enough not to slip in the
      gaits used here;
    - torsional 0.003 m: the torsional coefficient is a length (yaw torque limit =
      0.003 m x normal force, ~0.44 N m at full body weight), i.e. the radius of a small
      contact patch. A rigid metal point has almost no patch, so the stance foot can slip in
      yaw, the practical problem the paper names;
    - no rolling friction (condim 4, the third value is unused): a point foot pivots freely.
  The foot spheres have priority="1", so their friction and condim are used whatever the
  terrain geom's own values are (MuJoCo would otherwise take the element-wise maximum).
-->
<mujoco model="adam">
  <compiler angle="radian" autolimits="true"/>

  <default>
    <default class="adam">
      <joint type="hinge" limited="true" armature="0.005" damping="0" frictionloss="0"/>
      <motor gear="1" ctrllimited="true" ctrlrange="-33.5 33.5"/>
      <!-- Shape geoms: collide with the terrain only (see the collision scheme above). -->
      <geom contype="1" conaffinity="0" condim="3" group="1" rgba="0.75 0.75 0.78 1"/>
      <site group="4" size="0.01" rgba="1 0.2 0.2 1"/>
      <default class="adam_dark">
        <geom rgba="0.25 0.27 0.3 1"/>
      </default>
      <default class="adam_foot">
        <geom type="sphere" size="0.02" contype="1" conaffinity="0" condim="4" priority="1"
              friction="1.0 0.003 0.0001" group="2" rgba="0.15 0.15 0.15 1"/>
      </default>
    </default>
  </default>

  <worldbody>
    <!-- Zero configuration: torso 0.72 m high, feet 0.011 m above the ground. -->
    <body name="torso" pos="0 0 0.72" childclass="adam">
      <freejoint name="root"/>
      <inertial pos="0 0 0" mass="6.000" fullinertia="0.032940 0.026016 0.014564 0 0 0"/>
      <site name="imu" pos="0 0 0" size="0.015"/>
      <geom name="torso" type="box" size="0.06 0.075 0.125" pos="0 0 0.015"/>
      <geom name="pelvis" class="adam_dark" type="box" size="0.05 0.07 0.025" pos="0 0 -0.11"/>
      <geom name="head" type="sphere" size="0.065" pos="0 0 0.175"/>

      <!-- Left leg -->
      <body name="left_hip_yaw_link" pos="0 0.047 -0.13">
        <joint name="left_hip_yaw" axis="0 0 1" range="-0.175 1.571"/>
        <inertial pos="-0.04376 0.03756 -0.056" mass="0.80187"
                  fullinertia="0.001127 0.000947 0.000798 -0.000131 0.000228 -0.000149"/>
        <geom name="left_hip_yaw_link" class="adam_dark" type="capsule" size="0.03"
              fromto="0 0 0 -0.0255 0.04175 -0.056"/>
        <body name="left_hip_roll_link" pos="-0.0255 0.04175 -0.056">
          <joint name="left_hip_roll" axis="1 0 0" range="-0.175 0.785"/>
          <inertial pos="0.04899 -0.05101 -0.01656" mass="0.79036"
                    fullinertia="0.000620 0.000973 0.000726 -0.000064 -0.000075 0.000024"/>
          <geom name="left_hip_roll_link" class="adam_dark" type="capsule" size="0.03"
                fromto="0 0 0 0.060 -0.0275 -0.02325"/>
          <body name="left_thigh" pos="0.060 -0.0275 -0.02325">
            <joint name="left_hip_pitch" axis="0 1 0" range="-0.873 0.873"/>
            <inertial pos="0.003462 0.043697 -0.041604" mass="1.201702"
                      fullinertia="0.008223 0.008083 0.001422 -0.000095 -0.000226 0.001134"/>
            <geom name="left_thigh" type="capsule" size="0.035" fromto="0 0 -0.01 0 0.021 -0.23"/>
            <body name="left_shin" pos="0 0.021 -0.250">
              <joint name="left_knee_pitch" axis="0 1 0" range="0 1.571"/>
              <inertial pos="0.000692 0 -0.100317" mass="0.197026"
                        fullinertia="0.001694 0.001701 0.000039 0 0.000016 0"/>
              <geom name="left_shin" type="capsule" size="0.018" fromto="0 0 0 0 0 -0.20"/>
              <geom name="left_foot_contact" class="adam_foot" pos="0 0 -0.23"/>
              <site name="left_foot" pos="0 0 -0.250"/>
            </body>
          </body>
        </body>
      </body>

      <!-- Right leg: the left leg mirrored in y -->
      <body name="right_hip_yaw_link" pos="0 -0.047 -0.13">
        <joint name="right_hip_yaw" axis="0 0 1" range="-1.571 0.175"/>
        <inertial pos="-0.04376 -0.03756 -0.056" mass="0.80187"
                  fullinertia="0.001127 0.000947 0.000798 0.000131 0.000228 0.000149"/>
        <geom name="right_hip_yaw_link" class="adam_dark" type="capsule" size="0.03"
              fromto="0 0 0 -0.0255 -0.04175 -0.056"/>
        <body name="right_hip_roll_link" pos="-0.0255 -0.04175 -0.056">
          <joint name="right_hip_roll" axis="1 0 0" range="-0.785 0.175"/>
          <inertial pos="0.04899 0.05101 -0.01656" mass="0.79036"
                    fullinertia="0.000620 0.000973 0.000726 0.000064 -0.000075 -0.000024"/>
          <geom name="right_hip_roll_link" class="adam_dark" type="capsule" size="0.03"
                fromto="0 0 0 0.060 0.0275 -0.02325"/>
          <body name="right_thigh" pos="0.060 0.0275 -0.02325">
            <joint name="right_hip_pitch" axis="0 1 0" range="-0.873 0.873"/>
            <inertial pos="0.003462 -0.043697 -0.041604" mass="1.201702"
                      fullinertia="0.008223 0.008083 0.001422 0.000095 -0.000226 -0.001134"/>
            <geom name="right_thigh" type="capsule" size="0.035" fromto="0 0 -0.01 0 -0.021 -0.23"/>
            <body name="right_shin" pos="0 -0.021 -0.250">
              <joint name="right_knee_pitch" axis="0 1 0" range="0 1.571"/>
              <inertial pos="0.000692 0 -0.100317" mass="0.197026"
                        fullinertia="0.001694 0.001701 0.000039 0 0.000016 0"/>
              <geom name="right_shin" type="capsule" size="0.018" fromto="0 0 0 0 0 -0.20"/>
              <geom name="right_foot_contact" class="adam_foot" pos="0 0 -0.23"/>
              <site name="right_foot" pos="0 0 -0.250"/>
            </body>
          </body>
        </body>
      </body>

      <!-- Left arm -->
      <body name="left_shoulder_yaw_link" pos="0 0.047 0.13">
        <joint name="left_shoulder_yaw" axis="0 0 1" range="-1.571 1.571"/>
        <inertial pos="0 0.00048 0.06448" mass="0.83551"
                  fullinertia="0.000900 0.001202 0.000543 0 0 0.000004"/>
        <geom name="left_shoulder_yaw_link" class="adam_dark" type="capsule" size="0.03"
              fromto="0 0 0.02 0 0.0263 0.075"/>
        <body name="left_upper_arm" pos="0 0.0263 0.075">
          <joint name="left_shoulder_pitch" axis="0 1 0" range="-3.142 3.142"/>
          <inertial pos="0 0.04587 -0.06272" mass="0.3485"
                    fullinertia="0.001911 0.001902 0.000189 0 0 -0.000156"/>
          <geom name="left_upper_arm" type="capsule" size="0.025" fromto="0 0.02 0 0 0.058 -0.15"/>
          <body name="left_forearm" pos="0 0.058 -0.170">
            <joint name="left_elbow_pitch" axis="0 1 0" range="-1.571 0"/>
            <inertial pos="0 0 -0.08948" mass="0.12898"
                      fullinertia="0.000668 0.000673 0.000015 0 0 0"/>
            <geom name="left_forearm" type="capsule" size="0.02" fromto="0 0 0 0 0 -0.16"/>
            <geom name="left_hand" class="adam_dark" type="sphere" size="0.025" pos="0 0 -0.18"/>
            <site name="left_hand" pos="0 0 -0.18"/>
          </body>
        </body>
      </body>

      <!-- Right arm: the left arm mirrored in y -->
      <body name="right_shoulder_yaw_link" pos="0 -0.047 0.13">
        <joint name="right_shoulder_yaw" axis="0 0 1" range="-1.571 1.571"/>
        <inertial pos="0 -0.00048 0.06448" mass="0.83551"
                  fullinertia="0.000900 0.001202 0.000543 0 0 -0.000004"/>
        <geom name="right_shoulder_yaw_link" class="adam_dark" type="capsule" size="0.03"
              fromto="0 0 0.02 0 -0.0263 0.075"/>
        <body name="right_upper_arm" pos="0 -0.0263 0.075">
          <joint name="right_shoulder_pitch" axis="0 1 0" range="-3.142 3.142"/>
          <inertial pos="0 -0.04587 -0.06272" mass="0.3485"
                    fullinertia="0.001911 0.001902 0.000189 0 0 0.000156"/>
          <geom name="right_upper_arm" type="capsule" size="0.025" fromto="0 -0.02 0 0 -0.058 -0.15"/>
          <body name="right_forearm" pos="0 -0.058 -0.170">
            <joint name="right_elbow_pitch" axis="0 1 0" range="-1.571 0"/>
            <inertial pos="0 0 -0.08948" mass="0.12898"
                      fullinertia="0.000668 0.000673 0.000015 0 0 0"/>
            <geom name="right_forearm" type="capsule" size="0.02" fromto="0 0 0 0 0 -0.16"/>
            <geom name="right_hand" class="adam_dark" type="sphere" size="0.025" pos="0 0 -0.18"/>
            <site name="right_hand" pos="0 0 -0.18"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <!-- Torque-controlled joints, 33.5 N m bound (PARAMETERS.md), same order as the joints. -->
  <actuator>
    <motor class="adam" name="left_hip_yaw" joint="left_hip_yaw"/>
    <motor class="adam" name="left_hip_roll" joint="left_hip_roll"/>
    <motor class="adam" name="left_hip_pitch" joint="left_hip_pitch"/>
    <motor class="adam" name="left_knee_pitch" joint="left_knee_pitch"/>
    <motor class="adam" name="right_hip_yaw" joint="right_hip_yaw"/>
    <motor class="adam" name="right_hip_roll" joint="right_hip_roll"/>
    <motor class="adam" name="right_hip_pitch" joint="right_hip_pitch"/>
    <motor class="adam" name="right_knee_pitch" joint="right_knee_pitch"/>
    <motor class="adam" name="left_shoulder_yaw" joint="left_shoulder_yaw"/>
    <motor class="adam" name="left_shoulder_pitch" joint="left_shoulder_pitch"/>
    <motor class="adam" name="left_elbow_pitch" joint="left_elbow_pitch"/>
    <motor class="adam" name="right_shoulder_yaw" joint="right_shoulder_yaw"/>
    <motor class="adam" name="right_shoulder_pitch" joint="right_shoulder_pitch"/>
    <motor class="adam" name="right_elbow_pitch" joint="right_elbow_pitch"/>
  </actuator>

  <!-- IMU on the torso origin (VN-100 class) and motion-capture-like torso pose/velocity. -->
  <sensor>
    <accelerometer name="imu_acc" site="imu"/>
    <gyro name="imu_gyro" site="imu"/>
    <framequat name="imu_quat" objtype="site" objname="imu"/>
    <framepos name="torso_pos" objtype="xbody" objname="torso"/>
    <framelinvel name="torso_vel" objtype="xbody" objname="torso"/>
  </sensor>
</mujoco>
