# Controller settings for ADAM. The defaults (the key table of docs/controller.md, from the
# controller's schema) are ADAM's, tuned in MuJoCo on the HZD library
# data/gaits/adam_library.yaml; this file holds only what differs from them: nothing.
# Copy it and add keys to change a setting, e.g.
#   stepping: {x_max: 0.3}
