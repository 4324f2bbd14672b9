# Optimiser options for Bolt (hzdhlip gait/library --config; keys: docs/hzd.md): the defaults
# with Bolt's step width (its standing feet are 0.11 m apart), COM height (0.25 m standing)
# and torque bound. The bundled data/gaits/bolt_library.yaml is made with them (README.md).
step_width: 0.11
z0: 0.23
torque_limit: 2.7
max_step_length: 0.15
min_foot_separation: 0.06
