#!/usr/bin/env bash
# Runs one libFuzzer target for a bounded time from its seed corpus and its kept regressions,
# and fails if it finds anything (crash, sanitizer report, leak, timeout, out of memory).
#   run_fuzzer.sh FUZZER SEEDS REGRESSIONS SECONDS WORK
# A finding is left in WORK/artifacts/; fix the bug, then keep the input in REGRESSIONS (it is
# replayed by the <target>.replay test in every build tree).
set -uo pipefail
fuzzer=$1
seeds=$2
regressions=$3
seconds=$4
work=$5
rm -rf "$work"
mkdir -p "$work/corpus" "$work/artifacts"
cp "$seeds"/* "$work/corpus/"
# The regressions are a read-only second corpus: libFuzzer adds new inputs to the first only.
# (regressions/<target>/ exists once the target has found something.)
corpora=("$work/corpus")
[[ -d $regressions ]] && corpora+=("$regressions")
"$fuzzer" -max_total_time="$seconds" -error_exitcode=77 -timeout=10 -rss_limit_mb=2048 \
  -print_final_stats=1 -artifact_prefix="$work/artifacts/" "${corpora[@]}" \
  >"$work/fuzzer.log" 2>&1
status=$?
grep -E '^(#[0-9]+ +DONE|stat::number_of_executed_units|stat::average_exec_per_sec|stat::new_units_added|stat::peak_rss_mb)' \
  "$work/fuzzer.log"
echo "corpus: $(ls "$work/corpus" | wc -l) inputs (from $(ls "$seeds" | wc -l) seeds)"
if [[ $status -ne 0 ]]; then
  tail -n 60 "$work/fuzzer.log"
  echo "FAILED: $(basename "$fuzzer") exited with $status; findings: $(ls "$work/artifacts")"
  exit 1
fi
grep -q '^stat::number_of_executed_units' "$work/fuzzer.log" ||
  { tail -n 20 "$work/fuzzer.log"; echo "FAILED: no final stats"; exit 1; }
