# The shell tests' verdicts: ok/fail lines, and finish (exit 1 on any failure).
FAILURES=0
fail() { echo "FAIL: $*"; FAILURES=$((FAILURES + 1)); }
ok() { echo "ok   $*"; }
finish() {
  if [ "$FAILURES" -ne 0 ]; then echo "$FAILURES failure(s)"; exit 1; fi
  echo "all passed (${SECONDS} s)"
}
