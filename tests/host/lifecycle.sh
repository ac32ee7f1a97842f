#!/usr/bin/env bash
# Every way out of a run deactivates the plugins (the host) and turns the motors off (the HAL),
# and says so in the summary — ros2_control's lifecycle, checked on the real processes:
#   host: normal end, a plugin fault, a lost peer (the simulator killed), SIGINT, SIGTERM; a
#     test controller keeps a journal of its configure / activate / deactivate calls;
#   hal:  normal end, a driver fault (the robot emulator killed), a lost peer (the host killed),
#     SIGINT, SIGTERM; hal_summary.json says deactivated and whether the robot confirmed motors
#     off, the emulator's summary whether it received the motors-off.
#   lifecycle.sh BIN_DIR SOURCE_DIR TEST_PLUGIN_DIR FIRST_DOMAIN host|hal
set -euo pipefail
bin=$1 source_dir=$2 test_plugins=$3 domain=$4 part=$5
source "$source_dir/tests/support/process_helpers.sh"
work=$(mktemp -d)
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill -9 "$p" 2>/dev/null || true; done
  rm -rf "$work"
}
trap cleanup EXIT
fail() { echo "FAILED: $*"; for f in "$work"/*/*.err; do echo "--- $f"; tail -n 15 "$f"; done; exit 1; }
expect_json() {  # expect_json FILE JQ_EXPRESSION WHAT
  jq -e "$2" "$1" >/dev/null || fail "$3: $(cat "$1")"
}

# The wheeled robot with the journaling test controller (it damps; a fault after N ticks).
robot() {  # robot FILE FAIL_AFTER JOURNAL
  sed -e "s|<urdf file=\"anymal_b.urdf\"/>|<urdf file=\"$source_dir/configs/robots/anymal_b.urdf\"/>|" \
      "$source_dir/configs/robots/anymal_b_wheels.xml" |
    perl -0pe 's{  <controller class="skate::VmcController"(?:/>|>.*?</controller>)}{  <controller class="test::FailingController" library="'"$test_plugins"'/libskate_test_failing.so">\n    <param name="fail_after_ticks" value="'"$2"'"/>\n    <param name="journal" value="'"$3"'"/>\n  </controller>}s' \
      >"$1"
}

host_case() {  # host_case NAME FAIL_AFTER ACTION EXPECTED_EXIT EXPECTED_END
  local name=$1 fail_after=$2 action=$3 expected=$4 end=$5 d=$((domain++))
  local dir=$work/$name
  mkdir -p "$dir"
  robot "$dir/robot.xml" "$fail_after" "$dir/journal"
  "$bin/skate-sim" "$dir/robot.xml" --duration 30 --domain "$d" --quiet 2>"$dir/sim.err" &
  local sim=$!
  pids+=("$sim")
  "$bin/skate-host" "$dir/robot.xml" --duration 3 --domain "$d" --report "$dir" --quiet \
    2>"$dir/host.err" &
  local host=$!
  pids+=("$host")
  if [[ $action != none ]]; then
    wait_for 60 has_rows "$dir/commands.csv" 200 || fail "$name: the run did not start"
    case $action in
      kill_sim) kill -9 "$sim" ;;
      sigint) kill -INT "$host" ;;
      sigterm) kill -TERM "$host" ;;
    esac
  fi
  local status=0
  wait_exit "$host" 60 || status=$?
  kill -9 "$sim" 2>/dev/null || true
  [[ $status -eq $expected ]] || fail "$name: host exit $status, expected $expected"
  [[ "$(cat "$dir/journal")" == $'configure\nactivate\ndeactivate' ]] ||
    fail "$name: the controller's lifecycle was: $(tr '\n' ' ' <"$dir/journal")"
  expect_json "$dir/host_summary.json" ".deactivated and .end == \"$end\" and .exit_code == $expected" \
    "$name: host_summary.json"
  echo "ok: host $name: exit $status, end $end, controller configure -> activate -> deactivate"
}

hal_case() {  # hal_case NAME ACTION EXPECTED_EXIT EXPECTED_END MOTORS_OFF
  local name=$1 action=$2 expected=$3 end=$4 motors_off=$5 d=$((domain++))
  local port=$((17490 + d % 100)) dir=$work/$name
  mkdir -p "$dir"
  cat >"$dir/hal.xml" <<XML
<?xml version="1.0"?>
<skate_hal name="lifecycle" format="1">
  <robot config="$source_dir/configs/robots/anymal_b_wheels.xml"/>
  <driver class="skate::hal::UdpDriver"><param name="port" value="$port"/></driver>
  <safety command_timeout_periods="3"/>
</skate_hal>
XML
  local robot_config=$source_dir/configs/robots/anymal_b_wheels.xml
  # The emulator outlasts the HAL's 5 s lockstep lease on the host: when the host is killed the
  # HAL must see it lost and damp before the emulator gives up on the HAL's silence (with both
  # at 5 s the two timers raced; the sanitizer tree's slower steps let the emulator win once).
  "$bin/skate-robot-emulator" "$robot_config" --duration 3 --port "$port" --idle-timeout 12 \
    --report "$dir" --quiet 2>"$dir/emulator.err" &
  local emulator=$!
  pids+=("$emulator")
  "$bin/skate-hal" "$dir/hal.xml" --duration 3 --domain "$d" --hold 0.2 --report "$dir" \
    --quiet 2>"$dir/hal.err" &
  local hal=$!
  pids+=("$hal")
  "$bin/skate-host" "$robot_config" --duration 3 --domain "$d" --report "$dir/host" --quiet \
    2>"$dir/host.err" &
  local host=$!
  pids+=("$host")
  if [[ $action != none ]]; then
    wait_for 60 has_rows "$dir/host/commands.csv" 200 || fail "$name: the run did not start"
    case $action in
      kill_emulator) kill -9 "$emulator" ;;
      kill_host) kill -9 "$host" ;;
      sigint) kill -INT "$hal" ;;
      sigterm) kill -TERM "$hal" ;;
    esac
  fi
  local status=0
  wait_exit "$hal" 60 || status=$?
  kill -9 "$host" 2>/dev/null || true
  wait_exit "$emulator" 30 || true
  [[ $status -eq $expected ]] || fail "$name: hal exit $status, expected $expected"
  expect_json "$dir/hal_summary.json" \
    ".deactivated and .end == \"$end\" and .exit_code == $expected and .motors_off == $motors_off" \
    "$name: hal_summary.json"
  if [[ $motors_off == true ]]; then
    expect_json "$dir/emulator_summary.json" ".motors_off" "$name: the robot never got motors off"
  fi
  echo "ok: hal $name: exit $status, end $end, motors off confirmed: $motors_off"
}

case $part in
  host)
    host_case normal_end 100000000 none 0 completed
    host_case plugin_fault 100 none 4 completed
    host_case lost_peer 100000000 kill_sim 3 peer_lost
    host_case sigint 100000000 sigint 130 stop_requested
    host_case sigterm 100000000 sigterm 143 stop_requested
    ;;
  hal)
    hal_case normal_end none 0 completed true
    # The robot is gone: the motors-off cannot be confirmed, and the summary says so.
    hal_case driver_fault kill_emulator 3 node_stopped false
    hal_case lost_peer kill_host 3 peer_lost true
    hal_case sigint sigint 130 stop_requested true
    hal_case sigterm sigterm 143 stop_requested true
    ;;
  *)
    echo "unknown part $part"
    exit 2
    ;;
esac
