#!/usr/bin/env bash
# The main job: installs what is missing, builds, and runs the default scenario headless.
set -euo pipefail
top=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$top/scripts/install-deps.sh"
"$top/scripts/build.sh"
skate="${SKATE_BUILD_DIR:-$top/build}/bin/skate"
"$skate" plugins
"$skate" check "$top/configs/robots/anymal_b_wheels.xml"
