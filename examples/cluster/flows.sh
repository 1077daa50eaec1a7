# Sourced by submit.sh and parallel.sh: reads their arguments N FLOW OUT [FLOW OUT ...]
# [-- REST ...] into n, flows and outs (as given; no two OUTs the same folder) and rest; on bad
# ones prints the caller's $usage or the reason, and exits 2.
read_flows() {
  local tool out seen canonical=()
  tool=$(basename "$0")
  [ $# -ge 3 ] || { echo "$usage" >&2; exit 2; }
  n=$1
  shift
  [[ $n =~ ^[1-9][0-9]*$ ]] || { echo "$tool: N must be a positive number of parts, not '$n'" >&2; exit 2; }
  flows=() outs=()
  while [ $# -gt 0 ] && [ "$1" != -- ]; do
    [ $# -ge 2 ] && [ "$2" != -- ] || { echo "$usage" >&2; exit 2; }
    out=$(realpath -m "$2")
    for seen in "${canonical[@]}"; do
      # Two flows' parts in one folder would be merged into one table.
      [ "$seen" != "$out" ] || { echo "$tool: $2 is the OUT of two flows" >&2; exit 2; }
    done
    flows+=("$1") outs+=("$2") canonical+=("$out")
    shift 2
  done
  [ $# -eq 0 ] || shift  # (the --)
  rest=("$@")
}
