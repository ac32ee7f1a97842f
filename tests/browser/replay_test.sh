#!/usr/bin/env bash
# A browser test of skate view: runs a short scenario in process, writes its replay page, and
# checks the page in headless Chromium (web/test/replay_test.js; docs/view.md). The screenshot
# stays in the report folder (REPORT/view/screenshot.png).
# replay_test.sh BIN_DIR SOURCE_DIR SCENARIO EXPECT REPORT_DIR [replay_test.js options...]
set -uo pipefail
bin=$1 src=$2 scenario=$3 expect=$4 report=$5
shift 5

rm -rf "$report" && mkdir -p "$(dirname "$report")" || exit 1
"$bin/skate" run "$scenario" --inprocess --quiet --report "$report" > "$report.summary.json"
code=$?
# The replay is under test, not the run's criteria: a run that completed (0 pass, 1 criteria
# failed) has a report to replay; anything else is a failure here.
if [[ $code -ne 0 && $code -ne 1 ]]; then
  echo "FAIL skate run exited $code"; cat "$report.summary.json"; exit 1
fi
index=$("$bin/skate" view "$report") || { echo "FAIL skate view exited $?"; exit 1; }
echo "replay: $index ($(du -sh "$report/view" | cut -f1), data.js $(du -h "$report/view/data.js" | cut -f1))"
exec node "$src/web/test/replay_test.js" "$report/view" "$report/ground_truth.csv" \
  --expect "$expect" --screenshot "$report/view/screenshot.png" "$@"
