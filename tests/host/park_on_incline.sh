#!/usr/bin/env bash
# The wheel lock through the whole stack (issue 23): a robot on passive wheels whose skates
# carry a lock (lock_torque 2 N·m, lock_engage_time 0.1 s), set down on the 10° incline and
# parked by the stand planner (lock_wheels): the controller asks the locks through the joint
# command (JointCommand::wheel_lock) and stands each leg on its locked rows once engaged. Run in
# process, over DDS (skate-sim) and through the hardware path (skate-host <-> DDS <-> skate-hal
# <-> UDP <-> skate-robot-emulator): every path holds the robot, the locks at their 2 N·m from
# 0.1 s; the same robot with lock_wheels false rolls away. The truth from ground_truth.csv.
#   park_on_incline.sh BIN SOURCE_DIR OUT DOMAIN
set -euo pipefail
bin=$1 src=$2 out=$3 domain=$4
source "$src/tests/support/process_helpers.sh"
fail() {
  echo "FAILED: $*" >&2
  exit 1
}
rm -rf "$out"
mkdir -p "$out"
src=$(cd "$src" && pwd) out=$(cd "$out" && pwd)
pids=()
trap 'for p in "${pids[@]}"; do kill -9 "$p" 2>/dev/null || true; done' EXIT

# The shipped wheel robot with a lock on its wheels and the stand planner in place of skating.
python3 - "$src/configs/robots/anymal_b_wheels.xml" "$out" <<'PY'
import re, sys
shipped, out = sys.argv[1], sys.argv[2]
text = open(shipped).read()
text = text.replace('<urdf file="anymal_b.urdf"', '<urdf file="%s"' % shipped.replace("anymal_b_wheels.xml", "anymal_b.urdf"))
radius = '<param name="radius" value="0.04"/>'
assert text.count(radius) == 1, "the wheel skate's radius line moved"
text = text.replace(radius, radius + '\n    <param name="lock_torque" value="2"/>'
                    '\n    <param name="lock_engage_time" value="0.1"/>')
for lock in ("true", "false"):
    robot, n = re.subn(r'<planner class="skate::SkatingPlanner">.*?</planner>',
                       '<planner class="skate::StandPlanner">\n    <param name="lock_wheels" value="%s"/>\n  </planner>' % lock,
                       text, flags=re.S)
    assert n == 1, "no skating planner to replace"
    open("%s/robot_lock_%s.xml" % (out, lock), "w").write(robot)
PY
cat >"$out/park_on_incline.xml" <<XML
<?xml version="1.0"?>
<skate_scenario name="park_on_incline" format="1">
  <robot config="$out/robot_lock_true.xml"/>
  <world file="$src/configs/worlds/incline_10deg.xml"/>
  <run duration="6" seed="1"/>
  <commands>
    <at t="0" mode="stand"/>
  </commands>
  <criteria>
    <criterion name="max_roll_pitch" value="0.1"/>
    <criterion name="max_height_deviation" value="0.03"/>
    <criterion name="max_non_skate_contact_force" value="5"/>
    <criterion name="max_path_length" value="0.1"/>
  </criteria>
</skate_scenario>
XML

# check REPORT LOCKED: the truth of one run against what a parked (or a free) robot does.
check() {
  python3 - "$1" "$2" <<'PY'
import csv, sys
report, locked = sys.argv[1], sys.argv[2] == "true"
gt = list(csv.DictReader(open(report + "/ground_truth.csv")))
legs = ["LF", "RF", "LH", "RH"]
radius, engage = 0.04, 0.1
t = [float(r["time"]) for r in gt]
dt = t[1] - t[0]
# Each wheel's roll along the slope after the lock's engage time (m, at the rim), and the
# torso's net travel down the slope over the run.
roll = max(abs(sum(float(r[l + "_wheel_qd"]) for r in gt if float(r["time"]) > engage)) * dt * radius
           for l in legs)
travel = float(gt[-1]["p_IB_I_x"]) - float(gt[0]["p_IB_I_x"])
lock_at = min((float(r["time"]) for r in gt if all(float(r[l + "_wheel_lock"]) >= 2.0 for l in legs)),
              default=float("nan"))
print("%s: wheel roll after %.1f s %.4f m, torso travel %.4f m, every lock at 2 N·m from %.4f s"
      % (report, engage, roll, travel, lock_at))
if locked:
    ok = roll <= 0.005 and abs(travel) <= 0.01 and abs(lock_at - engage) <= 0.01
else:
    ok = travel < -5.0 and lock_at != lock_at and all(float(r[l + "_wheel_lock"]) == 0.0 for r in gt for l in legs)
sys.exit(0 if ok else 1)
PY
}

