#!/usr/bin/env bash
# Sets up, then runs the benchmarks, each printing its table:
#   core     aircraft-steps per second of the simulation core (30, 300 aircraft)
#   decision one decision's latency, plain and DA+DO, vs the arithmetic limit
#            and PyTorch (installs Debian's python3-torch and OpenBLAS)
#   runtime  in-process vs distributed wall time, round trips, agent RSS,
#            step time with 10-200 agent processes (several minutes)
#   deploy/bench.sh [core|decision|runtime ...]   (default: all three)
set -euo pipefail
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
BUILD_DIR=${BUILD_DIR:-$ROOT/build}
"$ROOT/deploy/setup.sh"
which=("$@")
[ ${#which[@]} -gt 0 ] || which=(core decision runtime)
for b in "${which[@]}"; do
  case "$b" in
    core) "$BUILD_DIR/airspace_sim/atc_core_bench" ;;
    decision)
      missing=()
      for p in python3-torch python3-numpy libopenblas0; do
        dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
      done
      if [ ${#missing[@]} -gt 0 ]; then
        SUDO=""; [ "$(id -u)" -eq 0 ] || SUDO=sudo
        DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}" >/dev/null
      fi
      "$BUILD_DIR/doda/atc_decision_bench" --rounds 3 ;;
    runtime) "$BUILD_DIR/supervisor/atc_runtime_bench" --rounds 3 ;;
    *) echo "unknown benchmark '$b' (core, decision, runtime)" >&2; exit 2 ;;
  esac
  echo
done
