# Fig. 5: mean rates over gdot, and sigma of the rates against I with the power law of eq. (6).
# The legends where no data is: above the means (top right, they covered eps_s and w at 0.5),
# top left of the standard deviations (which rise to the right).
load "common.gp"
set multiplot layout 1,2
s = dir."/summary.tsv"
set logscale x
set xlabel "I"
set format x "10^{%L}"
set ylabel "<rate> / gdot"
set yrange [-0.1:0.8]
set key inside top right horizontal
set title "means (the paper: eps_s = w = gdot/2, eps_v = 0)"
plot s using 1:9 with linespoints pt 7 title "eps_s", s using 1:10 with linespoints pt 5 title "w", \
     s using 1:11 with linespoints pt 9 title "eps_v", 0.5 lc "gray" notitle
set logscale xy
unset yrange
set key inside top left vertical
set ylabel "sigma (1/t_i)"
set title "standard deviations, eq. (6)"
b = law("sigma_eps_s", "prefactor"); m = law("sigma_eps_s", "exponent")
f(x) = b * x**m
e1 = col("sigma_eps_s_error"); e2 = col("sigma_w_error"); e3 = col("sigma_eps_v_error")
plot s using 1:6:(column(e1)) with yerrorbars pt 7 title "eps_s", s using 1:7:(column(e2)) with yerrorbars pt 5 title "w", \
     s using 1:8:(column(e3)) with yerrorbars pt 9 title "eps_v", f(x) lc "black" title sprintf("eps_s: %.2f I^{%.2f}", b, m)
unset multiplot
