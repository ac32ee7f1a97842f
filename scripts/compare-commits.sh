#!/usr/bin/env bash
# Runs every shipped scenario at two commits and compares their five logs (compare_logs.py):
# the check that a refactoring changed no behaviour.
#   scripts/compare-commits.sh OLD NEW [--map tests/regression/log_columns_X_to_Y.csv]
# Each commit is built in its own worktree under ${SKATE_COMPARE_DIR:-/tmp/skate-compare}
# (tests and benchmarks off); the scenarios are OLD's, run one at a time, lockstep over DDS
# (one run at a time: a busy 2-core machine made older commits lose their peer). Exit 0 when
# every log of every scenario is identical; the data hashes are printed.
set -euo pipefail
top=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
if [ $# -lt 2 ]; then
  echo "usage: $0 OLD NEW [--map MAP.csv]" >&2
  exit 2
fi
old=$1 new=$2
shift 2
map=()
if [ "${1:-}" = "--map" ]; then map=(--map "$top/$2"); fi
work=${SKATE_COMPARE_DIR:-/tmp/skate-compare}
mkdir -p "$work"
for rev in "$old" "$new"; do
  tree=$work/$rev
  if [ ! -d "$tree" ]; then git -C "$top" worktree add -f --detach "$tree" "$rev" >/dev/null; fi
  echo "compare-commits: building $rev in $tree" >&2
  cmake -S "$tree" -B "$tree/build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DSKATE_BUILD_TESTS=OFF -DSKATE_BUILD_BENCHMARKS=OFF >"$tree/configure.log" 2>&1 ||
    { cat "$tree/configure.log"; exit 1; }
  cmake --build "$tree/build" -j "$(nproc)" >"$tree/build.log" 2>&1 || { tail -30 "$tree/build.log"; exit 1; }
done
status=0
for scenario in "$work/$old"/configs/scenarios/*.xml; do
  name=$(basename "$scenario" .xml)
  for rev in "$old" "$new"; do
    out=$work/reports/$rev/$name
    rm -rf "$out"
    mkdir -p "$work/reports/$rev"
    (cd "$work/$rev" && ./build/bin/skate run "configs/scenarios/$name.xml" --quiet \
      --report "$out" >"$out.json" 2>"$out.err") ||
      echo "$rev $name: skate run exit $? (its logs are compared all the same; see $out.err)"
  done
  echo "== $name"
  python3 "$top/tests/regression/compare_logs.py" "$work/reports/$old/$name" \
    "$work/reports/$new/$name" "${map[@]}" || status=1
done
exit $status
