# Optimiser options for gaits shaped for unknown ground (keys: docs/hzd.md, "Gaits for
# unknown ground"): the defaults of data/hzd/default.yaml (10 intervals, degree 5) plus a
# swing foot at least 7 cm up over the middle of the step and a landing from above (the foot
# within 3 cm of its landing point over the last 20 % of the step). A library of them:
#   hzdhlip library --vx=-0.3:0.1:0.8 --config data/hzd/terrain.yaml --out lib.yaml --json
# (12 gaits, about 25 s). The shin's lean bound (`shin:`) is not among them: with the knees
# bending forward it is infeasible at z0 = 0.6 m (docs/hzd.md).
intervals: 10
cot_smoothing: 0.1       # the CoT's smoothed |power|: warm starts of a library solve 2-3x faster
                         # than with the exact one, cold starts slower (docs/hzd.md)
bezier_degree: 5
swing_clearance: 0.07
clearance_from: 0.3
clearance_to: 0.7
touchdown_approach: {phase: 0.8, height: 0.04, reach: 0.03}
