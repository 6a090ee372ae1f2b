#!/usr/bin/env bash
# The same atc_run command twice gives byte-identical result files; another
# seed gives different ones; no temporary file is left in the output; a
# rerun without --record-tracks leaves no earlier run's tracks.csv behind.
source "$(dirname "$0")/lib.sh"
RUN=$1
"$RUN" --case B --policy random --sims 6 --seed 3 --jobs 2 --quiet --out "$TMP/a" >/dev/null || exit 1
"$RUN" --case B --policy random --sims 6 --seed 3 --jobs 1 --quiet --out "$TMP/b" >/dev/null || exit 1
"$RUN" --case B --policy random --sims 6 --seed 4 --quiet --out "$TMP/c" >/dev/null || exit 1
if ! diff -r "$TMP/a" "$TMP/b"; then echo "FAIL: same seed, different files"; FAILURES=$((FAILURES + 1)); fi
if cmp -s "$TMP/a/simulations.csv" "$TMP/c/simulations.csv"; then echo "FAIL: other seed, same results"; FAILURES=$((FAILURES + 1)); fi
for f in simulations.csv aircraft.csv separation_violations.log summary.json summary.txt; do
  [ -s "$TMP/a/$f" ] || { echo "FAIL: $f missing"; FAILURES=$((FAILURES + 1)); }
done
if ls -A "$TMP/a" | grep -q '\.tmp\.'; then echo "FAIL: temporary file left"; FAILURES=$((FAILURES + 1)); fi
"$RUN" --case B --policy random --sims 1 --seed 3 --record-tracks --quiet --out "$TMP/d" >/dev/null || exit 1
[ -s "$TMP/d/tracks.csv" ] || { echo "FAIL: --record-tracks wrote no tracks.csv"; FAILURES=$((FAILURES + 1)); }
"$RUN" --case B --policy random --sims 1 --seed 3 --quiet --out "$TMP/d" >/dev/null || exit 1
[ ! -e "$TMP/d/tracks.csv" ] || { echo "FAIL: an earlier run's tracks.csv was left beside new results"; FAILURES=$((FAILURES + 1)); }
finish
