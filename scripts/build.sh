#!/usr/bin/env bash
# Configures and builds Skate in build/ (Ninja, ccache). Sourced by run.sh and test.sh.
# SKATE_BUILD_DIR overrides the folder; SKATE_CMAKE_ARGS adds cmake options.
set -euo pipefail
top=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir=${SKATE_BUILD_DIR:-$top/build}
jobs=$(nproc)
mkdir -p "$build_dir"
# shellcheck disable=SC2086
cmake -S "$top" -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  ${SKATE_CMAKE_ARGS:-} >"$build_dir/configure.log" 2>&1 ||
  { cat "$build_dir/configure.log"; exit 1; }
cmake --build "$build_dir" -j "$jobs"
