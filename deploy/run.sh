#!/usr/bin/env bash
# Sets up (packages, configure, build) and runs the main job: 50 simulations
# of case B, in process, with the MVP-style resolver; results in runs/main.
set -euo pipefail
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
BUILD_DIR=${BUILD_DIR:-$ROOT/build}
"$ROOT/deploy/setup.sh"
exec "$BUILD_DIR/airspace_sim/atc_run" --case B --policy mvp --sims 50 --seed 1 --out "$ROOT/runs/main" "$@"
