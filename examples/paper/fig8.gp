# Fig. 8: the REV size of eps_s for the 95% and 90% criteria.
load "common.gp"
set terminal pngcairo size 600,450 font "DejaVu Sans,11"
set output out
set logscale xy
set format x "10^{%L}"
set xlabel "I"
set ylabel "W_0 / d"
s = dir."/summary.tsv"
z1 = law("W0_eps_s", "prefactor"); r1 = law("W0_eps_s", "exponent")
z2 = law("W0_eps_s_90", "prefactor"); r2 = law("W0_eps_s_90", "exponent")
f1(x) = z1 * x**r1
f2(x) = z2 * x**r2
e1 = col("W0_eps_s_error"); e2 = col("W0_eps_s_90_error")
plot s using 1:12:(column(e1)) with yerrorbars pt 7 title "95%", s using 1:13:(column(e2)) with yerrorbars pt 5 title "90%", \
     f1(x) title sprintf("%.2f I^{%.2f}", z1, r1), f2(x) title sprintf("%.2f I^{%.2f}", z2, r2)
