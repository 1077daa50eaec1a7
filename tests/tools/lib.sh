# Helpers for the tool tests: run a command, check its status and its stderr exactly.
# Sourced by tests/tools/*.sh with TOOLS set to the folder of the built tools.
set -uo pipefail
failures=0
passes=0
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

pass() { passes=$((passes + 1)); }
fail() { echo "FAIL: $*" >&2; failures=$((failures + 1)); }

# expect_status STATUS CMD... : runs CMD, its stderr in $work/err, stdout in $work/out.
expect_status() {
  local want=$1; shift
  "$@" > "$work/out" 2> "$work/err"
  local got=$?
  if [ "$got" -ne "$want" ]; then
    fail "'$*' exited $got, expected $want; stderr: $(head -c 400 "$work/err")"
  else
    pass
  fi
}

# expect_stderr TEXT : the last command's stderr is exactly TEXT.
expect_stderr() {
  local got
  got=$(cat "$work/err")
  if [ "$got" != "$1" ]; then fail "stderr was '$got', expected '$1'"; else pass; fi
}

finish() {
  echo "$passes passed, $failures failed"
  [ "$failures" -eq 0 ]
}

# require PROGRAM PACKAGE : skips the test (status 77) when PROGRAM is not installed.
require() {
  command -v "$1" > /dev/null && return
  echo "SKIP: $1 (Debian package $2) is not installed; 'make deps' installs it"
  exit 77
}
