#!/usr/bin/env bash
# A foreign participant on the run's domain publishing spoofed and garbage
# advisories and broken states crashes nothing and gets nothing applied: the
# distributed result equals the in-process one, and the refusals are counted
# in the run summary.
source "$(dirname "$0")/lib.sh"
ROGUE=$BUILD/tests/atc_rogue
"$SUPERVISOR" --case B --policy baseline --sims 1 --seed 4 --domain 106 --out "$TMP/run" --quiet >"$TMP/sup.out" 2>&1 &
SUP=$!
STARTED_PIDS+=("$SUP")
"$ROGUE" --domain 106 --seconds 60 >"$TMP/rogue.out" 2>&1 &
ROG=$!
STARTED_PIDS+=("$ROG")
wait "$SUP"; code=$?
kill -TERM "$ROG" 2>/dev/null; wait "$ROG" 2>/dev/null
[ "$code" -eq 0 ] && ok "supervisor finished under foreign traffic" || { fail "supervisor exit $code"; tail "$TMP/sup.out"; }
"$RUNNER" --case B --policy baseline --sims 1 --seed 4 --out "$TMP/inproc" --quiet >/dev/null
diff <(body "$TMP/run/aircraft.csv") <(body "$TMP/inproc/aircraft.csv") >/dev/null && ok "nothing applied: result equals in-process" \
  || fail "foreign advisories changed the result"
rejected=$(grep -o 'samples rejected (malformed, stale, foreign): [0-9]*' "$TMP/run/summary.txt" | grep -o '[0-9]*$')
[ -n "$rejected" ] && [ "$rejected" -gt 100 ] && ok "summary counts $rejected rejected samples" || fail "summary: $(cat "$TMP/run/summary.txt")"
for why in "writer is not the agent" "action outside the enumeration" "stale advisory" "future step" "not active"; do
  grep -q "$why" "$TMP/run/logs/sim_0000.log" && ok "simulator logged: $why" || fail "no '$why' in the simulator log"
done
grep -q "rejected the sweep of step .*: not from the simulator's process" "$TMP/run/logs/sim_0000_agents.log" && ok "agents rejected the foreign sweeps" || fail "agents did not reject sweeps"
grep -q "roster entry from a process that is not the supervisor" "$TMP/run/logs/sim_0000.log" && ok "simulator refused the spoofed roster" || fail "spoofed roster not refused"
[ -z "$(leftovers 106)" ] && ok "no process left" || fail "processes left"
finish
