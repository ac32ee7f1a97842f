#!/usr/bin/env bash
# Walking on locked skates (issue 23): the shipped wheel robot (its skate, sensors and EKF) with
# a lock on each wheel (2 N·m, engaged in 0.1 s), the trot's planner with lock_wheels and the
# trot's controller, on the trot scenario (0.3 m/s for 19 s). With the EKF's touchdown taken
# only once the foot has stopped (contact_speed_max 0.05 m/s for contact_settle_time 0.01 s)
# seeds 1-5 walk without a fall; by the force alone (the EKF's default) a swing that ends a few
# millimetres up is taken as a touchdown and the robot falls (seed 2 at ≈ 14 s). In process.
#   walk_on_locked_wheels.sh SKATE SOURCE_DIR OUT
set -euo pipefail
skate=$1 src=$2 out=$3
rm -rf "$out"
mkdir -p "$out"
src=$(cd "$src" && pwd) out=$(cd "$out" && pwd)
python3 - "$src/configs/robots" "$out" <<'PY'
import re, sys
robots, out = sys.argv[1], sys.argv[2]
wheels = open(robots + "/anymal_b_wheels.xml").read()
trot = open(robots + "/anymal_b_trot.xml").read()
parts = re.search(r"  <sensors>.*?</estimator>", wheels, re.S).group(0)
radius = '<param name="radius" value="0.04"/>'
assert parts.count(radius) == 1, "the wheel skate's radius line moved"
parts = parts.replace(radius, radius + '\n    <param name="lock_torque" value="2"/>'
                      '\n    <param name="lock_engage_time" value="0.1"/>')
robot, n = re.subn(r'  <skate model="skate::PointFoot">.*?<estimator class="skate::EkfEstimator"/>',
                   lambda m: parts, trot, flags=re.S)
assert n == 1, "the trot robot's skate and estimator moved"
robot = robot.replace('<urdf file="anymal_b.urdf"', '<urdf file="%s/anymal_b.urdf"' % robots)
robot = robot.replace('<planner class="skate::WalkingPlanner">',
                      '<planner class="skate::WalkingPlanner">\n    <param name="lock_wheels" value="true"/>')
open(out + "/force_only.xml", "w").write(robot)
settle = ('<estimator class="skate::EkfEstimator">\n    <param name="contact_speed_max" value="0.05"/>'
          '\n    <param name="contact_settle_time" value="0.01"/>')
assert robot.count('<estimator class="skate::EkfEstimator">') == 1
open(out + "/settled.xml", "w").write(robot.replace('<estimator class="skate::EkfEstimator">', settle))
PY
run() {  # run NAME CONFIG SEED: the run's summary JSON into OUT/NAME.json (criteria may fail)
  local status=0
  timeout 120 "$skate" run "$src/configs/scenarios/trot.xml" --inprocess --quiet --seed "$3" \
    --robot "$out/$2.xml" --report "$out/$1" >"$out/$1.json" || status=$?
  # 1: criteria failed (judged below); anything else: the run itself did not happen.
  if ((status > 1)); then
    echo "FAILED: $1: skate run exit $status" >&2
    exit 1
  fi
}
for seed in 1 2 3 4 5; do run "settled_$seed" settled "$seed"; done
run force_only_2 force_only 2
python3 - "$out" <<'PY'
import json, sys
out = sys.argv[1]
bad = 0
for seed in range(1, 6):
    d = json.load(open("%s/settled_%d.json" % (out, seed)))
    ok = (d["fell"] == 0.0 and d["mean_speed"] >= 0.25 and d["height_deviation"] <= 0.03
          and d["roll_pitch"] <= 0.1)
    print("seed %d: fell %g, mean speed %.3f m/s, height deviation %.4f m, roll/pitch %.3f rad, "
          "COT %.3f, estimator roll/pitch RMS %.4f rad: %s" % (seed, d["fell"], d["mean_speed"],
          d["height_deviation"], d["roll_pitch"], d["cot"], d["estimator_roll_pitch_rms"],
          "ok" if ok else "FAILED"))
    bad |= not ok
d = json.load(open(out + "/force_only_2.json"))
print("force only, seed 2: fell %g (expected: a fall)" % d["fell"])
bad |= d["fell"] != 1.0
sys.exit(1 if bad else 0)
PY
echo "ok: walking on locked wheels, seeds 1-5"
