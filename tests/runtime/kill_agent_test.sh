#!/usr/bin/env bash
# An aircraft_agent killed mid-run is detected and logged, its aircraft holds
# speed meanwhile, a replacement resumes it from the DDS state, and the
# simulation finishes with every aircraft accounted for.
source "$(dirname "$0")/lib.sh"
"$SUPERVISOR" --case B --policy mvp --sims 1 --seed 2 --domain 103 --agent-traces --out "$TMP/run" --quiet >"$TMP/sup.out" 2>&1 &
SUP=$!
STARTED_PIDS+=("$SUP")
LOG=$TMP/run/logs/sim_0000_agents.log
victim=""
for _ in $(seq 1 300); do  # up to 30 s for aircraft 12's agent to start
  victim=$(grep -o 'aircraft_agent 12\.0: started (pid [0-9]*' "$LOG" 2>/dev/null | grep -o '[0-9]*$')
  [ -n "$victim" ] && break
  sleep 0.1
done
[ -n "$victim" ] || { fail "agent of aircraft 12 never started"; finish; }
# Kill it once its aircraft is flying: it has made 3 decisions.
TRACE=$TMP/run/logs/sim_0000_aircraft_012.0.trace.csv
for _ in $(seq 1 300); do [ "$(wc -l <"$TRACE" 2>/dev/null || echo 0)" -gt 3 ] && break; sleep 0.05; done
if tr '\0' ' ' </proc/"$victim"/cmdline 2>/dev/null | grep -q "aircraft_agent --aircraft-id 12 "; then
  kill -KILL "$victim" && ok "killed agent of aircraft 12 (pid $victim)"
else
  fail "pid $victim is not the running agent of aircraft 12"
fi
wait "$SUP"; code=$?
[ "$code" -eq 0 ] && ok "supervisor finished" || { fail "supervisor exit $code"; tail -5 "$TMP/sup.out"; }
grep -q "agent of aircraft 12 (pid $victim) ended while its aircraft flies: killed by signal 9" "$TMP/sup.out" \
  && ok "death detected and logged" || fail "no death log line"
grep -q "aircraft_agent 12\.1: started" "$LOG" && ok "replacement 12.1 started" || fail "no replacement"
grep -q "replacements: 1" "$TMP/sup.out" && ok "one replacement counted" || fail "$(grep replacements "$TMP/sup.out")"
row=$(body "$TMP/run/aircraft.csv" | awk -F, '$2 == 12')
holds=$(echo "$row" | cut -d, -f8)
[ -n "$row" ] && [ "$holds" -ge 1 ] && ok "aircraft 12 held $holds step(s) while it had no agent" || fail "aircraft 12 row: $row"
[ "$(body "$TMP/run/aircraft.csv" | tail -n +2 | wc -l)" -eq 30 ] && ok "all 30 aircraft accounted for" || fail "aircraft missing"
[ -z "$(leftovers 103)" ] && ok "no process left" || fail "processes left"
finish
