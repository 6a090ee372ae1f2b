#!/usr/bin/env bash
# The supervisor as the run's discovery server (ATC_DDS_DISCOVERY=hub,
# idl/wire/discovery.h; the default past the standard ports, forced here on
# case B): the lockstep run over the hub equals the in-process result; a
# process outside the run joins it with the two values the supervisor
# prints and sees every aircraft; one with simple discovery finds nothing.
source "$(dirname "$0")/lib.sh"
DOMAIN=42
ATC_DDS_DISCOVERY=hub "$SUPERVISOR" --case B --policy baseline --sims 1 --seed 6 --domain $DOMAIN --out "$TMP/run" --quiet \
  >"$TMP/sup.out" 2>&1 &
SUP=$!
STARTED_PIDS+=("$SUP")
for _ in $(seq 1 200); do grep -q "DDS discovery" "$TMP/sup.out" && break; sleep 0.05; done
line=$(grep "DDS discovery" "$TMP/sup.out")
join=$(echo "$line" | grep -oE 'ATC_DDS_(DISCOVERY|PORTS)=[^ )]+' | tr '\n' ' ')
[[ "$join" == *"ATC_DDS_DISCOVERY=hub:"*"ATC_DDS_PORTS=standard"* ]] && ok "the supervisor names how to join: $join" \
  || fail "no joining values in: $line"
# shellcheck disable=SC2086  # $join is two VAR=value words
env $join "$BUILD/tests/atc_observer" --domain $DOMAIN --seconds 120 >"$TMP/joined.out" 2>&1 &
JOINED=$!
STARTED_PIDS+=("$JOINED")
ATC_DDS_DISCOVERY=simple "$BUILD/tests/atc_observer" --domain $DOMAIN --seconds 8 >"$TMP/outside.out" 2>&1 &
OUTSIDE=$!
STARTED_PIDS+=("$OUTSIDE")
wait "$SUP"; code=$?
[ "$code" -eq 0 ] && ok "supervisor finished over the hub" || { fail "supervisor exit $code"; tail "$TMP/sup.out"; }
"$RUNNER" --case B --policy baseline --sims 1 --seed 6 --out "$TMP/inproc" --quiet >/dev/null || fail "atc_run failed"
for f in simulations.csv aircraft.csv separation_violations.log; do
  diff <(body "$TMP/run/$f") <(body "$TMP/inproc/$f") >/dev/null && ok "$f equals in-process" || fail "$f differs"
done
wait "$JOINED" && grep -qE "^observer: aircraft 30, ended 30, reports [0-9]{3,}," "$TMP/joined.out" \
  && ok "the joined observer saw every aircraft: $(cat "$TMP/joined.out")" || fail "joined observer: $(cat "$TMP/joined.out")"
wait "$OUTSIDE"
grep -q "^observer: aircraft 0, ended 0, reports 0" "$TMP/outside.out" \
  && ok "an observer with simple discovery found no part of the hub run" || fail "outside observer: $(cat "$TMP/outside.out")"
[ -z "$(leftovers $DOMAIN)" ] && ok "no process left" || fail "processes left: $(leftovers $DOMAIN)"
finish
