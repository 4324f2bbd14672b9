# Lateral push while walking in place: 60 N to the left on the torso for 0.1 s at
# t = 5.2 s (just after the touchdown that starts a right stance, at 5.197 s with the
# bundled controller), the paper's push-recovery experiment (recovered within 4 steps there). The
# bundled controller recovers it in 4 steps; over 12 phases and both directions it takes
# 3-6 steps (16 of 24 within 4) and never falls. The phase x direction sweep is
# data/sweeps/push_lateral.yaml; the table is in docs/controller.md ("Push recovery").
duration: 10.0
command:
  - [0.0, 0.0, 0.0, 0.0]
pushes:
  - {t: 5.2, force: [0, 60, 0], duration: 0.1}
terrain: {type: flat}
estimator: truth
seed: 0
