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
# by name (for the error bars), read by kin-table (tools: the tools' folder).
law(q, field) = real(system(sprintf("%s/kin-table -q %s/results.tsv -c %s -w quantity=%s --first", tools, dir, field, q)))
col(name) = int(system(sprintf("%s/kin-table -q %s/summary.tsv --index %s", tools, dir, name)))
