# Rough terrain (the paper's Sec. V-B): walk at 0.2 m/s over an unstructured pile of mats up
# to 0.11 m high, with the state estimated from simulated IMU and motion capture by the
# error-state Kalman filter. The controller is blind to the terrain; for unknown terrain it
# lifts the swing foot 3 cm higher mid-step, keeps lowering it (0.5 m/s) after the nominal
# end of the step until it lands (a step down), accepts a touchdown from tau = 0.6 on (a step
# up), holds a foot that is still far from its step up (touchdown hold), and lets the swing
# foot's height follow the torso's tilt as the whole-body IK has it (swing_leg_measured_axes
# z = 0). (The heading follow of session 3 is no longer used here: it let the robot yaw away
# and walk off the side of the pile, which the sweep now counts as a failure.)
# NOT yet crossed: see docs/controller.md "Terrain".
duration: 20.0
command:
  - [0.0, 0.0, 0.0, 0.0]
  - [2.0, 0.2, 0.0, 0.0]
terrain: {type: rough, max_height: 0.11}
estimator: kalman
controller: {swing_z_clearance: 0.03, swing_z_descent_speed: 0.5, min_phase: 0.6, swing_z_hold_gain: 0.3,
             swing_leg_measured_axes: [1, 1, 0]}
seed: 0
