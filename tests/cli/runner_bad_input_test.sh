#!/usr/bin/env bash
# Bad input to atc_run stops before anything runs, with a message naming
# what was wrong, a non-zero exit code, and nothing written.
source "$(dirname "$0")/lib.sh"
RUN=$1
OUT="$TMP/out_dir"

cat >"$TMP/broken.yaml" <<'YAML'
name: broken
routes:
  - name: r0
    start: {lat_deg: 41.0, lon_deg: -95.0}
    exit:  {lat_deg: 41.0, lon_deg: -95.0}
  - name: r1
    start: {lat_deg: 40.0, lon_deg: west}
    exit:  {lat_deg: 42.0, lon_deg: -94.0}
YAML
cat >"$TMP/missing.yaml" <<'YAML'
name: missing
routes:
  - name: r0
    start: {lat_deg: 41.0, lon_deg: -95.0}
YAML
cat >"$TMP/interval.yaml" <<'YAML'
name: interval
routes:
  - {name: r0, start: {lat_deg: 41.0, lon_deg: -95.0}, exit: {lat_deg: 41.0, lon_deg: -93.0}}
traffic:
  density: custom
  interarrival: {min_s: 400, max_s: 300}
YAML

expect_failure "unknown case" "'Q' is neither a shipped case \(case_a, case_b, case_c, case_d\)" \
  "$RUN" --case Q --policy hold --out "$OUT"
expect_failure "unknown policy" "unknown policy 'greedy' \(known: hold" \
  "$RUN" --case B --policy greedy --out "$OUT"
expect_failure "bad number" "broken.yaml:7:[0-9]+: routes\[1\]\.start\.lon_deg: expected a finite number, got 'west'" \
  "$RUN" --case "$TMP/broken.yaml" --policy hold --out "$OUT"
expect_failure "missing field" "missing.yaml:3:[0-9]+: routes\[0\]\.exit: missing" \
  "$RUN" --case "$TMP/missing.yaml" --policy hold --out "$OUT"
expect_failure "min > max interval in file" "interval.yaml:6:[0-9]+: traffic.interarrival: min_s \(400\) is greater than max_s \(300\)" \
  "$RUN" --case "$TMP/interval.yaml" --policy hold --out "$OUT"
expect_failure "min > max interval option" "--interarrival: min_s \(400\) is greater than max_s \(300\)" \
  "$RUN" --case B --interarrival 400:300 --policy hold --out "$OUT"
expect_failure "unknown density" "--density: unknown density 'extreme'" \
  "$RUN" --case B --density extreme --policy hold --out "$OUT"
expect_failure "zero simulations" "--sims" "$RUN" --case B --policy hold --sims 0 --out "$OUT"
expect_failure "not a number" "--sims" "$RUN" --case B --policy hold --sims many --out "$OUT"
expect_failure "negative seed" "--seed: a seed is a whole number .*got '-1'" "$RUN" --case B --policy hold --seed -1 --out "$OUT"
expect_failure "seeds past 2^64" "with --sims 3: seeds --seed \+ i for i < 3 would pass 2\^64 - 1" \
  "$RUN" --case B --policy hold --sims 3 --seed 18446744073709551614 --out "$OUT"
expect_failure "missing file" "nope.yaml" "$RUN" --case "$TMP/nope.yaml" --policy hold --out "$OUT"
expect_failure "zero interval" "--interarrival MIN: must be between 1 and 86400 s, got 0" \
  "$RUN" --case B --interarrival 0:0 --policy hold --out "$OUT"
grep -q -- "--interarrival MAX: must be between 1 and 86400 s, got 0" "$TMP/err" ||
  { echo "FAIL zero interval: MAX not named"; FAILURES=$((FAILURES + 1)); }

# An unusable --out fails before the simulations (a million of them would
# take minutes), and names the option and the path.
touch "$TMP/a_file"
expect_failure "--out is a file" "--out $TMP/a_file: exists and is not a directory" \
  timeout 30 "$RUN" --case B --policy hold --sims 1000000 --out "$TMP/a_file"
expect_failure "--out under a file" "--out $TMP/a_file/sub: cannot create the directory \(Not a directory\)" \
  timeout 30 "$RUN" --case B --policy hold --sims 1000000 --out "$TMP/a_file/sub"

if [ -e "$OUT" ]; then echo "FAIL: $OUT was created by a failing run"; FAILURES=$((FAILURES + 1)); fi
"$RUN" --help | grep -q -- "--policy" || { echo "FAIL: --help does not list --policy"; FAILURES=$((FAILURES + 1)); }
finish
