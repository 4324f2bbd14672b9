# Each uneven-ground mechanism of the default controller switched off in turn, on the bundled
# rough-terrain scenario (up to 0.11 m) and the held-out seeds 7000-7019, which no setting was
# chosen on: what each one is worth where it was not tuned (docs/results.md, "Each mechanism
# on held-out seeds"). The first value is the defaults.
#   hzdhlip eval data/sweeps/ablation_rough_heldout.yaml --jobs 2 --json
scenario: ../scenarios/rough_terrain.yaml
repeats: 1
# Crossed: no fall, and the torso beyond the pile's far edge (x >= 5.6 m) within its sides.
success_region: {x: [5.6, 50.0], y: [-0.8, 0.8]}
axes:
  - name: switched_off
    key: controller
    values:
      - {}                                                                  # none: the defaults
      - {heading: {follow: {rate: 0}, course_hold: 0}}                      # heading follow and course hold
      - {touchdown: {height_transition: {com_phase: 0, swing_phase: 0}}}    # the height transition
      - {swing: {clearance: 0}}                                             # the swing clearance
      - {stepping: {reach: 0}}                                              # the sagittal reach
  - {name: seed, key: seed, values: [7000, 7001, 7002, 7003, 7004, 7005, 7006, 7007, 7008, 7009, 7010, 7011, 7012, 7013, 7014, 7015, 7016, 7017, 7018, 7019]}
