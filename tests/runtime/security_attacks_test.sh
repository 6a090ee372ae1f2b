#!/usr/bin/env bash
# A secure lockstep run of case B (every process with --secure, one host)
# equals the in-process result, which the plain distributed run equals too
# (runtime.lockstep_equals_inprocess). Then a second secure run under
# attack; the attackers, at once:
#  - a participant with no certificate and a forged GUID prefix (the
#    simulator's pid): matches nothing, hears nothing, is not heard;
#  - a participant with the valid identity of aircraft 3's agent advising
#    every aircraft, and trying to publish sweeps (RUN_ABORTED too), roster
#    entries, clocks and lifecycle events: its advisories for other aircraft
#    are refused by the simulator and counted, its other writers are refused
#    by access control, no agent leaves early;
#  - the same identity posing as a launcher (a host announce for a host
#    that does not exist) and as a supervisor (launch requests to start a
#    simulator and to signal an agent): access control refuses both writers.
source "$(dirname "$0")/lib.sh"
DOMAIN=95
ROGUE=$BUILD/tests/atc_rogue
KS=$TMP/keystore
bash "$(dirname "$0")/../../deploy/security/make_keystore.sh" --out "$KS" --aircraft 30 >"$TMP/ks.out" 2>&1 \
  && ok "keystore made: $(tail -1 "$TMP/ks.out")" || { fail "make_keystore: $(cat "$TMP/ks.out")"; finish; }

"$SUPERVISOR" --case B --policy da+do --sims 1 --seed 3 --domain $DOMAIN --secure "$KS" --out "$TMP/plain_secure" --quiet \
  >"$TMP/sup0.out" 2>&1 || fail "secure supervisor exit $?: $(tail -3 "$TMP/sup0.out")"
"$RUNNER" --case B --policy da+do --sims 1 --seed 3 --out "$TMP/inproc" --quiet >/dev/null || fail "atc_run failed"
for f in simulations.csv aircraft.csv separation_violations.log; do
  if diff <(body "$TMP/plain_secure/$f") <(body "$TMP/inproc/$f") >"$TMP/diff"; then ok "secure $f equals the plain result"
  else fail "secure $f differs:"; head "$TMP/diff"; fi
done

# Under attack. The attackers start first: with them, Fast DDS 2.9 now and
# then misses one agent's handshake with the simulator (about 1 run in 3;
# the agent leaves after 30 s for a replacement and its aircraft holds
# meanwhile), so the result equals the plain one unless that happened.
"$ROGUE" --domain $DOMAIN --seconds 20 --guid-pid $(($$ & 0xFFFF)) >"$TMP/rogue_nocert.out" 2>&1 &
R1=$!
STARTED_PIDS+=("$R1")
"$ROGUE" --domain $DOMAIN --seconds 20 --period-ms 50 --secure "$KS" --identity aircraft_agent_3 --partition aircraft_3 \
  >"$TMP/rogue_agent3.out" 2>&1 &
R2=$!
STARTED_PIDS+=("$R2")
sleep 2
"$SUPERVISOR" --case B --policy da+do --sims 1 --seed 3 --domain $DOMAIN --secure "$KS" --out "$TMP/secure" --quiet \
  >"$TMP/sup.out" 2>&1 &
SUP=$!
STARTED_PIDS+=("$SUP")
wait "$SUP"; code=$?
wait "$R1" "$R2"  # they end by themselves after 20 s, printing what they sent and heard
[ "$code" -eq 0 ] && ok "secure supervisor finished under attack" || { fail "supervisor exit $code"; tail "$TMP/sup.out"; }

if grep -q "agent processes started: 30 (replacements: 0)" "$TMP/sup.out"; then
  for f in simulations.csv aircraft.csv separation_violations.log; do
    if diff <(body "$TMP/secure/$f") <(body "$TMP/inproc/$f") >"$TMP/diff"; then ok "under attack: $f equals the plain result"
    else fail "under attack: $f differs:"; head "$TMP/diff"; fi
  done
else
  ok "under attack: $(grep -c 'leaving for a replacement' "$TMP/secure/logs/sim_0000_agents.log") agent(s) missed the handshake and were replaced; result not compared"
  grep "leaving for a replacement" "$TMP/secure/logs/sim_0000_agents.log" | grep -qv "matched with 0 writers" \
    && fail "an agent left for another reason: $(grep 'leaving' "$TMP/secure/logs/sim_0000_agents.log" | head -2)"
fi

grep -q "rogue: .* 0 heard" "$TMP/rogue_nocert.out" && ok "no certificate: heard nothing ($(tail -1 "$TMP/rogue_nocert.out"))" \
  || fail "no-certificate rogue: $(tail -3 "$TMP/rogue_nocert.out")"
for w in "sweep writer" "roster writer" "clock writer" "lifecycle writer" "host announce writer" "launch request writer"; do
  grep -q "rogue: no $w" "$TMP/rogue_agent3.out" && ok "agent-3 identity: access control refused its $w" \
    || fail "agent-3 identity got a $w: $(head -5 "$TMP/rogue_agent3.out")"
done
grep -qE "rogue: [1-9][0-9]* samples sent, [1-9][0-9]* heard" "$TMP/rogue_agent3.out" \
  && ok "agent-3 identity read sweeps and sent advisories: $(tail -1 "$TMP/rogue_agent3.out")" \
  || fail "agent-3 rogue did not attack: $(tail -3 "$TMP/rogue_agent3.out")"
# Which other aircraft it hits first depends on when its handshake ends
# (aircraft leave the sector); any aircraft but 3 must be refused.
refused=$(grep -oE "rejected advisory for aircraft [0-9]+ .*writer is not the agent of the aircraft" "$TMP/secure/logs/sim_0000.log" |
          grep -oE "aircraft [0-9]+" | grep -vx "aircraft 3" | head -1)
[ -n "$refused" ] && ok "agent 3's advisory for $refused refused by the simulator" \
  || fail "no refusal of agent 3 advising another aircraft in the simulator log"
rejected=$(grep -o 'samples rejected (malformed, stale, foreign): [0-9]*' "$TMP/secure/summary.txt" | grep -o '[0-9]*$')
[ -n "$rejected" ] && [ "$rejected" -gt 0 ] && ok "summary counts $rejected rejected samples" || fail "summary: no rejections counted"
! grep -q "not from the simulator's process" "$TMP/secure/logs/sim_0000_agents.log" \
  && ok "no forged sweep reached any agent" || fail "an agent saw a foreign sweep"
# A forged RUN_ABORTED would end agents mid-run: their aircraft would then hold.
holds=$(grep -o "holds forced [0-9]*" "$TMP/secure/logs/sim_0000.log" | grep -o "[0-9]*$")
replaced=$(grep -c "leaving for a replacement" "$TMP/secure/logs/sim_0000_agents.log")
[ "${holds:-1}" -eq 0 ] || [ "$replaced" -gt 0 ] && ok "no agent left for a forged end of run (holds forced: ${holds:-?})" \
  || fail "aircraft held without a replacement: an agent ended early"
[ -z "$(leftovers $DOMAIN)" ] && ok "no process left" || fail "processes left: $(leftovers $DOMAIN)"
finish
