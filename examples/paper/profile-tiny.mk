# The test profile (make test): three inertial numbers (kin-fit needs three points for a law
# with errors), a few hundred grains, a few strains.
INERTIA  = 0.1 0.3 1
GRAINS   = 400
LENGTH   = 20
PRESHEAR = 1
STRAIN   = 1
EVERY    = 0.1
WIDTHS   = 2:8:1
# C along y to 8 d: the box is about 20 d high, and past Ly/2 C is the periodic image's
CORR_MAX = 8
BLOCKS   = 5
