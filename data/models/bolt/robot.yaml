# Bolt (ODRI) for hzdhlip: what the MuJoCo model does not say. Keys: docs/robot-config.md.
model: scene.xml
library: ../../gaits/bolt_library.yaml   # hzdhlip library (README.md)
controller: controller.yaml   # untuned starting gains (README.md)
torso_body: base_link
feet:
  left: {site: FL_FOOT, geom: FL_FOOT}
  right: {site: FR_FOOT, geom: FR_FOOT}
mirror:
  left_prefix: FL_
  right_prefix: FR_
  negate: [HAA]
hip_yaw_joint: ''             # the legs have no yaw joint
standing:
  base: [0, 0, 0.2705, 0, 0, 0]
  joints: {FL_HAA: -0.3, FL_HFE: 0.785, FL_KFE: -1.571, FR_HAA: 0.3, FR_HFE: 0.785, FR_KFE: -1.571}
# The simulation's thresholds: a fall when the base is below 0.12 m (half its 0.25 m walking
# height); a foot switch on above 2 N (16 % of its 12.3 N weight).
fall_height: 0.12
foot_contact_force: 2
