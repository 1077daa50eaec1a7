# Shared by the hostile-input tests: the tool helpers, and small inputs to break.
# shellcheck source=../tools/lib.sh
source "$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)/../tools/lib.sh"
inputs=$(cd "$(dirname "${BASH_SOURCE[0]}")/../golden/inputs" && pwd)
cd "$work"
cp "$inputs/flow2d.dump" s.dump  # LAMMPS's own 2D dump: 121 atoms, 3 frames
cp "$inputs/flow2d.xyz" s.xyz    # kin-shear's: 200 grains, 3 frames

# expect_stderr_has TEXT: the last command's stderr holds TEXT (fixed string).
expect_stderr_has() {
  if grep -qF -- "$1" "$work/err"; then pass; else fail "stderr lacks '$1': $(head -c 400 "$work/err")"; fi
}
# expect_one_line: the last command's stderr is one line (errors are one line).
expect_one_line() {
  local n
  n=$(wc -l < "$work/err")
  if [ "$n" -eq 1 ]; then pass; else fail "stderr has $n lines: $(head -c 400 "$work/err")"; fi
}
# expect_no_stdout: the last command wrote nothing on stdout.
expect_no_stdout() {
  if [ ! -s "$work/out" ]; then pass; else fail "stdout not empty: $(head -c 200 "$work/out")"; fi
}
# save FILE...: copies of the files under saved/; unchanged FILE...: they hold the same bytes as
# their saved copies (a failed run changed nothing).
save() { mkdir -p saved && cp -p "$@" saved/; }
unchanged() {
  local f
  for f in "$@"; do
    cmp -s "$f" "saved/$(basename "$f")" || { fail "$f was changed or removed"; return; }
  done
  pass
}
