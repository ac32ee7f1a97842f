#!/usr/bin/env bash
# The replay of a robot drawn from mesh files: ANYmal B with its torso as a COLLADA file (mm,
# Y up, quads, a node transform) and its shanks as a binary STL (scaled by the URDF), found by
# package:// (make_mesh_robot.py). The browser test (replay_test.js --expect wheels --meshes 5)
# checks the torso's pixels where its pose projects and moving as the ground truth does, and
# that the five meshes are drawn with nothing skipped.
#   mesh_test.sh BIN_DIR SOURCE_DIR REPORT_DIR
set -euo pipefail
bin=$1 src=$2 report=$3
rm -rf "$report" && mkdir -p "$report"
scenario=$(python3 "$src/tests/browser/make_mesh_robot.py" "$src" "$report/robot")
exec bash "$src/tests/browser/replay_test.sh" "$bin" "$src" "$scenario" wheels "$report/run" \
  --meshes 5
