#!/usr/bin/env bash
# Installs the Debian 12 packages the project needs, configures and builds it.
# Idempotent: when everything is in place it only runs an incremental build.
#   deploy/setup.sh            # build into ./build
#   BUILD_DIR=/tmp/b deploy/setup.sh
set -euo pipefail
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
BUILD_DIR=${BUILD_DIR:-$ROOT/build}
JOBS=${JOBS:-2}

# Build: compiler, CMake, DDS (Fast DDS 2.9, Fast-CDR, fastddsgen), Eigen,
# Boost, yaml-cpp (scenario files), CLI11 (options), nlohmann-json (results),
# tinyxml2 (surveillance properties of a QoS file without Fast DDS's global
# profile registry), zlib (the model file checksum), GoogleTest. Run time: fastdds-tools (shm clean, discovery server), iproute2
# and nftables (LAN tests: namespaces, loss), gnuplot (plots), procps (soak: ps,
# pgrep), python3 (QoS profile generator deploy/qos/make_profile.py, LAN tests).
# Packaging: dpkg-dev and file (CPack's dpkg-shlibdeps, deploy/package.sh),
# systemd (systemd-analyze verify of the launcher unit). Interop test: Cyclone
# DDS (cyclonedds-dev: library and headers; cyclonedds-tools: idlc, only
# recommended by -dev, so --no-install-recommends leaves it out) as a
# non-Fast-DDS subscriber.
# DDS-Security: libssl-dev (keystore checks, agent identities minted at start)
# and openssl (deploy/security/make_keystore.sh).
PACKAGES=(
  g++ cmake make cpp
  libfastrtps-dev libfastcdr-dev fastddsgen fastdds-tools
  libeigen3-dev libboost-dev libyaml-cpp-dev libcli11-dev nlohmann-json3-dev libtinyxml2-dev libgtest-dev zlib1g-dev
  libssl-dev openssl
  iproute2 nftables procps gnuplot-nox python3
  dpkg-dev file systemd gcc cyclonedds-dev cyclonedds-tools
)
# Tests only (deploy/test.sh sets ATC_SETUP_TESTS=1, so the main job's set-up
# stays lean): chromium, the headless browser of the viewer's tests (tests/view).
[ "${ATC_SETUP_TESTS:-0}" != 1 ] || PACKAGES+=(chromium)

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO=sudo
  export DEBIAN_FRONTEND=noninteractive
  # Refresh the package lists only when an install from the cached ones fails.
  $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}" >/dev/null 2>&1 ||
    { $SUDO apt-get update -q >/dev/null && $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}" >/dev/null; }
fi

if [ ! -f "$BUILD_DIR/CMakeCache.txt" ]; then
  cmake -S "$ROOT" -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release -DATC_WERROR=ON >/dev/null
fi
log="$BUILD_DIR/build.log"
if ! cmake --build "$BUILD_DIR" -j "$JOBS" >"$log" 2>&1; then
  grep -E -B2 -A12 'error|Error' "$log" | head -80
  echo "setup: build failed; full log in $log" >&2
  exit 1
fi
echo "setup: built in $BUILD_DIR"
