#!/usr/bin/env bash
# The wheel scenarios with their passive-wheel encoders taken off (--no-wheel-encoders): the
# estimator has leg odometry, the claws' bites and the IMU only. Each scenario, seeds 1-5, must
# pass its criteria, the estimator's with their `without_wheel_encoders` bounds (1.25 × the worst
# of seeds 1-5 at most, the scenario says); the run must say it had no encoders. Prints each
# estimator figure's worst seed and its margin to the bound. In process, two runs at a time.
#   without_wheel_encoders.sh SKATE OUT SCENARIO...
set -euo pipefail
skate=$1
out=$2
shift 2
rm -rf "$out"
mkdir -p "$out"

source "$(dirname "${BASH_SOURCE[0]}")/inprocess_runs.sh"
runs=() tags=()
for scenario in "$@"; do
  for seed in 1 2 3 4 5; do
    tags+=("$(basename "$scenario" .xml)_seed$seed")
    runs+=("${tags[-1]} $scenario --no-wheel-encoders --seed $seed")
  done
done
run_in_process "$skate" "$out" "${runs[@]}"
status=0
all_passed "$out" "${tags[@]}" || status=1
for tag in "${tags[@]}"; do
  if [[ -f $out/$tag.json ]] && ! jq -e '.wheel_encoders == 0' "$out/$tag.json" >/dev/null 2>&1; then
    echo "FAIL $tag: the run says it had wheel encoders"
    status=1
  fi
done

# Per scenario and estimator figure: the seeds' values, the worst, the bound in force and the
# margin to it.
for scenario in "$@"; do
  name=$(basename "$scenario" .xml)
  for metric in estimator_glide_velocity_rms estimator_distance_error host_cot_error \
    estimator_yaw_drift; do
    values=$(for seed in 1 2 3 4 5; do jq -r ".$metric // \"nan\"" "$out/${name}_seed$seed.json"; done |
      tr '\n' ' ')
    bound=$(xmllint --xpath "string(//criterion[@name='max_$metric']/@without_wheel_encoders)" \
      "$scenario" 2>/dev/null || true)
    [[ -z $bound ]] && bound=$(xmllint --xpath "string(//criterion[@name='max_$metric']/@value)" \
      "$scenario" 2>/dev/null || true)
    awk -v n="$name" -v m="$metric" -v vals="$values" -v b="${bound:-none}" 'BEGIN {
      k = split(vals, v, " "); worst = v[1]; list = ""
      for (i = 1; i <= k; ++i) {
        if (v[i] + 0 > worst + 0) worst = v[i]
        list = list sprintf("%s%.4g", i > 1 ? " " : "", v[i])
      }
      if (b == "none") printf "%s %s: seeds 1-5 [%s] worst %.4g (reported, no bound)\n", n, m, list, worst
      else printf "%s %s: seeds 1-5 [%s] worst %.4g, bound %s (margin %.0f %%)\n", n, m, list, worst, b, 100 * (b - worst) / b
    }'
  done
done
exit $status
