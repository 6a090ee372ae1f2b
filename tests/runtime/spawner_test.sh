#!/usr/bin/env bash
# Agents forked from the pre-loaded spawner (--agent-start fork, the
# default) against exec'd ones (--agent-start exec), real processes over
# real DDS: the same result files; the spawner has one thread at every fork
# and the agents show their own command lines; a killed agent is replaced
# by a forked one; a killed spawner is said, restarted, and the run completes
# with the same results. (Malformed control messages: atc_runtime_unit_tests,
# RealSpawner.*.)
source "$(dirname "$0")/lib.sh"
DOMAIN=88
run() {  # run NAME ARGS...: a lockstep run of case B in $TMP/NAME
  local name=$1; shift
  "$SUPERVISOR" --case B --sims 1 --domain $DOMAIN --out "$TMP/$name" --quiet "$@" >"$TMP/$name.out" 2>&1
}
run_bg() {  # run_bg NAME ARGS... &: as run, its $! the supervisor's pid
  local name=$1; shift
  exec "$SUPERVISOR" --case B --sims 1 --domain $DOMAIN --out "$TMP/$name" --quiet "$@" >"$TMP/$name.out" 2>&1
}
same_results() {  # same_results A B: the result files equal
  for f in simulations.csv aircraft.csv separation_violations.log; do
    if diff <(body "$TMP/$1/$f") <(body "$TMP/$2/$f") >"$TMP/diff"; then ok "$2: $f equals $1's"; else fail "$2: $f differs from $1's:"; head "$TMP/diff"; fi
  done
}

# 1. exec and fork, DA+DO with the shipped model: byte for byte the same.
run exec --policy da+do --seed 3 --agent-start exec || fail "exec run: exit $?"
grep -q "agent start: exec" "$TMP/exec.out" && ok "exec run exec'd its agents" || fail "exec run: $(grep 'agent start' "$TMP/exec.out")"
run_bg fork --policy da+do --seed 3 &
SUP=$!
STARTED_PIDS+=("$SUP")
LOG=$TMP/fork/logs/sim_0000_agents.log
spawner=""
for _ in $(seq 1 100); do
  spawner=$(grep -o 'agent spawner started (pid [0-9]*' "$TMP/fork.out" 2>/dev/null | grep -o '[0-9]*$')
  [ -n "$spawner" ] && grep -q 'started (pid' "$LOG" 2>/dev/null && break
  sleep 0.1
