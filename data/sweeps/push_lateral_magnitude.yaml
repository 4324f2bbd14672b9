# Lateral push magnitude x direction x phase while walking in place: 0.1 s pushes of
# 20-100 N (impulses 2-10 N s) to either side, at 6 times spread over one step (a left
# stance 4.90-5.12 s, a right stance 5.12-5.35 s). `group_by` pools the phases per force:
# the largest impulse recovered in >= 90 % of the runs is read off the "by fy" table.
# A run succeeds when the robot does not fall and the push is recovered (pre-impact H-LIP
# error under 0.02 m / 0.1 m/s at two consecutive impacts) before the run ends (5 s after
# the push, ~22 steps); docs/scenario-format.md, "Sweeps".
scenario: ../scenarios/push_lateral.yaml
repeats: 1
axes:
  - {name: fy, key: pushes.0.force.1, values: [-100, -80, -60, -40, -20, 20, 40, 60, 80, 100]}
  - {name: t, key: pushes.0.t, values: [5.0, 5.042, 5.083, 5.125, 5.167, 5.208]}
group_by: [fy]
