#!/usr/bin/env bash
# Real time x60 (0.2 s a decision step): an agent frozen with SIGSTOP misses
# its deadlines; its aircraft holds speed, which is counted and logged, and
# the DDS deadline QoS reports the misses; after SIGCONT it answers again
# and the simulation finishes with every aircraft accounted for.
source "$(dirname "$0")/lib.sh"
"$SUPERVISOR" --case B --aircraft 9 --policy baseline --sims 1 --seed 6 --domain 109 --realtime --time-scale 60 \
  --sim-stats --agent-traces --out "$TMP/run" --quiet >"$TMP/sup.out" 2>&1 &
SUP=$!
STARTED_PIDS+=("$SUP")
LOG=$TMP/run/logs/sim_0000_agents.log
TRACE=$TMP/run/logs/sim_0000_aircraft_004.0.trace.csv
victim=""
for _ in $(seq 1 600); do
  victim=$(grep -o 'aircraft_agent 4\.0: started (pid [0-9]*' "$LOG" 2>/dev/null | grep -o '[0-9]*$')
  [ -n "$victim" ] && [ "$(wc -l <"$TRACE" 2>/dev/null || echo 0)" -gt 3 ] && break
  sleep 0.05
done
[ -n "$victim" ] || { fail "agent of aircraft 4 never flew"; finish; }
before=$(($(wc -l <"$TRACE") - 1))
kill -STOP "$victim" && ok "froze agent of aircraft 4 (pid $victim) after $before decisions"
sleep 2
kill -CONT "$victim"
wait "$SUP"; code=$?
[ "$code" -eq 0 ] && ok "supervisor finished" || { fail "supervisor exit $code"; tail -5 "$TMP/sup.out"; }
grep -qE "no advisory from aircraft 4 before the deadline \(.*\); it holds speed" "$TMP/run/logs/sim_0000.log" \
  && ok "missed deadlines logged" || fail "no deadline log line"
holds=$(body "$TMP/run/aircraft.csv" | awk -F, '$2 == 4 { print $8 }')
[ -n "$holds" ] && [ "$holds" -ge 5 ] && ok "aircraft 4 held $holds steps" || fail "aircraft 4 holds: '$holds'"
misses=$(grep -o '"deadline_misses": [0-9]*' "$TMP/run/logs/sim_0000_stats.json" | grep -o '[0-9]*$')
[ -n "$misses" ] && [ "$misses" -ge 1 ] && ok "DDS deadline QoS counted $misses misses" || fail "deadline misses: '$misses'"
after=$(($(wc -l <"$TRACE") - 1))
[ "$after" -gt $((before + 3)) ] && ok "agent resumed ($after decisions in all)" || fail "agent did not resume ($after)"
[ "$(body "$TMP/run/aircraft.csv" | tail -n +2 | wc -l)" -eq 9 ] && ok "all 9 aircraft accounted for" || fail "aircraft missing"
[ -z "$(leftovers 109)" ] && ok "no process left" || fail "processes left"
finish
