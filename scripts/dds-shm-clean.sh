#!/usr/bin/env bash
# Removes the Fast DDS shared-memory files that processes killed with SIGKILL left in /dev/shm:
# the SHM transport's (fastdds shm clean: its own liveness check) and the data-sharing pools
# (fast_datasharing_*, which fastdds shm clean does not know): a pool that no live process
# maps and that is older than SKATE_SHM_MIN_AGE seconds (default 60; a pool being created is
# mapped within microseconds) is stale. Safe while other Fast DDS processes run. Prints how
# many files it removed.
set -uo pipefail
shm=${SKATE_SHM_DIR:-/dev/shm}
before=$(find "$shm" -maxdepth 1 -name 'fast*' 2>/dev/null | wc -l)
if command -v fastdds >/dev/null; then
  fastdds shm clean >/dev/null 2>&1 || echo "dds-shm-clean: fastdds shm clean failed" >&2
fi
mapped=$(cat /proc/[0-9]*/maps 2>/dev/null | grep -o "$shm/fast_datasharing_[^ ]*" | sort -u)
while IFS= read -r f; do
  [[ -n "$f" ]] || continue
  grep -qxF "$f" <<<"$mapped" || rm -f -- "$f"
done < <(find "$shm" -maxdepth 1 -name 'fast_datasharing_*' \
  ! -newermt "@$(($(date +%s) - ${SKATE_SHM_MIN_AGE:-60}))" 2>/dev/null)
after=$(find "$shm" -maxdepth 1 -name 'fast*' 2>/dev/null | wc -l)
echo "dds-shm-clean: removed $((before - after)) stale Fast DDS files from $shm ($after left)"
