# Fig. 7: REV curves of eps_s (normalised by <sigma>(W_max)), and W0 against I with eq. (7).
load "common.gp"
set multiplot layout 1,2
pick(c) = strcol(1) eq c ? 1 : 1/0
set xlabel "cell side W / d"
set ylabel "<sigma>(W) / <sigma>(W_max)"
set title "REV curves, eps_s"
plot for [k=1:n_runs] run(k)."/rev.tsv" using 6:($5*pick("eps_s")) with linespoints pt 7 ps 0.4 title label(k), \
     0.95 lc "gray" dt 2 notitle
set logscale xy
set xlabel "I"
set ylabel "W_0 / d"
set title "REV size, eq. (7)"
s = dir."/summary.tsv"
z = 4.5; r = -0.25
f(x) = z * x**r
if (n_runs >= 3) { fit log(f(x)) s using 1:(log($12)) via z, r }
plot s using 1:12 with points pt 7 title "eps_s", s using 1:14 with points pt 5 title "w", \
     s using 1:15 with points pt 9 title "eps_v", s using 1:16 with points pt 11 title "v_y", \
     f(x) lc "black" title sprintf("%.2f I^{%.2f}", z, r)
unset multiplot
