# Helpers for the multi-process tests: real processes over real DDS, each
# test on its own domain id; everything a test starts is stopped by PID, and
# its temp dir removed, also on failure.
set -u
[ -n "${ATC_TEST_OWN_NETNS:-}" ] || source "$(dirname "${BASH_SOURCE[0]}")/../isolate_net.sh"
BUILD=$1
SUPERVISOR=$BUILD/supervisor/supervisor
RUNNER=$BUILD/tools/atc_run
SIM=$BUILD/airspace_sim/airspace_sim
AGENT=$BUILD/aircraft_agent/aircraft_agent
TMP=$(mktemp -d "${TMPDIR:-/tmp}/atc-runtime-test.XXXXXX")
STARTED_PIDS=()
cleanup() {
  for p in "${STARTED_PIDS[@]}"; do kill -TERM "$p" 2>/dev/null; done
  sleep 0.5
  for p in "${STARTED_PIDS[@]}"; do kill -KILL "$p" 2>/dev/null; done
  # A failed test says what its processes logged about waits that ran out
  # (the usual cause on a loaded machine), so a CI log alone tells why.
  if [ "${FAILURES:-0}" -ne 0 ]; then
    grep -rhE "no radar sweep|never appeared|no sweep after|no advisory from|dropped: nothing heard|found again" "$TMP" \
      --include='*.log' 2>/dev/null | head -8 | cut -c1-400 | sed 's/^/why: /'
  fi
  # ATC_KEEP_FAILED=DIR: a failed test's files (logs, results) are moved there to be read.
  if [ -n "${ATC_KEEP_FAILED:-}" ] && [ "${FAILURES:-0}" -ne 0 ]; then
    mkdir -p "$ATC_KEEP_FAILED" && mv "$TMP" "$ATC_KEEP_FAILED/" && echo "kept: $ATC_KEEP_FAILED/$(basename "$TMP")"
  fi
  rm -rf "$TMP"
}
trap cleanup EXIT
trap "exit 143" TERM
trap "exit 130" INT
source "$(dirname "${BASH_SOURCE[0]}")/check.sh"
# Result files without their "# " header lines (which name the tool).
body() { grep -v '^#' "$1"; }
# The project's processes still running on DDS domain $1 (every process of
# a run gets --domain on its command line), in this test's network namespace
# (another test run's processes on the same domain are not this test's).
leftovers() { local ns; ns=$(readlink /proc/$$/ns/net); pgrep -f -- "--domain $1( |$)" | while read -r p; do
  [ "$(readlink /proc/"$p"/ns/net 2>/dev/null)" = "$ns" ] || continue
  { tr '\0' ' ' </proc/"$p"/cmdline; } 2>/dev/null | grep -qE '(airspace_sim|aircraft_agent|supervisor) ' && echo "$p"; done; }
