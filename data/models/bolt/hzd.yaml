# Optimiser options for Bolt (hzdhlip gait/library --config; keys: docs/hzd.md): the defaults
# with Bolt's step width (its standing feet are 0.11 m apart), COM height (0.25 m standing),
# torque bound and step period, and an upright base.
# The period is ADAM's 0.25 s scaled to Bolt's pendulum: the H-LIP's time constant
# sqrt(z0 / g) is 0.153 s for Bolt and 0.247 s for ADAM, so 0.25 s x 0.153 / 0.247 = 0.155 s.
# Over one step a state the step law did not predict (Bolt's legs are half its mass) grows by
# cosh(T sqrt(g / z0)): 1.56 for ADAM at 0.25 s, 2.65 for Bolt at 0.25 s, 1.59 at 0.16 s.
# With 0.25 s Bolt's forward speed swings by about ±0.2 m/s from step to step, in place too,
# and walking forward it falls; with 0.16 s it tracks the command (README.md).
# The bounds on the base's pitch: without them the optimiser leans Bolt's base by -0.44 rad
# (within the default |pitch| <= 0.5), and on those gaits Bolt falls after five steps.
# The bundled data/gaits/bolt_library.yaml is made with these options (README.md).
step_width: 0.11
z0: 0.23
period: 0.16
torque_limit: 2.7
max_step_length: 0.15
min_foot_separation: 0.06
torso_pitch_min: -0.1
torso_pitch_max: 0.1
