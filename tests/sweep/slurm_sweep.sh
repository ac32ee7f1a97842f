#!/usr/bin/env bash
# slurm_sweep.sh SKATE SOURCE_DIR OUT: a real single-node Slurm (munge, slurmctld and slurmd on
# this host, configuration in a temporary folder, as root), the small sweep submitted with
# --slurm as 2 array tasks plus the dependent merge job; the merged report must equal a local
# run of the same sweep. Everything is torn down after; every wait is bounded. When the daemons
# cannot start, the test fails saying why (it never skips).
set -euo pipefail
skate=$1 src=$2 out=$3
here=$src/tests/sweep
fail() { echo "FAIL: $*"; exit 1; }

[[ $(id -u) -eq 0 ]] || fail "the Slurm test starts slurmctld/slurmd/munged and must run as root"
for p in munged munge unmunge slurmctld slurmd sbatch squeue sinfo; do
  command -v "$p" >/dev/null || fail "$p not found (scripts/install-deps.sh installs slurm-wlm and munge)"
done

rm -rf "$out"
mkdir -p "$out"
dir=$(mktemp -d /tmp/skate-slurm.XXXXXX)
started_munge=""
teardown() {
  set +e
  for d in slurmd slurmctld; do
    [[ -f $dir/$d.pid ]] && kill "$(cat "$dir/$d.pid")" 2>/dev/null
  done
  for _ in $(seq 50); do
    alive=0
    for d in slurmd slurmctld; do
      [[ -f $dir/$d.pid ]] && kill -0 "$(cat "$dir/$d.pid")" 2>/dev/null && alive=1
    done
    ((alive)) || break
    sleep 0.1
  done
  for d in slurmd slurmctld; do
    [[ -f $dir/$d.pid ]] && kill -9 "$(cat "$dir/$d.pid")" 2>/dev/null
  done
  [[ -n $started_munge ]] && kill "$started_munge" 2>/dev/null
  cp "$dir"/*.log "$out/" 2>/dev/null
  rm -rf "$dir"
}
trap teardown EXIT

# munge: use a running munged, else start one (Debian's package creates /etc/munge/munge.key).
if ! munge -n 2>/dev/null | unmunge >/dev/null 2>&1; then
  [[ -f /etc/munge/munge.key ]] || fail "no /etc/munge/munge.key (the munge package creates it)"
  mkdir -p /run/munge
  munged --force 2>"$out/munged.err" || fail "munged did not start: $(cat "$out/munged.err")"
  for _ in $(seq 50); do munge -n 2>/dev/null | unmunge >/dev/null 2>&1 && break; sleep 0.1; done
  munge -n | unmunge >/dev/null || fail "munged runs but credentials do not verify"
  started_munge=$(cat /run/munge/munged.pid 2>/dev/null || true)
fi

host=$(hostname -s)
mkdir -p "$dir/state" "$dir/spool"
cat >"$dir/slurm.conf" <<CONF
ClusterName=skatetest
SlurmctldHost=$host
SlurmUser=root
SlurmdUser=root
SlurmctldPort=16817
SlurmdPort=16818
AuthType=auth/munge
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/slurmctld.log
SlurmdLogFile=$dir/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
MpiDefault=none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
MailProg=/bin/true
NodeName=$host CPUs=$(nproc) State=UNKNOWN
PartitionName=skate Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF=$dir/slurm.conf
slurmctld -c || fail "slurmctld did not start: $(tail -5 "$dir/slurmctld.log" 2>/dev/null)"
slurmd || fail "slurmd did not start: $(tail -5 "$dir/slurmd.log" 2>/dev/null)"
for _ in $(seq 60); do
  [[ $(sinfo -h -o %T 2>/dev/null) == idle* ]] && break
  sleep 0.5
done
[[ $(sinfo -h -o %T 2>/dev/null) == idle* ]] ||
  fail "the node is not idle after 30 s (sinfo: $(sinfo -h 2>&1)); slurmd.log: $(tail -5 "$dir/slurmd.log")"

# 6 jobs as 2 array tasks (at most 2 at a time), one run at a time each.
"$skate" sweep "$here/small_sweep.xml" --slurm --shards 2 --array-max 2 -j 1 \
  --partition skate -o "$out/cluster" >"$out/submit.json"
cat "$out/submit.json"
merge_job=$(jq -r .merge_job "$out/submit.json")
array_job=$(jq -r .array_job "$out/submit.json")
# One task per shard, at most 2 at a time (the %M throttle).
[[ $(jq -r .array "$out/cluster/slurm/jobs.json") == "--array=0-1%2" ]] ||
  fail "submitted with $(jq -r .array "$out/cluster/slurm/jobs.json"), expected --array=0-1%2"
for _ in $(seq 240); do
  [[ -f $out/cluster/done.json ]] && ! squeue -h -j "$merge_job" 2>/dev/null | grep -q . && break
  sleep 1
done
[[ -f $out/cluster/done.json ]] ||
  fail "no merged report after 240 s; squeue: $(squeue -h 2>&1); $(tail -3 "$dir/slurmctld.log")"
ls "$out/cluster/slurm/"
for t in 0 1; do
  [[ -f $out/cluster/slurm/array_${array_job}_$t.out ]] || fail "array task $t left no output"
  [[ -f $out/cluster/shards/$t/done.json ]] || fail "shard $t has no done-marker"
done
[[ -f $out/cluster/slurm/merge_$merge_job.out ]] || fail "the merge job left no output"
"$skate" sweep status "$out/cluster" | tee "$out/status.txt"
grep -q "shards done: 2/2" "$out/status.txt" || fail "status does not count 2/2 shards"

"$skate" sweep "$here/small_sweep.xml" -j 2 -o "$out/local"
python3 "$here/check_sweep.py" same "$out/local" "$out/cluster"
echo "slurm_sweep: ok"
