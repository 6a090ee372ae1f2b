#!/usr/bin/env bash
# Choosing the noisy QoS profile changes what the agents observe, as its
# properties say (500 m position error), deterministically; the clean one
# does not; the distributed noisy run equals the in-process noisy run.
source "$(dirname "$0")/lib.sh"
QOS=$(cd "$(dirname "$0")/../../deploy/qos" && pwd)
run() {  # name domain profile
  "$SUPERVISOR" --case B --aircraft 9 --policy hold --sims 1 --seed 5 --domain "$2" --qos "$QOS/$3.xml" \
    --agent-traces --out "$TMP/$1" --quiet >"$TMP/$1.out" 2>&1 || { fail "$1 run: exit $?"; cat "$TMP/$1.out"; }
}
run clean 102 clean
run noisy_a 102 noisy
ATC_QOS_PROFILE=$QOS/noisy.xml "$SUPERVISOR" --case B --aircraft 9 --policy hold --sims 1 --seed 5 --domain 102 \
  --agent-traces --out "$TMP/noisy_b" --quiet >"$TMP/noisy_b.out" 2>&1 || fail "noisy run via environment"
grep -q "position 500 m" "$TMP/noisy_a/summary.txt" && ok "summary records the noise parameters" || fail "summary: $(grep surveillance "$TMP/noisy_a/summary.txt")"
grep -q "position 500 m" "$TMP/noisy_b/summary.txt" && ok "ATC_QOS_PROFILE selects the profile" || fail "environment variable ignored"
if diff -r "$TMP/noisy_a/logs" "$TMP/noisy_b/logs" -x '*.log' >/dev/null; then ok "noisy traces identical across runs"; else fail "noisy traces differ between runs"; fi
python3 - "$TMP" <<'PY' || fail "observation statistics"
import glob, math, sys
tmp = sys.argv[1]
def load(run):
    rows = {}
    for f in glob.glob(f"{tmp}/{run}/logs/*.trace.csv"):
        for line in open(f).read().splitlines()[1:]:
            v = line.split(",")
            rows[(int(v[0]), int(v[1]))] = [float(x) for x in v[4:]]
    return rows
clean, noisy = load("clean"), load("noisy_a")
assert clean.keys() == noisy.keys() and clean, "same decisions expected (hold flies the same traffic)"
own = [abs(a - b) for k in clean for a, b in zip(clean[k][:5], noisy[k][:5])]
assert max(own) == 0.0, "ownship features must be exact (own navigation)"
diffs = []
for k in clean:
    c, n = clean[k][5:], noisy[k][5:]
    if len(c) != len(n):
        continue  # the noise changed which intruders count: fine
    diffs += [n[i] - c[i] for i in range(4, len(c), 7)]  # own-intruder distance / max_d
rms = math.sqrt(sum(d * d for d in diffs) / len(diffs))
max_d = 1852 * 115.5  # case B's longest route, about
expected = 500.0 / max_d  # one noisy position, 500 m sigma per axis, projected on the line of sight
print(f"intruder distance feature: rms change {rms:.5f}, expected about {expected:.5f} ({len(diffs)} values)")
assert 0.5 * expected < rms < 2.0 * expected, "noise not of the configured size"
PY
"$RUNNER" --case B --aircraft 9 --policy hold --sims 1 --seed 5 --qos "$QOS/noisy.xml" --out "$TMP/inproc" --quiet >/dev/null
diff <(body "$TMP/noisy_a/aircraft.csv") <(body "$TMP/inproc/aircraft.csv") >/dev/null && ok "distributed noisy = in-process noisy" || fail "noisy results differ"
finish
