# Helpers of the teleop tests (sourced). Every wait is bounded; every process started is
# recorded in `pids` and killed by the EXIT trap of the test.
pids=()

# wait_bounded PID SECONDS: the exit status of PID, or 124 after killing it when it outlives
# SECONDS.
wait_bounded() {
  local pid=$1 deadline=$((SECONDS + $2))
  while kill -0 "$pid" 2>/dev/null && ((SECONDS < deadline)); do sleep 0.2; done
  if kill -0 "$pid" 2>/dev/null; then
    kill -9 "$pid" 2>/dev/null || true
    wait "$pid" 2>/dev/null || true
    return 124
  fi
  local status=0
  wait "$pid" || status=$?
  return $status
}

kill_all() { for p in "${pids[@]}"; do kill -9 "$p" 2>/dev/null || true; done; }

# json_number FILE KEY: a number of a JSON summary.
json_number() { jq -r ".$2" "$1"; }

# The real-time processes (host, sim; the teleop a little lower) run SCHED_FIFO when allowed
# (root, as in CI): on a 2-core machine shared with compilers, normal priority saw stalls of
# 0.2-0.4 s that made the real-time robot fall — as it would on hardware.
rt_robot=() rt_teleop=()
if chrt -f 1 true 2>/dev/null; then
  rt_robot=(chrt -f 30)
  rt_teleop=(chrt -f 20)
fi

# stop_window PLAN_CSV: the sim-time window "t0 t1" in which a stopped robot must be still:
# from 3 s after the host's plan turned to stand (mode 0 after mode 1; the robot is still 1.5 s
# after it) to 5 s after it, but ending 0.2 s before the host's last plan row. The host's
# real-time clock starts at its launch, the sim's a variable start-up later and the teleop's
# after DDS discovery (seen up to 6.5 s and 2.5 s on a fresh CI machine), so a fixed sim-time
# window can fall after the host has left and the sim holds the robot in damping. The host and
# the sim run 28 s for a 17 s script. Fails when less than 1 s of the window lies within the
# host's run.
stop_window() {
  awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) if ($i == "mode") m = i; next }
    { if ($m == 1) moving = 1; if (moving && $m == 0 && stand == "") stand = $2; last = $2 }
    END {
      if (m == "" || stand == "") { print "no stand after skating in the host plan" > "/dev/stderr"; exit 1 }
      t0 = stand + 3.0; t1 = stand + 5.0; if (t1 > last - 0.2) t1 = last - 0.2
      if (t1 - t0 < 1.0) {
        printf "the host left %.2f s after the stop (sim time %.2f): too soon to judge it\n", last - stand, stand > "/dev/stderr"
        exit 1
      }
      printf "%.3f %.3f\n", t0, t1
    }' "$1"
}

# wait_robot_time HOST_ERR T SECONDS: until skate-host's progress on HOST_ERR reached robot time
# T (its "skate-host: t   T s" line; a line per second of robot time), at most SECONDS of wall
# time; fails the test after that.
wait_robot_time() {
  local file=$1 t=$2 deadline=$((SECONDS + $3))
  local pattern
  pattern=$(printf 'skate-host: t %6.2f s' "$t")
  until grep -qF "$pattern" "$file" 2>/dev/null; do
    if ((SECONDS >= deadline)); then
      echo "the robot did not reach t = $t s within $3 s"
      cat "$file"
      return 1
    fi
    sleep 0.2
  done
}

# start_rt_robot BIN ROBOT DOMAIN DURATION OUT: skate-host then skate-sim in real time with their
# defaults (but --sensor-timeout 0.5: a CI machine stalls a process past the 0.1 s a robot is
# given), reports and stderr in OUT/host and OUT/sim; sets `host` and `sim` to their pids and
# returns once the host's robot time reached 1 s (at most 30 s).
start_rt_robot() {
  local bin=$1 robot=$2 domain=$3 duration=$4 out=$5
  mkdir -p "$out/host" "$out/sim"
  "${rt_robot[@]}" "$bin/skate-host" "$robot" --realtime --sensor-timeout 0.5 --duration "$duration" \
    --domain "$domain" --report "$out/host" 2>"$out/host.err" &
  host=$!
  pids+=("$host")
  sleep 1  # the host first: the sim's first sensors are answered at once
  "${rt_robot[@]}" "$bin/skate-sim" "$robot" --realtime --duration "$duration" --domain "$domain" \
    --report "$out/sim" --quiet 2>"$out/sim.err" &
  sim=$!
  pids+=("$sim")
  wait_robot_time "$out/host.err" 1.00 30
}
