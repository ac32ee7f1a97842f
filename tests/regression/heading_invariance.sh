#!/usr/bin/env bash
# Friction acts in each contact's own frame, so a robot turned in the world meets the same
# physics: SCENARIO started at headings 0°, 30°, 45° and 90° (--initial-yaw turns the robot,
# never the world) must pass its criteria and give distance, speed and COT within 3 % of each
# other (range over mean) and no further apart than seeds 1-5 at 0°. In process (the logs are
# the DDS run's, byte for byte), two runs at a time.
#   heading_invariance.sh SKATE SCENARIO OUT
set -euo pipefail
skate=$1
scenario=$2
out=$3
name=$(basename "$scenario" .xml)
rm -rf "$out"
mkdir -p "$out"

source "$(dirname "${BASH_SOURCE[0]}")/inprocess_runs.sh"
runs=()
for yaw in 0 30 45 90; do runs+=("yaw$yaw $scenario --seed 1 --initial-yaw $yaw"); done
for seed in 2 3 4 5; do runs+=("seed$seed $scenario --seed $seed"); done
run_in_process "$skate" "$out" "${runs[@]}"
status=0
all_passed "$out" yaw0 yaw30 yaw45 yaw90 seed2 seed3 seed4 seed5 | sed "s/^FAIL /FAIL $name /" || status=1

# Spread (max - min) / mean of a metric over a set of runs, in percent.
spread() {
  local metric=$1
  shift
  for tag in "$@"; do jq -r ".$metric" "$out/$tag.json"; done |
    awk '{v[NR]=$1; s+=$1} END {min=v[1]; max=v[1]; for (i in v) {if (v[i]<min) min=v[i]; if (v[i]>max) max=v[i]}; printf "%.3f", 100*(max-min)/(s/NR)}'
}
headings=(yaw0 yaw30 yaw45 yaw90)
seeds=(yaw0 seed2 seed3 seed4 seed5)
for metric in distance mean_speed cot; do
  h=$(spread "$metric" "${headings[@]}")
  s=$(spread "$metric" "${seeds[@]}")
  values=$(for tag in "${headings[@]}"; do jq -r ".$metric" "$out/$tag.json"; done | tr '\n' ' ')
  verdict=pass
  if ! awk -v h="$h" -v s="$s" 'BEGIN {exit !(h <= 3.0 && h <= s)}'; then
    verdict=FAIL
    status=1
  fi
  echo "$verdict $name $metric: headings 0/30/45/90 [$values] spread $h % (bound 3 %; seeds 1-5 at 0°: $s %)"
done
exit $status
