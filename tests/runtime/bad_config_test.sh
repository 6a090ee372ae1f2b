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
# Every error in a --config file exits 2 with FILE:LINE (CLI11 alone exited
# 103/105/110/114, called 'sims = [1' "At least 1 required but received 0"
# and echoed a binary file's bytes), and nothing is started.
expect_config() {  # name pattern toml-text args...: the text goes into $TMP/NAME.toml
  local name=$1 pattern=$2 text=$3; shift 3
  printf '%b' "$text" >"$TMP/$name.toml"
  expect "config_$name" "--config $TMP/$name.toml:$pattern" --config "$TMP/$name.toml" "$@"
  if LC_ALL=C tr -d '\n\t' <"$TMP/config_$name.out" | LC_ALL=C grep -q '[^ -~]'; then
    fail "config_$name: unprintable bytes in the message"
  fi
}
expect_config unknown_key "3: unknown key 'simulations' \(keys are the option names without --" \
  'case = "B"\npolicy = "hold"\nsimulations = 3\n'
expect_config open_list "2: the list of 'sims' is not closed: a \] is missing" 'case = "B"\nsims = [1\npolicy = "hold"\n'
expect_config list_for_one "1: 'sims' takes one value, not a list" 'sims = [1, 2]\n' --case B --policy hold
expect_config out_of_range "2: --sims: Value 0 not in range 1 to 1000000" 'case = "B"\nsims = 0\n' --policy hold
expect_config not_a_number "1: .*--sims.*1\\.5" 'sims = 1.5\n' --case B --policy hold
expect_config bare_string "1: 'case': 'B' is not a value \(a string needs quotes" 'case = B\n' --policy hold
expect_config flag_value "1: 'realtime' is a flag: true or false" 'realtime = 1\n' --case B --policy hold
expect_config needs_realtime "1: --time-scale requires --realtime" 'time-scale = 10\n' --case B --policy hold
expect_config twice "3: 'sims' is set twice \(also on line 1\)" 'sims = 1\n# again\nsims = 2\n' --case B --policy hold
expect_config table "1: tables \(\[...\]\) are not used" '[run]\ncase = "B"\n' --policy hold
expect_config unclosed_string "1: 'policy': the string is not closed on its line" 'policy = "hold\n' --case B
expect_config escape_bytes "2: control character 0x1B" 'case = "B"\npolicy = "\033[2J\033[31mhold"\n'
expect_config required " --policy is required: neither the file nor the command line sets it" 'case = "B"\n'
# A binary file (the supervisor itself): named, none of its bytes shown.
cp "$SUPERVISOR" "$TMP/binary.toml"
expect config_binary "--config $TMP/binary.toml: not a text file" --config "$TMP/binary.toml" --case B --policy hold
LC_ALL=C tr -d '\n\t' <"$TMP/config_binary.out" | LC_ALL=C grep -q '[^ -~]' && fail "config_binary: unprintable bytes shown"
expect config_missing "--config $TMP/nope.toml: cannot read it \(no such file\)" --config "$TMP/nope.toml" --case B --policy hold
expect config_directory "--config $TMP: cannot read it \(a directory\)" --config "$TMP" --case B --policy hold
# The command line overrides the file, whose value is then not checked;
# an error on the command line stays the command line's.
printf 'sims = 0\npolicy = "hold"\n' >"$TMP/zero.toml"
expect config_overridden "'Q' is neither a shipped case" --config "$TMP/zero.toml" --sims 1 --case Q
expect_usage config_cli_error "^--domain: Value 500 not in range" --config "$TMP/zero.toml" --sims 1 --case B --domain 500
# Late profile errors are found before anything starts (and no run state is left "running").
sed 's/profile_name="atc_participant"/profile_name="other_participant"/' "$(dirname "$0")/../../deploy/qos/clean.xml" >"$TMP/no_participant.xml"
expect no_participant_profile "QoS profile .*no_participant.xml: no participant profile 'atc_participant'" \
  --case B --policy hold --qos "$TMP/no_participant.xml"
sed 's|<data_sharing><kind>OFF</kind></data_sharing>|<data_sharing><kind>SOMETIMES</kind></data_sharing>|' \
  "$(dirname "$0")/../../deploy/qos/clean.xml" >"$TMP/fastdds_refuses.xml"
expect fastdds_refuses "QoS profile .*fastdds_refuses.xml: Fast DDS could not parse it" \
  --case B --policy hold --qos "$TMP/fastdds_refuses.xml"
for n in no_participant_profile fastdds_refuses; do
  grep -qs '"running"' "$TMP/out_$n/run_state.json" && fail "$n: run state left running" || ok "$n: no run state left running"
done
for exe in "$SUPERVISOR" "$SIM" "$AGENT" "$RUNNER" "$BUILD/doda/atc_train"; do
  "$exe" --help >"$TMP/help" 2>&1 && grep -q "Usage" "$TMP/help" && ok "$(basename "$exe") --help" || fail "$(basename "$exe") --help"
done
# An agent that receives no sweep (here: no simulator at all) leaves with
# exit 4, for the supervisor to start a replacement, instead of waiting out
# its aircraft's start timeout, and says how far it got with the simulator.
"$AGENT" --aircraft-id 3 --run-id 1 --case B --policy hold --domain 105 --first-sweep-timeout 1 >"$TMP/agent.out" 2>&1; code=$?
[ "$code" -eq 4 ] && grep -q "no radar sweep from the simulator within 1.* matched with 0 writers.*the simulator's participant: not discovered)" "$TMP/agent.out" \
  && ok "agent without sweeps: exit 4, $(grep -o 'no radar sweep.*' "$TMP/agent.out" | cut -c1-80)" \
  || { fail "agent without sweeps: exit $code"; cat "$TMP/agent.out"; }
finish
