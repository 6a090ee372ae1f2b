#!/usr/bin/env bash
# Explicit schedules and BlueSky scenarios through atc_run, as a user meets
# them: a schedule's traffic exported with --export-scn and flown again from
# the .scn gives the same results under --on-los continue; importing a .scn
# says what it made and what it ignored; a bad schedule or a traffic option
# that does not apply stops the run naming the file, line and problem.
source "$(dirname "$0")/lib.sh"
RUN=$1

cat >"$TMP/sched.yaml" <<'YAML'
name: sched
routes:
  - {name: R0, start: {lat_deg: 41.0144, lon_deg: -92.5640}, exit: {lat_deg: 41.0144, lon_deg: -95.0246}}
  - {name: R1, start: {lat_deg: 41.5920, lon_deg: -95.0246}, exit: {lat_deg: 41.5920, lon_deg: -92.5640}}
  - {name: R2, start: {lat_deg: 42.2628, lon_deg: -93.79429}, exit: {lat_deg: 40.3548, lon_deg: -93.79429}}
traffic:
  schedule: flights.csv
YAML
{
  echo "t_s,route,callsign"
  for k in 0 1 2 3 4 5; do
    echo "$((k * 270)),R0,A$k"; echo "$((k * 270 + 100)),R2,C$k"; echo "$((k * 270 + 190)),R1,B$k"
  done
} >"$TMP/flights.csv"

body() { grep -v '^#' "$1"; }
"$RUN" --case "$TMP/sched.yaml" --policy hold --sims 2 --on-los continue --export-scn "$TMP/sched.scn" --quiet \
  --out "$TMP/yaml" >"$TMP/out1" 2>"$TMP/err1" || { echo "FAIL: schedule run"; cat "$TMP/err1"; exit 1; }
grep -q "wrote the traffic of simulation 0 (seed 1), 18 aircraft on 3 routes" "$TMP/err1" \
  || { echo "FAIL: export not reported"; cat "$TMP/err1"; FAILURES=$((FAILURES + 1)); }
"$RUN" --case "$TMP/sched.scn" --policy hold --sims 2 --on-los continue --quiet --out "$TMP/scn" \
  >"$TMP/out2" 2>"$TMP/err2" || { echo "FAIL: .scn run"; cat "$TMP/err2"; exit 1; }
grep -q "sched.scn: 18 aircraft on 3 routes (R0, R1, R2), created at their CRE times (0.00-1540.00 s)" "$TMP/err2" \
  || { echo "FAIL: import not reported"; cat "$TMP/err2"; FAILURES=$((FAILURES + 1)); }
! grep -q "ignored" "$TMP/err2" || { echo "FAIL: the export holds something the import ignores"; FAILURES=$((FAILURES + 1)); }
for f in simulations.csv aircraft.csv separation_violations.log; do
  if diff <(body "$TMP/yaml/$f") <(body "$TMP/scn/$f") >"$TMP/diff"; then echo "ok   $f equal after export and import"
  else echo "FAIL: $f differs after export and import:"; head "$TMP/diff"; FAILURES=$((FAILURES + 1)); fi
done
# Offsets that make C_k meet A_(k+1) and B_k meet C_(k+1) near the crossings: 10 episodes.
[ "$(body "$TMP/yaml/separation_violations.log" | wc -l)" -eq 20 ] \
  || { echo "FAIL: expected 10 LoS episodes in each of 2 simulations"; FAILURES=$((FAILURES + 1)); }
grep -q "^# on LoS: continue" "$TMP/yaml/separation_violations.log" \
  || { echo "FAIL: the log does not record --on-los continue"; FAILURES=$((FAILURES + 1)); }
grep -q "^0,0,R0,0.00,.*,A0$" "$TMP/yaml/aircraft.csv" \
  || { echo "FAIL: aircraft.csv lacks the schedule's times or callsigns"; head -12 "$TMP/yaml/aircraft.csv"; FAILURES=$((FAILURES + 1)); }
# The default (remove) records nothing about it.
"$RUN" --case "$TMP/sched.yaml" --policy hold --sims 1 --quiet --out "$TMP/remove" >/dev/null 2>&1 || exit 1
! grep -q "on LoS" "$TMP/remove/summary.txt" "$TMP/remove/separation_violations.log" \
  || { echo "FAIL: the default handling is recorded"; FAILURES=$((FAILURES + 1)); }

# What the import drops is listed once, with counts.
sed 's/^\(.*\)>CRE A1,\(.*\)$/&\n00:04:40.00>SPD A1 260/' "$TMP/sched.scn" >"$TMP/extra.scn"
printf '00:00:00.00>DT 0.05\n00:10:00.00>SPD B2 250\n' >>"$TMP/extra.scn"
"$RUN" --case "$TMP/extra.scn" --policy hold --sims 1 --quiet --out "$TMP/extra" >/dev/null 2>"$TMP/err3" || exit 1
grep -q "extra.scn: ignored: 2 x SPD, 1 x DT$" "$TMP/err3" || { echo "FAIL: ignored commands not listed"; cat "$TMP/err3"; FAILURES=$((FAILURES + 1)); }

printf 't_s,route,callsign\n0,R0,A0\n60,R9,A1\n' >"$TMP/flights.csv"
expect_failure "unknown route" "flights.csv:3: route: A1: unknown route 'R9' \(known: R0, R1, R2\)" \
  "$RUN" --case "$TMP/sched.yaml" --policy hold --out "$TMP/bad"
printf 't_s,route,callsign\n0,R0,A0\n5,R0,A1\n' >"$TMP/flights.csv"
expect_failure "too close at creation" "flights.csv:3: t_s: A1: created 0\.[0-9]+ nm behind A0 \(t_s 0\) on route R0, closer than the separation minimum \(3 nm\)" \
  "$RUN" --case "$TMP/sched.yaml" --policy hold --out "$TMP/bad"
printf 't_s,route\n0,R0\n' >"$TMP/flights.csv"
expect_failure "--aircraft with a schedule" "--aircraft: does not apply: .*sched.yaml has an explicit schedule of 1 aircraft" \
  "$RUN" --case "$TMP/sched.yaml" --aircraft 30 --policy hold --out "$TMP/bad"
expect_failure "unknown --on-los" "--on-los" "$RUN" --case B --on-los ignore --policy hold --out "$TMP/bad"
[ ! -e "$TMP/bad" ] || { echo "FAIL: a refused run wrote results"; FAILURES=$((FAILURES + 1)); }
finish
