# The paper's set-up: 10^4 grains, a box 100 d long, 5 strains of preshear and 15 recorded every
# 1/20 strain, I from 10^-3 to 1. Resumable: each run checkpoints every frame interval.
INERTIA  = 0.001 0.00316 0.01 0.0316 0.1 0.316 1
GRAINS   = 10000
LENGTH   = 100
PRESHEAR = 5
STRAIN   = 15
EVERY    = 0.05
WIDTHS   = 2:40:1
CORR_MAX = 20
# 6 blocks of 50 frames (2.5 strains each)
BLOCKS   = 6
# 25 steps per contact time, half kin-shear's default: the runs add up to 2.9 x 10^11
# grain-steps at 50 (the I = 10^-3 run alone 2 x 10^11, over 100 minutes on one thread), about
# half that at 25. Measured (measured/README.md): a head-on collision's restitution is then right
# to 3e-3 instead of 1e-3, and over 30 strains at I = 0.1 phi and mu are the same within their
# errors, sigma(v_y) 1.0% higher (1.95 errors). make PROFILE=full STEPS_PER_CONTACT=50 runs
# the default.
STEPS_PER_CONTACT = 25
