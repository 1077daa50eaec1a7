#!/usr/bin/env bash
# Golden outputs: each case is a command line run on the fixed inputs of inputs/, and its
# stdout, stderr and exit status must be byte for byte those kept in expected/. A change that
# means to move a result regenerates them (`make golden`, which runs this with --update); the
# diff of expected/ is then what a reviewer reads.
# Usage: run.sh [--update] TOOLS_DIR CASES_FILE...
set -uo pipefail
update=0
if [ "${1:-}" = --update ]; then update=1; shift; fi
tools=$(cd "$1" && pwd); shift
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# The outputs must not depend on these; fixed so that a difference is the tools' own.
export PATH="$tools:$PATH" OMP_NUM_THREADS=2 LC_ALL=C TZ=UTC

failures=0 cases=0
# Prints where got differs from want first: the file, the line number, both lines.
first_difference() {
  local want=$1 got=$2 line
  line=$(cmp "$want" "$got" 2>&1 | sed -n 's/.*line \([0-9]*\).*/\1/p')
  if [ -z "$line" ]; then  # one is a prefix of the other
    line=$(( $(wc -l < "$want") < $(wc -l < "$got") ? $(wc -l < "$want") + 1 : $(wc -l < "$got") + 1 ))
  fi
  echo "  ${want#"$root"/} differs at line $line:"
  echo "  expected: $(sed -n "${line}p" "$want" | cut -c1-200)"
  echo "  got:      $(sed -n "${line}p" "$got" | cut -c1-200)"
}

# golden NAME COMMAND: one case, COMMAND run by bash in a folder holding a copy of inputs/.
golden() {
  local name=$1 command=$2 dir=$work/$1
  cases=$((cases + 1))
  ran+=("$name")
  mkdir -p "$dir" && cp "$here"/inputs/* "$dir"/
  (cd "$dir" && bash -c "$command" > "$work/$name.out" 2> "$work/$name.err"; echo "exit $?" >> "$work/$name.err")
  rm -rf "$dir"
  for kind in out err; do
    local want=$expected/$name.$kind got=$work/$name.$kind
    if [ "$update" -eq 1 ]; then
      cmp -s "$want" "$got" 2> /dev/null || { cp "$got" "$want"; echo "updated ${want#"$root"/}"; }
    elif [ ! -f "$want" ]; then
      echo "FAIL: golden $name: no ${want#"$root"/} (make golden writes it)"
      failures=$((failures + 1))
    elif ! cmp -s "$want" "$got"; then
      echo "FAIL: golden $name: '$command'"
      first_difference "$want" "$got"
      failures=$((failures + 1))
    fi
  done
}

# Each CASES_FILE keeps its expected outputs in expected/<its name>/; a file there that no case
# writes is stale (a case renamed or removed).
for cases_file in "$@"; do
  expected=$here/expected/$(basename "$cases_file" .cases)
  mkdir -p "$expected"
  ran=()
  # shellcheck source=/dev/null
  source "$cases_file"
  for file in "$expected"/*; do
    [ -e "$file" ] || continue
    base=$(basename "$file")
    # (Not `printf ... | grep -q`: bash's printf writes a line at a time, and under pipefail
    # the SIGPIPE it gets once grep has matched and left made a found case look missing.)
    found=0
    for name in "${ran[@]}"; do [ "$name" = "${base%.*}" ] && found=1 && break; done
    [ "$found" -eq 1 ] && continue
    if [ "$update" -eq 1 ]; then
      rm "$file" && echo "removed ${file#"$root"/}"
    else
      echo "FAIL: ${file#"$root"/} belongs to no case (make golden removes it)"
      failures=$((failures + 1))
    fi
  done
done
echo "$cases golden cases, $failures differences"
[ "$failures" -eq 0 ]
