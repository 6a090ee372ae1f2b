#!/usr/bin/env bash
# Real time (x20, 0.6 s a decision step): host h3 cut off from the LAN for
# 30 s (every UDP packet on its interface dropped), then healed. Its
# aircraft miss their deadlines and hold speed, which is logged; the host
# timeout (120 s) and the launcher's orphan grace (60 s) outlast the
# partition, so nothing is re-placed; after the heal DDS rediscovers the
# host and the same agents fly their aircraft again.
source "$(dirname "$0")/lan_lib.sh"
lan_start "$(lan_tag p)" 3 120 peers 115 "$TMP/lan" || { fail "LAN not started"; finish; }
lan_supervisor --sim-host h2 --host-timeout 120 --realtime --time-scale 20 --case B --policy baseline --aircraft 9 \
  --interarrival 60:90 --sims 1 --seed 9 --agent-traces --out "$TMP/run" --quiet >"$TMP/sup.out" 2>&1 &
SUP=$!
STARTED_PIDS+=("$SUP")
# In the run directory of the launcher that ran it (launch_args.h).
trace() { local f; f=$(printf 'sim_0000_aircraft_%03d.0.trace.csv' "$1"); ls "$LAN_DIR"/hosts/h*/run_*/"$f" 2>/dev/null | head -1; }
lines() { [ -f "$(trace "$1")" ] && echo $(($(wc -l <"$(trace "$1")") - 1)) || echo 0; }
victim=""
for _ in $(seq 1 600); do
  for key in $(lan_keys_on 3); do
    id=${key%.*}
    [ "$(lines "$id")" -ge 2 ] && { victim=$id; break; }
  done
  [ -n "$victim" ] && break
  sleep 0.1
done
[ -n "$victim" ] || { fail "no aircraft of h3 flying"; finish; }
bash "$LAN_SCRIPT" loss --tag "$LAN_TAG" --host 3 --percent 100 && ok "h3 cut off while aircraft $victim flies ($(lines "$victim") decisions)"
sleep 30
on_h3=$(lan_keys_on 3 | sed 's/\..*//' | sort -n | tr '\n' ' ')
declare -A at_heal
for id in $on_h3; do at_heal[$id]=$(lines "$id"); done
bash "$LAN_SCRIPT" loss --tag "$LAN_TAG" --host 3 --percent 0 && ok "healed after 30 s (h3 runs aircraft $on_h3)"
wait "$SUP"; code=$?
[ "$code" -eq 0 ] && ok "supervisor finished" || { fail "supervisor exit $code"; tail -5 "$TMP/sup.out"; }
SIMLOG=$(ls "$TMP"/lan/hosts/h2/run_*/sim_0000.log | head -1)  # beside run_R: the spawner's log
grep -qE "no advisory from aircraft $victim before the deadline \(.*\); it holds speed" "$SIMLOG" \
  && ok "aircraft $victim's missed deadlines logged" || fail "no deadline line for aircraft $victim"
holds=$(body "$TMP/run/aircraft.csv" | awk -F, -v id="$victim" '$2 == id { print $8 }')
[ -n "$holds" ] && [ "$holds" -ge 10 ] && ok "aircraft $victim held $holds steps" || fail "aircraft $victim holds: '$holds'"
recovered=""
for id in $on_h3; do [ "$(lines "$id")" -gt $((at_heal[$id] + 2)) ] && recovered+=" $id"; done
[ -n "$recovered" ] && ok "after the heal the same agents decided again for aircraft$recovered" || fail "no agent of h3 recovered"
! grep -q "host h3 lost" "$TMP/sup.out" && ok "h3 not declared lost" || fail "h3 declared lost"
[ "$(grep -c 'replacements: 0' "$TMP/sup.out")" -eq 1 ] && ok "no agent replaced" || fail "$(grep replacements "$TMP/sup.out")"
[ "$(body "$TMP/run/aircraft.csv" | tail -n +2 | wc -l)" -eq 9 ] && ok "all 9 aircraft accounted for" || fail "aircraft missing"
lan_stop
[ -z "$(leftovers 115)" ] && ok "no process left" || fail "left: $(leftovers 115)"
finish
