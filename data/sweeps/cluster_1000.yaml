# 1000 short runs for checking that a sweep split into shards (or killed and resumed) gives
# the table of one process (docs/cluster.md): 1 s of walking in place with a lateral push
# of 0-450 N at one of 10 phases, 10 seeds each.
#   hzdhlip eval data/sweeps/cluster_1000.yaml --jobs 2 --out one.csv
scenario:
  duration: 1.0
  command: [[0, 0, 0, 0]]
  pushes:
    - {t: 0.4, force: [0, 60, 0], duration: 0.1}
repeats: 10
axes:
  - {name: fy, key: pushes.0.force.1, values: [0, 50, 100, 150, 200, 250, 300, 350, 400, 450]}
  - {name: t, key: pushes.0.t, values: [0.3, 0.33, 0.36, 0.39, 0.42, 0.45, 0.48, 0.51, 0.54, 0.57]}
