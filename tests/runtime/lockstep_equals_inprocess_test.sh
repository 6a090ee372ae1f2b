#!/usr/bin/env bash
# A 30-aircraft lockstep run of case B with DA+DO and the shipped model
# completes with one aircraft_agent process per aircraft and equals the
# in-process runner's result aircraft by aircraft, and step by step: the
# tracks the supervisor records from the radar sweeps equal atc_run's. An
# observer of atc/aircraft_state sees every aircraft's reports and its
# instance ended.
source "$(dirname "$0")/lib.sh"
DOMAIN=101
"$BUILD/tests/atc_observer" --domain $DOMAIN --seconds 200 >"$TMP/observer.out" 2>&1 &
OBS=$!
STARTED_PIDS+=("$OBS")
"$SUPERVISOR" --case B --policy da+do --sims 1 --seed 3 --domain $DOMAIN --record-tracks --sim-stats --out "$TMP/dist" --quiet >"$TMP/sup.out" 2>&1 \
  || { fail "supervisor exit $?"; cat "$TMP/sup.out"; }
"$RUNNER" --case B --policy da+do --sims 1 --seed 3 --record-tracks --out "$TMP/inproc" --quiet >/dev/null || fail "atc_run failed"
for f in simulations.csv aircraft.csv separation_violations.log tracks.csv; do
  if diff <(body "$TMP/dist/$f") <(body "$TMP/inproc/$f") >"$TMP/diff"; then ok "$f equal"; else fail "$f differs:"; head "$TMP/diff"; fi
done
# The simulator's figures add up: one entry a step, every aircraft in the
# air at a step answered it (lockstep, no forced hold), each answer timed.
python3 - "$TMP/dist/logs/sim_0000_stats.json" "$(body "$TMP/dist/simulations.csv" | tail -n +2 | cut -d, -f11)" <<'PY' \
  && ok "sim stats: $(python3 -c "import json,sys; d=json.load(open(sys.argv[1])); print(d['steps'], 'steps,', d['advisories'], 'advisories timed, rtt p50', round(d['round_trip_us']['p50']), 'us')" "$TMP/dist/logs/sim_0000_stats.json")" \
  || fail "sim stats do not add up: $(head -c 600 "$TMP/dist/logs/sim_0000_stats.json")"
import json, sys
d = json.load(open(sys.argv[1]))
p = d["per_step"]
assert d["steps"] == int(sys.argv[2]) == len(p["active"]) == len(p["wall_us"]), "steps"
assert max(p["active"]) == d["max_active"], "max_active"
assert d["holds_forced"] == 0 and sum(p["active"]) == d["advisories"], "advisories"
assert all(w > 0 for w in p["wall_us"]), "wall times"
PY
agents=$(grep -c 'started (pid' "$TMP/dist/logs/sim_0000_agents.log")
pids=$(grep -o 'started (pid [0-9]*' "$TMP/dist/logs/sim_0000_agents.log" | sort -u | wc -l)
aircraft=$(body "$TMP/dist/aircraft.csv" | tail -n +2 | wc -l)
[ "$aircraft" -eq 30 ] && ok "30 aircraft flown" || fail "$aircraft aircraft flown"
points=$(body "$TMP/dist/tracks.csv" | tail -n +2 | wc -l)
[ "$points" -gt 1000 ] && ok "tracks.csv: $points points (aircraft x steps)" || fail "tracks.csv: $points points"
# An agent that no sweep reached (discovery on a loaded machine) leaves and
# is tried again, waited for (runtime.no_sweep_retry): the same result, an
# agent process more.
retries=$(grep -c "sweeps did not reach it, so the step waits for its replacement" "$TMP/sup.out")
n=$((30 + retries))
[ "$agents" -eq "$n" ] && [ "$pids" -eq "$n" ] && ok "$n agent processes, $n distinct pids ($retries tried again: no sweep reached them)" \
  || fail "$agents agent starts, $pids pids, $retries tried again"
grep -q "agent processes started: $n (replacements: $retries)" "$TMP/sup.out" && ok "supervisor counted $n" || fail "supervisor count: $(grep 'agent processes' "$TMP/sup.out")"
wait "$OBS" && grep -qE "^observer: aircraft 30, ended 30, reports ([3-9][0-9]|[0-9]{3,})," "$TMP/observer.out" \
  && ok "observer saw 30 aircraft and their ends: $(cat "$TMP/observer.out")" || fail "observer: $(cat "$TMP/observer.out")"
[ -z "$(leftovers $DOMAIN)" ] && ok "no process left" || fail "processes left: $(leftovers $DOMAIN)"
finish
