#!/usr/bin/env bash
# A robot on passive wheels set down on a 3° slope and asked to stand: it rolls back, then the
# claw brake (claw_brake.h) puts the front skates' heel claws down and it stays parked on them.
# In process, the truth read from ground_truth.csv: at rest (every 0.25 s window's net speed
# below 0.02 m/s) from before 2.5 s to the end, the front claws bearing load, the roll-back
# under 0.45 m. Measured: at rest from 1.54 s, 0.303 m down. (With brake off the stand's heel
# claws happen to touch on this slope as the robot pitches back: at rest from 1.6 s, 0.22 m; the
# brake does not beat that here, it makes the hold deliberate.)
#   stand_on_slope.sh SKATE SOURCE_DIR OUT
set -euo pipefail
skate=$1 src=$2 out=$3
rm -rf "$out"
mkdir -p "$out"
cat >"$out/slope_3deg.xml" <<XML
<?xml version="1.0"?>
<skate_world name="slope_3deg" format="1">
  <incline angle_deg="3" heading_deg="0" height="0" friction="0.8"/>
</skate_world>
XML
cat >"$out/stand_on_slope.xml" <<XML
<?xml version="1.0"?>
<skate_scenario name="stand_on_slope" format="1">
  <robot config="$src/configs/robots/anymal_b_wheels.xml"/>
  <world file="$out/slope_3deg.xml"/>
  <run duration="6" seed="1"/>
  <commands>
    <at t="0" mode="stand"/>
  </commands>
  <criteria>
    <criterion name="max_roll_pitch" value="0.25"/>
    <criterion name="max_height_deviation" value="0.08"/>
    <criterion name="max_non_skate_contact_force" value="5"/>
  </criteria>
</skate_scenario>
XML
timeout 120 "$skate" run "$out/stand_on_slope.xml" --inprocess --quiet --report "$out/run" >"$out/run.json"
python3 - "$out/run" <<'PY'
import csv, math, sys
gt = list(csv.DictReader(open(sys.argv[1] + "/ground_truth.csv")))
t = [float(r["time"]) for r in gt]
x = [float(r["p_IB_I_x"]) for r in gt]
W = 0.25
j, rest = len(gt) - 1, 0.0
for i in range(len(gt) - 1, -1, -1):  # the last window still moving, from the end back
    while j > i and t[j - 1] >= t[i] + W:
        j -= 1
    if t[j] < t[i] + W - 1e-9:
        continue
    if abs(x[j] - x[i]) / (t[j] - t[i]) >= 0.02:
        rest = t[min(i + 1, len(gt) - 1)]
        break
claws = min(float(r["LF_claw_fn"]) + float(r["RF_claw_fn"]) for r in gt if float(r["time"]) > rest)
back = min(x)
print("at rest from t %.2f s (bound 2.5), %.3f m down the slope (bound 0.45), front claws bearing "
      "at least %.0f N from then on" % (rest, -back, claws))
assert rest <= 2.5, "not at rest on the slope by 2.5 s"
assert -back <= 0.45, "rolled too far before stopping"
assert claws > 50.0, "the front claws do not hold it"
PY
echo "stand_on_slope: ok"
