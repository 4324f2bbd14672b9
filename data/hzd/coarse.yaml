# Coarse optimiser options (4 Hermite-Simpson intervals, degree-4 Beziers): the bundled
# data/gaits/adam_library.yaml was built with
#   hzdhlip library --vx=-0.3:0.1:0.5 --config data/hzd/coarse.yaml --out data/gaits/adam_library.yaml
# (about 7 minutes on 2 busy cores), then extended to 1.2 m/s (max_step_length) with
#   hzdhlip library --vx=0.6:0.1:1.2 --init data/gaits/adam_library.yaml --config data/hzd/coarse.yaml \
#       --out data/gaits/adam_library.yaml
# (about 6 minutes), and to -0.5 m/s with
#   hzdhlip library --vx=-0.5:0.1:-0.4 --init data/gaits/adam_library.yaml --config data/hzd/coarse.yaml \
#       --out data/gaits/adam_library.yaml
# (about 1 s). Keys: docs/hzd.md.
intervals: 4
cot_smoothing: 0.1       # the CoT's smoothed |power| of the bundled library's gaits (the default 0
                         # charges it exactly and solves 2-3x faster: docs/hzd.md)
bezier_degree: 4
lbfgs_memory: 6
max_iterations: 1500
