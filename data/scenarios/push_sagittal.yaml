# Sagittal push while walking in place: 60 N forward on the torso for 0.1 s at t = 5.0 s.
# The phase and direction are swept in data/sweeps/push_sagittal.yaml.
duration: 10.0
command:
  - [0.0, 0.0, 0.0, 0.0]
pushes:
  - {t: 5.0, force: [60, 0, 0], duration: 0.1}
terrain: {type: flat}
estimator: truth
seed: 0
