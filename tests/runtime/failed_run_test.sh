#!/usr/bin/env bash
# Runs that fail late end as failures, never quietly or half-done (real
# processes over real DDS, domain 113):
# - a full disk (a file-size limit: ulimit -f, writes past it fail with
#   EFBIG) while the results are written: exit 1 naming the file, the
#   previous result set left byte for byte, run_state.json "failed" with the
#   reason, and the next run in the directory finds nothing interrupted;
# - no agent ever answers (--agent-binary /bin/false): exit 3, the message
#   says so and that the results are not the policy's, state "failed", and
#   the result has all its aircraft;
# - half the aircraft never get an answer: over --max-forced-holds 0.1 the
#   run fails (exit 3, the share named), under 0.9 it passes.
source "$(dirname "$0")/lib.sh"
OUT=$TMP/run
ARGS=(--case B --policy mvp --aircraft 6 --sims 1 --domain 113 --quiet)
RESULTS="simulations.csv aircraft.csv separation_violations.log tracks.csv summary.txt summary.json"
state() { tr -d '\n' <"$1/run_state.json" 2>/dev/null; }

# 1. A full disk at the end.
"$SUPERVISOR" "${ARGS[@]}" --seed 1 --record-tracks --out "$OUT" >"$TMP/sup1.out" 2>&1 \
  || { fail "first run: exit $?"; tail -5 "$TMP/sup1.out"; finish; }
mkdir "$TMP/before"
for f in $RESULTS; do cp -p "$OUT/$f" "$TMP/before/" || fail "first run wrote no $f"; done
# Another seed, so that results replaced would differ. The limit (16 KB) is
# above every log and result file but tracks.csv (~29 KB).
( trap '' XFSZ; ulimit -f 16; exec "$SUPERVISOR" "${ARGS[@]}" --seed 2 --record-tracks --out "$OUT" ) >"$TMP/sup2.out" 2>&1
code=$?
[ "$code" -eq 1 ] && ok "full disk: exit 1" || { fail "full disk: exit $code"; tail -5 "$TMP/sup2.out"; }
grep -q "$OUT/tracks.csv: cannot write it (File too large); nothing in $OUT was replaced" "$TMP/sup2.out" \
  && ok "full disk: $(grep -o 'error: .*' "$TMP/sup2.out" | cut -c1-110)" || { fail "full disk: message"; tail -5 "$TMP/sup2.out"; }
same=1
for f in $RESULTS; do cmp -s "$TMP/before/$f" "$OUT/$f" || { same=0; fail "full disk: $f changed"; }; done
[ "$same" -eq 1 ] && ok "full disk: the previous result set is there, byte for byte"
[ -z "$(find "$OUT" -maxdepth 1 -name '.results.staging.*')" ] && ok "full disk: no staging directory left" \
  || fail "staging left: $(find "$OUT" -maxdepth 1 -name '.results.staging.*')"
state "$OUT" | grep -q '"state": "failed".*"reason": "error: .*tracks.csv: cannot write it (File too large)' \
  && ok "full disk: run state failed, with the reason" || fail "full disk: run state $(state "$OUT")"
"$SUPERVISOR" "${ARGS[@]}" --seed 2 --out "$OUT" >"$TMP/sup3.out" 2>&1; code=$?
[ "$code" -eq 0 ] && ! grep -q "interrupted" "$TMP/sup3.out" && [ ! -e "$OUT/logs.interrupted.1" ] \
  && ok "next run: finished, nothing called interrupted, logs not moved" \
  || fail "next run: exit $code, $(grep interrupted "$TMP/sup3.out"; ls "$OUT")"

# 2. No agent ever answers. Such a run is over in milliseconds, before
# discovery ends, which once left the supervisor with the final clock ahead
# of every lifecycle event: a result of 0 aircraft. Three runs: that came 6
# times in 10.
for k in 1 2 3; do
  "$SUPERVISOR" "${ARGS[@]}" --agent-binary /bin/false --out "$TMP/none" >"$TMP/none.out" 2>&1; code=$?
  [ "$code" -eq 3 ] && ok "no agent ($k): exit 3" || { fail "no agent ($k): exit $code"; tail -5 "$TMP/none.out"; }
  n=$(body "$TMP/none/simulations.csv" | tail -1 | cut -d, -f3)
  [ "$n" = 6 ] && ok "no agent ($k): the result has its 6 aircraft" || fail "no agent ($k): the result has '$n' aircraft"
done
grep -q "run failed: no agent ever answered: 100.0% of aircraft-steps (\([0-9]*\) of \1) were forced holds.*not of policy mvp" \
  "$TMP/none.out" && ok "no agent: $(grep -o 'no agent ever answered.*forced holds' "$TMP/none.out")" \
  || { fail "no agent: message"; tail -5 "$TMP/none.out"; }
state "$TMP/none" | grep -q '"state": "failed".*"reason": "run failed: no agent ever answered' \
  && ok "no agent: run state failed, with the reason" || fail "no agent: run state $(state "$TMP/none")"

# 3. Agents for the even aircraft only: about half the aircraft-steps held.
cat >"$TMP/half_agent.sh" <<SH
#!/bin/sh
for a; do [ "\$prev" = --aircraft-id ] && id=\$a; prev=\$a; done
[ \$((id % 2)) -eq 0 ] && exec "$AGENT" "\$@"
exit 1
SH
chmod +x "$TMP/half_agent.sh"
"$SUPERVISOR" "${ARGS[@]}" --agent-binary "$TMP/half_agent.sh" --max-forced-holds 0.1 --out "$TMP/half" >"$TMP/half.out" 2>&1
code=$?
[ "$code" -eq 3 ] && grep -q "run failed: [0-9.]*% of aircraft-steps .* were forced holds .*, more than --max-forced-holds 0.1" "$TMP/half.out" \
  && ! grep -q "no agent ever answered" "$TMP/half.out" \
  && ok "half answered, --max-forced-holds 0.1: exit 3, $(grep -o '[0-9.]*% of aircraft-steps' "$TMP/half.out")" \
  || { fail "half answered, 0.1: exit $code"; tail -5 "$TMP/half.out"; }
"$SUPERVISOR" "${ARGS[@]}" --agent-binary "$TMP/half_agent.sh" --max-forced-holds 0.9 --out "$TMP/half9" >"$TMP/half9.out" 2>&1
code=$?
[ "$code" -eq 0 ] && grep -q '"state": "finished"' "$TMP/half9/run_state.json" \
  && ok "half answered, --max-forced-holds 0.9: finished" || { fail "half answered, 0.9: exit $code"; tail -5 "$TMP/half9.out"; }
for _ in $(seq 1 50); do [ -z "$(leftovers 113)" ] && break; sleep 0.1; done
[ -z "$(leftovers 113)" ] && ok "no process left" || fail "left: $(leftovers 113)"
finish
