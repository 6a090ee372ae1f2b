# Helpers for command-line tests: a private temp dir removed on exit, and
# expectations that print what was wrong.
set -u
TMP=$(mktemp -d "${TMPDIR:-/tmp}/atc-cli-test.XXXXXX")
trap 'rm -rf "$TMP"' EXIT
FAILURES=0

# expect_failure NAME PATTERN CMD... : CMD exits non-zero, stderr matches PATTERN.
expect_failure() {
  local name=$1 pattern=$2
  shift 2
  local code=0
  "$@" >"$TMP/out" 2>"$TMP/err" || code=$?
  if [ "$code" -eq 0 ]; then
    echo "FAIL $name: exit code 0, expected failure"; FAILURES=$((FAILURES + 1)); return
  fi
  if ! grep -qE -- "$pattern" "$TMP/err"; then
    echo "FAIL $name: stderr does not match /$pattern/:"; sed 's/^/  | /' "$TMP/err"; FAILURES=$((FAILURES + 1)); return
  fi
  echo "ok   $name (exit $code): $(head -1 "$TMP/err")"
}

finish() {
  if [ "$FAILURES" -ne 0 ]; then echo "$FAILURES failure(s)"; exit 1; fi
  echo "all passed"
}
