# Lateral push while walking in place, with the Kalman estimator in the loop (simulated
# VN-100 IMU and Optitrack motion capture; defaults in docs/scenario-format.md). At this
# phase (just after a left-stance touchdown) it takes 5 steps, as with the true state; over
# 12 phases with the estimator 13 of 24 pushes are recovered within 4 (docs/controller.md).
duration: 10.0
command:
  - [0.0, 0.0, 0.0, 0.0]
pushes:
  - {t: 5.0, force: [0, 60, 0], duration: 0.1}
terrain: {type: flat}
estimator: kalman
seed: 0
