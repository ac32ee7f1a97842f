#!/usr/bin/env bash
# Breaks one line of a good config and checks that `skate check` fails naming that line.
set -euo pipefail
skate=$1
good=$2
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
cp "$(dirname "$good")"/*.urdf "$dir"/
line=$(grep -n 'name="rolling_resistance"' "$good" | cut -d: -f1)
sed "${line}s/rolling_resistance/rolling_resistence/" "$good" >"$dir/broken.xml"
set +e
out=$("$skate" check "$dir/broken.xml" 2>&1)
status=$?
set -e
echo "$out"
[[ $status -ne 0 ]] || { echo "expected a non-zero exit"; exit 1; }
grep -q "broken.xml:${line}: .*rolling_resistence.*unknown parameter" <<<"$out" ||
  { echo "expected the message to name broken.xml:${line}"; exit 1; }
echo "ok: exit $status, points at line $line"
