#!/usr/bin/env bash
# The replay in a real browser: a run of case B recorded by atc_run is
# served by atc_view --replay; headless Chromium opens the page at the step
# of the run's first loss of separation, and the page itself reports that
# it drew as many aircraft as tracks.csv has in the air at that step and
# marked that loss. Screenshot: build/tests/view/output/replay.png.
source "$(dirname "$0")/../runtime/lib.sh"
source "$(dirname "$0")/view_lib.sh"
"$RUNNER" --case B --density high --policy hold --sims 2 --seed 1 --record-tracks --out "$TMP/run" --quiet >/dev/null \
  || fail "atc_run failed"
# The first loss of simulation 1 (not 0: the seek names the simulation).
read -r SIM STEP A B < <(grep -v '^#' "$TMP/run/separation_violations.log" | awk -F', *' '$2 == 1 {print $2, $3, $4, $5; exit}')
[ -n "${STEP:-}" ] || { fail "no loss of separation in simulation 1"; finish; }
IN_AIR=$(awk -F, -v s="$SIM" -v t="$STEP" '$1 == s && $2 == t' "$TMP/run/tracks.csv" | wc -l)
"$VIEW" --replay "$TMP/run" --listen 127.0.0.1:0 >"$TMP/view.out" 2>&1 &
STARTED_PIDS+=($!)
URL=$(wait_url "$TMP/view.out" 10) || { fail "no URL from atc_view: $(cat "$TMP/view.out")"; finish; }
ok "atc_view serves the replay at $URL"
$CDP --url "${URL}?sim=$SIM&step=$STEP" --timeout 60 \
  wait:"window.atcView && atcView.report().sim === $SIM && atcView.report().step === $STEP" \
  shot:"$SHOTS/replay.png" eval:'(() => { const r = atcView.report(); delete r.history; return r; })()' \
  >"$TMP/report.json" 2>"$TMP/cdp.err" || fail "browser: $(cat "$TMP/cdp.err")"
python3 - "$TMP/report.json" "$IN_AIR" "$A-$B@$STEP" <<'PY' && ok "step $STEP of sim $SIM: $IN_AIR aircraft drawn, loss $A-$B marked" || fail "page report: $(cat "$TMP/report.json")"
import json, sys
r = json.loads(open(sys.argv[1]).read())
assert r["drawn"] == int(sys.argv[2]) == r["in_air"], ("drawn", r["drawn"], "in the air", sys.argv[2])
assert sys.argv[3] in r["los_marked"], ("marked", r["los_marked"])
assert r["mode"] == "replay" and r["mismatches"] == 0
PY
[ -s "$SHOTS/replay.png" ] && ok "screenshot $SHOTS/replay.png" || fail "no screenshot"
finish
