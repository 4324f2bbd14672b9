# Optimiser options for gaits made for unknown ground (issue 17; keys: docs/hzd.md): the
# defaults of data/hzd/default.yaml (10 intervals, degree 5) plus a swing foot at least 7 cm
# up over the middle of the step, a landing from above, a landing shin no further forward
# than vertical, both shins 1 cm above the ground at every node, and a torso pitch in
# [-0.1, 0.35] rad. data/gaits/adam_library_terrain.yaml was built with
#   hzdhlip library --vx=-0.3:0.1:0.8 --config data/hzd/terrain.yaml --out lib.yaml --json
#   hzdhlip library --vx=-0.5:0.1:1.0 --init lib.yaml --config data/hzd/terrain.yaml \
#       --out data/gaits/adam_library_terrain.yaml --json
# (docs/results.md "Gait generation": CPU times, iterations, closed-loop figures).
intervals: 10
cot_smoothing: 0.1       # the CoT's smoothed |power| of the bundled library's gaits (the default 0
                         # charges it exactly and solves 2-3x faster: docs/hzd.md)
bezier_degree: 5
swing_clearance: 0.07
clearance_from: 0.3
clearance_to: 0.7
touchdown_approach: {phase: 0.8, height: 0.04, reach: 0.03}
shin: {max_lean: 0.0, lean_phase: 0.7, ground_clearance: 0.01}
torso_pitch_min: -0.1
torso_pitch_max: 0.35
