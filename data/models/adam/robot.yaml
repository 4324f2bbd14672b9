# ADAM for hzdhlip: what the MuJoCo model does not say. Keys: docs/robot-config.md.
model: scene.xml
library: ../../gaits/adam_library.yaml      # the default HZD gait library (hzdhlip library)
controller: ../../control/adam.yaml         # the default controller settings
torso_body: torso
feet:
  left: {site: left_foot, geom: left_foot_contact}
  right: {site: right_foot, geom: right_foot_contact}
mirror:
  left_prefix: left_
  right_prefix: right_
  negate: [hip_yaw, hip_roll, shoulder_yaw]
standing:
  base: [0, 0, 0.6844, 0, 0, 0]
  joints: {left_hip_pitch: -0.4, left_knee_pitch: 0.7, right_hip_pitch: -0.4, right_knee_pitch: 0.7}
# The simulation's thresholds: a fall when the torso origin is below 0.35 m (it is at
# 0.68 m standing, about 0.645 m walking); a foot switch on above 10 N (7 % of the weight).
fall_height: 0.35
foot_contact_force: 10
