#!/usr/bin/env bash
# An explicit schedule and --on-los continue reach the distributed run
# through the core: a lockstep run of a 12-aircraft BlueSky-style schedule
# whose first aircraft enters at 100 s (nothing flies before) and whose LoS
# episodes need the aircraft to fly on equals the in-process runner's result
# byte for byte.
source "$(dirname "$0")/lib.sh"
DOMAIN=99
{
  echo "00:00:00.00>DEFWPT R0,41.0144,-95.0246"
  echo "00:00:00.00>DEFWPT R1,41.592,-92.564"
  echo "00:00:00.00>DEFWPT R2,40.3548,-93.79429"
  for k in 0 1 2 3; do
    t=$((k * 270 + 100))
    printf '%02d:%02d:%02d.00>CRE A%d,A320,41.0144,-92.564,270,FL250,251\n' $((t / 3600)) $((t / 60 % 60)) $((t % 60)) $k
    printf '%02d:%02d:%02d.00>ADDWPT A%d R0\n' $((t / 3600)) $((t / 60 % 60)) $((t % 60)) $k
    t=$((k * 270 + 200))
    printf '%02d:%02d:%02d.00>CRE C%d,A320,42.2628,-93.79429,180,FL250,251\n' $((t / 3600)) $((t / 60 % 60)) $((t % 60)) $k
    printf '%02d:%02d:%02d.00>ADDWPT C%d R2\n' $((t / 3600)) $((t / 60 % 60)) $((t % 60)) $k
    t=$((k * 270 + 290))
    printf '%02d:%02d:%02d.00>CRE B%d,A320,41.592,-95.0246,90,FL250,251\n' $((t / 3600)) $((t / 60 % 60)) $((t % 60)) $k
    printf '%02d:%02d:%02d.00>ADDWPT B%d R1\n' $((t / 3600)) $((t / 60 % 60)) $((t % 60)) $k
  done
} >"$TMP/sched.scn"
"$SUPERVISOR" --case "$TMP/sched.scn" --on-los continue --policy hold --sims 1 --domain $DOMAIN --out "$TMP/dist" --quiet \
  >"$TMP/sup.out" 2>&1 || { fail "supervisor exit $?"; cat "$TMP/sup.out"; }
grep -q "sched.scn: 12 aircraft on 3 routes (R0, R1, R2)" "$TMP/sup.out" && ok "the supervisor reports the import" \
  || fail "the supervisor does not report the import"
"$RUNNER" --case "$TMP/sched.scn" --on-los continue --policy hold --sims 1 --out "$TMP/inproc" --quiet >/dev/null 2>&1 \
  || fail "atc_run failed"
for f in simulations.csv aircraft.csv separation_violations.log; do
  if diff <(body "$TMP/dist/$f") <(body "$TMP/inproc/$f") >"$TMP/diff"; then ok "$f equal"; else fail "$f differs:"; head "$TMP/diff"; fi
done
n=$(body "$TMP/inproc/separation_violations.log" | wc -l)
[ "$n" -ge 4 ] && ok "$n LoS episodes, each counted once" || fail "expected LoS episodes, got $n"
# Under continue an aircraft that lost separation still flies its whole route (over 900 s here).
short=$(body "$TMP/inproc/aircraft.csv" | awk -F, 'NR > 1 && $5 - $4 < 900' | wc -l)
grep -q ",lost_separation," "$TMP/inproc/aircraft.csv" && [ "$short" -eq 0 ] \
  && ok "aircraft that lost separation flew on to their exits" || fail "$short aircraft ended early under continue"
[ -z "$(leftovers $DOMAIN)" ] && ok "no process left on domain $DOMAIN" || fail "processes left: $(leftovers $DOMAIN)"
finish
