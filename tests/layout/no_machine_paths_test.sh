#!/usr/bin/env bash
# No committed file names a path of the machine that made it: results,
# models and docs must read the same wherever the checkout is. Fails on
# (1) this checkout's own absolute path in any tracked file, and (2) any
# absolute path under a home, work or temporary directory in the committed
# outputs (results/, doda/models/).
#   tests/layout/no_machine_paths_test.sh SOURCE_DIR
set -u
SRC=$(cd "${1:-$(dirname "$0")/../..}" && pwd)
cd "$SRC" || exit 1
if git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  files() { git ls-files -z -- "$@"; }
else  # an unpacked tarball: every file but the build's
  files() { find "${@:-.}" -type f -not -path './build*' -print0 2>/dev/null; }
fi
bad=0
own=$(files | xargs -0 grep -l -I -F -- "$SRC/" 2>/dev/null)
if [ -n "$own" ]; then
  echo "FAIL: $(echo "$own" | wc -l) committed files name this checkout's path $SRC/, e.g.:"
  echo "$own" | head -5 | sed 's/^/  /'
  bad=1
fi
machine=$(files results doda/models | xargs -0 grep -l -I -E -- '(^|[ ("=])/(home|root|work|tmp|mnt|srv)/[A-Za-z0-9._+-]+/' 2>/dev/null)
if [ -n "$machine" ]; then
  echo "FAIL: $(echo "$machine" | wc -l) committed outputs name a machine path, e.g.:"
  echo "$machine" | head -5 | while read -r f; do echo "  $f: $(grep -m1 -o -E '/(home|root|work|tmp|mnt|srv)/[^ )",]*' "$f")"; done
  bad=1
fi
[ "$bad" -eq 0 ] && echo "ok   no committed file names a machine path"
exit "$bad"
