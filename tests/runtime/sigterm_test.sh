#!/usr/bin/env bash
# SIGTERM (and SIGINT) to the supervisor mid-run stops every process it
# started, leaves nothing in /dev/shm, writes no result files and exits 130.
source "$(dirname "$0")/lib.sh"
shm_before=$(ls /dev/shm | sort)
for sig in TERM INT; do
  "$SUPERVISOR" --case B --policy da+do --sims 5 --seed 1 --domain 104 --out "$TMP/run_$sig" --quiet >"$TMP/sup_$sig.out" 2>&1 &
  SUP=$!
  STARTED_PIDS+=("$SUP")
  for _ in $(seq 1 100); do grep -q 'started (pid' "$TMP/run_$sig/logs/sim_0000_agents.log" 2>/dev/null && break; sleep 0.1; done
  sleep 1
  started=$(leftovers 104)
  running=$(echo "$started" | grep -c .)
  [ "$running" -ge 2 ] && ok "SIG$sig: $running processes running before the signal" || fail "SIG$sig: only $running running"
  started="$started $(leftovers 104)"  # again just before the signal
  kill -$sig "$SUP"
  wait "$SUP"; code=$?
  [ "$code" -eq 130 ] && ok "SIG$sig: supervisor exit 130" || fail "SIG$sig: supervisor exit $code"
  [ -z "$(leftovers 104)" ] && ok "SIG$sig: no orphan process" || fail "SIG$sig: left $(leftovers 104)"
  [ ! -e "$TMP/run_$sig/summary.json" ] && ok "SIG$sig: no result written" || fail "SIG$sig: results written"
  # Only this run's processes: other tests run alongside, and a container's
  # PID 1 may not reap what is reparented to it.
  zombies=$(for p in $started; do ps -o stat= -p "$p" 2>/dev/null | grep -q '^Z' && echo "$p"; done)
  [ -z "$zombies" ] && ok "SIG$sig: no zombie" || fail "SIG$sig: zombies $zombies"
done
[ "$shm_before" = "$(ls /dev/shm | sort)" ] && ok "/dev/shm unchanged" || fail "/dev/shm changed: $(comm -13 <(echo "$shm_before") <(ls /dev/shm | sort))"
finish
