#!/usr/bin/env bash
# Builds the Debian package of the project: set-up and build as
# deploy/setup.sh (packages, configure, build), then CPack's DEB generator
# (deploy/install.cmake). Its Depends: come from dpkg-shlibdeps, so it
# installs with apt on any Debian 12 host whose CPU has the build's ISA
# level (x86-64-v4 or v3, named in the package description).
#   deploy/package.sh                                   # -> build/package/atc-doda_<version>_amd64.deb
#   ATC_ISA=x86-64-v3 BUILD_DIR=build-v3 deploy/package.sh   # for AVX2-only hosts
# Then, on the host: apt install ./atc-doda_<version>_amd64.deb (README "Install on a host").
set -euo pipefail
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
BUILD_DIR=${BUILD_DIR:-$ROOT/build}
BUILD_DIR=$(mkdir -p "$BUILD_DIR" && cd "$BUILD_DIR" && pwd)
if [ -n "${ATC_ISA:-}" ]; then
  # An ISA level other than the build machine's: configure before setup.sh builds.
  cmake -S "$ROOT" -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release -DATC_WERROR=ON -DATC_ISA="$ATC_ISA" >/dev/null
fi
BUILD_DIR=$BUILD_DIR "$ROOT/deploy/setup.sh"
out=$BUILD_DIR/package
mkdir -p "$out"
log=$out/cpack.log
if ! (cd "$BUILD_DIR" && cpack -G DEB -B "$out") >"$log" 2>&1; then
  tail -20 "$log"
  echo "package: cpack failed; full log in $log" >&2
  exit 1
fi
deb=$(ls -t "$out"/atc-doda_*.deb | head -1)
echo "package: $deb"
dpkg-deb -f "$deb" Package Version Architecture Depends | sed 's/^/  /'
