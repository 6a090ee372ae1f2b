#!/usr/bin/env bash
# The DODA study pipeline (issue 20) on a reduced grid: the committed verdict
# and sensitivity experiment files, cut down to case B and 3 simulations, for
# two agents; then atc_study's pooled and sweep tables, checked against the
# per-simulation scores they come from, and its errors on bad input.
set -u
BUILD=$1
SRC=$(cd "$(dirname "$0")/../.." && pwd)
EXP=$BUILD/tools/atc_experiment
STUDY=$BUILD/tools/atc_study
TMP=$(mktemp -d "${TMPDIR:-/tmp}/atc-study-test.XXXXXX")
trap 'rm -rf "$TMP"' EXIT
FAILURES=0
fail() { echo "FAIL: $*"; FAILURES=$((FAILURES + 1)); }
ok() { echo "ok   $*"; }
cd "$SRC"
reduce() {  # committed experiment file -> reduced copy in dir $2
  mkdir -p "$2"
  sed -e 's/^cases: .*/cases: [B]/' -e 's/^densities: .*/densities: [default]/' \
      -e 's/^simulations: .*/simulations: 3/' -e 's/^policies: .*/policies: [baseline, da+do]/' "$1" >"$2/experiment.yaml"
}
for s in 1 2; do
  reduce results/doda_agents/verdict/sample/seed$s/experiment.yaml "$TMP/seed$s"
  "$EXP" "$TMP/seed$s/experiment.yaml" --out "$TMP/seed$s" --quiet --no-plots >"$TMP/seed$s.out" 2>&1 \
    || fail "verdict seed $s: exit $? $(tail -3 "$TMP/seed$s.out")"
done
"$STUDY" pool --out "$TMP/pool" s1="$TMP/seed1" s2="$TMP/seed2" >"$TMP/pool.out" 2>&1 || fail "pool: exit $? $(cat "$TMP/pool.out")"
rows=$(grep -c '^B,default,' "$TMP/pool/pooled.csv" 2>/dev/null)
[ "$rows" = 4 ] && ok "pooled.csv: 2 agents + 2 pooled rows for B/da+do" || fail "pooled.csv has $rows rows for B: $(cat "$TMP/pool/pooled.csv")"

# The pooled-over-seeds mean is the mean over seeds and agents of (da+do - baseline).
scores() { awk -F, '/^#/ || /^sim,/ { next } { print $4 }' "$1/simulations.csv"; }
expected=$(paste <(scores "$TMP/seed1/cells/B_default_clean_da+do") <(scores "$TMP/seed1/cells/B_default_clean_baseline") \
                 <(scores "$TMP/seed2/cells/B_default_clean_da+do") <(scores "$TMP/seed2/cells/B_default_clean_baseline") |
           awk '{ s += ($1 - $2 + $3 - $4) / 2; n++ } END { printf "%.4f", s / n }')
got=$(awk -F, '$6 == "pooled_over_seeds" { print $8 }' "$TMP/pool/pooled.csv")
[ -n "$expected" ] && [ "$expected" = "$got" ] && ok "pooled over seeds = $got, as computed from simulations.csv" \
  || fail "pooled over seeds $got, expected $expected"
per_agent=$(awk -F, '$6 == "s1" || $6 == "s2" { s += $8; n++ } END { printf "%.4f", s / n }' "$TMP/pool/pooled.csv")
got_agents=$(awk -F, '$6 == "pooled_over_agents" { print $8 }' "$TMP/pool/pooled.csv")
[ "$per_agent" = "$got_agents" ] && ok "pooled over agents = mean of the agents' gains ($got_agents)" \
  || fail "pooled over agents $got_agents, mean of agents $per_agent"
grep -q "| B | da+do |" "$TMP/pool/pooled.md" && ok "pooled.md has the B row" || fail "pooled.md: $(cat "$TMP/pool/pooled.md")"

# A sweep over two values of a, from the committed sensitivity files.
for a in 0.05 0.2; do
  reduce results/doda_agents/sensitivity/a_$a/experiment.yaml "$TMP/a_$a"
  "$EXP" "$TMP/a_$a/experiment.yaml" --out "$TMP/a_$a" --quiet --no-plots >"$TMP/a_$a.out" 2>&1 || fail "sweep a=$a: exit $?"
done
"$STUDY" sweep --param a --out "$TMP/sweep" 0.05="$TMP/a_0.05" 0.2="$TMP/a_0.2" >"$TMP/sweep.out" 2>&1 \
  || fail "sweep: exit $? $(cat "$TMP/sweep.out")"
