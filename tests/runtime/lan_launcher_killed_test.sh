#!/usr/bin/env bash
# A host's launcher killed (SIGKILL) with its agents mid-run: the supervisor
# finds the host lost, places those aircraft again on the surviving hosts
# (replacements resume them from the DDS state), and the simulation
# finishes with every aircraft accounted for; nothing is left.
source "$(dirname "$0")/lan_lib.sh"
lan_start "$(lan_tag k)" 3 116 peers 113 "$TMP/lan" || { fail "LAN not started"; finish; }
lan_supervisor --sim-host h2 --host-timeout 3 --case B --policy baseline --aircraft 15 --sims 1 --seed 7 \
  --out "$TMP/run" --quiet >"$TMP/sup.out" 2>&1 &
SUP=$!
STARTED_PIDS+=("$SUP")
for _ in $(seq 1 600); do [ "$(lan_keys_on 3 | wc -l)" -ge 2 ] && break; sleep 0.1; done
sleep 0.5  # its aircraft fly (with O(N) discovery the run is fast: after 3 s they had all landed once)
victims=$(lan_keys_on 3 | tr '\n' ' ')
[ -n "$victims" ] && ok "h3 runs agents $victims" || { fail "no agent on h3"; finish; }
kill -KILL "${LAUNCHER_PID[3]}" && ok "killed launcher h3 (pid ${LAUNCHER_PID[3]})"
wait "$SUP"; code=$?
[ "$code" -eq 0 ] && ok "supervisor finished" || { fail "supervisor exit $code"; tail -5 "$TMP/sup.out"; }
grep -q "host h3 lost" "$TMP/sup.out" && ok "host loss logged" || fail "no host-loss line"
replaced=$(grep -c "on h3) ended .*host h3 lost" "$TMP/sup.out")
[ "$replaced" -ge 1 ] && ok "$replaced agent(s) of h3 replaced" || fail "no replacement of h3's agents"
moved=$( (lan_keys_on 1; lan_keys_on 2) | grep -c '\.[1-9]$')
[ "$moved" -ge 1 ] && ok "$moved replacement(s) started on h1/h2" || fail "no replacement on the surviving hosts"
! lan_keys_on 3 | grep -q '\.[1-9]$' && ok "nothing re-placed on the lost host" || fail "re-placed on h3"
[ "$(body "$TMP/run/aircraft.csv" | tail -n +2 | wc -l)" -eq 15 ] && ok "all 15 aircraft accounted for" || fail "aircraft missing"
lan_stop
[ -z "$(leftovers 113)" ] && ok "no process left" || fail "left: $(leftovers 113)"
finish
