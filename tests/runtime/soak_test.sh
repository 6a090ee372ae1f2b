#!/usr/bin/env bash
# Two minutes of soak: simulations back to back with a fault every 15 s
# (an agent killed, an agent frozen then resumed, 20% packet loss for 10 s
# in a private network namespace). Every fault is recovered, and the
# supervisor's memory, files and threads do not grow (slopes, not levels);
# no zombie, nothing left in /dev/shm.
ATC_TEST_OWN_NETNS=1  # --netns: the soak makes its own namespace
source "$(dirname "$0")/lib.sh"
[ "$(id -u)" -eq 0 ] && unshare -n -m true 2>/dev/null && command -v nft >/dev/null \
  || { echo "skipped: the loss fault needs a network namespace (root) and nftables"; exit 77; }
SOAK=$BUILD/supervisor/atc_soak
# Two minutes are mostly the allocator's warm-up: the supervisor grew
# 14 -> 20 MB in one CI run (312 KB/min over 4 samples), in another less, so
# this short soak samples every 10 s and fails only on gross growth (the
# advisory-history leak found earlier grew ~16 MB/min). The 300 KB/min line
# is held by the hour-long soak (results/soak). The limit is per minute but
# the growth is per simulation (13-36 KB each, in a Fast DDS thread's arena:
# results/soak/README.md), and forked agents run 4-5x more simulations a
# minute than exec'd ones did (65 a minute here), so the line that catches
# that gross leak is 4000 KB/min, not the 2000 set for exec'd agents.
"$SOAK" --duration 120 --case B --aircraft 12 --policy baseline --faults kill,stop,loss --fault-every 15 --netns \
  --report-every 10 --max-rss-slope 4000 --domain 100 --out "$TMP/soak" >"$TMP/soak.out" 2>&1 &
S=$!
STARTED_PIDS+=("$S")
wait "$S"; code=$?
R=$TMP/soak/soak_report.txt
[ "$code" -eq 0 ] && ok "soak passed" || { fail "soak exit $code"; cat "$R" 2>/dev/null || tail -5 "$TMP/soak.out"; }
grep -q "verdict: PASS" "$R" && ok "verdict PASS" || fail "verdict: $(grep verdict "$R")"
! grep -q "slopes not judged" "$R" && ok "slopes judged" || fail "$(grep 'slopes not judged' "$R")"
sims=$(grep -o 'simulations [0-9]*' "$R" | head -1 | grep -o '[0-9]*$')
[ -n "$sims" ] && [ "$sims" -ge 2 ] && ok "$sims simulations" || fail "simulations: '$sims'"
grep -E '^faults' "$R"
faults=$(grep -oE 'faults injected [0-9]+' "$R" | grep -oE '[0-9]+$')
[ -n "$faults" ] && [ "$faults" -ge 4 ] && ok "$faults faults injected" || fail "faults injected: '$faults'"
[ -f "$TMP/soak/soak_samples.csv" ] && [ "$(wc -l <"$TMP/soak/soak_samples.csv")" -ge 5 ] && ok "resource samples written" || fail "no samples"
grep -E "^supervisor RSS|^open files|^/dev/shm" "$R"
[ -z "$(leftovers 100)" ] && ok "no process left" || fail "left: $(leftovers 100)"
finish