for lock in true false; do
  status=0
  timeout 120 "$bin/skate" run "$out/park_on_incline.xml" --inprocess --quiet \
    --robot "$out/robot_lock_$lock.xml" --report "$out/inprocess_$lock" >"$out/inprocess_$lock.json" || status=$?
  if [[ $lock == true ]]; then
    [[ $status -eq 0 ]] || fail "parked in process: skate run exit $status: $(cat "$out/inprocess_$lock.json")"
  else
    [[ $status -eq 1 ]] || fail "free in process: skate run exit $status, expected 1 (criteria fail)"
  fi
  check "$out/inprocess_$lock" "$lock" || fail "in process, lock_wheels $lock"
done
echo "ok: in process, parked with its locks and rolling away without"

timeout 120 "$bin/skate" run "$out/park_on_incline.xml" --quiet --domain "$domain" \
  --report "$out/dds" >"$out/dds.json" || fail "parked over DDS: $(cat "$out/dds.json")"
check "$out/dds" true || fail "over DDS"
cmp -s "$out/dds/ground_truth.csv" "$out/inprocess_true/ground_truth.csv" ||
  fail "over DDS the run differs from the one in process"
echo "ok: over DDS (skate-sim), the same run bit for bit"

# The hardware path: the lock bits cross the HAL's safety layer and the UDP protocol.
d=$((domain + 1)) port=$((17560 + (domain + 1) % 100))
hal=$out/hal
mkdir -p "$hal"
cat >"$hal/hal.xml" <<XML
<?xml version="1.0"?>
<skate_hal name="park_on_incline" format="1">
  <robot config="$out/robot_lock_true.xml"/>
  <driver class="skate::hal::UdpDriver"><param name="port" value="$port"/></driver>
  <safety command_timeout_periods="3" soft_start="0"/>
</skate_hal>
XML
"$bin/skate-robot-emulator" "$out/robot_lock_true.xml" --scenario "$out/park_on_incline.xml" \
  --port "$port" --report "$hal" --quiet 2>"$hal/emulator.err" &
emulator=$!
pids+=("$emulator")
"$bin/skate-hal" "$hal/hal.xml" --scenario "$out/park_on_incline.xml" --domain "$d" \
  --report "$hal" --quiet 2>"$hal/hal.err" &
hal_pid=$!
pids+=("$hal_pid")
"$bin/skate-host" "$out/robot_lock_true.xml" --scenario "$out/park_on_incline.xml" --domain "$d" \
  --report "$hal" --quiet 2>"$hal/host.err" &
host=$!
pids+=("$host")
status=0
wait_exit "$emulator" 120 || status=$?
[[ $status -eq 0 ]] || fail "emulator exit $status: $(cat "$hal/emulator.err")"
status=0
wait_exit "$hal_pid" 30 || status=$?
[[ $status -eq 0 ]] || fail "skate-hal exit $status: $(cat "$hal/hal.err")"
status=0
wait_exit "$host" 30 || status=$?
[[ $status -eq 0 || $status -eq 4 ]] || fail "skate-host exit $status: $(cat "$hal/host.err")"
check "$hal" true || fail "through the HAL"
cmp -s "$hal/ground_truth.csv" "$out/inprocess_true/ground_truth.csv" ||
  fail "through the HAL the run differs from the one in process"
echo "ok: through the HAL and the UDP protocol, the same run bit for bit"
