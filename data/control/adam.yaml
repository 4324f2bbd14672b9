# Controller settings for ADAM (keys: docs/controller.md). Same values as the built-in
# defaults (defaultControllerConfig()). Tuned in MuJoCo on the HZD library
# data/gaits/adam_library.yaml (docs/controller.md, "Tuning").
gain: deadbeat
step_filter_time: 0.01
step_integral_gain: 0.1   # sagittal integral action on the pre-impact v_x error
step_integral_gain_y: 0.1 # frontal integral action on the pre-impact outward COM offset
step_time_adaptation: 0.3 # the H-LIP's step time follows the measured touchdown phase
gain_scale_y: [1.15, 0.75] # frontal deadbeat gain scaled (fitted to the 12-phase lateral push sweep)
swing_leg_ik: measured_base  # the swing foot placed from the measured base, not the torso's target
swing_leg_yaw_follow: 1.0    # ... but turned with a torso yaw error beyond 0.2 rad (yaw runaway)
swing_leg_yaw_deadband: 0.2
swing_leg_yaw_turn_rate: 0.02  # ... a deadband that shrinks to 0.2 / (1 + |yaw rate cmd| / 0.02) when turning
swing_z_end_offset: -0.004  # swing_z lowered in proportion to the phase (-4 mm at the end)
step_x_max: 0.25
step_y_min: 0.03
step_y_max: 0.45
min_phase: 0.75
max_phase: 1.25
arm_yaw_gain: 3.0
gravity_compensation: true
stance_gains: {hip_yaw: [60, 1.5], hip_roll: [400, 6], hip_pitch: [400, 6], knee_pitch: [400, 6]}
swing_gains: {hip_yaw: [60, 1.5], hip_roll: [150, 3], hip_pitch: [150, 3], knee_pitch: [150, 3]}
default_gain: [40, 1.0]
