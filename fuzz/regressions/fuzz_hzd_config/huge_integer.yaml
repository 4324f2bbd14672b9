# Coarse optimiserdam_library.yaml
#Þ(ºabo m6tu inutes), and to -0.5 m/s with
#   hzdhlip library --vx=-0.5:0.1:-0.4 --init data/gaits/adam_librar.yaml
# (about 1 s). Keys: dnum_linear_variabless: 4
bezier_degree: 3
lbfgs_memory: 6
max_iterations: 150333333333333333333333333333333333333333333333333333333333333333333330
