# Fig. 9: C(Delta) of v_y along y, and the correlation length against the REV size of v_y.
load "common.gp"
set multiplot layout 1,2
set xlabel "Delta / d"
set ylabel "C(Delta)"
set title "spatial correlation of v_y"
plot for [k=1:n_runs] run(k)."/corr.tsv" using 1:2 with lines title label(k), 0 lc "gray" notitle
set logscale x
set format x "10^{%L}"
set xlabel "I"
set ylabel "length / d"
set title "correlation length and REV size"
s = dir."/summary.tsv"
plot s using 1:17 with linespoints pt 7 title "ell", s using 1:16 with linespoints pt 5 title "W_0(v_y)"
unset multiplot
