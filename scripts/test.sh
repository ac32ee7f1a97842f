#!/usr/bin/env bash
# The test command: installs what is missing, builds (warnings are errors), and runs every
# test label, printing the time each phase took. Exits non-zero if anything failed.
set -uo pipefail
top=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir=${SKATE_BUILD_DIR:-$top/build}
export SKATE_BUILD_DIR=$build_dir
export SKATE_CMAKE_ARGS="-DSKATE_WERROR=ON ${SKATE_CMAKE_ARGS:-}"

declare -a phases=()
status=0
phase() {  # phase NAME COMMAND... : runs and times one phase
  local name=$1
  shift
  local start=$SECONDS
  echo "=== $name ==="
  "$@"
  local rc=$?
  local took=$((SECONDS - start))
  phases+=("$(printf '%-24s %5ds  %s' "$name" "$took" "$([[ $rc -eq 0 ]] && echo ok || echo FAILED)")")
  [[ $rc -eq 0 ]] || status=1
  return $rc
}

phase install "$top/scripts/install-deps.sh" || { printf '%s\n' "${phases[@]}"; exit 1; }
phase build "$top/scripts/build.sh" || { printf '%s\n' "${phases[@]}"; exit 1; }

cd "$build_dir" || exit 1
for label in unit integration regression fuzz; do
  count=$(ctest -N -L "^${label}\$" | sed -n 's/^Total Tests: //p')
  if [[ "${count:-0}" -eq 0 ]]; then
    phases+=("$(printf '%-24s %5s   no tests with this label yet' "test:$label" "-")")
    continue
  fi
  phase "test:$label" ctest -L "^${label}\$" -j "$(nproc)" --output-on-failure --timeout 600
done

echo
echo "=== phase times ==="
printf '%s\n' "${phases[@]}"
exit $status
