#!/usr/bin/env bash
# sweep_local.sh SKATE SOURCE_DIR OUT MODE
#   maps:   the friction (5) x payload (3) x 2 seeds sweep, two at a time: sweep.csv, summary.md
#           and both maps, every map cell agreeing with the CSV; only summaries kept (log level
#           summary).
#   shards: the small sweep unsharded and in 3 shards merged: identical CSV (wall-clock columns
#           excepted) and summary; a bad spec and a bad merge fail with a clear message.
#   dims:   commanded speed x yaw rate x planner/swing_height x incline (16 jobs): each job ran
#           what its row says (its plan's commands and swing apex, its world's slope); an
#           unknown plugin parameter is refused before any job runs.
#   payload: 0 and 5 kg, declared to the controller's model or unknown to it, 2 seeds: each job's
#           model and simulated masses, and the known load's better height tracking; a 10 kg
#           declared payload is refused by skate check (the front legs cannot push it).
set -euo pipefail
skate=$1 src=$2 out=$3 mode=$4
here=$(cd "$src/tests/sweep" && pwd)
rm -rf "$out"
mkdir -p "$out"

# refused NAME PARAMETER_ELEMENT PATTERN: a one-parameter spec of the short scenario, OUT/NAME.xml,
# must be refused before any job runs, its stderr matching PATTERN (file:line and what).
refused() {
  local name=$1 element=$2 pattern=$3 bad=$out/$1.xml
  printf '<skate_sweep name="x" format="1">\n  <scenario file="%s"/>\n  %s\n</skate_sweep>\n' \
    "$here/short_skate.xml" "$element" >"$bad"
  if "$skate" sweep "$bad" -o "$out/$name" 2>"$out/$name.err"; then
    echo "FAIL: $bad ran"; exit 1
  fi
  grep -q "$pattern" "$out/$name.err" || { cat "$out/$name.err"; exit 1; }
  if find "$out/$name/runs" -name 'job_*' 2>/dev/null | grep -q .; then echo "FAIL: jobs ran"; exit 1; fi
}

case $mode in
maps)
  timeout 300 "$skate" sweep "$here/friction_payload.xml" -j 2 -o "$out/sweep"
  python3 "$here/check_sweep.py" maps "$out/sweep"
  # Log level summary: every run's summary.json kept, no CSV log left.
  n=$(find "$out/sweep/runs" -name summary.json | wc -l)
  [[ $n -eq 30 ]] || { echo "FAIL: $n run summaries kept, expected 30"; exit 1; }
  if find "$out/sweep/runs" -name '*.csv' | grep -q .; then
    echo "FAIL: CSV logs left at log level summary"; exit 1
  fi
  ;;
shards)
  timeout 300 "$skate" sweep "$here/small_sweep.xml" -j 2 -o "$out/whole"
  for i in 0 1 2; do
    timeout 300 "$skate" sweep "$here/small_sweep.xml" -j 2 --shard "$i/3" -o "$out/shard$i"
    [[ -f $out/shard$i/done.json ]] || { echo "FAIL: shard $i has no done-marker"; exit 1; }
    # Only its own jobs (k mod 3 == i).
    awk -F, -v i="$i" 'NR > 1 && $1 % 3 != i { print "FAIL: job " $1 " in shard " i; bad = 1 }
                       END { exit bad }' "$out/shard$i/sweep.csv"
  done
  # A merge with a shard missing fails, naming it.
  if "$skate" sweep merge "$out/shard0" "$out/shard2" -o "$out/partial" 2>"$out/partial.err"; then
    echo "FAIL: a merge without shard 1 succeeded"; exit 1
  fi
  grep -q "shard 1 is missing" "$out/partial.err" || { cat "$out/partial.err"; exit 1; }
  "$skate" sweep merge "$out/shard2" "$out/shard0" "$out/shard1" -o "$out/merged"
  python3 "$here/check_sweep.py" same "$out/whole" "$out/merged"
  cmp "$out/whole/maps/success_rate.dat" "$out/merged/maps/success_rate.dat"
  # Log level none: no run folder left.
  if find "$out/whole/runs" -mindepth 1 | grep -q .; then echo "FAIL: runs kept at none"; exit 1; fi
  # A bad spec: file, line and what was expected.
  refused bad '<parameter name="gravity" values="1"/>' "bad.xml:3: unknown parameter 'gravity'"
  ;;
dims)
  timeout 300 "$skate" sweep "$here/dims_sweep.xml" -j 2 -o "$out/dims"
  python3 "$here/check_sweep.py" dims "$out/dims"
  # A plugin parameter its plugin does not take: refused once, before any job, naming the
  # spec's line and the plugin's list.
  refused bad_param '<parameter name="planner/no_such_param" values="1"/>' \
    "bad_param.xml:3: planner/no_such_param: .*unknown parameter; this plugin reads"
  ;;
payload)
  timeout 300 "$skate" sweep "$here/payload_sweep.xml" -j 2 -o "$out/payload"
  python3 "$here/check_sweep.py" payload "$out/payload"
  # The set-up check sees a declared payload: 10 kg is more than the front legs can push with.
  job=$(awk -F, 'NR > 1 && $2 == 5 && $3 == 1 { print $1; exit }' "$out/payload/sweep.csv")
  sed 's/<payload mass="5"/<payload mass="10"/' \
    "$out/payload/runs/job_$(printf %06d "$job")/robot.xml" >"$out/heavy.xml"
  if "$skate" check "$out/heavy.xml" >"$out/heavy.out" 2>&1; then
    echo "FAIL: skate check accepts a declared 10 kg payload"; cat "$out/heavy.out"; exit 1
  fi
  grep -q "joint 'LF_HFE' push torque / effort limit" "$out/heavy.out" || { cat "$out/heavy.out"; exit 1; }
  cat "$out/heavy.out"
  # payload_declared is 0 or 1.
  refused bad_declared '<parameter name="payload_declared" values="0 0.5"/>' \
    "bad_declared.xml:3: parameter 'payload_declared': expected values 0 .* or 1 (declared), got 0.5"
  ;;
k8s)
  "$skate" sweep "$here/small_sweep.xml" --k8s --shards 3 -j 1 -o "$out/k8s_sweep" >/dev/null
  python3 "$here/check_sweep.py" k8s "$out/k8s_sweep/k8s/sweep.json" 3
  ;;
*)
  echo "unknown mode $mode"; exit 2 ;;
esac
echo "sweep_local $mode: ok"
