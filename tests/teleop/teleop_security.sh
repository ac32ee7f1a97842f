#!/usr/bin/env bash
# DDS-Security end to end (`skate security init`, --security on skate-host, skate-sim and
# skate teleop; loopback profile):
#   1. a tampered permissions or governance file stops skate-host at start: non-zero exit,
#      the message names the file;
#   2. against a secure robot, none of these moves it: a teleop whose identity comes from
#      another CA, the "observer" identity (permissions without publish on rt/cmd_vel), a
#      teleop without security — the host accepts no command and the robot stays put;
#   3. the authorized teleop identity drives it forward.
#   teleop_security.sh BIN_DIR SOURCE_DIR DOMAIN
set -euo pipefail
bin=$1 source_dir=$2 domain=$3
work=$(mktemp -d /tmp/skate-teleop-security.XXXXXX)
source "$source_dir/tests/teleop/teleop_common.sh"
cleanup() { kill_all; rm -rf "$work"; }
trap cleanup EXIT
robot=$source_dir/configs/robots/anymal_b_wheels.xml
script=$source_dir/tests/teleop/forward_short.xml
sec=$work/sec rogue=$work/rogue

"$bin/skate" security init "$sec"
"$bin/skate" security init "$rogue"
for id in host sim hal teleop observer; do
  for f in cert.pem key.pem permissions.p7s; do [[ -s $sec/$id/$f ]] || { echo "no $id/$f"; exit 1; }; done
  openssl verify -CAfile "$sec/ca/ca.pem" "$sec/$id/cert.pem" >/dev/null
  openssl smime -verify -in "$sec/$id/permissions.p7s" -CAfile "$sec/ca/ca.pem" -out /dev/null 2>/dev/null
done
# A second init into the same directory must not silently replace the CA.
status=0
"$bin/skate" security init "$sec" 2>"$work/again.err" || status=$?
[[ $status -ne 0 ]] && grep -q "already holds a CA" "$work/again.err"

# 1. Tampered files: the signed text changes, the signature no longer matches.
for target in host/permissions.p7s governance.p7s; do
  rm -rf "$work/bad" && cp -r "$sec" "$work/bad"
  sed -i 's|skate/joint_command|skate/joint_commanx|; s|<rtps_protection_kind>SIGN<|<rtps_protection_kind>NONE<|' \
    "$work/bad/$target"
  ! cmp -s "$sec/$target" "$work/bad/$target" || { echo "tampering changed nothing"; exit 1; }
  status=0
  timeout 30 "$bin/skate-host" "$robot" --realtime --sensor-timeout 0.5 --duration 1 --domain "$domain" \
    --security "$work/bad" 2>"$work/tampered.err" || status=$?
  cat "$work/tampered.err"
  [[ $status -ne 0 && $status -ne 124 ]] || { echo "tampered $target: host exit $status"; exit 1; }
  grep -q "$work/bad/$target: the signature of this .* document does not verify" "$work/tampered.err"
done
echo "ok: tampered permissions and governance are refused at start, naming the file"

start_robot() {  # start_robot REPORT SECONDS
  "${rt_robot[@]}" "$bin/skate-host" "$robot" --realtime --sensor-timeout 0.5 --duration "$2" --domain "$domain" --report "$1" \
    --security "$sec" 2>"$1.host.err" &
  host=$!
  pids+=("$host")
  sleep 1
  "${rt_robot[@]}" "$bin/skate-sim" "$robot" --realtime --duration "$2" --domain "$domain" --report "$1" \
    --quiet --security "$sec" 2>"$1.sim.err" &
  sim=$!
  pids+=("$sim")
}
stop_robot() {  # stop_robot REPORT
  local hs=0 ss=0
  wait_bounded "$host" 60 || hs=$?
  wait_bounded "$sim" 60 || ss=$?
  tail -n 1 "$1.host.err"
  [[ $hs -eq 0 && $ss -eq 0 ]] || { echo "host exit $hs, sim exit $ss"; cat "$1.host.err" "$1.sim.err"; exit 1; }
}

# 2. Unauthorized operators against a secure robot.
mkdir -p "$work/denied"
start_robot "$work/denied" 20
status=0
timeout 60 "${rt_teleop[@]}" "$bin/skate" teleop --script "$script" --domain "$domain" --security "$rogue" \
  --wait-for-robot 6 2>"$work/rogue.err" || status=$?
cat "$work/rogue.err"
[[ $status -eq 3 ]] || { echo "teleop of another CA: expected exit 3 (no robot matched), got $status"; exit 1; }
status=0
timeout 60 "${rt_teleop[@]}" "$bin/skate" teleop --script "$script" --domain "$domain" --security "$sec" \
  --identity observer --wait-for-robot 6 2>"$work/observer.err" || status=$?
cat "$work/observer.err"
[[ $status -eq 2 ]] || { echo "observer: expected exit 2 (writer refused), got $status"; exit 1; }
grep -q "cannot create the DDS writer of rt/cmd_vel.*$sec/observer/permissions.p7s" "$work/observer.err"
status=0
timeout 60 "${rt_teleop[@]}" "$bin/skate" teleop --script "$script" --domain "$domain" --wait-for-robot 5 \
  2>"$work/plain.err" || status=$?
cat "$work/plain.err"
[[ $status -eq 3 ]] || { echo "teleop without security: expected exit 3, got $status"; exit 1; }
stop_robot "$work/denied"
accepted=$(json_number "$work/denied/host_summary.json" operator_accepted)
((accepted == 0)) || { echo "the host accepted $accepted commands from unauthorized operators"; exit 1; }
awk -F, 'NR > 1 { d = sqrt($3 * $3 + $4 * $4); if (d > m) m = d }
         END { printf "robot moved at most %.4f m while unauthorized operators tried\n", m; exit !(m < 0.1) }' \
  "$work/denied/ground_truth.csv"
echo "ok: another CA, permissions without rt/cmd_vel, and no security cannot move the robot"

# 3. The authorized teleop.
mkdir -p "$work/allowed"
start_robot "$work/allowed" 14
status=0
timeout 60 "${rt_teleop[@]}" "$bin/skate" teleop --script "$script" --domain "$domain" --security "$sec" \
  2>"$work/allowed.err" || status=$?
grep -v "cmd fwd" "$work/allowed.err"
[[ $status -eq 0 ]] || { echo "authorized teleop exit $status"; exit 1; }
stop_robot "$work/allowed"
accepted=$(json_number "$work/allowed/host_summary.json" operator_accepted)
((accepted > 100)) || { echo "the host accepted only $accepted commands"; exit 1; }
awk -F, 'NR > 1 { x = $3 } END { printf "robot went %.3f m forward under DDS security\n", x; exit !(x > 1.0) }' \
  "$work/allowed/ground_truth.csv"
echo "ok: the authorized teleop drives the robot with DDS security on"
