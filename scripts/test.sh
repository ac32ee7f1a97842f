#!/usr/bin/env bash
# The test command: installs what is missing, builds (warnings are errors, as in run.sh: one
# build serves both), and runs every
# test label, printing the time each phase took. Exits non-zero if anything failed.
# Then the same sources in a clang tree with AddressSanitizer + UBSan and the libFuzzer targets
# (SKATE_SANITIZE_BUILD_DIR, default build-sanitize/): its unit and integration labels, and each
# fuzz target for a bounded time. SKATE_TEST_SANITIZE=0 skips that tree.
set -uo pipefail
top=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir=${SKATE_BUILD_DIR:-$top/build}
export SKATE_BUILD_DIR=$build_dir
sanitize_dir=${SKATE_SANITIZE_BUILD_DIR:-$top/build-sanitize}
# ccache: paths relative to the top in the hash, so that a clone in another folder can share
# the cache. (With -g ccache also hashes the working directory; CCACHE_NOHASHDIR=1 lifts that,
# at the price of debug info naming the first clone's folder. Not set here.)
export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$top}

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
# cluster (a real single-node Slurm) and browser (a real headless Chromium) run here only, never
# in the sanitizer tree below.
for label in unit integration regression cluster browser; do
  count=$(ctest -N -L "^${label}\$" | sed -n 's/^Total Tests: //p')
  if [[ "${count:-0}" -eq 0 ]]; then
    phases+=("$(printf '%-24s %5s   no tests with this label yet' "test:$label" "-")")
    continue
  fi
  phase "test:$label" ctest -L "^${label}\$" -j "$(nproc)" --output-on-failure --timeout 600
done

# The sanitizer tree's unit and integration labels. Integration runs one test at a time: ASan
# slows every process several times, and two multi-process DDS tests side by side on 2 cores
# starve each other past the 100 ms liveliness lease. The real-time HAL tests and the teleop
# tests that drive a real-time robot are left to the gcc tree: they need 400 Hz deadlines,
# which sanitized code cannot meet.
sanitize_tests() {
  local rc=0
  ctest --test-dir "$sanitize_dir" -L '^unit$' -j "$(nproc)" --output-on-failure --timeout 600 || rc=1
  # ASan slows every process several-fold: the 100 ms liveliness lease (the fault detector whose
  # latency the gcc tree's kill tests measure) becomes 500 ms for the sanitized processes, else
  # a stall past it ends a healthy lockstep run ("peer lost").
  local profiles="$sanitize_dir/skate_dds_profiles_sanitize.xml"
  sed 's|<nanosec>100000000</nanosec>|<nanosec>500000000</nanosec>|' \
    "$top/configs/dds/skate_dds_profiles.xml" >"$profiles"
  # The tests that time the lease itself (a killed peer reported within it) keep it.
  SKATE_DDS_PROFILES=$profiles ctest --test-dir "$sanitize_dir" -L '^integration$' \
    --output-on-failure --timeout 900 \
    -E '^(DdsLockstep\.Kill|HalPath\.(RealTimeRun|KillingTheHostInRealTime|RestartedHost)|teleop\.(script_drives_robot|ros2_publisher_drives_host|ros2_twist_only|ros2_state_topics|lan_insecure|netns|security)$|LoopPacing\.)' ||
    rc=1
  ctest --test-dir "$sanitize_dir" -L '^integration$' -R '^DdsLockstep\.Kill' --output-on-failure \
    --timeout 900 || rc=1
  return $rc
}

if [[ ${SKATE_TEST_SANITIZE:-1} != 0 ]]; then
  # Every finding aborts the process (the tree is built with -fno-sanitize-recover=all, and
  # halt_on_error says so again); leaks are errors but for the third-party ones listed, with
  # reasons, in tests/sanitize/lsan.supp. Set for the build too: test discovery runs the tests.
  # new_delete_type_mismatch=0: Fast DDS 2.9 (Debian's, not instrumented) deletes its
  # statistics::StatisticsReaderImpl/WriterImpl through a base of another size when a reader or
  # writer is deleted; ASan cannot suppress that report by library, only switch it off.
  export ASAN_OPTIONS="detect_leaks=1:check_initialization_order=1:new_delete_type_mismatch=0"
  export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
  export LSAN_OPTIONS="suppressions=$top/tests/sanitize/lsan.supp:print_suppressions=0"
  if phase build:sanitize env SKATE_BUILD_DIR="$sanitize_dir" \
    SKATE_CMAKE_ARGS="-DCMAKE_CXX_COMPILER=clang++-14 -DSKATE_WERROR=ON -DSKATE_SANITIZE=ON -DSKATE_FUZZ=ON -DSKATE_BUILD_BENCHMARKS=OFF" \
    "$top/scripts/build.sh"; then
    phase test:sanitize sanitize_tests
    phase test:fuzz ctest --test-dir "$sanitize_dir" -L '^fuzz$' -j "$(nproc)" --output-on-failure \
      --timeout 300
  fi
fi

echo
echo "=== phase times ==="
printf '%s\n' "${phases[@]}"
exit $status
