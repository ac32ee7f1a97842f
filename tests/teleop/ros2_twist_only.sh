#!/usr/bin/env bash
# A ROS 2 machine drives the robot with nothing but a Twist (issue: "auto" mode, the teleop
# default): skate-sim and skate-host in real time with their defaults (but --sensor-timeout 0.5, as every
# real-time test here: a CI machine stalls a process past the 0.1 s a robot is given), and ros2_twist_publisher
# (plain Fast DDS, ROS 2's types and topic names only, no Skate code).
#   1. 0.3 m/s forward for 10 s: the robot skates >= 2 m forward (ground truth), and once the
#      twists stop it comes to rest (|v| < 0.02 m/s) and stays still; the host's plan shows
#      stand -> skate_forward -> stand, chosen by the velocity alone. At rest within 3 s of
#      the last Twist: the stand request (0.5 s of no Twist) brakes on the hind claws
#      (claw_brake.h); before the brake the robot coasted, 3.0-8.5 s.
#   2. A pure yaw rate (0.3 rad/s, 14 s): the stepping turn turns the robot >= 45 degrees.
#      Then rt/skate/mode (std_msgs/msg/String, as `ros2 topic pub /skate/mode`): a text that
#      is no mode is rejected and counted; "stand" holds the robot standing under a forward
#      twist (an explicit mode overrides auto).
#   ros2_twist_only.sh BIN_DIR SOURCE_DIR PUBLISHER DOMAIN
set -euo pipefail
bin=$1 source_dir=$2 publisher=$3 domain=$4
work=$(mktemp -d /tmp/skate-ros2-twist.XXXXXX)
source "$source_dir/tests/teleop/teleop_common.sh"
cleanup() { kill_all; [[ -n ${KEEP:-} ]] || rm -rf "$work"; }
trap cleanup EXIT
robot=$source_dir/configs/robots/anymal_b_wheels.xml

# run NAME DURATION PUBLISHER_ARGS...: host + sim in real time with defaults, one or more
# publisher invocations separated by ";;".
start_robot() {
  local out=$work/$1 duration=$2
  mkdir -p "$out/host" "$out/sim"
  "${rt_robot[@]}" "$bin/skate-host" "$robot" --realtime --sensor-timeout 0.5 --duration "$duration" --domain "$domain" \
    --report "$out/host" 2>"$out/host.err" &
  host=$!
  pids+=("$host")
  sleep 1
  "${rt_robot[@]}" "$bin/skate-sim" "$robot" --realtime --duration "$duration" --domain "$domain" \
    --report "$out/sim" --quiet 2>"$out/sim.err" &
  sim=$!
  pids+=("$sim")
  # Drive only once the robot runs: the host ticks on the simulator's sensors, and a simulator
  # that starts late (a fresh machine) would otherwise see the Twists come and go before it.
  wait_robot_time "$out/host.err" 1.00 30
}
finish_robot() {
  local out=$work/$1 status=0
  wait_bounded "$host" 60 || status=$?
  wait_bounded "$sim" 30 || true
  tail -n 1 "$out/host.err"
  [[ $status -eq 0 ]] || { echo "host exit $status"; cat "$out/host.err"; exit 1; }
}

# 1. Forward.
start_robot forward 30
timeout 40 "$publisher" --domain "$domain" --forward 0.3 --seconds 10 --rate 20 | tee "$work/pub1.out"
grep -q "published 200" "$work/pub1.out"
finish_robot forward
python3 - "$work/forward" <<'PY'
import csv, json, math, sys
out = sys.argv[1]
plan = list(csv.DictReader(open(out + "/host/plan.csv")))
gt = list(csv.DictReader(open(out + "/sim/ground_truth.csv")))
host = json.load(open(out + "/host/host_summary.json"))
modes = []
for r in plan:
    m = int(float(r["mode"]))
    if not modes or modes[-1] != m:
        modes.append(m)
print("plan modes in order:", modes, "mode changes", host["operator_mode_changes"])
assert modes == [0, 1, 0], "expected stand -> skate_forward -> stand from the Twist alone"
# The twists stopped where the command's plateau ends, less the deadman (0.5 s).
t_fall = next(float(r["time"]) for r, nxt in zip(plan, plan[1:])
              if float(r["v_forward"]) > 0.2999 and float(nxt["v_forward"]) < 0.2999)
t_stop = t_fall - 0.5
x0 = float(gt[0]["p_IB_I_x"])
def at(t):
    return min(gt, key=lambda r: abs(float(r["time"]) - t))
