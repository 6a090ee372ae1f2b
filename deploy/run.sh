#!/usr/bin/env bash
# Sets up (packages, configure, build) and runs the main job: a distributed
# simulation on this host (deploy/runs/main.toml: case B, DA+DO, the shipped
# model, 5 simulations, one aircraft_agent process per aircraft). Prints
# progress, the score table and where the results and logs are. Extra
# arguments go to the supervisor (e.g. --sims 20, --qos deploy/qos/noisy.xml).
set -euo pipefail
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
BUILD_DIR=${BUILD_DIR:-$ROOT/build}
"$ROOT/deploy/setup.sh"
cd "$ROOT"
exec "$BUILD_DIR/supervisor/supervisor" --config deploy/runs/main.toml "$@"
