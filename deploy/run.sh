#!/usr/bin/env bash
# Sets up (packages, configure, build) and runs the main job: a distributed
# simulation on this host (deploy/runs/main.toml: case B, DA+DO, the best
# shipped agent (case-A agent of seed 2), 5 simulations, one aircraft_agent process per aircraft). Prints
# progress, the score table and where the results and logs are. Extra
# arguments go to the supervisor (e.g. --sims 20, --qos deploy/qos/noisy.xml).
# --view [ADDR:]PORT: watch it in a browser, then replay it (below).
# --secure (first): every process with DDS-Security, from the keystore
# runs/keystore, made once by deploy/security/make_keystore.sh.
set -euo pipefail
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
BUILD_DIR=${BUILD_DIR:-$ROOT/build}
"$ROOT/deploy/setup.sh"
cd "$ROOT"
if [ "${1:-}" = "--secure" ] && { [ $# -eq 1 ] || [[ "${2}" == --* ]]; }; then
  shift
  KEYSTORE=runs/keystore
  [ -d "$KEYSTORE/enclaves" ] || bash deploy/security/make_keystore.sh --out "$KEYSTORE" --aircraft 100
  set -- --secure "$KEYSTORE" "$@"
fi
# --view [ADDR:]PORT: the run live in a browser (supervisor --view, tracks
# recorded), then the finished run served as a replay until Ctrl-C.
VIEW="" OUT=runs/main args=()
while [ $# -gt 0 ]; do
  case "$1" in
    --view) [ $# -ge 2 ] || { echo "run.sh: --view needs [ADDR:]PORT" >&2; exit 2; }; VIEW=$2; shift 2 ;;
    --view=*) VIEW=${1#--view=}; shift ;;
    --out) args+=("$1" "${2:-}"); OUT=${2:-}; shift $(($# >= 2 ? 2 : 1)) ;;
    --out=*) args+=("$1"); OUT=${1#--out=}; shift ;;
    *) args+=("$1"); shift ;;
  esac
done
model=$(sed -n 's/^model = "\(.*\)"/\1/p' deploy/runs/main.toml)
echo "run.sh: flying ${model:-the default model} (the best learned agent shipped, see deploy/runs/main.toml)"
[ -n "$VIEW" ] || exec "$BUILD_DIR/supervisor/supervisor" --config deploy/runs/main.toml "${args[@]}"
code=0
"$BUILD_DIR/supervisor/supervisor" --config deploy/runs/main.toml --view "$VIEW" --record-tracks "${args[@]}" || code=$?
# 0 and 3 wrote results; anything else (interrupted, failed, bad options) did not.
[ "$code" -eq 0 ] || [ "$code" -eq 3 ] || exit "$code"
echo "run.sh: the run is over; serving it as a replay until Ctrl-C"
"$BUILD_DIR/tools/view/atc_view" --replay "$OUT" --listen "$VIEW" || { c=$?; [ "$c" -eq 130 ] || [ "$c" -eq 0 ] || exit "$c"; }
exit "$code"
