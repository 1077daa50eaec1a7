# Sourced by summarize.sh and agreement.sh: cells of kin tables by name. Each fails, naming
# the table, when what it asks for is not there (the caller's set -e then stops the script).
# meta TABLE KEY: a kin table's '# KEY=value'.
meta() { sed -n "s/^# $2=//p" "$1" | head -1 | grep . || { echo "${0##*/}: $1: no '# $2='" >&2; exit 1; }; }
# cell TABLE COLUMN [NAME VALUE]...: COLUMN of the first row whose column NAME is VALUE, for
# each pair (of the first row, with no pairs).
cell() {
  local table=$1 column=$2
  shift 2
  grep -v '^#' "$table" | awk -F'\t' -v c="$column" -v want="$*" '
    NR == 1 { for (k = 1; k <= NF; k++) col[$k] = k; if (!(c in col)) exit 1; n = split(want, m, " "); next }
    { ok = 1; for (q = 1; q < n; q += 2) if (!(m[q] in col) || $col[m[q]] != m[q + 1]) ok = 0
      if (ok) { print $col[c]; found = 1; exit } }
    END { exit !found }' || { echo "${0##*/}: $table: no column '$column'${*:+ in a row with $*}" >&2; exit 1; }
}
# block_error RUN_DIR FAMILY KEY: the standard error of KEY from the run's tables of blocks of
# frames, RUN_DIR/blocks/FAMILY.K.tsv (kin-blocks; TOOLS the tools' folder).
block_error() {
  local blocks
  blocks=$("${TOOLS:+$TOOLS/}kin-blocks" -q -k "$3" "$1"/blocks/"$2".*.tsv)
  cell <(echo "$blocks") error quantity "$3"
}
