#!/usr/bin/env bash
# The DODA study of issue 20, one command: every agent x DODA mode x case x
# density for both action readings (verdict/), the sensitivity sweeps of the
# shipped agent (sensitivity/), then the pooled and sweep tables and plots.
# Finished cells are kept, so an interrupted run resumes where it stopped.
#   results/doda_agents/run.sh            # everything
#   results/doda_agents/run.sh verdict    # or: sensitivity, tables (no simulation)
#   results/doda_agents/run.sh all --update
# Cells made elsewhere (another ISA level, model or numerics revision) are
# never overwritten unless --update is given: atc_experiment then writes
# them to runs/NAME instead, and the tables here keep the committed cells.
set -euo pipefail
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
BUILD_DIR=${BUILD_DIR:-$ROOT/build}
HERE=results/doda_agents  # relative: the tables and plot scripts name no machine path
WHAT=${1:-all}
UPDATE=()
case "${2:-}" in "") ;; --update) UPDATE=(--update) ;; *) echo "run.sh: the second argument may only be --update, got '$2'" >&2; exit 2 ;; esac
case "$WHAT" in all|verdict|sensitivity|tables) ;; *) echo "run.sh: expected all, verdict, sensitivity or tables, got '$WHAT'" >&2; exit 2 ;; esac
cd "$ROOT"
run() { "$BUILD_DIR/tools/atc_experiment" --quiet "$@"; }
if [ "$WHAT" = all ] || [ "$WHAT" = verdict ]; then
  for f in "$HERE"/verdict/*/seed*/experiment.yaml; do run "$f" "${UPDATE[@]}" >/dev/null; done
fi
if [ "$WHAT" = all ] || [ "$WHAT" = sensitivity ]; then
  for f in "$HERE"/sensitivity/*/experiment.yaml; do run "$f" "${UPDATE[@]}" >/dev/null; done
fi
for reading in sample argmax; do
  args=()
  for d in "$HERE"/verdict/$reading/seed*/; do args+=("$(basename "$d")=$d"); done
  "$BUILD_DIR/tools/atc_study" pool --out "$HERE/verdict/$reading" "${args[@]}" >/dev/null
done
for p in a p n; do
  args=()
  for d in $(ls -d "$HERE"/sensitivity/${p}_*/ | sort -t_ -k2 -g); do v=$(basename "$d"); args+=("${v#${p}_}=$d"); done
  "$BUILD_DIR/tools/atc_study" sweep --param "$p" --out "$HERE/sensitivity" "${args[@]}" >/dev/null
done
echo "results: $HERE/verdict/{sample,argmax}/pooled.md, $HERE/sensitivity/sweep_{a,p,n}.{md,png}"
