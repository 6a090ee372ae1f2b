#!/usr/bin/env bash
# A distributed simulation across an N-host test LAN made of network
# namespaces on this machine (root): builds the LAN (netns_lan.sh), writes a
# QoS profile per host naming its address, starts a discovery server if
# asked, one atc_launcher per host, runs the supervisor on host 1 with
# airspace_sim on host 2 (--sim-host), and removes everything afterwards,
# also when something fails or on Ctrl-C.
#
#   deploy/lan/simulate_on_lan.sh --hosts 3 --discovery peers --out runs/lan -- --case B --policy da+do --sims 2
#
# Options (before --): --hosts N (default 3), --discovery multicast|peers|server
# (default peers), --loss P (percent on every host), --domain D (default 7),
# --tag TAG, --subnet-third-octet X, --out DIR (required), --secure KEYSTORE
# (default: a new keystore in OUT/lan/keystore for these hosts and aircraft
# 0..--aircraft-slots-1, default 100), --insecure (no DDS-Security). After --:
# supervisor options (scenario, policy, --sims, --seed, ...).
set -u
HERE=$(cd "$(dirname "$0")" && pwd)
source "$HERE/lan_lib.sh"
usage() { sed -n '2,18p' "$0" | sed 's/^# \{0,1\}//'; }
hosts=3 discovery=peers loss=0 domain=7 tag=s$RANDOM octet=$((RANDOM % 200 + 20)) out="" keystore="" insecure=0 slots=100
while [ $# -gt 0 ]; do
  case $1 in
    --hosts) hosts=$2; shift 2 ;;
    --discovery) discovery=$2; shift 2 ;;
    --loss) loss=$2; shift 2 ;;
    --domain) domain=$2; shift 2 ;;
    --tag) tag=$2; shift 2 ;;
    --subnet-third-octet) octet=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --secure) keystore=$2; shift 2 ;;
    --insecure) insecure=1; shift ;;
    --aircraft-slots) slots=$2; shift 2 ;;
    -h|--help) usage; exit 0 ;;
    --) shift; break ;;
    *) echo "simulate_on_lan.sh: unknown option '$1' (see --help)" >&2; exit 2 ;;
  esac
done
[ -n "$out" ] || { echo "simulate_on_lan.sh: --out DIR is required" >&2; exit 2; }
[[ $hosts =~ ^[0-9]+$ ]] && [ "$hosts" -ge 2 ] && [ "$hosts" -le 16 ] || { echo "simulate_on_lan.sh: --hosts must be 2..16" >&2; exit 2; }
[ "$(id -u)" -eq 0 ] || { echo "simulate_on_lan.sh: network namespaces need root" >&2; exit 2; }
mkdir -p "$out"
out=$(cd "$out" && pwd)
trap lan_stop EXIT
trap 'exit 130' INT TERM
if [ "$insecure" -eq 0 ]; then
  if [ -z "$keystore" ]; then
    keystore=$out/lan/keystore
    bash "$HERE/../security/make_keystore.sh" --out "$keystore" --force --aircraft "$slots" \
      --hosts "$(seq -s, -f 'h%g' 1 "$hosts")" >&2 || exit 2
  fi
  export LAN_KEYSTORE=$keystore
fi
lan_start "$tag" "$hosts" "$octet" "$discovery" "$domain" "$out/lan" || exit 2
if [ "$loss" != 0 ]; then
  for k in $(seq 1 "$hosts"); do bash "$LAN_SCRIPT" loss --tag "$tag" --host "$k" --percent "$loss" || exit 2; done
fi
lan_supervisor --sim-host h2 --out "$out" "$@"
code=$?
echo "simulate_on_lan.sh: supervisor exit $code; per-host process output in $out/lan/hosts/" >&2
exit $code
