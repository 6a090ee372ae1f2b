#!/usr/bin/env bash
# A simulation across three namespace hosts (launcher on each, supervisor on
# host 1, airspace_sim on host 2), once per discovery mode: multicast on the
# named interface, initial peers, and a discovery server. Agents run on every
# host and the result equals the in-process runner's; nothing is left.
source "$(dirname "$0")/lan_lib.sh"
"$RUNNER" --case B --policy baseline --aircraft 9 --sims 1 --seed 5 --out "$TMP/inproc" --quiet >/dev/null
octet=112
for disc in peers multicast server; do
  tag=$(lan_tag "${disc:0:1}")
  lan_start "$tag" 3 $octet "$disc" 112 "$TMP/lan_$disc" || { fail "$disc: LAN not started"; continue; }
  # One run with a longer step timeout: remote agents must be told the sweep-gap timeout that goes with it.
  timeout_args=(); [ "$disc" = peers ] && timeout_args=(--advisory-timeout 100)
  lan_supervisor --sim-host h2 --case B --policy baseline --aircraft 9 --sims 1 --seed 5 --out "$TMP/run_$disc" --quiet \
    "${timeout_args[@]}" >"$TMP/sup_$disc.out" 2>&1; code=$?
  [ "$code" -eq 0 ] && ok "$disc: supervisor finished" || { fail "$disc: supervisor exit $code"; tail -3 "$TMP/sup_$disc.out"; }
  if [ "$disc" = peers ]; then
    # 100 s step timeout + case B's 30 s first-sweep timeout, on the hosts without the simulator too.
    n=$(cat "$LAN_DIR"/hosts/h[13]/run_*/sim_0000_agents.log 2>/dev/null | grep -c 'first-sweep timeout 30 s, sweep-gap timeout 130 s')
    [ "$n" -gt 0 ] && ok "$disc: agents on h1 and h3 were given the sweep-gap timeout of a 100 s step timeout ($n)" \
      || fail "$disc: no agent of h1/h3 logs a 130 s sweep-gap timeout: $(cat "$LAN_DIR"/hosts/h[13]/run_*/sim_0000_agents.log 2>/dev/null | grep -m1 'started (pid')"
  fi
  lan_check_run "$disc" "$TMP/run_$disc" "$TMP/inproc"
  lan_stop
  [ "$(lan_namespaces_left "$tag")" -eq 0 ] && ok "$disc: LAN removed" || fail "$disc: namespaces left"
  octet=$((octet + 1))
done
[ -z "$(leftovers 112)" ] && ok "no process left" || fail "left: $(leftovers 112)"
finish
