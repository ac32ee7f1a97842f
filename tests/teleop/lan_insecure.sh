#!/usr/bin/env bash
# Open to the network only on purpose: skate-host (and skate-hal: same code, MakeParticipant)
# on the "lan" profile without DDS-Security refuses to start, naming the switch; with
# --insecure it starts and says once what is open. The started host runs in a network
# namespace of its own (only lo), so the lan profile's traffic never leaves it.
#   lan_insecure.sh BIN_DIR SOURCE_DIR DOMAIN
set -euo pipefail
bin=$1 source_dir=$2 domain=$3
work=$(mktemp -d /tmp/skate-lan-insecure.XXXXXX)
trap 'rm -rf "$work"' EXIT
sed -e "s|<urdf file=\"anymal_b.urdf\"/>|<urdf file=\"$source_dir/configs/robots/anymal_b.urdf\"/>|" \
    -e 's|profile="loopback"|profile="lan"|' \
    "$source_dir/configs/robots/anymal_b_wheels.xml" >"$work/robot_lan.xml"
grep -q 'profile="lan"' "$work/robot_lan.xml"
status=0
timeout 30 "$bin/skate-host" "$work/robot_lan.xml" --realtime --duration 0.5 --domain "$domain" \
  2>"$work/refused.err" || status=$?
cat "$work/refused.err"
((status == 2)) || { echo "expected exit 2 (refused), got $status"; exit 1; }
grep -q -- "--insecure" "$work/refused.err" || { echo "the refusal does not name --insecure"; exit 1; }
grep -q "robot_lan.xml" "$work/refused.err" || { echo "the refusal does not name the config"; exit 1; }
# With the switch, in a namespace whose only interface is lo.
status=0
timeout 60 unshare --net bash -c "ip link set lo up && exec '$bin/skate-host' '$work/robot_lan.xml' \
  --insecure --realtime --duration 1 --sensor-timeout 0.5 --domain $domain" 2>"$work/open.err" || status=$?
cat "$work/open.err"
grep -q "INSECURE: DDS profile 'lan' without DDS-Security" "$work/open.err" ||
  { echo "the host did not say what is open"; exit 1; }
(($(grep -c "INSECURE" "$work/open.err") == 1)) || { echo "said more than once"; exit 1; }
grep -q "skate-host: anymal_b_wheels, domain $domain" "$work/open.err" ||
  { echo "the host did not start (exit $status)"; exit 1; }
echo "ok: lan without security refused naming --insecure; with it the host starts and says what is open"
