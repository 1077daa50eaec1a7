# Shared by the figure scripts: output, and the run folders. Called with out, dir, inertia set.
set terminal pngcairo size 1200,450 font "DejaVu Sans,11"
set output out
set datafile separator "\t"
set datafile missing "nan"
set key top right samplen 2
run(k) = sprintf("%s/I%s", dir, word(inertia, k))
n_runs = words(inertia)
lowest = run(1)
highest = run(n_runs)
label(k) = sprintf("I = %s", word(inertia, k))
# The laws as kin-fit fitted them (results.tsv, a row per quantity), and summary.tsv's columns
# by name (for the error bars).
law(q, field) = real(system(sprintf("grep -v '^#' %s/results.tsv | awk -F'\\t' -v q=%s -v f=%s 'NR == 1 { for (k = 1; k <= NF; k++) c[$k] = k; next } $2 == q { print $c[f] }'", dir, q, field)))
col(name) = int(system(sprintf("awk -F'\\t' '!/^#/ { for (k = 1; k <= NF; k++) if ($k == \"%s\") print k; exit }' %s/summary.tsv", name, dir)))
