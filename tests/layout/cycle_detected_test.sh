#!/usr/bin/env bash
# include_cycles.py must fail on a tree with a cycle, and name it: a small
# tree whose core includes a program that includes the core back.
set -euo pipefail
HERE=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$tmp/core/world" "$tmp/tools/run"
printf '#include "tools/run/main.h"\n' >"$tmp/core/world/world.h"
printf '#include "core/world/world.h"\n' >"$tmp/tools/run/main.h"
printf '#pragma once\n' >"$tmp/core/world/ok.h"
if out=$(python3 "$HERE/include_cycles.py" "$tmp"); then
  echo "FAIL: no cycle reported for a tree with one"; exit 1
fi
grep -q 'core/world <-> tools/run' <<<"$out" || { echo "FAIL: the cycle is not named: $out"; exit 1; }
rm "$tmp/core/world/world.h"
python3 "$HERE/include_cycles.py" "$tmp" >/dev/null || { echo "FAIL: a cycle reported for a tree without one"; exit 1; }
echo "ok: a planted cycle is found and named, its removal passes"