done
threads=$(awk '/^Threads:/ {print $2}' /proc/"$spawner"/status 2>/dev/null)
[ "$threads" = 1 ] && ok "spawner (pid $spawner) has 1 thread while agents run" || fail "spawner threads: '$threads'"
agent=$(grep -o 'aircraft_agent [0-9]*\.0: started (pid [0-9]*' "$LOG" | head -1)
apid=${agent##* }; aid=${agent#aircraft_agent }; aid=${aid%%.*}
tr '\0' ' ' </proc/"$apid"/cmdline 2>/dev/null | grep -q "aircraft_agent --aircraft-id $aid --incarnation 0 --sim-pid [0-9]* --case B " \
  && ok "forked agent $aid (pid $apid) shows its own command line" \
  || fail "agent $apid's command line: $(tr '\0' ' ' </proc/"$apid"/cmdline 2>/dev/null | head -c 200)"
parent=$(awk '/^PPid:/ {print $2}' /proc/"$apid"/status 2>/dev/null)
[ "$parent" = "$SUP" ] && ok "forked agent's parent is the supervisor (pid $SUP), not the spawner" \
  || fail "agent $apid's parent: $parent ($(cat /proc/"$parent"/comm 2>/dev/null)), supervisor $SUP"
wait "$SUP" || fail "fork run: exit $?"
grep -q "agent start: fork" "$TMP/fork.out" && ok "fork run forked its agents" || fail "fork run: $(grep 'agent start' "$TMP/fork.out")"
same_results exec fork
forks=$(grep -c 'forked agent .* from 1 thread' "$TMP/fork/logs/spawner.log")
[ "$forks" -eq 30 ] && ok "30 agents forked, each from a spawner of 1 thread" || fail "$forks forks from 1 thread: $(tail -3 "$TMP/fork/logs/spawner.log")"
grep -q "agent processes started: 30 (replacements: 0)" "$TMP/fork.out" && ok "30 agent processes" || fail "$(grep 'agent processes' "$TMP/fork.out")"
[ "$(grep -c ': cpu .* ms to the first decision' "$LOG")" -eq 30 ] && ok "every forked agent reported its CPU" || fail "CPU lines: $(grep -c ': cpu ' "$LOG")"

# 2. The spawner killed mid-run: said, restarted, nothing lost.
run exec_mvp --policy mvp --seed 5 --agent-start exec || fail "exec mvp run: exit $?"
run_bg killed --policy mvp --seed 5 &
SUP=$!
STARTED_PIDS+=("$SUP")
LOG=$TMP/killed/logs/sim_0000_agents.log
for _ in $(seq 1 300); do n=$(grep -c 'started (pid' "$LOG" 2>/dev/null); [ "${n:-0}" -ge 5 ] && break; sleep 0.1; done
spawner=$(grep -o 'agent spawner started (pid [0-9]*' "$TMP/killed.out" | grep -o '[0-9]*$')
kill -KILL "$spawner" && ok "killed the spawner (pid $spawner) after 5 agents" || fail "no spawner to kill"
wait "$SUP"; code=$?
[ "$code" -eq 0 ] && ok "the run completed" || { fail "supervisor exit $code"; tail -5 "$TMP/killed.out"; }
# "ended", or "ended before answering" if it was killed with a request in hand
grep -q "agent spawner (pid $spawner) [^:]*: killed by signal 9.*; restarting it" "$TMP/killed.out" \
  && ok "the spawner's death was said: $(grep -o "agent spawner (pid $spawner) [^:]*: killed by signal 9" "$TMP/killed.out")" \
  || fail "no death line: $(grep spawner "$TMP/killed.out")"
[ "$(grep -c 'agent spawner started (pid' "$TMP/killed.out")" -eq 2 ] && ok "a new spawner was started" || fail "spawners: $(grep -c 'spawner started' "$TMP/killed.out")"
grep -q "agent processes started: 30 (replacements: 0)" "$TMP/killed.out" && ok "no agent was lost" || fail "$(grep 'agent processes' "$TMP/killed.out")"
same_results exec_mvp killed

# 3. An agent killed while its aircraft flies is replaced, by a forked one.
run_bg kill_agent --policy mvp --seed 2 --agent-traces &
SUP=$!
STARTED_PIDS+=("$SUP")
LOG=$TMP/kill_agent/logs/sim_0000_agents.log
victim=""
for _ in $(seq 1 300); do
  victim=$(grep -o 'aircraft_agent 12\.0: started (pid [0-9]*' "$LOG" 2>/dev/null | grep -o '[0-9]*$')
  [ -n "$victim" ] && break
  sleep 0.1
done
TRACE=$TMP/kill_agent/logs/sim_0000_aircraft_012.0.trace.csv
for _ in $(seq 1 300); do [ "$(wc -l <"$TRACE" 2>/dev/null || echo 0)" -gt 3 ] && break; sleep 0.05; done
[ -n "$victim" ] && kill -KILL "$victim" && ok "killed agent 12 (pid $victim)" || fail "no agent 12 to kill"
wait "$SUP"; code=$?
[ "$code" -eq 0 ] && ok "the run completed" || fail "supervisor exit $code"
grep -q "agent of aircraft 12 (pid $victim) ended while its aircraft flies: killed by signal 9" "$TMP/kill_agent.out" \
  && ok "its death was seen (the supervisor is its parent)" || fail "no death line"
grep -q "forked agent 12.1, pid" "$TMP/kill_agent/logs/spawner.log" && grep -q "aircraft_agent 12\.1: started" "$LOG" \
  && ok "replacement 12.1 forked and started" || fail "no forked replacement"
[ -z "$(leftovers $DOMAIN)" ] && ok "no process left" || fail "processes left: $(leftovers $DOMAIN)"
finish
