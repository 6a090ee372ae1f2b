#!/usr/bin/env bash
# Sets up, then runs the benchmarks, each printing its table:
#   core     aircraft-steps per second of the simulation core (30, 300 aircraft)
#   decision one decision's latency, plain and DA+DO, vs the arithmetic limit
#            and PyTorch (installs Debian's python3-torch and OpenBLAS)
#   runtime  in-process vs distributed wall time and ratio (plain, DA+DO),
#            round trips, agent RSS and PSS, the floors, step time with
#            10-500 agent processes under both discovery modes (~20 minutes)
#            (BENCH_SAVE=FILE keeps its rows, default $BUILD_DIR/runtime_bench.json;
#            BENCH_BASELINE=FILE prints each row beside that earlier file's)
#   view     the live viewer's RSS and CPU beside a 200-aircraft run, 10 clients
#   deploy/bench.sh [core|decision|runtime|view ...]   (default: the first three)
#   deploy/bench.sh decision --isa x86-64-v3
#            also the decision bench built for another ISA level (x86-64-v4,
#            x86-64-v3, x86-64-v2, baseline; --isa may repeat) in a build
#            directory of its own, $BUILD_DIR-<level> (the bench only), when
#            this CPU can execute that level: on an AVX-512 machine this
#            prints the v4 table (the default build) and the v3 table
set -euo pipefail
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
BUILD_DIR=${BUILD_DIR:-$ROOT/build}

which=()
isa_levels=()
while [ $# -gt 0 ]; do
  case "$1" in
    --isa) [ $# -ge 2 ] || { echo "--isa needs a level (x86-64-v4, x86-64-v3, x86-64-v2, baseline)" >&2; exit 2; }
           isa_levels+=("$2"); shift 2 ;;
    --isa=*) isa_levels+=("${1#--isa=}"); shift ;;
    *) which+=("$1"); shift ;;
  esac
done
[ ${#which[@]} -gt 0 ] || which=(core decision runtime)

# The CPU flags code of each level may use (as /proc/cpuinfo names them; abm = lzcnt).
isa_flags() {
  local v2="cx16 lahf_lm popcnt sse4_1 sse4_2 ssse3"
  local v3="$v2 avx avx2 bmi1 bmi2 f16c fma abm movbe xsave"
  case "$1" in
    baseline) echo "" ;;
    x86-64-v2) echo "$v2" ;;
    x86-64-v3) echo "$v3" ;;
    x86-64-v4) echo "$v3 avx512f avx512bw avx512cd avx512dq avx512vl" ;;
    *) return 1 ;;
  esac
}
if [ ${#isa_levels[@]} -gt 0 ]; then
  [[ " ${which[*]} " == *" decision "* ]] ||
    { echo "--isa applies to the decision bench; name it: deploy/bench.sh decision --isa ${isa_levels[0]}" >&2; exit 2; }
  cpu_flags=" $(grep -m1 '^flags' /proc/cpuinfo | cut -d: -f2) "
  for level in "${isa_levels[@]}"; do
    need=$(isa_flags "$level") ||
      { echo "unknown ISA level '$level' (x86-64-v4, x86-64-v3, x86-64-v2, baseline)" >&2; exit 2; }
    lacking=""
    for f in $need; do [[ "$cpu_flags" == *" $f "* ]] || lacking+=" $f"; done
    [ -z "$lacking" ] || { echo "this CPU cannot execute $level code (it lacks$lacking); name a lower level" >&2; exit 2; }
  done
fi

# Builds the decision bench for level $1 in $BUILD_DIR-$1 (or $ISA_BUILD_DIR);
# prints its path.
isa_bench() {
  local dir="${ISA_BUILD_DIR:-$BUILD_DIR-$1}"
  cmake -S "$ROOT" -B "$dir" -DCMAKE_BUILD_TYPE=Release -DATC_WERROR=ON -DATC_ISA="$1" -DATC_BUILD_TESTS=OFF >/dev/null
  if ! cmake --build "$dir" -j "${JOBS:-2}" --target atc_decision_bench >"$dir/build.log" 2>&1; then
    grep -E -B2 -A12 'error|Error' "$dir/build.log" | head -40 >&2
    echo "bench: the $1 build failed; full log in $dir/build.log" >&2
    return 1
  fi
  echo "$dir/doda/atc_decision_bench"
}

"$ROOT/deploy/setup.sh"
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
      "$BUILD_DIR/doda/atc_decision_bench" --rounds 3
      for level in "${isa_levels[@]}"; do
        echo
        echo "decision bench built for $level (${ISA_BUILD_DIR:-$BUILD_DIR-$level}):"
        bench=$(isa_bench "$level")
        "$bench" --rounds 3
      done ;;
    # Both discovery modes side by side (idl/wire/discovery.h); BENCH_BASELINE=FILE
    # (an earlier run's --save) prints each step-time row beside its former self.
    runtime) "$BUILD_DIR/supervisor/atc_runtime_bench" --rounds 3 --discovery simple,hub --scale 10,50,100,200,500 \
               --save "${BENCH_SAVE:-$BUILD_DIR/runtime_bench.json}" ${BENCH_BASELINE:+--baseline "$BENCH_BASELINE"} ;;
    view) "$BUILD_DIR/tools/view/atc_view_bench" --aircraft 200 --clients 10 ;;
    *) echo "unknown benchmark '$b' (core, decision, runtime, view)" >&2; exit 2 ;;
  esac
  echo
done
