# Rough terrain (the paper's Sec. V-B): walk at 0.2 m/s over an unstructured pile of rubber
# mats up to 0.11 m high, with the state estimated from simulated IMU and motion capture by
# the error-state Kalman filter. The controller is blind to the terrain.
#
# The mats are 1-2 cm thick here (typical rubber floor mats; the paper gives only the pile's
# 0.11 m maximum). On this pile the path rises at most to about 3-5 cm: `hzdhlip sim --json`
# reports the highest foothold of a run as max_foothold_height. With the generator's default
# 2-4 cm mats the landing shin catches mat edges and the pile is NOT crossed
# (data/sweeps/rough_terrain_thick_mats.yaml; docs/results.md "Terrain"). A taller pile of
# the same mats (terrain.stacking 0.5, data/sweeps/rough_terrain_stacked.yaml) is crossed on
# 10 of 20 seeds only, and a hill of them whose top is at 0.10-0.11 m (terrain.layout mound,
# data/sweeps/rough_terrain_mound.yaml) on 5 of 20.
#
# For unknown terrain the controller lifts the swing foot 3 cm higher mid-step, keeps
# lowering it (0.5 m/s) after the nominal end of the step until it lands (a step down),
# accepts a touchdown from tau = 0.6 on (a step up), holds a foot that is still far from its
# step (touchdown hold), lets the swing foot's height follow the torso's tilt as the
# whole-body IK has it (swing.measured_axes z = 0), and carries the COM and swing-height
# references over a change of stance level, blending the jump out over the step
# (touchdown.height_transition; on the seeds 100-119 and 200-219 it was tuned on: 28 of 40 crossed
# without it, 39 with it). The point feet cannot stop the torso's yaw drift on this pile, so
# the heading frame follows the torso (heading.follow, 5 /s) and is turned back to the
# commanded course (heading.course_hold, 2 /s): on 720 seeds not tuned on it crosses 92 %. Without
# those two keys it crossed 163 of the fresh seeds 800-999, against 182 with them
# (docs/results.md "Terrain").
duration: 20.0
command:
  - [0.0, 0.0, 0.0, 0.0]
  - [2.0, 0.2, 0.0, 0.0]
terrain: {type: rough, max_height: 0.11, mat_thickness: [0.01, 0.02]}
estimator: kalman
mismatch: {}     # none (a sweep sets keys here, e.g. data/sweeps/rough_terrain_yaw_friction.yaml)
controller:
  swing: {clearance: 0.03, descent_speed: 0.5, hold: {gain: 0.3}, measured_axes: [1, 1, 0]}
  touchdown: {min_phase: 0.6, height_transition: {com_phase: 1.0, swing_phase: 0.8}}
  heading: {follow: {rate: 5}, course_hold: 2}
seed: 0
