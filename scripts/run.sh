#!/usr/bin/env bash
# The main job: installs what is missing, builds, and runs the default scenario headless.
set -euo pipefail
top=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$top/scripts/install-deps.sh"
"$top/scripts/build.sh"
skate="${SKATE_BUILD_DIR:-$top/build}/bin/skate"
"$skate" check "$top/configs/robots/anymal_b_wheels.xml"
# The default skating scenario, headless: skate-sim + skate-host over DDS (loopback only),
# progress on stderr, a one-line JSON summary on stdout, logs and summary in report/.
"$skate" run "$top/configs/scenarios/wheels_straight.xml" --report "$top/report/wheels_straight"
