# Shell helpers of the in-process regression checks (source it).
#
# run_in_process SKATE OUT RUN...: each RUN is "TAG SCENARIO [ARGS...]"; runs
#   `SKATE run SCENARIO --inprocess --quiet ARGS --report OUT/TAG` with its JSON line in
#   OUT/TAG.json, two at a time (the in-process runner keeps one core busy).
run_in_process() {
  local skate=$1 out=$2
  shift 2
  local pids=() run tag scenario args
  for run in "$@"; do
    read -r tag scenario args <<<"$run"
    # shellcheck disable=SC2086
    "$skate" run "$scenario" --inprocess --quiet $args --report "$out/$tag" >"$out/$tag.json" &
    pids+=($!)
    if ((${#pids[@]} >= 2)); then
      wait "${pids[0]}" || true
      pids=("${pids[@]:1}")
    fi
  done
  local p
  for p in "${pids[@]}"; do wait "$p" || true; done
}

# all_passed OUT TAG...: prints "FAIL TAG: <failed criteria>" for each run of OUT whose summary
# does not pass (or is missing); false if any.
all_passed() {
  local out=$1 status=0 tag
  shift
  for tag in "$@"; do
    if ! jq -e '.pass == true' "$out/$tag.json" >/dev/null 2>&1; then
      echo "FAIL $tag: $(jq -c '.failed' "$out/$tag.json" 2>/dev/null || echo 'no summary')"
      status=1
    fi
  done
  return $status
}
