#!/usr/bin/env bash
# A bad configuration stops the supervisor with a clear message and exit
# code 2 before any process is started; every executable has --help.
source "$(dirname "$0")/lib.sh"
expect() {  # name pattern args...
  local name=$1 pattern=$2; shift 2
  "$SUPERVISOR" --domain 105 --out "$TMP/out_$name" "$@" >"$TMP/$name.out" 2>&1; code=$?
  if [ "$code" -ne 2 ]; then fail "$name: exit $code"; return; fi
  grep -qE -- "$pattern" "$TMP/$name.out" && ok "$name: $(grep -E -- "$pattern" "$TMP/$name.out" | head -1 | cut -c1-120)" \
    || { fail "$name: message"; cat "$TMP/$name.out"; }
  [ ! -e "$TMP/out_$name/logs/sim_0000.log" ] && ok "$name: nothing started" || fail "$name: a simulation was started"
}
expect_usage() {  # name pattern args...: refused by the option parser (its own exit codes, 100+)
  local name=$1 pattern=$2; shift 2
  "$SUPERVISOR" --domain 105 --out "$TMP/out_$name" "$@" >"$TMP/$name.out" 2>&1; code=$?
  [ "$code" -ge 100 ] && grep -qE -- "$pattern" "$TMP/$name.out" && [ ! -e "$TMP/out_$name" ] \
    && ok "$name: $(grep -E -- "$pattern" "$TMP/$name.out" | head -1 | cut -c1-120)" \
    || { fail "$name: exit $code"; cat "$TMP/$name.out"; }
}
printf 'not a model' >"$TMP/bad.model"
printf '<dds><profiles>' >"$TMP/bad.xml"
cat >"$TMP/bad.toml" <<'TOML'
case = "B"
policy = "hold"
simulations = 3
TOML
expect unknown_case "'Q' is neither a shipped case" --case Q --policy hold
expect unknown_policy "unknown policy 'greedy'" --case B --policy greedy
expect bad_density "--density: unknown density" --case B --density extreme --policy hold
expect bad_model "model file .*bad.model: not a D2MAV-A model file" --case B --policy da+do --model "$TMP/bad.model"
expect bad_qos "QoS profile .*bad.xml" --case B --policy hold --qos "$TMP/bad.xml"
expect missing_qos "QoS profile .*nope.xml: no such file" --case B --policy hold --qos "$TMP/nope.xml"
expect bad_doda "--doda-m: disturbed states must be in" --case B --policy da+do --doda-m 0
expect seed_span "--seed 18446744073709551615 with --sims 2: seeds --seed \+ i for i < 2 would pass 2\^64 - 1" --case B --policy hold --sims 2 \
  --seed 18446744073709551615
expect_usage negative_seed "--seed: a seed is a whole number in \[0, 18446744073709551615\], got '-1'" --case B --policy hold --seed -1
expect_usage time_scale_nan "--time-scale: must be a finite number in \[0.01, 10000\], got 'nan'" --case B --policy hold --realtime --time-scale nan
expect_usage launch_lead_inf "--launch-lead: must be a finite number in \[0, 600\], got 'inf'" --case B --policy hold --launch-lead inf
expect_usage time_scale_lockstep "--time-scale requires --realtime" --case B --policy hold --time-scale 10
"$SUPERVISOR" --domain 105 --case B --policy hold --out "$TMP/bad.model/run" >"$TMP/out_file.out" 2>&1; code=$?
[ "$code" -eq 2 ] && grep -q -- "--out .*bad.model/run: cannot create the directory (Not a directory)" "$TMP/out_file.out" \
  && ok "--out under a file: $(grep -o -- '--out .*' "$TMP/out_file.out" | cut -c1-100)" \
  || { fail "--out under a file: exit $code"; cat "$TMP/out_file.out"; }
"$SUPERVISOR" --config "$TMP/bad.toml" --out "$TMP/out_toml" >"$TMP/toml.out" 2>&1; code=$?
[ "$code" -ne 0 ] && grep -q -- "--config .*bad.toml: .*simulations" "$TMP/toml.out" && ok "unknown key in a config file is named, with the file" \
  || { fail "config file key: exit $code"; cat "$TMP/toml.out"; }
for exe in "$SUPERVISOR" "$SIM" "$AGENT" "$RUNNER" "$BUILD/doda/atc_train"; do
  "$exe" --help >"$TMP/help" 2>&1 && grep -q "Usage" "$TMP/help" && ok "$(basename "$exe") --help" || fail "$(basename "$exe") --help"
done
# An agent that receives no sweep (here: no simulator at all) leaves with
# exit 4, for the supervisor to start a replacement, instead of waiting out
# its aircraft's start timeout.
"$AGENT" --aircraft-id 3 --run-id 1 --case B --policy hold --domain 105 --first-sweep-timeout 1 >"$TMP/agent.out" 2>&1; code=$?
[ "$code" -eq 4 ] && grep -q "no radar sweep from the simulator within 1.* matched with 0 writers" "$TMP/agent.out" \
  && ok "agent without sweeps: exit 4, $(grep -o 'no radar sweep.*' "$TMP/agent.out" | cut -c1-80)" \
  || { fail "agent without sweeps: exit $code"; cat "$TMP/agent.out"; }
finish
