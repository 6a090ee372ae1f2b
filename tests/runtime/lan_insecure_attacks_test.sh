#!/usr/bin/env bash
# A plain LAN (--insecure: no access control) whose launchers are attacked
# by a rogue participant on host 3 that reads host announcements and launch
# statuses, as anyone on the network can (tests/runtime/rogue_publisher.cc,
# --attack-launcher). Host h2 runs the simulator; the rogue sends its
# launcher, during the run:
#   (a) STARTs naming paths, a model outside the allow-list, '..', an
#       unknown policy and absurd numbers;
#   (b) a SIGNAL (SIGKILL) and a RELEASE of every process the supervisor
#       runs there, the simulator too, with their exact run and incarnation;
#   (c) a START in the supervisor's run, then valid STARTs of its own
#       enough to fill the host's capacity (12; quota 6 per supervisor);
#   (d) once its own process of (c) is gone (a slot of its quota free),
#       every START of (c) again, unchanged: a replay.
# Each of (a) and (b) is refused with its reason and counted (launcher log,
# launch_status, the summary at exit); of (c) the rogue gets its quota and
# no more, its process in the supervisor's run writes into a directory of
# its own; of (d) nothing starts, each START is handled once; the supervisor's run finishes with no replacement and equals the
# in-process result, as it does without the attack (lan.three_hosts).
source "$(dirname "$0")/lan_lib.sh"
"$RUNNER" --case B --policy baseline --aircraft 9 --sims 1 --seed 5 --out "$TMP/inproc" --quiet >/dev/null
export LAN_CAPACITY=12
tag=$(lan_tag a)
lan_start "$tag" 3 126 peers 93 "$TMP/lan" || { fail "LAN not started"; finish; }
bash "$LAN_SCRIPT" exec --tag "$tag" --host 3 -- "$BUILD/tests/atc_rogue" --domain 93 --qos "${LAN_PROFILE[3]}" \
  --seconds 30 --period-ms 200 --profile-peers --attack-launcher h2 --fill 12 >"$TMP/rogue.out" 2>&1 &
ROG=$!
STARTED_PIDS+=("$ROG")
# It attacks as soon as the supervisor's processes run on h2 (it learns them from launch_status).
sleep 2
lan_supervisor --sim-host h2 --case B --policy baseline --aircraft 9 --sims 1 --seed 5 --out "$TMP/run" --quiet \
  >"$TMP/sup.out" 2>&1; code=$?
[ "$code" -eq 0 ] && ok "supervisor finished under attack" || { fail "supervisor exit $code"; tail -5 "$TMP/sup.out"; }
lan_check_run "under attack" "$TMP/run" "$TMP/inproc"
grep -q "agent processes started: 9 (replacements: 0)" "$TMP/sup.out" && ok "no agent replaced" \
  || fail "$(grep 'agent processes started' "$TMP/sup.out")"
[ "$(grep -c 'started airspace_sim' "$TMP/lan/launcher_h2.log")" -eq 1 ] && ok "one simulator, never killed or replaced" \
  || fail "simulators started on h2: $(grep -c 'started airspace_sim' "$TMP/lan/launcher_h2.log")"
grep -q "host h2 has refused [1-9][0-9]* launch requests so far" "$TMP/sup.out" \
  && ok "the supervisor was told: $(grep -m1 -o 'host h2 has refused.*' "$TMP/sup.out")" || fail "no refusal count in the supervisor's log"
wait "$ROG"
L=$TMP/lan/launcher_h2.log
for what in "model '/etc/shadow' is not a plain file name" \
            "model '../../../../etc/passwd' is not a plain file name" \
            "model 'not_shipped.model' is in none of the launcher's model directories" \
            "scenario '/tmp/atc-rogue.yaml' is neither" \
            "policy '--exec=/bin/sh' is not a known policy" \
            "aircraft 4000000000 is more than" \
            "DODA p nan" \
            "sweep-gap timeout -1 s is not 0" \
            "a SIGNAL of airspace_sim .*(not the requester's process" \
            "a RELEASE of airspace_sim .*(not the requester's process" \
            "(over the requester's quota"; do
  grep -q -- "$what" "$L" && ok "h2 refused: $(grep -m1 -o -- "$what.*" "$L" | cut -c1-110)" || fail "h2 did not log a refusal matching '$what'"
