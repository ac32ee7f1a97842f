#!/usr/bin/env bash
# Broken physical set-ups and a broken scenario: `skate check` exits non-zero naming the file,
# the line, the leg and the number; skate-sim refuses to start on the same robot.
#   check_broken_setup.sh BIN_DIR SOURCE_DIR DOMAIN
set -euo pipefail
bin=$1 source_dir=$2 domain=$3
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
cp "$source_dir"/configs/robots/anymal_b.urdf "$dir"/
good=$source_dir/configs/robots/anymal_b_wheels.xml

expect_failure() {  # expect_failure NAME PATTERN COMMAND...
  local name=$1 pattern=$2 status=0 out
  shift 2
  out=$("$@" 2>&1) || status=$?
  head -n 8 <<<"$out"  # not a pipe: head leaving early must not SIGPIPE a writer under pipefail
  [[ $status -ne 0 ]] || { echo "$name: expected a non-zero exit"; exit 1; }
  grep -qE "$pattern" <<<"$out" || { echo "$name: expected /$pattern/ in the output"; exit 1; }
  echo "ok: $name (exit $status)"
}

# The hind legs' toe claws 15 mm below the wheels (lines 8 and 9: LH and RH).
sed 's|<param name="radius" value="0.04"/>|<param name="radius" value="0.04"/><param name="claw_position" value="0.07 0 -0.045"/>|' \
  "$good" >"$dir/low_claw.xml"
expect_failure "claw below the wheel" \
  "low_claw.xml:8: leg LH: claw 'claw' clearance above the ground -0.015 m, expected >= 0.005 m" \
  "$bin/skate" check "$dir/low_claw.xml"
expect_failure "skate-sim refuses it" "low_claw.xml:8: the physical set-up fails 2 check" \
  "$bin/skate-sim" "$dir/low_claw.xml" --duration 1 --domain "$domain" --quiet

# The torso on the ground: skates mounted 0.45 m up.
sed 's|<legs>|<legs mount_xyz="0 0 0.45">|' "$good" >"$dir/touching.xml"
expect_failure "link colliders on the ground" \
  "leg LF: link 'LF_SHANK' collider clearance above the ground -0\.[0-9]+ m, expected >= 0.005 m" \
  "$bin/skate" check "$dir/touching.xml"

# A stance out of reach: LF's leg straight.
sed 's|foot_frame="LF_FOOT" nominal_joint_positions="0.03 0.4 -0.8"|foot_frame="LF_FOOT" nominal_joint_positions="0.03 0 0"|' \
  "$good" >"$dir/straight.xml"
expect_failure "a straight leg" "straight.xml:6: leg LF: foot reach ratio .* expected >= 0.1" \
  "$bin/skate" check "$dir/straight.xml"

# Knees too weak to stand.
sed 's/effort="40"/effort="12"/' "$source_dir/configs/robots/anymal_b.urdf" >"$dir/weak.urdf"
sed 's|file="anymal_b.urdf"|file="weak.urdf"|' "$good" >"$dir/weak.xml"
expect_failure "weak knees" "leg [LR][FH]: joint '[LR][FH]_KFE' standing torque / effort limit 1\.[0-9]+, expected <= 0.6 \(15\.[0-9]+ of 12" \
  "$bin/skate" check "$dir/weak.xml"

# A foot frame named wrong.
sed 's|foot_frame="RH_FOOT"|foot_frame="RH_FOT"|' "$good" >"$dir/foot_name.xml"
expect_failure "foot frame named wrong" "leg 'RH': foot frame 'RH_FOT' is not a link of the URDF" \
  "$bin/skate" check "$dir/foot_name.xml"

# A skate of two wheels per leg that does not say which carries the robot's wheel encoder.
sed 's|<param name="track" value="0.05"/>|<param name="track" value="0.05"/><param name="encoder" value="unmarked"/>|' \
  "$source_dir/tests/test_plugins/configs/anymal_b_side_by_side.xml" |
  sed "s|\.\./\.\./\.\./configs/robots/|$(realpath "$source_dir")/configs/robots/|" >"$dir/unmarked.xml"
export SKATE_PLUGIN_PATH=$bin/../test_plugins
expect_failure "which wheel carries the encoder" \
  "unmarked.xml:[0-9]+: .*skate model test::SideBySideSkate: leg LF carries 2 wheels and none is marked" \
  "$bin/skate" check "$dir/unmarked.xml"
expect_failure "skate-sim refuses it too" "unmarked.xml:[0-9]+: <skate>: .*leg LF carries 2 wheels and none is marked" \
  "$bin/skate-sim" "$dir/unmarked.xml" --duration 1 --domain "$domain" --quiet
unset SKATE_PLUGIN_PATH

# A scenario with a misspelled criterion: file:line, through the scenario's own checks.
scenario=$source_dir/configs/scenarios/wheels_straight.xml
line=$(grep -n 'name="max_lateral_drift"' "$scenario" | cut -d: -f1)
mkdir -p "$dir/scenarios"
sed -e "${line}s/max_lateral_drift/max_lateral_drfit/" \
    -e "s|\.\./robots/|$source_dir/configs/robots/|" -e "s|\.\./worlds/|$source_dir/configs/worlds/|" \
    "$scenario" >"$dir/scenarios/bad_criterion.xml"
expect_failure "misspelled criterion" \
  "bad_criterion.xml:${line}: criterion 'max_lateral_drfit': no run has a figure 'lateral_drfit'" \
  "$bin/skate" check "$dir/scenarios/bad_criterion.xml"

# Not a Skate file.
expect_failure "not a Skate file" "skate_dds_profiles.xml:[0-9]+: .*expected a Skate XML file" \
  "$bin/skate" check "$source_dir/configs/dds/skate_dds_profiles.xml"
echo "ok: every broken set-up refused, naming file, line, leg and number"
