#!/usr/bin/env bash
# A secure lockstep run of case B (every process with --secure, one host,
# every agent with an identity minted at its start) equals the in-process
# result, which the plain distributed run equals too
# (runtime.lockstep_equals_inprocess), and leaves no minted key. Then a
# second secure run under attack; the attackers, at once:
#  - a participant with no certificate and a forged GUID prefix (the
#    simulator's pid): matches nothing, hears nothing, is not heard;
#  - a participant with a valid minted identity of aircraft 3's agent advising
#    every aircraft, and trying to publish sweeps (RUN_ABORTED too), roster
#    entries, clocks and lifecycle events: its advisories for other aircraft
#    are refused by the simulator and counted, its other writers are refused
#    by access control, no agent leaves early;
#  - the same identity posing as a launcher (a host announce for a host
#    that does not exist) and as a supervisor (launch requests to start a
#    simulator and to signal an agent): access control refuses both writers.
# Then a run under a flood of forged participant announcements: the result
# is the plain one, and the simulator's answer hold stays within its bound.
# Last, two runs killed while agents start, by SIGTERM and by SIGKILL: the
# first removes every minted identity; after the second only the key of an
# agent that was being started can be left (an agent deletes its key once
# its participant has read it), and the next run in the directory removes it.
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
[ ! -e "$TMP/plain_secure/identities" ] && [ -z "$(find "$TMP/plain_secure" -name key.pem)" ] \
  && ok "the run's minted identities and keys are gone" || fail "left: $(find "$TMP/plain_secure" -name key.pem -o -name identities | head -3)"

# Under attack. The attackers start first and hold participant ids 2 and 3,
# which shifts the agents' ids onto one another's: before the port claims
# (idl/wire/port_claim.h) two agents then raced for one id about 1 run in
# 3, and the one that kept it never completed a handshake (30 s for a
# replacement). Now no agent may be replaced, and the result is the plain one.
"$ROGUE" --domain $DOMAIN --seconds 20 --guid-pid $(($$ & 0xFFFF)) >"$TMP/rogue_nocert.out" 2>&1 &
R1=$!
STARTED_PIDS+=("$R1")
# The agent-3 attacker's identity is minted as the supervisor mints its agents'.
"$BUILD/tests/atc_mint" --keystore "$KS" --aircraft 3 --run 1 --out "$TMP/minted3" >"$TMP/mint.out" 2>&1 \
  || fail "atc_mint: $(cat "$TMP/mint.out")"
"$ROGUE" --domain $DOMAIN --seconds 20 --period-ms 50 --secure "$TMP/minted3" --identity aircraft_agent_3 --partition aircraft_3 \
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

grep -q "agent processes started: 30 (replacements: 0)" "$TMP/sup.out" && ok "under attack: no agent was replaced" \
  || fail "under attack: $(grep -o 'agent processes started: .*' "$TMP/sup.out"): $(grep 'leaving' "$TMP/secure/logs/sim_0000_agents.log" | head -2)"
for f in simulations.csv aircraft.csv separation_violations.log; do
  if diff <(body "$TMP/secure/$f") <(body "$TMP/inproc/$f") >"$TMP/diff"; then ok "under attack: $f equals the plain result"
  else fail "under attack: $f differs:"; head "$TMP/diff"; fi
done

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
[ "${holds:-1}" -eq 0 ] && ok "no agent left for a forged end of run (holds forced: 0)" \
  || fail "aircraft held (holds forced: ${holds:-?}): an agent ended early"

# A flood of forged participant announcements (one datagram each, no
# identity) at the simulator's and the supervisor's discovery ports during
# a secure run: each is a new participant to Fast DDS before any handshake,
# and the 2 ms answer hold (idl/wire/peer_log.h) must stay within its bound
# (kHoldBurst: 50 holds, then kHoldShare: 10% of the time; the figures
# below mirror them) instead of sleeping 2 ms for every one.
"$SUPERVISOR" --case B --policy da+do --sims 1 --seed 3 --domain $DOMAIN --secure "$KS" --sim-stats --out "$TMP/flood" --quiet \
  >"$TMP/flood.out" 2>&1 &
