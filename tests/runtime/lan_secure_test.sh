#!/usr/bin/env bash
# A secure lockstep simulation with DA+DO across three namespace hosts:
# every launcher, the supervisor and every process the launchers start run
# with --secure (one keystore, an identity per host and per aircraft slot);
# agents run on every host, and every result file equals the in-process
# runner's, as the plain LAN run does (lan.three_hosts, baseline). A plain
# participant on host 3 hears nothing of it.
source "$(dirname "$0")/lan_lib.sh"
"$RUNNER" --case B --policy da+do --aircraft 9 --sims 1 --seed 5 --out "$TMP/inproc" --quiet >/dev/null
export LAN_KEYSTORE=$TMP/keystore
bash "$(dirname "$0")/../../deploy/security/make_keystore.sh" --out "$LAN_KEYSTORE" --aircraft 9 --hosts h1,h2,h3 >/dev/null 2>&1 \
  && ok "keystore for 3 hosts and 9 aircraft" || { fail "make_keystore failed"; finish; }
tag=$(lan_tag s)
lan_start "$tag" 3 124 peers 97 "$TMP/lan" || { fail "LAN not started"; finish; }
bash "$LAN_SCRIPT" exec --tag "$tag" --host 3 -- "$BUILD/tests/atc_rogue" --domain 97 --qos "${LAN_PROFILE[3]}" --seconds 15 \
  >"$TMP/rogue.out" 2>&1 &
ROG=$!
STARTED_PIDS+=("$ROG")
lan_supervisor --sim-host h2 --case B --policy da+do --aircraft 9 --sims 1 --seed 5 --out "$TMP/run" --quiet \
  >"$TMP/sup.out" 2>&1; code=$?
[ "$code" -eq 0 ] && ok "secure supervisor finished" || { fail "supervisor exit $code"; tail -3 "$TMP/sup.out"; }
lan_check_run "secure LAN, DA+DO" "$TMP/run" "$TMP/inproc"
for f in simulations.csv separation_violations.log; do
  cmp -s <(body "$TMP/run/$f") <(body "$TMP/inproc/$f") && ok "secure LAN, DA+DO: $f equals the in-process run" \
    || fail "secure LAN, DA+DO: $f differs from the in-process run"
done
wait "$ROG"
grep -q "rogue: 0 samples sent, 0 heard" "$TMP/rogue.out" && ok "a participant without certificate on h3 heard nothing" \
  || fail "rogue: $(tail -2 "$TMP/rogue.out")"
lan_stop
[ "$(lan_namespaces_left "$tag")" -eq 0 ] && ok "LAN removed" || fail "namespaces left"
[ -z "$(leftovers 97)" ] && ok "no process left" || fail "left: $(leftovers 97)"
finish
