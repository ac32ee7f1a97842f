#!/usr/bin/env bash
# The live view in a real browser: skate-host and skate-sim in real time (as the teleop tests),
# `skate teleop --script` skating the robot forward, `skate view --live` watching what the host
# publishes, and headless Chromium on its page (web/test/live_test.js): at least 20 distinct
# robot timestamps a second reach the page and the robot moves on it. The view only reads: the
# simulator counts no reader of its ground truth (the criterion ground_truth_readers counts the
# host's), and it leaves on SIGINT with exit 0. The screenshot stays in REPORT_DIR.
# With MODE truth, the view also reads the ground truth (--truth): the page draws the true
# contact forces (some above 50 N) and the simulator counts the view as its one reader.
#   live_test.sh BIN_DIR SOURCE_DIR REPORT_DIR DOMAIN [estimate|truth]
set -euo pipefail
bin=$1 src=$2 report=$3 domain=$4 mode=${5:-estimate}
view_flags=() page_flags=() readers_expected=0
if [[ $mode == truth ]]; then
  view_flags=(--truth) page_flags=(--expect-forces 50 --expect-source "ground truth") readers_expected=1
elif [[ $mode != estimate ]]; then
  echo "unknown mode $mode"; exit 2
fi
port=$((18000 + domain))
rm -rf "$report" && mkdir -p "$report"
work=$report
source "$src/tests/teleop/teleop_common.sh"
trap kill_all EXIT
robot=$src/configs/robots/anymal_b_wheels.xml

"$bin/skate" view --live "${view_flags[@]}" --robot "$robot" --domain "$domain" --port "$port" --duration 60 \
  -o "$work/page" >"$work/view.out" 2>"$work/view.err" &
view=$!
pids+=("$view")
start_rt_robot "$bin" "$robot" "$domain" 30 "$work"
grep -q "http://127.0.0.1:$port/index.html" "$work/view.out" || { cat "$work/view.out" "$work/view.err"; exit 1; }
# Stand 1 s, skate forward at 0.35 m/s for 14 s, stand (the script's own clock).
timeout 40 "${rt_teleop[@]}" "$bin/skate" teleop --script "$src/tests/browser/live_forward.xml" \
  --domain "$domain" --quiet >"$work/teleop.out" 2>"$work/teleop.err" &
teleop=$!
pids+=("$teleop")
# Measure while it skates (the browser starts in a few seconds), 4 s long.
status=0
node "$src/web/test/live_test.js" "http://127.0.0.1:$port/index.html" --seconds 4 --min-rate 20 \
  --screenshot "$work/live_screenshot.png" "${page_flags[@]}" || status=$?
wait_bounded "$teleop" 30 || true
# The simulator counts its ground-truth readers as it ends: the view leaves after it.
wait_bounded "$host" 40 || true
wait_bounded "$sim" 30 || true
kill -INT "$view"
view_status=0
wait_bounded "$view" 10 || view_status=$?
cat "$work/view.out"
[[ $status -eq 0 ]] || { echo "FAIL the page's checks"; tail -n 3 "$work/host.err"; exit 1; }
[[ $view_status -eq 0 ]] || { echo "FAIL skate view --live exit $view_status"; cat "$work/view.err"; exit 1; }
grep -Eq "skate view --live: [1-9][0-9]* frames streamed" "$work/view.out" || { echo "FAIL no frames streamed"; exit 1; }
readers=$(json_number "$work/sim/sim_summary.json" ground_truth_readers)
[[ $readers == "$readers_expected" ]] || {
  echo "FAIL the simulator counted $readers ground-truth readers, expected $readers_expected (the view is one only with --truth)"; exit 1; }
echo "live_test $mode: ok (ground_truth_readers $readers)"
