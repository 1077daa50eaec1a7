# The paper's set-up: 10^4 grains, a box 100 d long, 5 strains of preshear and 15 recorded every
# 1/20 strain, I from 10^-3 to 1. Resumable: each run checkpoints every frame interval.
INERTIA  = 0.001 0.00316 0.01 0.0316 0.1 0.316 1
GRAINS   = 10000
LENGTH   = 100
PRESHEAR = 5
STRAIN   = 15
EVERY    = 0.05
WIDTHS   = 2:40:1
# 6 blocks of 50 frames (2.5 strains each)
BLOCKS   = 6
