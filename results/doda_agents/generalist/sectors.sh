#!/usr/bin/env bash
# Issue 20, item 5: how well does the generalist fly procedural sectors, the
# kind it was trained on? Sectors 0..K-1 of generator seed 1 (trained on:
# episode e flew sector e) and of seed 77 (never trained on), 5 simulations
# each, plain generalist against hold, the MVP-style resolver and a case-A
# agent. Separates "cannot learn the task" (low on trained sectors too) from
# "does not transfer" (high on trained, low on new ones).
#   results/doda_agents/generalist/sectors.sh [K]      # default K = 40
# Writes sectors.csv (one row per sector and policy) and sectors.md, here or
# in $SECTORS_OUT (the CI test's scratch directory).
set -euo pipefail
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/../../.." && pwd)
BUILD_DIR=${BUILD_DIR:-$ROOT/build}
K=${1:-40}
[[ "$K" =~ ^[1-9][0-9]*$ ]] || { echo "sectors.sh: K must be a positive integer, got '$K'" >&2; exit 2; }
HERE=results/doda_agents/generalist
cd "$ROOT"
OUT=${SECTORS_OUT:-$HERE}
mkdir -p "$OUT"
SIMS=5
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
policies=("hold:hold:" "mvp:mvp:" "generalist:baseline:doda/models/procedural_seed1.model"
          "case_a_seed2:baseline:doda/models/case_a_seed2.model")
out=$OUT/sectors.csv
echo "generator_seed,sector,policy,mean_score" >"$TMP/rows.csv"
for gseed in 1 77; do
  for ((i = 0; i < K; ++i)); do
    for p in "${policies[@]}"; do
      IFS=: read -r label policy model <<<"$p"
      args=(--case "procedural:$gseed:$i" --policy "$policy" --sims "$SIMS" --seed 1 --jobs 1 --quiet --out "$TMP/run")
      [ -n "$model" ] && args+=(--model "$model")
      "$BUILD_DIR/tools/atc_run" "${args[@]}" >/dev/null
      mean=$(grep -v '^#' "$TMP/run/simulations.csv" | awk -F, 'NR > 1 { s += $4; n++ } END { printf "%.2f", s / n }')
      echo "$gseed,$i,$label,$mean" >>"$TMP/rows.csv"
    done
  done
done
mv "$TMP/rows.csv" "$out"
# Mean over sectors with a 95% CI (normal, sectors independent), and the
# paired difference to hold per sector (same sector, same seeds).
{
  echo "# The generalist on procedural sectors ($K sectors x $SIMS simulations, seeds 1-$SIMS)"
  echo
  echo "Made by \`$HERE/sectors.sh $K\`. Score of 30; 95% CI over sectors."
  echo
  echo "| sectors | policy | mean score | vs hold (paired) |"
  echo "|---|---|---:|---:|"
  for gseed in 1 77; do
    name=$([ "$gseed" = 1 ] && echo "seed 1 (trained on)" || echo "seed 77 (new)")
    for p in "${policies[@]}"; do
      label=${p%%:*}
      awk -F, -v g="$gseed" -v l="$label" -v name="$name" '
        NR > 1 && $1 == g && $3 == "hold" { hold[$2] = $4 }
        NR > 1 && $1 == g && $3 == l { v[$2] = $4 }
        END {
          n = 0; s = 0; ss = 0; ds = 0; dss = 0
          for (k in v) { n++; s += v[k]; ss += v[k] * v[k]; d = v[k] - hold[k]; ds += d; dss += d * d }
          m = s / n; sd = sqrt((ss - n * m * m) / (n - 1)); dm = ds / n; dsd = sqrt((dss - n * dm * dm) / (n - 1))
          if (l == "hold") diff = "" ; else diff = sprintf("%+.2f +- %.2f", dm, 1.96 * dsd / sqrt(n))
          printf "| %s | %s | %.2f +- %.2f | %s |\n", name, l, m, 1.96 * sd / sqrt(n), diff
        }' "$out"
    done
  done
} >"$OUT/sectors.md"
cat "$OUT/sectors.md"
