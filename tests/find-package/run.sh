#!/usr/bin/env bash
# Installs the build into a temporary prefix and builds tests/find-package against it.
# Usage: run.sh BUILD_DIR CONSUMER_SOURCE_DIR CMAKE
set -euo pipefail
build=$1 src=$2 cmake=$3
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$cmake" --install "$build" --prefix "$tmp/prefix" > "$tmp/install.log"
test -x "$tmp/prefix/bin/kin-convert"
test -f "$tmp/prefix/include/kin/frame.hpp"
"$cmake" -S "$src" -B "$tmp/build" -DCMAKE_PREFIX_PATH="$tmp/prefix" -DCMAKE_BUILD_TYPE=Release > "$tmp/configure.log"
"$cmake" --build "$tmp/build" -j 2 > "$tmp/build.log"
test -x "$tmp/prefix/bin/kin-h5md-reader"
# A program of the user's finds kin's H5MD reader process on PATH, as the user finds the tools.
out=$(PATH="$tmp/prefix/bin:$PATH" "$tmp/build/consumer" "$tmp/frame.h5")
test "$out" = ok
echo "find_package(kin): consumer built and ran against $tmp/prefix"
