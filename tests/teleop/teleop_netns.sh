#!/usr/bin/env bash
# Teleop across hosts: two network namespaces joined by a veth pair stand for the operator's
# machine and the robot. In the robot's: skate-host and skate-sim --realtime on the lan
# profile (Fast DDS default transports: multicast discovery, UDP + SHM); in the operator's:
# skate teleop --script on lan_udp_only, so nothing can reach the robot but UDP over the veth
# (the namespaces have only lo and the veth). The robot must follow the script: forward,
# left turn, stop. Needs root (ip netns); names are unique per run; everything is removed on
# every exit path.
#   teleop_netns.sh BIN_DIR SOURCE_DIR DOMAIN
set -euo pipefail
bin=$1 source_dir=$2 domain=$3
work=$(mktemp -d /tmp/skate-teleop-netns.XXXXXX)
source "$source_dir/tests/teleop/teleop_common.sh"
tag=$$$RANDOM
tag=${tag: -8}
ns_robot=skr$tag ns_op=sko$tag veth_robot=vr$tag veth_op=vo$tag
net=10.$((RANDOM % 200 + 20)).$((RANDOM % 250))
cleanup() {
  kill_all
  ip netns del "$ns_robot" 2>/dev/null || true
  ip netns del "$ns_op" 2>/dev/null || true
  rm -rf "$work"
}
trap cleanup EXIT

ip netns add "$ns_robot"
ip netns add "$ns_op"
ip link add "$veth_robot" type veth peer name "$veth_op"
ip link set "$veth_robot" netns "$ns_robot"
ip link set "$veth_op" netns "$ns_op"
ip -n "$ns_robot" addr add "$net.1/24" dev "$veth_robot"
ip -n "$ns_op" addr add "$net.2/24" dev "$veth_op"
for pair in "$ns_robot $veth_robot" "$ns_op $veth_op"; do
  set -- $pair
  ip -n "$1" link set lo up
  ip -n "$1" link set "$2" up
  ip -n "$1" route add 224.0.0.0/4 dev "$2"  # discovery multicast goes out on the veth
done
echo "namespaces $ns_robot ($net.1) and $ns_op ($net.2), veth $veth_robot-$veth_op"

# The robot config on the lan profile (the URDF path made absolute for the copy).
sed -e "s|<urdf file=\"anymal_b.urdf\"/>|<urdf file=\"$source_dir/configs/robots/anymal_b.urdf\"/>|" \
    -e 's|profile="loopback"|profile="lan"|' \
    "$source_dir/configs/robots/anymal_b_wheels.xml" >"$work/robot_lan.xml"
grep -q 'profile="lan"' "$work/robot_lan.xml"

# --insecure: the lan profile without DDS-Security is refused otherwise (here the namespaces are
# the whole network).
ip netns exec "$ns_robot" "${rt_robot[@]}" "$bin/skate-host" "$work/robot_lan.xml" --realtime --sensor-timeout 0.5 \
  --insecure --duration 28 --domain "$domain" --report "$work" 2>"$work/host.err" &
host=$!
pids+=("$host")
sleep 1
# The seeded sensors and drives, as every scenario has them. The host ticks on each sensor
# sample's arrival (skate-host --realtime, the robot being the clock): of 11 200 steps the
# simulator ran 4-8 with a command that answered older sensors (late_commands in its summary,
# against 11-97 with the host on its own timer (--own-clock), whose phase to the
# simulator's clock is left to chance.
ip netns exec "$ns_robot" "${rt_robot[@]}" "$bin/skate-sim" "$work/robot_lan.xml" --realtime \
  --duration 28 \
  --domain "$domain" --report "$work" --quiet 2>"$work/sim.err" &
sim=$!
pids+=("$sim")
rx_before=$(ip netns exec "$ns_robot" cat "/sys/class/net/$veth_robot/statistics/rx_bytes")
teleop_status=0 host_status=0 sim_status=0
timeout 60 ip netns exec "$ns_op" "${rt_teleop[@]}" "$bin/skate" teleop --script \
  "$source_dir/tests/teleop/drive_turn_stop.xml" --domain "$domain" --profile lan_udp_only \
  --echo >"$work/teleop.out" 2>"$work/teleop.err" || teleop_status=$?
rx_after=$(ip netns exec "$ns_robot" cat "/sys/class/net/$veth_robot/statistics/rx_bytes")
wait_bounded "$host" 30 || host_status=$?
wait_bounded "$sim" 30 || sim_status=$?
cat "$work/teleop.out"
grep -v "cmd fwd" "$work/teleop.err" || true
tail -n 1 "$work/host.err"
[[ $teleop_status -eq 0 ]] || { echo "teleop exit $teleop_status"; exit 1; }
[[ $host_status -eq 0 ]] || { echo "host exit $host_status"; cat "$work/host.err"; exit 1; }
[[ $sim_status -eq 0 ]] || { echo "sim exit $sim_status"; cat "$work/sim.err"; exit 1; }
echo "veth into the robot's namespace: $((rx_after - rx_before)) bytes during the session"
# 20 Hz Twist samples for 17 s plus discovery are well over 50 kB.
(( rx_after - rx_before > 50000 )) || { echo "too little traffic crossed the veth"; exit 1; }
late=$(json_number "$work/sim_summary.json" late_commands)
echo "simulator: $late steps ran with a command that answered older sensors"
accepted=$(json_number "$work/host_summary.json" operator_accepted)
echo "host: accepted $accepted"
((accepted > 250)) || { echo "the host accepted only $accepted commands"; exit 1; }
read -r stop_t0 stop_t1 < <(stop_window "$work/plan.csv") || exit 1
awk -v t0=0.5 -v min_x=2.0 -v yaw_min=0.1 -v yaw_max=0.6 -v stop_t0="$stop_t0" -v stop_t1="$stop_t1" \
  -f "$source_dir/tests/teleop/robot_motion.awk" "$work/ground_truth.csv"
echo "ok: teleop in another network namespace drove the robot over the veth (lan profile)"