dx = float(at(t_stop)["p_IB_I_x"]) - x0
# Until half a second before the host's last tick: when the host leaves, the simulator holds the
# robot in damping, which is not the robot standing.
t_end = float(plan[-1]["time"]) - 0.5
speed = lambda r: math.hypot(float(r["v_IB_I_x"]), float(r["v_IB_I_y"]))
# Still = no net motion: every 0.5 s window's net speed (displacement / 0.5 s) below 0.02 m/s.
# (A one-sample velocity is not: a 0.1 s stall of a loaded machine's real-time loop twitches a
# standing robot, e.g. 0.035 m/s for a tenth of a second, 3 mm, then back.)
def net_speed(t):
    a, b = at(t), at(t + 0.5)
    return math.hypot(float(b["p_IB_I_x"]) - float(a["p_IB_I_x"]),
                      float(b["p_IB_I_y"]) - float(a["p_IB_I_y"])) / 0.5
starts = [t_stop + 0.1 * k for k in range(int((t_end - 0.5 - t_stop) / 0.1) + 1)]
moving = [t for t in starts if net_speed(t) >= 0.02]
t_rest = (moving[-1] + 0.5) if moving else t_stop
at3 = speed(at(t_stop + 3.0))
claws = [float(r["LH_claw_fn"]) + float(r["RH_claw_fn"]) for r in gt if float(r["time"]) > t_stop]
print("twists stopped at t %.2f s: %.2f m forward (bound 2); |v| %.3f m/s 3 s later; at rest "
      "(every 0.5 s window's net speed < 0.02 m/s from then on) from t %.2f s, %.2f s after the "
      "last Twist (bound 3); %.1f s of rest seen; hind claws' load after it up to %.0f N" %
      (t_stop, dx, at3, t_rest, t_rest - t_stop, t_end - t_rest, max(claws)))
assert dx >= 2.0, "skated less than 2 m"
assert t_rest - t_stop <= 3.0, "not at rest within 3 s of the twists stopping"
assert max(claws) > 20.0, "the hind claws never bit: it did not brake on them"
assert t_end - t_rest >= 2.0, "too little of the run after the stop to see it stay at rest"
PY

# 2. Yaw only, then rt/skate/mode.
start_robot yaw 30
timeout 40 "$publisher" --domain "$domain" --forward 0 --yaw-rate 0.3 --seconds 14 --rate 20 | tee "$work/pub2.out"
timeout 30 "$publisher" --domain "$domain" --mode no_such_mode --forward 0 --seconds 0.5 --rate 20 | tee "$work/pub3.out"
timeout 30 "$publisher" --domain "$domain" --mode stand --forward 0.3 --seconds 3 --rate 20 | tee "$work/pub4.out"
grep -q "mode stand (matched)" "$work/pub4.out"
finish_robot yaw
python3 - "$work/yaw" <<'PY'
import csv, json, math, sys
out = sys.argv[1]
plan = list(csv.DictReader(open(out + "/host/plan.csv")))
gt = list(csv.DictReader(open(out + "/sim/ground_truth.csv")))
host = json.load(open(out + "/host/host_summary.json"))
def yaw(r):
    w, x, y, z = (float(r["q_IB_" + c]) for c in "wxyz")
    return math.atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))
total, prev = 0.0, yaw(gt[0])
for r in gt[1:]:
    y = yaw(r)
    d = (y - prev + math.pi) % (2 * math.pi) - math.pi
    total += d
    prev = y
modes = sorted(set(int(float(r["mode"])) for r in plan))
pushed = [r for r in plan if float(r["v_forward"]) > 0.1]
print("turned %.1f deg (bound 45); plan modes %s; mode text rejected %d; forward-commanded rows "
      "%d, their modes %s" % (math.degrees(total), modes, host["operator_mode_rejected"],
                              len(pushed), sorted(set(int(float(r["mode"])) for r in pushed))))
assert math.degrees(total) >= 45.0, "the stepping turn turned less than 45 degrees"
assert host["operator_mode_rejected"] == 1, "the unknown mode text was not rejected once"
assert pushed, "the forward twist after 'stand' never reached the planner"
assert all(int(float(r["mode"])) == 0 for r in pushed), "an explicit stand did not hold"
assert modes == [0], "the robot left stand"
PY
echo "ok: a Twist alone drives the robot forward and turns it; it stops when the twists stop; rt/skate/mode is obeyed"
