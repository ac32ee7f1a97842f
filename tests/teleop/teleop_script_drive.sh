#!/usr/bin/env bash
# `skate teleop --script` drives a robot in real time: skate-host --realtime and
# skate-sim --realtime on the loopback profile, the teleop plays drive_turn_stop.xml on the
# wall clock over rt/cmd_vel + skate/mode_request. The robot (the sim's ground truth) must go
# forward, turn left and stop, upright; the host must have accepted the commands.
#   teleop_script_drive.sh BIN_DIR SOURCE_DIR DOMAIN
set -euo pipefail
bin=$1 source_dir=$2 domain=$3
work=$(mktemp -d /tmp/skate-teleop-script.XXXXXX)
source "$source_dir/tests/teleop/teleop_common.sh"
cleanup() { kill_all; rm -rf "$work"; }
trap cleanup EXIT
robot=$source_dir/configs/robots/anymal_b_wheels.xml
script=$source_dir/tests/teleop/drive_turn_stop.xml

# The host first, so the sim's first sensors are answered at once (a sim without commands
# holds the robot in damping, which lets it sag and roll).
"${rt_robot[@]}" "$bin/skate-host" "$robot" --realtime --sensor-timeout 0.5 --duration 28 --domain "$domain" --report "$work" \
  2>"$work/host.err" &
host=$!
pids+=("$host")
sleep 1
# The seeded sensors and drives, as every scenario has them. The host ticks on each sensor
# sample's arrival (skate-host --realtime, the robot being the clock): of 11 200 steps the
# simulator ran 4-8 with a command that answered older sensors (late_commands in its summary,
# against 11-97 with the host on its own timer (--own-clock), whose phase to the
# simulator's clock is left to chance.
"${rt_robot[@]}" "$bin/skate-sim" "$robot" --realtime --duration 28 --domain "$domain" \
  --report "$work" --quiet \
  2>"$work/sim.err" &
sim=$!
pids+=("$sim")
teleop_status=0 host_status=0 sim_status=0
timeout 60 "${rt_teleop[@]}" "$bin/skate" teleop --script "$script" --domain "$domain" --echo \
  >"$work/teleop.out" 2>"$work/teleop.err" || teleop_status=$?
wait_bounded "$host" 30 || host_status=$?
wait_bounded "$sim" 30 || sim_status=$?
cat "$work/teleop.out"
grep -v "cmd fwd" "$work/teleop.err" || true
tail -n 1 "$work/host.err"
[[ $teleop_status -eq 0 ]] || { echo "teleop exit $teleop_status"; exit 1; }
[[ $host_status -eq 0 ]] || { echo "host exit $host_status"; cat "$work/host.err"; exit 1; }
[[ $sim_status -eq 0 ]] || { echo "sim exit $sim_status"; cat "$work/sim.err"; exit 1; }

# The teleop published the script's five commands, in order.
diff <(awk '{print $4, $8, $10}' "$work/teleop.out") - <<'COMMANDS'
0.0000 0.0000 stand
0.3500 0.0000 skate_forward
0.3500 0.1000 skate_forward
0.3500 0.0000 skate_forward
0.0000 0.0000 stand
COMMANDS
# The host took them (rt/cmd_vel at 20 Hz for 17 s: ~340) and rejected none.
late=$(json_number "$work/sim_summary.json" late_commands)
echo "simulator: $late steps ran with a command that answered older sensors"
accepted=$(json_number "$work/host_summary.json" operator_accepted)
rejected=$(json_number "$work/host_summary.json" operator_rejected)
echo "host: accepted $accepted, rejected $rejected"
((accepted > 250)) || { echo "the host accepted only $accepted commands"; exit 1; }
((rejected == 0)) || { echo "the host rejected $rejected commands"; exit 1; }
# Latency of the first command: teleop publish -> first host tick that used it (same clock).
sent=$(grep -o "first command published at wall time [0-9.]*" "$work/teleop.err" | awk '{print $NF}')
used=$(json_number "$work/host_summary.json" operator_first_command_wall_time)
awk -v a="$sent" -v b="$used" 'BEGIN { printf "first command latency %.2f ms\n", (b - a) * 1e3 }'

# The robot: the script stops it at t 14 of the teleop's clock; from 3 s after the host's plan
# turned to stand, while the host still runs (stop_window), it must be still. Commanded turn:
# 0.1 rad/s for 3 s = 0.3 rad.
read -r stop_t0 stop_t1 < <(stop_window "$work/plan.csv") || exit 1
awk -v t0=0.5 -v min_x=2.0 -v yaw_min=0.1 -v yaw_max=0.6 -v stop_t0="$stop_t0" -v stop_t1="$stop_t1" \
  -f "$source_dir/tests/teleop/robot_motion.awk" "$work/ground_truth.csv"
echo "ok: the teleop script drove the robot forward, turned it left and stopped it"
