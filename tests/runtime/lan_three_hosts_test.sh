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
  lan_supervisor --sim-host h2 --case B --policy baseline --aircraft 9 --sims 1 --seed 5 --out "$TMP/run_$disc" --quiet \
    >"$TMP/sup_$disc.out" 2>&1; code=$?
  [ "$code" -eq 0 ] && ok "$disc: supervisor finished" || { fail "$disc: supervisor exit $code"; tail -3 "$TMP/sup_$disc.out"; }
  lan_check_run "$disc" "$TMP/run_$disc" "$TMP/inproc"
  lan_stop
  [ "$(lan_namespaces_left "$tag")" -eq 0 ] && ok "$disc: LAN removed" || fail "$disc: namespaces left"
  octet=$((octet + 1))
done
[ -z "$(leftovers 112)" ] && ok "no process left" || fail "left: $(leftovers 112)"
finish
