# Fig. 7: REV curves of eps_s (normalised by <sigma>(W_max)), and W0 against I with eq. (7).
# Each legend where no data is: the curves' below their ends, the sizes' above them (top right, it
# covered the curves of the lowest I).
load "common.gp"
set multiplot layout 1,2
pick(c) = strcol(1) eq c ? 1 : 1/0
set xlabel "cell side W / d"
set ylabel "<sigma>(W) / <sigma>(W_{max})"
set title "REV curves, eps_s"
set key inside bottom right vertical maxcols 1 samplen 2
plot for [k=1:n_runs] run(k)."/rev.tsv" using 6:($5*pick("eps_s")) with linespoints pt 7 ps 0.4 title label(k), \
     0.95 lc "gray" dt 2 notitle
# (The top decade kept clear for the legend.)
set key inside top right vertical maxcols 1
set yrange [1:300]
set logscale xy
set format x "10^{%L}"
set xlabel "I"
set ylabel "W_0 / d"
set title "REV size, eq. (7)"
s = dir."/summary.tsv"
z = law("W0_eps_s", "prefactor"); r = law("W0_eps_s", "exponent")
f(x) = z * x**r
e1 = col("W0_eps_s_error"); e2 = col("W0_w_error"); e3 = col("W0_eps_v_error"); e4 = col("W0_vy_error")
plot s using 1:12:(column(e1)) with yerrorbars pt 7 title "eps_s", s using 1:14:(column(e2)) with yerrorbars pt 5 title "w", \
     s using 1:15:(column(e3)) with yerrorbars pt 9 title "eps_v", s using 1:16:(column(e4)) with yerrorbars pt 11 title "v_y", \
     f(x) lc "black" title sprintf("eps_s: %.2f I^{%.2f}", z, r)
unset multiplot
