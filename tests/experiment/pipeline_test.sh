#!/usr/bin/env bash
# The experiment pipeline end to end on a reduced grid (not the values):
# every cell present, numbers in range, a kill during the run and a restart
# finish with numbers identical to an uninterrupted run, and a distributed
# cell equals the in-process cell of the same seeds.
set -u
source "$(dirname "$0")/../isolate_net.sh"  # its distributed cell: a loopback of its own
BUILD=$1
EXP=$BUILD/tools/atc_experiment
TMP=$(mktemp -d "${TMPDIR:-/tmp}/atc-exp-test.XXXXXX")
PIDS=()
trap 'for p in "${PIDS[@]}"; do kill -TERM "$p" 2>/dev/null; done; sleep 0.3; rm -rf "$TMP"' EXIT
trap "exit 143" TERM
trap "exit 130" INT
FAILURES=0
fail() { echo "FAIL: $*"; FAILURES=$((FAILURES + 1)); }
ok() { echo "ok   $*"; }
grid() {  # dir runtime policies sims
  mkdir -p "$1"
  cat >"$1/experiment.yaml" <<YAML
name: reduced
description: CI pipeline check.
runtime: $2
cases: [B, C]
densities: [default]
profiles: [clean, noisy]
policies: [$3]
simulations: $4
seed: 7
reference: baseline
domain: 112
YAML
}
grid "$TMP/full" in-process "baseline, da+do, hold" 3
"$EXP" "$TMP/full/experiment.yaml" --quiet --no-plots >"$TMP/full.out" 2>&1 || fail "uninterrupted run: exit $?"
cells=$(ls "$TMP"/full/cells/*/cell.json 2>/dev/null | wc -l)
[ "$cells" -eq 12 ] && ok "12 cells finished" || fail "$cells cells finished, expected 12"
awk -F, 'NR > 1 && ($6 < 0 || $6 > 30 || $9 < 0 || $5 != 3) { bad = 1 } END { exit bad }' "$TMP/full/table.csv" \
  && ok "every score in [0, 30], 3 simulations a cell" || fail "numbers out of range: $(cat "$TMP/full/table.csv")"
grep -q "da+do" "$TMP/full/comparisons.csv" && ok "paired comparisons written" || fail "no comparisons"

# A bad seed is named with its line before anything runs.
grid "$TMP/bad_seed" in-process "baseline, hold" 1
sed -i 's/^seed: 7$/seed: -1/' "$TMP/bad_seed/experiment.yaml"
"$EXP" "$TMP/bad_seed/experiment.yaml" --quiet --no-plots >"$TMP/bad_seed.out" 2>&1; code=$?
[ "$code" -eq 2 ] && grep -q "experiment.yaml:[0-9]*:[0-9]*: seed: must be a whole number" "$TMP/bad_seed.out" \
  && [ ! -e "$TMP/bad_seed/cells" ] && ok "seed -1 refused: $(grep -o 'seed: must.*' "$TMP/bad_seed.out")" \
  || fail "seed -1: exit $code, $(cat "$TMP/bad_seed.out")"
echo "trajectories: yes" >>"$TMP/bad_seed/experiment.yaml"
sed -i 's/^seed: -1$/seed: 7/' "$TMP/bad_seed/experiment.yaml"
"$EXP" "$TMP/bad_seed/experiment.yaml" --quiet --no-plots >"$TMP/bad_traj.out" 2>&1; code=$?
[ "$code" -eq 2 ] && grep -q "trajectories: expected true or false, got 'yes'" "$TMP/bad_traj.out" \
  && ok "trajectories: yes refused" || fail "trajectories: yes: exit $code, $(cat "$TMP/bad_traj.out")"

# Interrupt after a couple of cells, then resume.
grid "$TMP/resumed" in-process "baseline, da+do, hold" 3
"$EXP" "$TMP/resumed/experiment.yaml" --quiet --no-plots --jobs 1 >"$TMP/kill.out" 2>&1 &
PID=$!
PIDS+=("$PID")
# Stopped on an event (the second cell written), however busy the machine;
# 120 s without it is a failure of its own.
for _ in $(seq 1 2400); do [ "$(ls "$TMP"/resumed/cells/*/cell.json 2>/dev/null | wc -l)" -ge 2 ] && break; sleep 0.05; done
[ "$(ls "$TMP"/resumed/cells/*/cell.json 2>/dev/null | wc -l)" -ge 2 ] || fail "the second cell was not written within 120 s"
kill -TERM "$PID"; wait "$PID"; code=$?
before=$(ls "$TMP"/resumed/cells/*/cell.json 2>/dev/null | wc -l)
[ "$code" -eq 130 ] && [ "$before" -ge 2 ] && [ "$before" -lt 12 ] && ok "killed with $before of 12 cells done (exit 130)" \
  || fail "kill: exit $code with $before cells"
ls -A "$TMP"/resumed/cells/*/ | grep -q '\.tmp\.' && fail "temporary file left after the kill" || ok "no half-written file"
"$EXP" "$TMP/resumed/experiment.yaml" --quiet --no-plots >"$TMP/resume.out" 2>&1 || fail "resume: exit $?"
grep -q "$before finished before" "$TMP/resume.out" && ok "resume kept the $before finished cells" || fail "resume: $(head -1 "$TMP/resume.out")"
for f in table.csv comparisons.csv; do
  cmp -s "$TMP/full/$f" "$TMP/resumed/$f" && ok "$f identical to the uninterrupted run" || { fail "$f differs after resume"; diff "$TMP/full/$f" "$TMP/resumed/$f"; }
done
"$EXP" "$TMP/resumed/experiment.yaml" --quiet --no-plots >"$TMP/again.out" 2>&1
grep -q "12 finished before" "$TMP/again.out" && ok "a finished experiment reruns nothing" || fail "rerun: $(head -1 "$TMP/again.out")"

# The distributed runtime gives the same cell as in process.
grid "$TMP/dist" distributed "baseline, da+do" 2
sed -i 's/profiles: \[clean, noisy\]/profiles: [noisy]/; s/cases: \[B, C\]/cases: [B]/' "$TMP/dist/experiment.yaml"
grid "$TMP/inproc" in-process "baseline, da+do" 2
sed -i 's/profiles: \[clean, noisy\]/profiles: [noisy]/; s/cases: \[B, C\]/cases: [B]/' "$TMP/inproc/experiment.yaml"
"$EXP" "$TMP/dist/experiment.yaml" --quiet --no-plots >"$TMP/dist.out" 2>&1 || { fail "distributed run: exit $?"; tail "$TMP/dist.out"; }
"$EXP" "$TMP/inproc/experiment.yaml" --quiet --no-plots >/dev/null 2>&1
cmp -s "$TMP/dist/table.csv" "$TMP/inproc/table.csv" && ok "distributed cells equal the in-process cells" \
  || { fail "distributed table differs"; diff "$TMP/dist/table.csv" "$TMP/inproc/table.csv"; }
# A cell made otherwise (its cell.json names another ISA level) is never
# overwritten unasked: the run goes to a fresh runs/reduced instead; an
# explicit --out there is refused; --update recomputes it in place.
cp -r "$TMP/full" "$TMP/elsewhere"
made=$TMP/elsewhere/cells/B_default_clean_baseline/cell.json
sed -i 's/x86-64-v[0-9]/x86-64-v9/' "$made"
sum=$(md5sum <"$made")
(cd "$TMP" && "$EXP" "$TMP/elsewhere/experiment.yaml" --quiet --no-plots >"$TMP/elsewhere.out" 2>&1) || fail "fresh run: exit $?"
grep -q "made otherwise (B_default_clean_baseline: isa: \"x86-64-v9\" there" "$TMP/elsewhere.out" && [ "$(md5sum <"$made")" = "$sum" ] \
  && cmp -s "$TMP/runs/reduced/table.csv" "$TMP/full/table.csv" \
  && ok "cells made otherwise kept; the run went to runs/reduced: $(grep -o 'writing to [^ ]*' "$TMP/elsewhere.out")" \
  || fail "made otherwise: $(cat "$TMP/elsewhere.out")"
"$EXP" "$TMP/elsewhere/experiment.yaml" --out "$TMP/elsewhere" --quiet --no-plots >"$TMP/refused.out" 2>&1; code=$?
[ "$code" -eq 2 ] && grep -q -- "--update recomputes them there" "$TMP/refused.out" && ok "--out over them refused (exit 2)" \
  || fail "--out over cells made otherwise: exit $code, $(cat "$TMP/refused.out")"
"$EXP" "$TMP/elsewhere/experiment.yaml" --update --quiet --no-plots >"$TMP/update.out" 2>&1 || fail "--update: exit $?"
grep -q "11 finished before" "$TMP/update.out" && ! grep -q "x86-64-v9" "$made" && grep -q '"made_with"' "$made" \
  && ok "--update recomputed the one cell in place" || fail "--update: $(head -2 "$TMP/update.out")"

# --verify recomputes a sample into a scratch directory: identical; a
# changed number is found, with its file and line.
TMPDIR=$TMP "$EXP" --verify "$TMP/full/experiment.yaml" --sample 3 --quiet >"$TMP/verify.out" 2>&1; code=$?
[ "$code" -eq 0 ] && [ "$(grep -c ': identical (committed on' "$TMP/verify.out")" -eq 3 ] \
  && ok "--verify --sample 3: 3 cells identical" || fail "--verify: exit $code, $(cat "$TMP/verify.out")"
sed -i '$ s/,[0-9.]*$/,999/' "$TMP/full/cells/C_default_clean_hold/simulations.csv"
TMPDIR=$TMP "$EXP" --verify "$TMP/full/experiment.yaml" --sample 3 --quiet >"$TMP/verify2.out" 2>&1; code=$?
[ "$code" -eq 1 ] && grep -q "C_default_clean_hold: differs (committed on .*simulations.csv:[0-9]*: committed \".*,999\"" "$TMP/verify2.out" \
  && ok "--verify finds the changed number: $(grep -o 'simulations.csv:[0-9]*' "$TMP/verify2.out")" \
  || fail "--verify of a changed cell: exit $code, $(cat "$TMP/verify2.out")"
[ -z "$(ls -d "$TMP"/atc-verify.* 2>/dev/null)" ] && ok "scratch directories removed" || fail "left: $(ls -d "$TMP"/atc-verify.*)"
[ "$FAILURES" -eq 0 ] && echo "all passed" || { echo "$FAILURES failure(s)"; exit 1; }
