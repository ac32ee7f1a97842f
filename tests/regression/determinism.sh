#!/usr/bin/env bash
# Runs one scenario twice with the same seed over DDS (each on a domain of its own) and once in
# process (skate run --inprocess), and requires identical state, estimate, plan, command and
# ground-truth logs from all three, byte for byte (the timing log is the only one allowed to
# differ): the in-process runner is the DDS path without the middleware.
set -euo pipefail
skate=$1
scenario=$2
out=$3
rm -rf "$out"
mkdir -p "$out"
# Each run leases its own DDS domain.
"$skate" run "$scenario" --quiet --report "$out/a" >"$out/a.json" || true
"$skate" run "$scenario" --quiet --report "$out/b" >"$out/b.json" || true
"$skate" run "$scenario" --inprocess --quiet --report "$out/inprocess" >"$out/inprocess.json" || true
status=0
for f in ground_truth.csv sensors.csv estimate.csv plan.csv commands.csv; do
  if [[ ! -s "$out/a/$f" ]]; then
    echo "missing or empty: $out/a/$f"
    status=1
    continue
  fi
  for other in b inprocess; do
    if cmp -s "$out/a/$f" "$out/$other/$f"; then
      echo "identical: $f, DDS run a and $other ($(wc -l <"$out/a/$f") lines)"
    else
      echo "DIFFERENT: $f, DDS run a and $other"
      cmp "$out/a/$f" "$out/$other/$f" | head -3 || true
      status=1
    fi
  done
done
exit $status
