# Rough terrain (the paper's Sec. V-B): walk at 0.2 m/s over an unstructured pile of mats up
# to 0.11 m high, with the state estimated from simulated IMU and motion capture by the
# error-state Kalman filter. The controller is blind to the terrain.
duration: 20.0
command:
  - [0.0, 0.0, 0.0, 0.0]
  - [2.0, 0.2, 0.0, 0.0]
terrain: {type: rough, max_height: 0.11}
estimator: kalman
seed: 0
