<!--
  ADAM on a flat floor: the default simulation scene of the project.

  Integrator: Euler (MuJoCo's semi-implicit Euler) at 1 ms, the rate of the hardware's
  off-board controller at its fastest. The robot has no joint damping, so the implicit
  integrator would buy nothing here; the small armature in adam.xml keeps the light arm links
  stable under stiff PD gains.

  Terrain geoms added to a scene must use contype="1" conaffinity="1" (see the collision
  scheme in adam.xml): then every robot geom touches them, and robot geoms never touch each
  other.
-->
<mujoco model="adam_scene">
  <include file="adam.xml"/>

  <option timestep="0.001" integrator="Euler"/>

  <statistic center="0 0 0.45" extent="1.2"/>

  <visual>
    <global offwidth="1920" offheight="1080" azimuth="90" elevation="-15"/>
    <headlight diffuse="0.6 0.6 0.6" ambient="0.3 0.3 0.3" specular="0 0 0"/>
    <quality shadowsize="4096"/>
    <rgba haze="0.15 0.25 0.35 1"/>
  </visual>

  <asset>
    <texture name="skybox" type="skybox" builtin="gradient" rgb1="0.3 0.5 0.7" rgb2="0 0 0"
             width="512" height="3072"/>
    <texture name="grid" type="2d" builtin="checker" mark="edge" rgb1="0.2 0.3 0.4"
             rgb2="0.1 0.2 0.3" markrgb="0.8 0.8 0.8" width="300" height="300"/>
    <material name="grid" texture="grid" texrepeat="5 5" texuniform="true" reflectance="0.2"/>
  </asset>

  <worldbody>
    <light name="sun" pos="0 0 3.5" dir="0 0 -1" directional="true" castshadow="true"/>
    <geom name="floor" type="plane" size="0 0 0.05" material="grid" contype="1" conaffinity="1"
          condim="3"/>
    <!-- Side view from 2.5 m. A world-body camera in trackcom mode keeps a constant offset
         from the centre of mass of the whole model, which is the robot's (the floor is
         static), and keeps its orientation: it follows the walking robot, seen from its right side. -->
    <camera name="track" mode="trackcom" pos="0 -2.5 0.85" xyaxes="1 0 0 0 0.15 1"/>
  </worldbody>

  <!-- Standing posture of PARAMETERS.md: hip pitch -0.4, knee 0.7, arms at zero.
       qpos = root (x y z, qw qx qy qz), left leg, right leg, left arm, right arm. -->
  <keyframe>
    <key name="stand"
         qpos="0 0 0.6844  1 0 0 0
               0 0 -0.4 0.7
               0 0 -0.4 0.7
               0 0 0
               0 0 0"/>
  </keyframe>
</mujoco>
