# Controller settings for Bolt: the defaults (docs/controller.md, tuned for ADAM) with gains
# for Bolt's joints (keyed by the name after FL_ / FR_), scaled down from ADAM's by the mass
# ratio (1.25 / 14.6 kg) and kept well inside the 2.7 N m bound; no arms, so no arm swing
# against yaw. Not tuned further: on its gait library (0.16 s steps) Bolt walks in place and
# forward at -0.2 ... 0.5 m/s with these (README.md).
joints:
  stance_gains: {HAA: [35, 0.5], HFE: [35, 0.5], KFE: [35, 0.5]}
  swing_gains: {HAA: [13, 0.25], HFE: [13, 0.25], KFE: [13, 0.25]}
yaw: {arm_gain: 0}
