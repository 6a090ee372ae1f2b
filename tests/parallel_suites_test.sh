#!/usr/bin/env bash
# Two test runs on one host at once do not collide: each DDS test below is
# run twice at the same moment, on the same domain ids, as two suites (two
# build directories, two CI jobs) would run it. Each copy lives in its own
# network namespace (isolate_net.sh); without that they would take each
# other's ports and samples. Root only (exit 77 otherwise).
set -u
BUILD=$1
HERE=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
[ "$(id -u)" -eq 0 ] && unshare --net true 2>/dev/null || { echo "skipped: network namespaces need root"; exit 77; }
TMP=$(mktemp -d "${TMPDIR:-/tmp}/atc-parallel-test.XXXXXX")
PIDS=()
trap 'for p in "${PIDS[@]}"; do kill -TERM "$p" 2>/dev/null; done; rm -rf "$TMP"' EXIT
failures=0
for t in lockstep_equals_inprocess kill_agent foreign_input; do
  PIDS=()
  for copy in a b; do
    # A fresh environment for each copy: each isolates itself.
    env -u ATC_TEST_NETNS bash "$HERE/runtime/${t}_test.sh" "$BUILD" >"$TMP/$t.$copy.out" 2>&1 &
    PIDS+=($!)
  done
  for i in 0 1; do
    if wait "${PIDS[$i]}"; then echo "ok   $t: copy $((i + 1)) of 2 passed beside the other"
    else echo "FAIL: $t: copy $((i + 1)) of 2 failed beside the other:"; grep -E "^(FAIL|why:)" "$TMP/$t.$([ $i = 0 ] && echo a || echo b).out" | head -12
      failures=$((failures + 1)); fi
  done
done
[ "$failures" -eq 0 ] && echo "ok   two suites' worth of DDS tests ran at once" || echo "$failures failure(s)"
exit $((failures > 0))
