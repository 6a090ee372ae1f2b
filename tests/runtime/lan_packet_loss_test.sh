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
  # Without the loss in place the comparison below proves nothing: stop here.
  bash "$LAN_SCRIPT" loss --tag "$tag" --host all --percent "$loss" && ok "$loss% loss on every host" \
    || { fail "$loss%: packet loss could not be injected"; finish; }
  start=$(date +%s)
  lan_supervisor --sim-host h2 --case B --policy baseline --aircraft 9 --sims 1 --seed 8 --record-tracks --out "$TMP/run_$loss" --quiet \
    >"$TMP/sup_$loss.out" 2>&1; code=$?
  [ "$code" -eq 0 ] && ok "$loss%: supervisor finished in $(($(date +%s) - start)) s" || { fail "$loss%: exit $code"; tail -3 "$TMP/sup_$loss.out"; }
  cmp -s <(body "$TMP/run_$loss/aircraft.csv") <(body "$TMP/inproc/aircraft.csv") && ok "$loss%: equals the in-process run" \
    || fail "$loss%: result differs"
  # A step's sweep can miss the supervisor when its repair comes after the
  # simulator has written 8 more (the sweep history; the simulator waits for
  # the agents, not for the recorder): seen at 5%, 1 step of 111 in one CI
  # run. Then the supervisor logs the gap, and every point it has must still
  # be the in-process one; more than 2 missing steps fails.
  if cmp -s <(body "$TMP/run_$loss/tracks.csv") <(body "$TMP/inproc/tracks.csv"); then
    ok "$loss%: tracks equal the in-process run ($(body "$TMP/inproc/tracks.csv" | tail -n +2 | wc -l) points)"
  else
    gap=$(grep -o 'tracks.csv lacks [0-9]* of' "$TMP/sup_$loss.out" | grep -o '[0-9]\+' | head -1)
    foreign=$(grep -cvxF -f <(body "$TMP/inproc/tracks.csv") <(body "$TMP/run_$loss/tracks.csv"))
    if [ -n "$gap" ] && [ "$gap" -le 2 ] && [ "$foreign" -eq 0 ]; then
      ok "$loss%: tracks equal the in-process run but for $gap logged step(s) whose sweep did not reach the supervisor"
    else
      fail "$loss%: tracks differ ($foreign points not in the in-process run): $(grep 'tracks.csv lacks' "$TMP/sup_$loss.out")"
    fi
  fi
  lan_stop
  octet=$((octet + 1))
done
[ -z "$(leftovers 114)" ] && ok "no process left" || fail "left: $(leftovers 114)"
finish
