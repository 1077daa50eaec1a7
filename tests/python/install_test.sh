#!/usr/bin/env bash
# `make install`'s Python part: the package installed into a temporary prefix imports from there
# (not from the build tree) and reads and analyses a frame.
# Usage: install_test.sh BUILD_DIR CMAKE SITE_DIR (SITE_DIR under the prefix: lib/python3.X/dist-packages)
set -euo pipefail
build=$1 cmake=$2 site=$3
inputs=$(cd "$(dirname "$0")/../golden/inputs" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$cmake" --install "$build" --prefix "$tmp/prefix" --component python > "$tmp/install.log"
cd "$tmp"
env -u KIN_H5MD_READER PATH=/usr/bin:/bin PYTHONPATH="$tmp/prefix/$site" /usr/bin/python3 - "$tmp/prefix" "$inputs/flow2d.xyz" <<'PY'
import sys
import kin
prefix, path = sys.argv[1], sys.argv[2]
assert kin.__file__.startswith(prefix), kin.__file__
frame = kin.gradient(next(kin.read(path)))
assert len(frame["eps_s"]) == 200
# H5MD is read in kin's reader process, installed beside the module (no tools on PATH here).
import os
assert os.access(os.path.join(os.path.dirname(kin.__file__), "kin-h5md-reader"), os.X_OK)
kin.write("run.h5", kin.read(path))
assert [f.step for f in kin.read("run.h5")] == [f.step for f in kin.read(path)]
print("kin imported from", kin.__file__)
PY
