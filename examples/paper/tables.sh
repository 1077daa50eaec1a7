# Sourced by summarize.sh and agreement.sh: cells of kin tables by name (kin-table; TOOLS the
# tools' folder). Each fails, naming the table and what is missing, when what it asks for is
# not there (the caller's set -e then stops the script).
kin_table() { "${TOOLS:+$TOOLS/}kin-table" -q "$@"; }
# meta TABLE KEY: a kin table's '# KEY=value'.
meta() { kin_table "$1" -k "$2"; }
# cell TABLE COLUMN [NAME VALUE]...: COLUMN of the first row whose column NAME is VALUE, for
# each pair (of the first row, with no pairs).
cell() {
  local table=$1 column=$2 where=()
  shift 2
  while [ $# -ge 2 ]; do where+=(-w "$1=$2"); shift 2; done
  kin_table "$table" -c "$column" "${where[@]}" --first
}
# block_error RUN_DIR FAMILY KEY: the standard error of KEY from the run's tables of blocks of
# frames, RUN_DIR/blocks/FAMILY.K.tsv (kin-blocks).
block_error() {
  "${TOOLS:+$TOOLS/}kin-blocks" -q -k "$3" "$1"/blocks/"$2".*.tsv | kin_table - -c error -w quantity="$3" --first
}
