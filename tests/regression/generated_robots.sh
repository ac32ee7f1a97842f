#!/usr/bin/env bash
# Robots nobody tuned for: the six quadrupeds of tests/support/quadruped_urdf.py --sample, each
# made a robot config by `skate robot init` from a shipped template (which also runs
# `skate check`), run through a shipped scenario with only the robot config changed. Every one
# must pass every criterion of the scenario. Prints each robot's figures and margins.
#   generated_robots.sh SKATE SOURCE_DIR BUILD_DIR SCENARIO TEMPLATE
# e.g. generated_robots.sh build/bin/skate . build wheels_straight anymal_b_wheels
set -euo pipefail
skate=$1 source_dir=$2 build_dir=$3 scenario=$4 template=$5
out=$build_dir/report/generated_robots_$scenario
rm -rf "$out"
mkdir -p "$out"
python3 "$source_dir/tests/support/quadruped_urdf.py" --sample "$out" >"$out/robots.list"
failed=0
while read -r robot; do
  config=$out/${robot}_$template.xml
  if ! "$skate" robot init "$out/$robot.urdf" --template "$source_dir/configs/robots/$template.xml" \
      -o "$config" --force >"$out/$robot.init.log" 2>&1; then
    cat "$out/$robot.init.log"
    echo "FAILED: skate robot init $robot"
    failed=1
    continue
  fi
  status=0
  "$skate" run "$source_dir/configs/scenarios/$scenario.xml" --inprocess --quiet \
    --robot "$config" --report "$out/$robot" >"$out/$robot.json" 2>"$out/$robot.err" || status=$?
  python3 - "$robot" "$out/$robot.json" "$status" <<'PY' || failed=1
import json, sys
robot, path, status = sys.argv[1], sys.argv[2], int(sys.argv[3])
try:
    d = json.loads(open(path).read().strip().splitlines()[-1])
except Exception as e:
    print("%-20s FAILED: no run summary (%s), skate run exit %d" % (robot, e, status))
    sys.exit(1)
keys = ["distance", "mean_speed", "cot", "claw_contact_outside_push", "com_shift_before_push",
        "lateral_tracking_rms", "com_support_margin"]
figures = " ".join("%s %.4g" % (k, d[k]) for k in keys if k in d)
ok = d.get("pass") is True and status == 0
print("%-20s %s  %s" % (robot, "pass" if ok else "FAILED " + "; ".join(d.get("failed", [])), figures))
sys.exit(0 if ok else 1)
PY
done <"$out/robots.list"
if [ "$failed" -ne 0 ]; then
  echo "FAILED: not every generated robot passes $scenario (configs, logs: $out)"
  exit 1
fi
echo "ok: every generated robot passes $scenario"
