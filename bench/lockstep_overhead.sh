#!/usr/bin/env bash
# Where a run's time goes, in one run, one after the other (run it on an otherwise idle machine):
#   - physics alone: the robot standing under a joint PD (bench/sim, a settled contact set), and
#     wheels_straight's own motion replayed from its commands with its ground-truth log written
#     (skate-bench-physics: sensor models, drives, physics; only the controller missing). The
#     replay is the baseline of the ratios: the same motion, the same logging as a run;
#   - physics + controller in one process (skate run --inprocess) and in lockstep over DDS
#     (skate run: skate-sim + skate-host), each real-time factor from its sim_summary.json (the
#     loop and its logs' closing, not the set-up), with the ratio to the baseline and the
#     absolute steps per second;
#   - the DDS round trip sensors -> command beside a raw UDP ping-pong (skate-bench-dds);
#   - the control tick's percentiles on a replayed run and the machine's own tail for a
#     computation of the same length (skate-bench-control).
#   bench/lockstep_overhead.sh [BUILD_DIR]
set -euo pipefail
build=$(cd "${1:-build}" && pwd)
top=$(cd "$(dirname "$0")/.." && pwd)
scenario="$top/configs/scenarios/wheels_straight.xml"
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
for tool in sim_step_bench skate-bench-physics skate-bench-dds skate-bench-control skate; do
  [[ -x "$build/bin/$tool" ]] || { echo "lockstep_overhead.sh: $build/bin/$tool is not built" >&2; exit 1; }
done
physics_hz=1200 control_hz=400 # wheels_straight's rates (configs/robots/anymal_b_wheels.xml)

echo "== physics alone" >&2
# The last CSV column of the wheels row is steps_per_s.
standing_steps_per_s=$("$build/bin/sim_step_bench" --benchmark_filter='Wheels' --benchmark_format=csv 2>/dev/null |
  awk -F, '/StandOnWheels/ {print $NF}')
replay_rtf=$("$build/bin/skate-bench-physics" "$scenario" | awk '/^replay_real_time_factor/ {print $2}')
echo "== in process" >&2
"$build/bin/skate" run "$scenario" --inprocess --quiet --report "$out/inprocess" >/dev/null 2>&1 ||
  { echo "lockstep_overhead.sh: the in-process run failed" >&2; exit 1; }
inprocess_rtf=$(jq .real_time_factor "$out/inprocess/sim_summary.json")
echo "== lockstep over DDS" >&2
"$build/bin/skate" run "$scenario" --quiet --report "$out/run" >/dev/null 2>&1 ||
  { echo "lockstep_overhead.sh: the DDS run failed" >&2; exit 1; }
dds_rtf=$(jq .real_time_factor "$out/run/sim_summary.json")
echo "== DDS round trip" >&2
dds_table=$("$build/bin/skate-bench-dds" 2>/dev/null | sed -n '/^round trip/,$p')
echo "== control tick" >&2
tick_table=$("$build/bin/skate-bench-control" --benchmark_filter=BM_DenseQp 2>/dev/null |
  grep -E "^replaying|^control tick|^machine floor|^  estimator|^  planner|^  controller")

echo
awk -v standing="$standing_steps_per_s" -v replay="$replay_rtf" -v inproc="$inprocess_rtf" \
  -v dds="$dds_rtf" -v phz="$physics_hz" -v chz="$control_hz" 'BEGIN {
  printf "%-52s %9s %12s %9s\n", "wheels_straight, 20 s", "x real", "physics/s", "/ replay"
  printf "%-52s %9.1f %12.0f %9s\n", "physics alone, standing under a joint PD", standing / phz, standing, "-"
  printf "%-52s %9.1f %12.0f %9.2f\n", "physics alone, the run replayed (the baseline)", replay, replay * phz, 1
  printf "%-52s %9.1f %12.0f %9.2f\n", "physics + controller, one process (--inprocess)", inproc, inproc * phz, inproc / replay
  printf "%-52s %9.1f %12.0f %9.2f\n", "lockstep over DDS (skate-sim + skate-host)", dds, dds * phz, dds / replay
  printf "(control steps/s = physics steps/s / %d)\n", phz / chz
}'
echo
echo "$dds_table"
echo
echo "$tick_table"