[ "$(grep -c '^a,' "$TMP/sweep/sweep_a.csv" 2>/dev/null)" = 2 ] && ok "sweep_a.csv: one row per value" \
  || fail "sweep_a.csv: $(cat "$TMP/sweep/sweep_a.csv" 2>/dev/null)"
if command -v gnuplot >/dev/null; then
  [ -s "$TMP/sweep/sweep_a.png" ] && ok "sweep plot drawn" || fail "no sweep_a.png"
fi

# Bad input: each refused with a message naming what is wrong.
"$STUDY" pool --out "$TMP/bad" s1="$TMP/nowhere" >"$TMP/bad1.out" 2>&1; code=$?
[ "$code" = 2 ] && grep -q "nowhere/cells: no such directory" "$TMP/bad1.out" && ok "missing experiment dir named" \
  || fail "missing dir: exit $code $(cat "$TMP/bad1.out")"
"$STUDY" pool --out "$TMP/bad" "$TMP/seed1" >"$TMP/bad2.out" 2>&1; code=$?
[ "$code" = 2 ] && grep -q "expected LABEL=EXPERIMENT_DIR" "$TMP/bad2.out" && ok "unlabelled dir refused" \
  || fail "unlabelled: exit $code $(cat "$TMP/bad2.out")"
sed -i 's/^seed: .*/seed: 50/' "$TMP/seed2/experiment.yaml"
"$EXP" "$TMP/seed2/experiment.yaml" --out "$TMP/other_seeds" --quiet --no-plots >/dev/null 2>&1
"$STUDY" pool --out "$TMP/bad" s1="$TMP/seed1" s2="$TMP/other_seeds" >"$TMP/bad3.out" 2>&1; code=$?
[ "$code" = 2 ] && grep -q "s2: cell B/default/da+do flew other seeds than s1's" "$TMP/bad3.out" \
  && ok "agents on other seeds refused" || fail "other seeds: exit $code $(cat "$TMP/bad3.out")"
"$STUDY" sweep --param a --out "$TMP/bad" x="$TMP/a_0.05" >"$TMP/bad4.out" 2>&1; code=$?
[ "$code" = 2 ] && grep -q "sweep value 'x' is not a number" "$TMP/bad4.out" && ok "non-numeric sweep value refused" \
  || fail "sweep value: exit $code $(cat "$TMP/bad4.out")"
[ "$FAILURES" -eq 0 ] && echo "doda study: all checks passed" || echo "doda study: $FAILURES failures"
# The generalist (item 5): its committed evaluation file, reduced, flies the
# shipped procedural model; sectors.sh on one sector of each generator seed.
reduce results/doda_agents/generalist/experiment.yaml "$TMP/generalist"
"$EXP" "$TMP/generalist/experiment.yaml" --out "$TMP/generalist" --quiet --no-plots >"$TMP/generalist.out" 2>&1 \
  || fail "generalist: exit $? $(tail -3 "$TMP/generalist.out")"
grep -q procedural "$TMP/generalist/cells/B_default_clean_baseline/cell.json" 2>/dev/null \
  && ok "generalist cell flew the procedural model" || fail "generalist cell: $(head -c 400 "$TMP/generalist/cells/B_default_clean_baseline/cell.json" 2>&1)"
SECTORS_OUT="$TMP/sectors" BUILD_DIR="$BUILD" bash results/doda_agents/generalist/sectors.sh 1 >"$TMP/sectors.out" 2>&1 \
  || fail "sectors.sh: exit $? $(tail -3 "$TMP/sectors.out")"
rows=$(awk -F, 'NR > 1' "$TMP/sectors/sectors.csv" 2>/dev/null | wc -l)
[ "$rows" = 8 ] && ok "sectors.csv: 2 sectors x 4 policies" || fail "sectors.csv has $rows rows"
grep -q '| seed 77 (new) | generalist |' "$TMP/sectors/sectors.md" && ok "sectors.md has the new-sector rows" || fail "sectors.md: $(cat "$TMP/sectors/sectors.md")"
SECTORS_OUT="$TMP/sectors" bash results/doda_agents/generalist/sectors.sh 0 >"$TMP/bad5.out" 2>&1; code=$?
[ "$code" = 2 ] && grep -q "K must be a positive integer" "$TMP/bad5.out" && ok "sectors.sh refuses K = 0" || fail "K = 0: exit $code"

exit $((FAILURES > 0))
