#!/usr/bin/env bash
# skate teleop's keyboard and joystick modes without hardware, and its bad-input errors:
#   - keyboard through a pseudo-terminal (teleop_devices.py): keys -> commands, raw mode on
#     while running and restored after q and after SIGTERM;
#   - joystick through a FIFO of js_event records (js_feed.py) -> commands, exit 0 when the
#     device closes;
#   - a bad mapping file (file:line), a bad --joystick-set, a missing device, no or two modes:
#     exit 2 with a message naming the culprit.
# The teleop publishes on the loopback profile, own domain; no robot is needed.
#   teleop_devices.sh BIN_DIR SOURCE_DIR DOMAIN
set -euo pipefail
bin=$1 source_dir=$2 domain=$3
work=$(mktemp -d /tmp/skate-teleop-devices.XXXXXX)
source "$source_dir/tests/teleop/teleop_common.sh"
cleanup() { kill_all; rm -rf "$work"; }
trap cleanup EXIT

timeout 60 python3 "$source_dir/tests/teleop/teleop_devices.py" "$bin/skate" "$domain" "$work"

mkfifo "$work/js0"
timeout 30 python3 "$source_dir/tests/teleop/js_feed.py" "$work/js0" &
pids+=($!)
status=0
timeout 30 "$bin/skate" teleop --joystick "$work/js0" --domain "$domain" --echo --quiet \
  >"$work/js.out" || status=$?
cat "$work/js.out"
[[ $status -eq 0 ]] || { echo "joystick: exit $status"; exit 1; }
# Each group's command appears, in order, and the last is the released stick. A group of two
# events read one at a time (a slow machine) shows its intermediate command too.
awk '{print $4, $8, $10}' "$work/js.out" | python3 -c '
import sys
got = [l.strip() for l in sys.stdin if l.strip()]
want = ["0.0000 0.0000 stand", "0.0000 0.0000 skate_forward", "0.5000 0.0000 skate_forward",
        "0.5000 0.2222 skate_forward", "0.0000 0.0000 skate_forward"]
it = iter(got)
missing = [w for w in want if not any(g == w for g in it)]
if missing or got[-1] != want[-1]:
    sys.exit("joystick commands %s, expected in order %s" % (got, want))
' 
echo "ok: joystick events became commands"

expect_error() {  # expect_error PATTERN ARGS...: exit 2 and PATTERN on stderr
  local pattern=$1 status=0
  shift
  timeout 30 "$bin/skate" teleop --domain "$domain" "$@" 2>"$work/err" >/dev/null || status=$?
  if [[ $status -ne 2 ]] || ! grep -q -- "$pattern" "$work/err"; then
    echo "FAILED: skate teleop $*: exit $status, stderr:"; cat "$work/err"; exit 1
  fi
  echo "ok: $(head -n 1 "$work/err")"
}
printf 'axis_forward = 1\naxis_yaw = 256\n' >"$work/bad.ini"
expect_error "$work/bad.ini:2: 'axis_yaw': expected an axis/button number" \
  --joystick "$work/js0" --joystick-config "$work/bad.ini"
expect_error "$work/none.ini: cannot open" --joystick "$work/js0" --joystick-config "$work/none.ini"
expect_error "--joystick-set scale=1: unknown key 'scale'" --joystick "$work/js0" --joystick-set scale=1
expect_error "--joystick /dev/input/js_missing: cannot open: No such file" --joystick /dev/input/js_missing
expect_error "give exactly one of --script, --keyboard, --joystick"
expect_error "give exactly one of" --keyboard --joystick "$work/js0"
expect_error "need --joystick" --keyboard --joystick-set axis_yaw=1
status=0
timeout 30 "$bin/skate" teleop --script "$work/missing.xml" 2>"$work/err" || status=$?
[[ $status -ne 0 ]] && grep -q "missing.xml" "$work/err" || { echo "missing script: exit $status"; cat "$work/err"; exit 1; }
echo "ok: $(head -n 1 "$work/err")"
