# Optimiser options for Bolt (hzdhlip gait/library --config; keys: docs/hzd.md): the defaults
# with Bolt's step width (its standing feet are 0.11 m apart), COM height (0.25 m standing)
# and torque bound, and an upright base: without the bounds on its pitch the optimiser leans
# Bolt's base by -0.44 rad (within the default |pitch| <= 0.5), and on those gaits Bolt fell
# after five steps in place; on upright ones it walks in place. The bundled
# data/gaits/bolt_library.yaml is made with these options (README.md).
step_width: 0.11
z0: 0.23
torque_limit: 2.7
max_step_length: 0.15
min_foot_separation: 0.06
torso_pitch_min: -0.1
torso_pitch_max: 0.1
