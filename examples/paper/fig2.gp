# Fig. 2: PDFs of grain and pair v_y (normal and exponential fits), their sigma and kurtosis.
load "common.gp"
set multiplot layout 1,3
set logscale y
set yrange [1e-4:*]
set xlabel "v_y (d/t_i)"
set ylabel "PDF"
set title sprintf("%s", label(1))
pick(c) = strcol(1) eq c ? 1 : 1/0
plot lowest."/pdf.tsv" using 2:($3*pick("dvy")) with points pt 7 ps 0.5 title "grain v_y", \
     lowest."/pairs.tsv" using 2:($3*pick("dvy")) with points pt 5 ps 0.5 title "pair v_y", \
     lowest."/pairs.tsv" using 2:($5*pick("dvy")) with lines lc "black" title "normal", \
     lowest."/pairs.tsv" using 2:($6*pick("dvy")) with lines lc "red" title "exponential"
unset yrange
set logscale xy
set xlabel "I"
set ylabel "sigma (d/t_i)"
set title "standard deviations, eq. (3)"
s = dir."/summary.tsv"
a = law("sigma_vy", "prefactor"); n = law("sigma_vy", "exponent")
ap = law("sigma_pair_vy", "prefactor"); np = law("sigma_pair_vy", "exponent")
f(x) = a * x**n
g(x) = ap * x**np
e1 = col("sigma_vy_error"); e2 = col("sigma_pair_vy_error")
plot s using 1:2:(column(e1)) with yerrorbars pt 7 title "grain v_y", s using 1:3:(column(e2)) with yerrorbars pt 5 title "pair v_y", \
     f(x) lc "black" title sprintf("%.2f I^{%.2f}", a, n), g(x) lc "black" dt 2 title sprintf("%.2f I^{%.2f}", ap, np)
unset logscale y
set ylabel "kurtosis"
set title "kurtosis (normal: 3, exponential: 6)"
k1 = col("kurtosis_vy_error"); k2 = col("kurtosis_pair_vy_error")
plot s using 1:4:(column(k1)) with yerrorlines pt 7 title "grain v_y", s using 1:5:(column(k2)) with yerrorlines pt 5 title "pair v_y", 3 lc "gray" notitle
unset multiplot
