#!/usr/bin/env bash
# What a ROS 2 machine sees: skate-sim and skate-host in real time with their defaults (but --sensor-timeout 0.5, as every
# real-time test here: a CI machine stalls a process past the 0.1 s a robot is given), a
# Twist driving the robot forward, and ros2_state_subscriber (plain Fast DDS, ROS 2 types and
# topic names only) on rt/odom, rt/joint_states, rt/tf, rt/imu. Each topic arrives at the rate
# the robot config's <ros2> states (defaults 50/50/50/100 Hz, +-15 %), stamped with increasing
# robot time; tf names odom -> base and the URDF's links; the odometry agrees with the
# simulator's ground truth within the estimator's criteria of wheels_straight (glide velocity
# RMS <= 0.05 m/s, distance error <= 2 %).
#   ros2_state_topics.sh BIN_DIR SOURCE_DIR PUBLISHER SUBSCRIBER DOMAIN
set -euo pipefail
bin=$1 source_dir=$2 publisher=$3 subscriber=$4 domain=$5
work=$(mktemp -d /tmp/skate-ros2-state.XXXXXX)
source "$source_dir/tests/teleop/teleop_common.sh"
cleanup() { kill_all; rm -rf "$work"; }
trap cleanup EXIT
robot=$source_dir/configs/robots/anymal_b_wheels.xml
start_rt_robot "$bin" "$robot" "$domain" 20 "$work"  # drive only once the robot runs
timeout 60 "$subscriber" --domain "$domain" --seconds 14 --odom-csv "$work/odom.csv" >"$work/sub.out" &
sub=$!
pids+=("$sub")
timeout 40 "$publisher" --domain "$domain" --forward 0.3 --seconds 9 --rate 20 >"$work/pub.out"
sub_status=0
wait_bounded "$sub" 40 || sub_status=$?
cat "$work/sub.out" | grep -v "^tf " || true
grep -m 5 "^tf " "$work/sub.out" || true
echo "tf transforms in the first message: $(grep -c '^tf ' "$work/sub.out")"
host_status=0
wait_bounded "$host" 60 || host_status=$?
wait_bounded "$sim" 30 || true
tail -n 1 "$work/host.err"
[[ $host_status -eq 0 ]] || { echo "host exit $host_status"; cat "$work/host.err"; exit 1; }
[[ $sub_status -eq 0 ]] || { echo "subscriber exit $sub_status: a topic was never received"; exit 1; }
python3 - "$work" <<'PY'
import csv, math, re, sys
work = sys.argv[1]
sub = open(work + "/sub.out").read()
want = {"rt/odom": 50, "rt/joint_states": 50, "rt/tf": 50, "rt/imu": 100}
for topic, hz in want.items():
    m = re.search(r"topic %s count (\d+) wall_rate ([\d.]+) stamp_rate ([\d.]+) stamps (\S+)" % topic, sub)
    assert m, topic + " missing"
    n, wall, stamp, order = int(m[1]), float(m[2]), float(m[3]), m[4]
    print("%-16s %5d samples, %.1f Hz on arrival, %.1f Hz by stamp (stated %d)" % (topic, n, wall, stamp, hz))
    assert order == "increasing", topic + ": stamps not increasing"
    assert abs(stamp - hz) <= 0.15 * hz and abs(wall - hz) <= 0.15 * hz, topic + ": not at its rate"
assert "tf odom -> base" in sub, "no odom -> base transform"
assert "tf base -> LF_HIP" in sub, "no base -> LF_HIP transform (URDF names)"
assert "joint_states names 12 first LF_HAA sizes 12 12 12" in sub, "joint_states names"
# Odometry against ground truth: the estimator's frame aligned with the truth at the first
# sample (its yaw starts from the AHRS), as the run metrics do.
odom = list(csv.DictReader(open(work + "/odom.csv")))
gt = list(csv.DictReader(open(work + "/sim/ground_truth.csv")))
assert odom[0]["frame_id"] == "odom" and odom[0]["child_frame_id"] == "base"
gt_t = [float(r["time"]) for r in gt]
import bisect
def truth(t):
    i = min(range(max(0, bisect.bisect_left(gt_t, t) - 1), min(len(gt), bisect.bisect_left(gt_t, t) + 1)),
            key=lambda k: abs(gt_t[k] - t))
    return gt[i]
def yaw(w, x, y, z):
    return math.atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))
o0 = odom[0]; g0 = truth(float(o0["stamp"]))
dyaw = yaw(*(float(g0["q_IB_" + c]) for c in "wxyz")) - yaw(*(float(o0[c]) for c in ("qw", "qx", "qy", "qz")))
c, s = math.cos(dyaw), math.sin(dyaw)
err2 = 0.0; n = 0
for o in odom:
    g = truth(float(o["stamp"]))
    w, x, y, z = (float(g["q_IB_" + k]) for k in "wxyz")
    # ground truth velocity in B (x along the torso)
    R = [[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
         [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
         [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]]
    v = [float(g["v_IB_I_" + k]) for k in "xyz"]
    vx_B = sum(R[i][0] * v[i] for i in range(3))
    err2 += (float(o["vx_B"]) - vx_B) ** 2; n += 1
rms = math.sqrt(err2 / n)
oN = odom[-1]; gN = truth(float(oN["stamp"]))
dxo = float(oN["x"]) - float(o0["x"]); dyo = float(oN["y"]) - float(o0["y"])
est = (c * dxo - s * dyo, s * dxo + c * dyo)
true = (float(gN["p_IB_I_x"]) - float(g0["p_IB_I_x"]), float(gN["p_IB_I_y"]) - float(g0["p_IB_I_y"]))
dist = math.hypot(*true)
derr = math.hypot(est[0] - true[0], est[1] - true[1]) / dist
print("odometry vs ground truth over %d samples: forward velocity RMS %.4f m/s (bound 0.05), "
      "%.2f m travelled, distance error %.2f %% (bound 2 %%); pose variance x %s, twist variance vx %s"
      % (n, rms, dist, 100 * derr, oN["var_x"], oN["var_vx"]))
assert dist > 1.0, "the robot did not move: nothing to compare"
assert rms <= 0.05 and derr <= 0.02, "the odometry disagrees with the ground truth"
assert float(oN["var_x"]) > 0 and float(oN["var_vx"]) > 0, "no covariance"
PY
echo "ok: rt/odom, rt/joint_states, rt/tf and rt/imu in ROS 2 types at their rates; the odometry agrees with the truth"