done
! grep -q "refused a " "$TMP/lan/launcher_h1.log" "$TMP/lan/launcher_h3.log" \
  && ok "h1 and h3 were not attacked" || fail "refusals on another host"
real=$(grep "started airspace_sim" "$L" | grep -o 'for participant.*')
rogue=$(grep "started aircraft_agent" "$L" | grep -vc -- "$real")
[ "$rogue" -eq 6 ] && ok "the rogue got its quota of 6 processes, not the host, and none by replaying" \
  || fail "rogue processes started on h2: $rogue"
run=$(grep -o 'started airspace_sim for run [0-9]*' "$L" | grep -o '[0-9]*$')
grep -q "started aircraft_agent for run $run, key 6000.0" "$L" && [ -f "$TMP/lan/hosts/h2/run_$run/sim_0000.log" ] \
  && [ -n "$(ls -d "$TMP/lan/hosts/h2/run_$run".* 2>/dev/null)" ] \
  && ok "its process in the supervisor's run $run writes in $(basename "$(ls -d "$TMP/lan/hosts/h2/run_$run".*)"), not run_$run" \
  || fail "rogue's START in run $run: $(grep "key 6000" "$L" | head -2); $(ls "$TMP/lan/hosts/h2")"
lan_stop
summary=$(grep -o "refused [0-9]* requests:.*" "$L" | tail -1)
n=$(echo "$summary" | grep -o '^refused [0-9]*' | grep -o '[0-9]*$')
[ -n "$n" ] && [ "$n" -gt 20 ] && ok "h2 at exit: $summary" || fail "no refusal summary at exit: $(tail -3 "$L")"
replayed=$(grep -o '[0-9]* of them replayed' "$TMP/rogue.out" | grep -o '^[0-9]*')
ignored=$(grep -o 'repeated STARTs ignored: [0-9]*' "$L" | grep -o '[0-9]*$')
[ "${replayed:-0}" -ge 7 ] && [ "${ignored:-0}" -ge "$replayed" ] && ok "h2 ignored the $replayed replayed STARTs (repeats ignored: $ignored)" \
  || fail "replayed ${replayed:-none}, h2 ignored ${ignored:-none}"
for kind in "bad field" "not allowed" "not the requester's process" "over the requester's quota"; do
  echo "$summary" | grep -q "[0-9] $kind" && ok "counted: $kind" || fail "summary lacks '$kind'"
done
grep -qE "rogue: launcher attack on h2: [1-9][0-9]* bad STARTs, [1-9][0-9]* SIGNAL/RELEASE .*[1-9][0-9]* refusals heard, the launcher's count [1-9]" \
  "$TMP/rogue.out" && ok "$(grep 'launcher attack' "$TMP/rogue.out")" || fail "rogue: $(tail -4 "$TMP/rogue.out")"
grep -q "rogue: refused: .*not a plain file name\|rogue: refused: .*in none of the launcher's" "$TMP/rogue.out" \
  && ok "the reason reached the requester on atc/launch_status" || fail "no reason on launch_status: $(grep 'rogue: refused' "$TMP/rogue.out" | head -3)"
[ ! -e /tmp/atc-rogue.yaml ] && [ -z "$(find "$TMP/lan/hosts/h2" -mindepth 1 -maxdepth 1 ! -name 'run_[0-9]*' ! -name spawner.log)" ] \
  && ok "nothing written outside the launcher's run directories" || fail "files outside run_*: $(ls "$TMP/lan/hosts/h2")"
[ "$(lan_namespaces_left "$tag")" -eq 0 ] && ok "LAN removed" || fail "namespaces left"
[ -z "$(leftovers 93)" ] && ok "no process left" || fail "left: $(leftovers 93)"
finish
