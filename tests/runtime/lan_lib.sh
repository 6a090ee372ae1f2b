# Helpers for the tests on a namespace LAN (deploy/lan): lib.sh's, plus the
# LAN's launchers and namespaces, stopped by PID and removed on any exit.
# Root only: a test exits 77 (skipped) otherwise.
ATC_TEST_OWN_NETNS=1  # it builds its own namespaces (deploy/lan)
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
lan_skip() { echo "skipped: $*"; trap - EXIT; rm -rf "$TMP"; exit 77; }
[ "$(id -u)" -eq 0 ] || lan_skip "network namespaces need root"
unshare -n -m true 2>/dev/null || lan_skip "cannot create network and mount namespaces here"
for c in ip nft python3; do command -v "$c" >/dev/null || lan_skip "'$c' not installed"; done
LAN_BUILD=$BUILD
source "$(dirname "${BASH_SOURCE[0]}")/../../deploy/lan/lan_lib.sh"
lan_cleanup() { lan_stop; cleanup; }
trap lan_cleanup EXIT
trap "exit 143" TERM
trap "exit 130" INT
# A fresh tag per LAN of a test run.
lan_tag() { echo "t$1$$" | cut -c1-8; }
# What host K's launcher started: "aircraft.incarnation" keys.
lan_keys_on() { grep -o 'started aircraft_agent for run [0-9]*, key [0-9]*\.[0-9]*' "$LAN_DIR/launcher_h$1.log" 2>/dev/null | awk '{print $NF}'; }
# The checks of a 3-host run with the simulator on h2: LABEL, its result
# directory, the in-process result directory it must equal.
lan_check_run() {
  local counts="" k
  grep -q "started airspace_sim" "$LAN_DIR/launcher_h2.log" && ok "$1: airspace_sim ran on h2" || fail "$1: no airspace_sim on h2"
  for k in 1 2 3; do counts+=" h$k:$(lan_keys_on $k | wc -l)"; done
  ! echo "$counts" | grep -q ':0' && ok "$1: agents on every host ($counts )" || fail "$1: agents per host$counts"
  # Each launcher forks its agents from its spawner, and never gave it up for exec.
  local forked=0
  for k in 1 2 3; do
    grep -q 'agent start: fork, from a spawner' "$LAN_DIR/launcher_h$k.log" 2>/dev/null \
      && ! grep -q "agents are exec'd from now on" "$LAN_DIR/launcher_h$k.log" && forked=$((forked + 1))
  done
  [ "$forked" = 3 ] && ok "$1: every launcher forks its agents from a spawner" || fail "$1: $forked of 3 launchers fork"
  cmp -s <(body "$2/aircraft.csv") <(body "$3/aircraft.csv") && ok "$1: equals the in-process run" \
    || fail "$1: result differs from the in-process run"
}
# Namespaces of the tag still present (must be none after lan_stop).
lan_namespaces_left() { ip netns list | grep -c "atc-$1-"; }
