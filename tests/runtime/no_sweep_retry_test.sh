#!/usr/bin/env bash
# An agent that no radar sweep reaches leaves (exit 4) and its replacement
# is a second try at a first agent: lockstep waits for it, so the run has
# no forced hold and equals the in-process one. The first agents of
# aircraft 0 and 3 are the real aircraft_agent told another simulator pid
# (every sweep is dropped as foreign) and a 3 s first-sweep timeout, as a
# process that discovery never joined to the simulator would be; the sim
# waits at aircraft 0's first step while it does. (Seen under load: such an
# agent's aircraft held once its replacement came, and the run differed.)
source "$(dirname "$0")/lib.sh"
DOMAIN=115
ARGS=(--case B --policy mvp --aircraft 12 --sims 1 --seed 4)
cat >"$TMP/agent.sh" <<SH
#!/bin/bash
# Incarnation 0 of aircraft 0 and 3: no sweep will count as the simulator's.
args=("\$@")
for ((i = 0; i < \${#args[@]}; i++)); do
  case "\${args[i]}" in --aircraft-id) id=\${args[i+1]};; --incarnation) inc=\${args[i+1]};; esac
done
if [ "\$inc" = 0 ] && { [ "\$id" = 0 ] || [ "\$id" = 3 ]; }; then
  for ((i = 0; i < \${#args[@]}; i++)); do
    case "\${args[i]}" in --sim-pid) args[i+1]=1;; --first-sweep-timeout) args[i+1]=3;; esac
  done
fi
exec "$AGENT" "\${args[@]}"
SH
chmod +x "$TMP/agent.sh"
"$RUNNER" "${ARGS[@]}" --out "$TMP/inproc" --quiet >/dev/null || fail "atc_run failed"
"$SUPERVISOR" "${ARGS[@]}" --agent-binary "$TMP/agent.sh" --domain $DOMAIN --sim-stats --out "$TMP/dist" --quiet \
  >"$TMP/sup.out" 2>&1 || { fail "supervisor exit $?"; tail -5 "$TMP/sup.out"; }
for id in 0 3; do
  grep -q "aircraft_agent $id\.0: no radar sweep from the simulator within 3\.0* s .*sweeps from other processes dropped [1-9]" \
    "$TMP/dist/logs/sim_0000_agents.log" && ok "agent $id.0 left: no sweep counted as the simulator's within 3 s" \
    || fail "agent $id.0: $(grep "aircraft_agent $id\.0" "$TMP/dist/logs/sim_0000_agents.log" | tail -2)"
  grep -q "agent of aircraft $id .*exit code 4; sweeps did not reach it, so the step waits for its replacement 1 starting" "$TMP/sup.out" \
    && ok "supervisor: $(grep -o "agent of aircraft $id .*" "$TMP/sup.out" | cut -c1-150)" || fail "supervisor log for $id: $(grep "aircraft $id " "$TMP/sup.out")"
done
grep -q "agent processes started: 14 (replacements: 2)" "$TMP/sup.out" && ok "14 agent processes for 12 aircraft, 2 replacements" \
  || fail "$(grep 'agent processes' "$TMP/sup.out")"
python3 -c "import json,sys; d=json.load(open(sys.argv[1])); sys.exit(d['holds_forced'] != 0)" "$TMP/dist/logs/sim_0000_stats.json" \
  && ok "no forced hold" || fail "holds forced: $(grep -o '"holds_forced": *[0-9]*' "$TMP/dist/logs/sim_0000_stats.json")"
for f in simulations.csv aircraft.csv separation_violations.log; do
  if diff <(body "$TMP/dist/$f") <(body "$TMP/inproc/$f") >"$TMP/diff"; then ok "$f equals the in-process run's"; else fail "$f differs:"; head "$TMP/diff"; fi
done
[ -z "$(leftovers $DOMAIN)" ] && ok "no process left" || fail "processes left: $(leftovers $DOMAIN)"
finish
