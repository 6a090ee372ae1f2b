#!/usr/bin/env bash
# A supervisor killed mid-run (SIGKILL: no chance to clean up) and started
# again on the same output directory: its processes are gone, the old run is
# marked interrupted, its logs are kept apart and intact, and the new run
# finishes with the in-process result.
source "$(dirname "$0")/lib.sh"
OUT=$TMP/run
"$SUPERVISOR" --case B --policy baseline --aircraft 10 --sims 20 --seed 4 --domain 111 --out "$OUT" --quiet >"$TMP/sup1.out" 2>&1 &
SUP=$!
STARTED_PIDS+=("$SUP")
# Killed on an event, not after a time: once the second simulation's agents
# have started (the first simulation's logs are complete by then).
for _ in $(seq 1 600); do grep -q 'started (pid' "$OUT/logs/sim_0001_agents.log" 2>/dev/null && break; sleep 0.05; done
grep -q '"state": "running"' "$OUT/run_state.json" && ok "run state: running" || fail "run state: $(cat "$OUT/run_state.json")"
kill -KILL "$SUP"; wait "$SUP" 2>/dev/null
for _ in $(seq 1 50); do [ -z "$(leftovers 111)" ] && break; sleep 0.1; done
[ -z "$(leftovers 111)" ] && ok "the killed supervisor's processes ended with it" || fail "left: $(leftovers 111)"

"$SUPERVISOR" --case B --policy baseline --aircraft 10 --sims 1 --seed 4 --domain 111 --out "$OUT" --quiet >"$TMP/sup2.out" 2>&1 &
SUP2=$!
STARTED_PIDS+=("$SUP2")
wait "$SUP2"; code=$?
[ "$code" -eq 0 ] && ok "restarted supervisor finished" || { fail "restart exit $code"; tail -5 "$TMP/sup2.out"; }
grep -q "earlier run started .* by supervisor pid $SUP .* was interrupted" "$TMP/sup2.out" && ok "interruption reported" \
  || fail "no interruption line: $(head -3 "$TMP/sup2.out")"
grep -q "supervisor pid $SUP .* was interrupted" "$OUT/interrupted_runs.log" && ok "interrupted_runs.log names it" || fail "interrupted_runs.log"
[ -d "$OUT/logs.interrupted.1" ] && ok "old logs kept in logs.interrupted.1" || fail "old logs not kept"
# Every old log line is whole: the processes wrote whole lines and were stopped.
bad=0
for f in "$OUT"/logs.interrupted.1/*.log; do [ -s "$f" ] && [ "$(tail -c1 "$f" | od -An -c | tr -d ' ')" != '\n' ] && bad=1; done
[ "$bad" -eq 0 ] && ok "old logs end in whole lines" || fail "a log ends mid-line"
[ -z "$(find "$OUT" -name '*.tmp*')" ] && ok "no half-written file" || fail "temporary files: $(find "$OUT" -name '*.tmp*')"
grep -q '"state": "finished"' "$OUT/run_state.json" && ok "run state: finished" || fail "run state: $(cat "$OUT/run_state.json")"
"$RUNNER" --case B --policy baseline --aircraft 10 --sims 1 --seed 4 --out "$TMP/inproc" --quiet >/dev/null
cmp -s <(body "$OUT/aircraft.csv") <(body "$TMP/inproc/aircraft.csv") && ok "result equals the in-process run" || fail "result differs"
# A directory owned by a live supervisor is refused.
"$SUPERVISOR" --case B --policy baseline --aircraft 10 --sims 2 --seed 4 --domain 111 --out "$TMP/busy" --quiet >"$TMP/sup3.out" 2>&1 &
SUP3=$!
STARTED_PIDS+=("$SUP3")
for _ in $(seq 1 100); do [ -f "$TMP/busy/run_state.json" ] && break; sleep 0.1; done
"$SUPERVISOR" --case B --policy baseline --sims 1 --domain 111 --out "$TMP/busy" --quiet >"$TMP/sup4.out" 2>&1; code=$?
[ "$code" -eq 2 ] && grep -q "supervisor pid $SUP3 is running in" "$TMP/sup4.out" && ok "a busy directory is refused" \
  || fail "busy directory: exit $code, $(cat "$TMP/sup4.out")"
kill -TERM "$SUP3"; wait "$SUP3"
grep -q '"state": "interrupted"' "$TMP/busy/run_state.json" && ok "SIGTERM marks the run interrupted" || fail "$(cat "$TMP/busy/run_state.json")"
finish
