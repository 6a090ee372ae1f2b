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
# Namespaces of the tag still present (must be none after lan_stop).
lan_namespaces_left() { ip netns list | grep -c "atc-$1-"; }