SUP=$!
STARTED_PIDS+=("$SUP")
sleep 0.3
python3 "$(dirname "$0")/spdp_flood.py" --port $((7400 + 250 * DOMAIN + 12)) --port $((7400 + 250 * DOMAIN + 10)) \
  --count 3000 --seconds 2 >"$TMP/flood_sent.out" 2>&1 || fail "spdp_flood: $(tail -2 "$TMP/flood_sent.out")"
wait "$SUP" && ok "supervisor finished under the flood ($(cat "$TMP/flood_sent.out"))" || fail "supervisor under the flood: exit $?"
for f in simulations.csv aircraft.csv separation_violations.log; do
  diff <(body "$TMP/flood/$f") <(body "$TMP/inproc/$f") >"$TMP/diff" && ok "under the flood: $f equals the plain result" \
    || { fail "under the flood: $f differs:"; head "$TMP/diff"; }
done
read -r seen held life < <(python3 -c "
import json; j = json.load(open('$TMP/flood/logs/sim_0000_stats.json'))
print(j['peers_discovered'], j['answers_held'], j['lifetime_s'])")
bound=$(python3 -c "print(int(50 + 0.1 * $life / 0.002) + 1)")
[ "${seen:-0}" -ge 1000 ] && ok "the simulator saw $seen new participants (the flood reached it)" \
  || fail "the flood did not reach the simulator: ${seen:-?} new participants"
[ -n "$held" ] && [ "$held" -le "$bound" ] && ok "it held its answer to $held of them (bound $bound over its ${life} s)" \
  || fail "answers held: ${held:-?} (bound $bound)"

# Killed while agents start. Waits until 4 agents have identities.
killed_run() {  # signal out
  "$SUPERVISOR" --case B --policy da+do --sims 1 --seed 3 --domain $DOMAIN --secure "$KS" --out "$2" --quiet \
    >"$2.out" 2>&1 &
  local sup=$! k
  STARTED_PIDS+=("$sup")
  for k in $(seq 300); do
    [ "$(ls "$2/identities" 2>/dev/null | wc -l)" -ge 4 ] && break
    sleep 0.1
  done
  kill -"$1" "$sup"; wait "$sup" 2>/dev/null
  for k in $(seq 50); do [ -z "$(leftovers $DOMAIN)" ] && break; sleep 0.2; done
}
killed_run TERM "$TMP/term"
[ ! -e "$TMP/term/identities" ] && [ -z "$(find "$TMP/term" -name key.pem)" ] \
  && ok "SIGTERM mid-run: every minted identity removed" || fail "SIGTERM left: $(find "$TMP/term" -name key.pem | head -3)"
killed_run KILL "$TMP/kill"
minted=$(ls "$TMP/kill/identities" 2>/dev/null | wc -l)
keys=$(find "$TMP/kill" -name key.pem | wc -l)
[ "$minted" -ge 4 ] && [ "$keys" -le 2 ] \
  && ok "SIGKILL mid-run: $keys key(s) left of $minted identities minted (agents delete their keys once read)" \
  || fail "SIGKILL mid-run: $keys keys left of $minted identities"
"$SUPERVISOR" --case B --policy da+do --sims 1 --seed 3 --domain $DOMAIN --secure "$KS" --out "$TMP/kill" --quiet \
  >"$TMP/rerun.out" 2>&1 || fail "rerun after SIGKILL: exit $?: $(tail -3 "$TMP/rerun.out")"
[ ! -e "$TMP/kill/identities" ] && [ -z "$(find "$TMP/kill" -name key.pem)" ] \
  && ok "the next run in that directory removed what the killed one left" || fail "still left: $(find "$TMP/kill" -name key.pem)"
[ -z "$(leftovers $DOMAIN)" ] && ok "no process left" || fail "processes left: $(leftovers $DOMAIN)"
finish
