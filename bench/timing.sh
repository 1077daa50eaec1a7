# Sourced by the bench scripts: best COMMAND_LINE prints the best wall seconds of 3 runs of a
# shell command line (its output thrown away; a pipeline fails if any stage does).
best() {
  local b="" s e d
  for _ in 1 2 3; do
    s=$(date +%s.%N)
    bash -o pipefail -c "$1" > /dev/null 2>&1
    e=$(date +%s.%N)
    d=$(awk -v a="$s" -v b="$e" 'BEGIN { printf "%.3f", b - a }')
    if [ -z "$b" ] || awk -v d="$d" -v b="$b" 'BEGIN { exit !(d < b) }'; then b=$d; fi
  done
  echo "$b"
}
