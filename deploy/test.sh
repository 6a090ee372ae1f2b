#!/usr/bin/env bash
# Sets up (packages, configure, build) and runs the whole test suite.
set -euo pipefail
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
BUILD_DIR=${BUILD_DIR:-$ROOT/build}
ATC_SETUP_TESTS=1 "$ROOT/deploy/setup.sh"  # with the test-only packages (chromium)
cd "$BUILD_DIR"
ctest --output-on-failure -j "${JOBS:-2}" "$@"
