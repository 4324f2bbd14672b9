# A small sweep for trying the cluster path (docs/cluster.md) and for the Slurm test
# (tests/slurm): lateral pushes of three sizes at two phases, 2.5 s walking in place,
# 12 runs of about half a second each. 40 N is recovered, 250 N and 600 N are not.
#   hzdhlip eval data/sweeps/cluster_smoke.yaml --slurm jobs/ --array-size 4 --submit
scenario:
  duration: 2.5
  command: [[0, 0, 0, 0]]
  pushes:
    - {t: 0.8, force: [0, 60, 0], duration: 0.1}
repeats: 2
axes:
  - {name: fy, key: pushes.0.force.1, values: [40, 250, 600]}
  - {name: t, key: pushes.0.t, values: [0.8, 0.9]}
