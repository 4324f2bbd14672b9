# Default options of the HZD gait optimiser (hzdhlip gait / hzdhlip library) for ADAM.
# Every key is documented in docs/hzd.md; keys left out keep the built-in defaults.
intervals: 10            # Hermite-Simpson intervals (21 nodes)
bezier_degree: 5
coarse_intervals: 4       # cold starts: first the gait at 4 intervals, degree 4 (docs/hzd.md)
coarse_bezier_degree: 4
period: 0.25             # T_S [s]
step_width: 0.165        # W [m]
z0: 0.60                 # nominal COM height [m]
vy: 0.0
swing_clearance: 0.04    # [m] at mid-step
touchdown_velocity: 0.05 # [m/s] downward at least
touchdown_angle: 0.2      # [rad] the swing foot lands at least this steep (docs/hzd.md)
min_foot_separation: 0.10
max_step_length: 0.30
com_height_tolerance: 0.01
com_flow_tolerance: 0.03
friction: 0.6
torque_limit: 33.5
weight_torque: 1.0
weight_cot: 1.0
cot_smoothing: 0.0       # the CoT's |power| exactly (split power variables; docs/hzd.md)
max_iterations: 3000
tolerance: 1.0e-6
acceptable_tolerance: 1.0e-3
constraint_tolerance: 1.0e-6  # = max_violation: IPOPT stops where the gait is accepted
max_violation: 1.0e-6
hessian: exact           # or limited-memory (quasi-Newton, lbfgs_memory pairs)
lbfgs_memory: 20
linear_solver: mumps
mumps_pivot_order: 3     # SCOTCH: 6x less CPU per iteration than METIS at this size (docs/hzd.md)
mu_strategy: monotone
mu_init: 0.1             # cold starts; 1e-3: half the iterations of one cold gait (docs/hzd.md)
warm_mu_init: 1.0e-4        # warm starts with the neighbour's multipliers (library)
init_mu_init: 1.0e-2        # starts from a gait without multipliers (--init, the coarse stage)
warm_mu_strategy: adaptive    # or monotone: re-solves from a close gait in a few iterations (docs/hzd.md)
