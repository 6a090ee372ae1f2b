#!/usr/bin/env bash
# The live view in a real browser: a short lockstep run (case B, high
# density, DA+DO: losses of separation in every simulation) started with supervisor
# --view; headless Chromium opens the URL the supervisor prints and stays
# until the run ends. The page reports every frame it drew: in each, as
# many aircraft as the run's tracks.csv has in the air at that step, and
# every loss of separation of the steps it saw is marked. Pictures in
# build/tests/view/output/: live.png, the page's own picture of its first
# frame with 12 aircraft and a loss being marked (the README's
# tools/view/docs/live.png), and live_end.png, the page at the run's end.
source "$(dirname "$0")/../runtime/lib.sh"
source "$(dirname "$0")/view_lib.sh"
DOMAIN=114
PORT=18114
# The browser starts first and opens the page as soon as the supervisor
# prints its URL: a run of a few seconds would be half over if Chromium
# started only then on a loaded machine, and the page would miss the frame
# its snapshot waits for.
$CDP --url about:blank --query "?snapshot=12" --timeout 150 --size 1280x860 \
  touch:"$TMP/browser.up" goto:"$TMP/sup.out" wait:'window.atcView && atcView.report().connected' waitfile:"$TMP/run.over" \
  canvas:"$SHOTS/live.png" shot:"$SHOTS/live_end.png" eval:'atcView.report()' \
  >"$TMP/report.json" 2>"$TMP/cdp.err" &
BROWSER=$!
STARTED_PIDS+=("$BROWSER")
# Ends the browser (it closes Chromium and removes its profile on SIGTERM).
stop_browser() { kill -TERM "$BROWSER" 2>/dev/null; wait "$BROWSER"; }
for ((i = 0; i < 600; i++)); do [ -e "$TMP/browser.up" ] && break; sleep 0.1; done
[ -e "$TMP/browser.up" ] || { fail "chromium not up in 60 s: $(cat "$TMP/cdp.err")"; stop_browser; finish; }
"$SUPERVISOR" --case B --density high --policy da+do --sims 3 --seed 1 --domain $DOMAIN --record-tracks \
  --view 127.0.0.1:$PORT --out "$TMP/run" --quiet >"$TMP/sup.out" 2>&1 &
SUP=$!
STARTED_PIDS+=("$SUP")
URL=$(wait_url "$TMP/sup.out" 20) || { fail "the supervisor printed no URL: $(cat "$TMP/sup.out")"; stop_browser; finish; }
ok "supervisor --view printed $URL"
running() { [ -e /proc/"$1" ] && [ "$(awk '{print $3}' /proc/"$1"/stat 2>/dev/null)" != Z ]; }
for ((i = 0; i < 1500; i++)); do running "$SUP" || break; sleep 0.1; done
! running "$SUP" || kill -TERM "$SUP" 2>/dev/null  # not over in 150 s
wait "$SUP"
code=$?
touch "$TMP/run.over"
wait "$BROWSER" || fail "browser: $(cat "$TMP/cdp.err")"
[ "$code" = 0 ] && ok "run finished" || fail "supervisor exit $code: $(tail -5 "$TMP/sup.out")"
python3 - "$TMP/report.json" "$TMP/run/tracks.csv" "$TMP/run/separation_violations.log" <<'PY' \
  && ok "$(cat "$TMP/checked")" || fail "page report against the run's files: $(head -c 400 "$TMP/report.json")"
import collections, json, os, sys
r = json.loads(open(sys.argv[1]).read())
in_air = collections.Counter()
for line in open(sys.argv[2]):
    if line[0].isdigit():
        f = line.split(",")
        in_air[f"{f[0]}:{f[1]}"] += 1
h = r["history"]
assert r["mode"] == "live" and r["mismatches"] == 0
assert len(h) >= 20, f"only {len(h)} frames drawn"
wrong = {k: (v, in_air[k]) for k, v in h.items() if v != in_air[k]}
assert not wrong, f"drawn != in the air at {list(wrong.items())[:5]}"
# Every loss of a step the page saw, and two steps after (its event travels on another topic), is marked.
losses = []
for line in open(sys.argv[3]):
    if line[0].isdigit():
        f = [x.strip() for x in line.split(",")]
        losses.append((f[1], int(f[2]), f[3], f[4]))
seen = [l for l in losses if f"{l[0]}:{l[1]}" in h and f"{l[0]}:{l[1] + 2}" in h]
missing = [l for l in seen if f"{l[0]}:{l[2]}-{l[3]}@{l[1]}" not in r["los_seen"]]
assert seen, f"no loss in the {len(h)} frames seen"
assert not missing, f"losses not marked: {missing}"
busiest = max(h.values())
open(os.path.join(os.path.dirname(sys.argv[1]), "checked"), "w").write(
    f"{len(h)} frames: aircraft drawn = in the air at every step (up to {busiest}); {len(seen)} losses seen, all marked")
PY
[ -s "$SHOTS/live.png" ] && [ -s "$SHOTS/live_end.png" ] && ok "pictures $SHOTS/live.png, live_end.png" || fail "no picture"
grep -q '"websocket_total":1' "$TMP/run/logs/view_stats.json" 2>/dev/null && ok "viewer stopped with the run: $(cat "$TMP/run/logs/view_stats.json")" \
  || fail "view_stats.json: $(cat "$TMP/run/logs/view_stats.json" 2>&1)"
[ -z "$(leftovers $DOMAIN)" ] && ok "no process left" || fail "processes left: $(leftovers $DOMAIN)"
finish
