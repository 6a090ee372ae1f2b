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
  grep -q "started airspace_sim" "$LAN_DIR/launcher_h2.log" && ok "$disc: airspace_sim ran on h2" || fail "$disc: no airspace_sim on h2"
  counts=""
  for k in 1 2 3; do counts+=" h$k:$(lan_keys_on $k | wc -l)"; done
  ! echo "$counts" | grep -q ':0' && ok "$disc: agents on every host ($counts )" || fail "$disc: agents per host$counts"
  cmp -s <(body "$TMP/run_$disc/aircraft.csv") <(body "$TMP/inproc/aircraft.csv") && ok "$disc: equals the in-process run" \
    || fail "$disc: result differs from the in-process run"
  lan_stop
  [ "$(lan_namespaces_left "$tag")" -eq 0 ] && ok "$disc: LAN removed" || fail "$disc: namespaces left"
  octet=$((octet + 1))
done
[ -z "$(leftovers 112)" ] && ok "no process left" || fail "left: $(leftovers 112)"
finish
