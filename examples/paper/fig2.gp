# Fig. 2 as the paper has it: (a), (b) the PDFs of grain and pair v_y at the runs nearest
# I = 0.01 and I = 1, each with its own normal fit (black) and the pairs' exponential fit (red),
# their means and standard deviations in the legend; (c), (d) the grain and the pair PDFs over
# the range of I; (e) their standard deviations with eq. (3); (f) their kurtosis.
load "common.gp"
set terminal pngcairo size 1500,950 font "DejaVu Sans,11"
set output out
set multiplot layout 2,3
pick(c) = strcol(1) eq c ? 1 : 1/0
meta(table, key) = real(system(sprintf("%s/kin-table -q %s -k %s", tools, table, key)))
set logscale y
set yrange [1e-4:*]
set xlabel "v_y (d/t_i)"
set ylabel "PDF"
set key below samplen 2
do for [target in "0.01 1"] {
  # The run whose I is nearest (in log) to the paper's.
  best = 1
  do for [k = 2:n_runs] {
    if (abs(log(word(inertia, k) + 0) - log(target + 0)) < abs(log(word(inertia, best) + 0) - log(target + 0))) {
      best = k
    }
  }
  g = run(best)."/pdf.tsv"
  p = run(best)."/pairs.tsv"
  set title sprintf("(%s) %s", target eq "1" ? "b" : "a", label(best))
  plot g using 2:($3*pick("dvy")) with points pt 7 ps 0.5 lc "#1f77b4" \
         title sprintf("grain v_y: mean %.2g, sd %.3g", meta(g, "dvy.mean"), meta(g, "dvy.std")), \
       p using 2:($3*pick("dvy")) with points pt 5 ps 0.5 lc "#2ca02c" \
         title sprintf("pair v_y: mean %.2g, sd %.3g", meta(p, "dvy.mean"), meta(p, "dvy.std")), \
       g using 2:($5*pick("dvy")) with lines lc "black" title "normal fits (each its own mean, sd)", \
       p using 2:($5*pick("dvy")) with lines lc "black" notitle, \
       p using 2:($6*pick("dvy")) with lines lc "red" title "exponential fit (pair)"
}
set key inside top right vertical maxcols 1 samplen 2
set title "(c) grain v_y over I"
plot for [k=1:n_runs] run(k)."/pdf.tsv" using 2:($3*pick("dvy")) with lines lw 1.5 title label(k)
set title "(d) pair v_y over I"
plot for [k=1:n_runs] run(k)."/pairs.tsv" using 2:($3*pick("dvy")) with lines lw 1.5 title label(k)
unset yrange
set logscale xy
set format x "10^{%L}"
set xlabel "I"
set ylabel "sigma (d/t_i)"
set key inside top left
set title "(e) standard deviations, eq. (3)"
s = dir."/summary.tsv"
a = law("sigma_vy", "prefactor"); n = law("sigma_vy", "exponent")
ap = law("sigma_pair_vy", "prefactor"); np = law("sigma_pair_vy", "exponent")
f(x) = a * x**n
h(x) = ap * x**np
e1 = col("sigma_vy_error"); e2 = col("sigma_pair_vy_error")
plot s using 1:2:(column(e1)) with yerrorbars pt 7 lc "#1f77b4" title "grain v_y", \
     s using 1:3:(column(e2)) with yerrorbars pt 5 lc "#2ca02c" title "pair v_y", \
     f(x) lc "black" title sprintf("%.2f I^{%.2f}", a, n), h(x) lc "black" dt 2 title sprintf("%.2f I^{%.2f}", ap, np)
unset logscale y
set ylabel "kurtosis"
set key inside top right
set title "(f) kurtosis (normal: 3, exponential: 6)"
k1 = col("kurtosis_vy_error"); k2 = col("kurtosis_pair_vy_error")
plot s using 1:4:(column(k1)) with yerrorlines pt 7 lc "#1f77b4" title "grain v_y", \
     s using 1:5:(column(k2)) with yerrorlines pt 5 lc "#2ca02c" title "pair v_y", 3 lc "gray" notitle
unset multiplot
