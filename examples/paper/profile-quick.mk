# The default profile (top-level make): six inertial numbers over 10^-2.5..1, 3000 grains in a
# box 70 d long (about 42 d high), 3 strains of preshear and 3 recorded every 1/20 strain. The
# trends with I show at this size: the widths at which the REV curves level off (a few d to
# about 20 d) and the correlation lengths stay below half the box, and 60 frames of 3000 grains
# give each standard deviation and kurtosis to a few percent. The slowest run (I = 10^-2.5,
# 6 strains of 316 t_i) takes most of the time.
INERTIA  = 0.00316 0.01 0.0316 0.1 0.316 1
GRAINS   = 3000
LENGTH   = 70
PRESHEAR = 3
STRAIN   = 3
EVERY    = 0.05
WIDTHS   = 2:40:1
CORR_MAX = 20
# 6 blocks of 10 frames (half a strain each)
BLOCKS   = 6
