#!/usr/bin/env bash
# 5% and 20% packet loss on every host of a three-host LAN (each way, so
# 10% and 36% between two hosts): in lockstep the reliable topics resend what
# is lost and the result equals the in-process runner's, down to the tracks
# the supervisor records from the radar sweeps.
source "$(dirname "$0")/lan_lib.sh"
"$RUNNER" --case B --policy baseline --aircraft 9 --sims 1 --seed 8 --record-tracks --out "$TMP/inproc" --quiet >/dev/null
octet=117
for loss in 5 20; do
  tag=$(lan_tag "l$loss")
  lan_start "$tag" 3 $octet peers 114 "$TMP/lan_$loss" || { fail "$loss%: LAN not started"; continue; }
  bash "$LAN_SCRIPT" loss --tag "$tag" --host all --percent "$loss" && ok "$loss% loss on every host"
  start=$(date +%s)
  lan_supervisor --sim-host h2 --case B --policy baseline --aircraft 9 --sims 1 --seed 8 --record-tracks --out "$TMP/run_$loss" --quiet \
    >"$TMP/sup_$loss.out" 2>&1; code=$?
  [ "$code" -eq 0 ] && ok "$loss%: supervisor finished in $(($(date +%s) - start)) s" || { fail "$loss%: exit $code"; tail -3 "$TMP/sup_$loss.out"; }
  cmp -s <(body "$TMP/run_$loss/aircraft.csv") <(body "$TMP/inproc/aircraft.csv") && ok "$loss%: equals the in-process run" \
    || fail "$loss%: result differs"
  cmp -s <(body "$TMP/run_$loss/tracks.csv") <(body "$TMP/inproc/tracks.csv") \
    && ok "$loss%: tracks equal the in-process run ($(body "$TMP/inproc/tracks.csv" | tail -n +2 | wc -l) points)" \
    || fail "$loss%: tracks differ: $(grep 'tracks.csv lacks' "$TMP/sup_$loss.out")"
  lan_stop
  octet=$((octet + 1))
done
[ -z "$(leftovers 114)" ] && ok "no process left" || fail "left: $(leftovers 114)"
finish
