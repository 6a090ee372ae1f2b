#!/usr/bin/env bash
# A run that cannot write its results (a full disk) leaves the previous
# result set byte for byte, exits non-zero naming the file, and leaves no
# staging directory. The disk is full in two ways: a file-size limit
# (ulimit -f: writes past it fail with EFBIG), and, as root, a small tmpfs
# (ENOSPC), mounted here and unmounted also on failure.
source "$(dirname "$0")/lib.sh"
RUN=$1
SMALL=$TMP/small
trap 'umount "$SMALL" 2>/dev/null; rm -rf "$TMP"' EXIT
RESULTS="simulations.csv aircraft.csv separation_violations.log tracks.csv summary.txt summary.json"

check() {  # name out_dir previous_copy err_file code
  local name=$1 out=$2 before=$3 err=$4 code=$5
  if [ "$code" -eq 0 ]; then echo "FAIL $name: exit 0"; FAILURES=$((FAILURES + 1)); return; fi
  if grep -qE "$out/tracks.csv: cannot write it \((File too large|No space left on device)\); nothing in $out was replaced" "$err"; then
    echo "ok   $name (exit $code): $(head -1 "$err" | cut -c1-150)"
  else
    echo "FAIL $name: message:"; sed 's/^/  | /' "$err"; FAILURES=$((FAILURES + 1))
  fi
  if diff -r "$before" "$out" >/dev/null; then
    echo "ok   $name: the previous results are there, byte for byte, and nothing else"
  else
    echo "FAIL $name: the previous results changed:"; diff -r "$before" "$out" | head -5; FAILURES=$((FAILURES + 1))
  fi
}

# 1. ulimit -f: tracks.csv (~270 KB) passes the limit, the other files do not.
"$RUN" --case B --policy mvp --sims 1 --seed 1 --record-tracks --quiet --out "$TMP/out" >/dev/null || exit 1
for f in $RESULTS; do [ -s "$TMP/out/$f" ] || { echo "FAIL: $f missing after the first run"; exit 1; }; done
cp -a "$TMP/out" "$TMP/before"
# SIGXFSZ ignored (the child inherits it), so the write returns EFBIG instead of killing the run.
( trap '' XFSZ; ulimit -f 64; exec "$RUN" --case B --policy mvp --sims 1 --seed 2 --record-tracks --quiet --out "$TMP/out" ) \
  >/dev/null 2>"$TMP/err"
check "file-size limit" "$TMP/out" "$TMP/before" "$TMP/err" $?

# 2. A full tmpfs: the previous set has no tracks (a few pages), the new one's do not fit.
if [ "$(id -u)" -eq 0 ] && mkdir -p "$SMALL" && mount -t tmpfs -o size=64k tmpfs "$SMALL" 2>/dev/null; then
  "$RUN" --case B --policy mvp --sims 1 --seed 1 --quiet --out "$SMALL/out" >/dev/null || exit 1
  cp -a "$SMALL/out" "$TMP/before_small"
  "$RUN" --case B --policy mvp --sims 1 --seed 2 --record-tracks --quiet --out "$SMALL/out" >/dev/null 2>"$TMP/err_small"
  check "full tmpfs" "$SMALL/out" "$TMP/before_small" "$TMP/err_small" $?
  umount "$SMALL"
else
  echo "skip full tmpfs: not root, or no tmpfs mount here"
fi
finish
