#!/usr/bin/env bash
# A test LAN of N hosts on this machine, made of network namespaces (root).
# Run with --help for the documentation.
set -u

PROG=netns_lan.sh
SELF=$(readlink -f "$0")
STATE_ROOT=/tmp
MAX_HOSTS=16

usage() {
  cat <<'EOF'
netns_lan.sh: a test LAN of N hosts on this machine, made of network
namespaces (root). Nothing outside the namespaces it creates is touched: no
interface, address, route or firewall rule of the machine changes.

Usage:
  netns_lan.sh up    --hosts N --tag TAG [--subnet-third-octet X]
  netns_lan.sh down  --tag TAG
  netns_lan.sh exec  --tag TAG --host K -- CMD [ARG...]
  netns_lan.sh loss  --tag TAG --host K|all [--percent P] [--delay MS [--jitter MS]]
  netns_lan.sh run   --hosts N [--tag TAG] [--subnet-third-octet X]
                     [--loss P] [--delay MS [--jitter MS]] -- CMD [ARG...]
  netns_lan.sh --help

Subcommands:
  up     Creates the LAN named TAG (fails if TAG is in use).
  down   Stops every process inside TAG's namespaces (TERM, then KILL after
         3 s), deletes the namespaces (and with them every interface and
         nftables rule in them) and the state directory. Idempotent: a TAG
         that does not exist is not an error.
  exec   Runs CMD inside host K's namespace with a private, empty /dev/shm
         (a fresh tmpfs in a private mount namespace). Prints nothing of its
         own. The chain ip netns exec -> unshare -> sh -> CMD is all exec, so
         the PID of `netns_lan.sh exec ... &` ($!) is CMD's PID. Every process
         CMD starts shares that /dev/shm; a second exec on the same host gets
         another one (start one launcher per host). CMD sees
         ATC_LAN_TAG, ATC_LAN_HOST (K) and ATC_LAN_ADDR (its IP address).
  loss   Packet loss on host K (or every host): P% of the UDP packets
         leaving host K through eth0 and P% of those arriving through eth0
         are dropped (nftables table `inet atc_lan` in K's namespace,
         hooks input and output, `numgen random mod 1000 < 10*P`). P has at
         most one decimal (0.1% steps). P=0 removes the rule; P=100 is a
         partition of K from the LAN (every UDP packet on eth0 dropped;
         processes on K still reach each other over lo). Between two hosts
         with loss p and q, a packet is lost with 1-(1-p)(1-q).
         --delay/--jitter (milliseconds) use tc netem on eth0 when the kernel
         has sch_netem; without it they are refused with an error (nftables
         cannot delay). --delay 0 removes the delay.
  run    up, then CMD on the machine itself (the controller: CMD places
         processes on hosts with `"$ATC_LAN" exec --tag "$ATC_LAN_TAG"
         --host K -- ...`), then down, always: also when CMD fails, and on
         Ctrl-C or SIGTERM (CMD gets SIGTERM, then everything is removed).
         Exits with CMD's status (130/143 on SIGINT/SIGTERM, 2 if the LAN
         could not be made). --loss/--delay/--jitter apply to every host
         before CMD starts. TAG defaults to a random one. CMD sees
         ATC_LAN (this script), ATC_LAN_TAG, ATC_LAN_HOSTS (N) and
         ATC_LAN_SUBNET (e.g. 10.201.0).

Options:
  --hosts N                 1..16
  --tag TAG                 1-8 characters [a-z0-9]; only in namespace names
  --host K                  1..N (1-based)
  --subnet-third-octet X    0..255 (default 0): hosts are 10.201.X.K/24, so
                            parallel LANs can be told apart by address
  --percent P, --loss P     0..100, one decimal at most

Topology (TAG t1, 3 hosts, X 0):
  namespace atc-t1-br : bridge br0 (mcast_snooping 0, so SPDP multicast
                        floods to every port), ports v1 v2 v3, no address
  namespace atc-t1-hK : lo up; eth0 = 10.201.0.K/24 (veth, peer vK on br0),
                        multicast on, route 224.0.0.0/4 dev eth0, IPv6 off;
                        no default route: no way out of the LAN
  state directory     : /tmp/atc-lan-t1/ (hosts, subnet, namespaces, pids);
                        down removes it

Examples:
  netns_lan.sh up --hosts 3 --tag demo
  netns_lan.sh exec --tag demo --host 2 -- python3 -m http.server --bind 10.201.0.2 &
  netns_lan.sh loss --tag demo --host 2 --percent 5       # 5% loss on host 2
  netns_lan.sh loss --tag demo --host 2 --percent 100     # partition host 2
  netns_lan.sh loss --tag demo --host 2 --percent 0       # heal
  netns_lan.sh down --tag demo

  # Three hosts, one atc_launcher on each, the supervisor on host 1:
  netns_lan.sh run --hosts 3 --loss 1 -- bash -c '
    for k in 1 2 3; do
      deploy/qos/make_profile.py --name lan --transport lan \
        --interface 10.201.0.$k --discovery multicast --out /tmp/lan-h$k.xml
      "$ATC_LAN" exec --tag "$ATC_LAN_TAG" --host $k -- build/supervisor/atc_launcher \
        --host h$k --capacity 64 --domain 0 --qos /tmp/lan-h$k.xml --log-dir /tmp/lan-logs/h$k &
    done
    "$ATC_LAN" exec --tag "$ATC_LAN_TAG" --host 1 -- build/supervisor/supervisor \
      --hosts 3 --sim-host h1 --case B --policy da+do --sims 5 --domain 0 \
      --qos /tmp/lan-h1.xml --out runs/lan3'
  (options of the supervisor: build/supervisor/supervisor --help)

Needs root, ip (iproute2), nft (nftables), unshare (util-linux); tc only for
--delay. Exit status 2 on a usage or setup error.
EOF
}

die() { echo "$PROG: error: $*" >&2; exit 2; }
note() { echo "$PROG: $*" >&2; }

need_root() { [ "$(id -u)" -eq 0 ] || die "must run as root (network namespaces need CAP_SYS_ADMIN and CAP_NET_ADMIN)"; }
need_cmds() {
  local c
  for c in "$@"; do
    command -v "$c" >/dev/null 2>&1 || die "'$c' not found (install: ip -> iproute2, nft -> nftables, unshare -> util-linux, tc -> iproute2)"
  done
}

check_tag() {
  [ -n "$1" ] || die "--tag TAG is required"
  [[ "$1" =~ ^[a-z0-9]{1,8}$ ]] || die "--tag '$1': 1 to 8 characters, [a-z0-9] only"
}
check_hosts() {
  [ -n "$1" ] || die "--hosts N is required"
  [[ "$1" =~ ^[0-9]+$ ]] && [ "$1" -ge 1 ] && [ "$1" -le "$MAX_HOSTS" ] || die "--hosts '$1': must be 1..$MAX_HOSTS"
}
check_octet() {
  [[ "$1" =~ ^[0-9]{1,3}$ ]] && [ "$1" -le 255 ] || die "--subnet-third-octet '$1': must be 0..255"
}
# Percent with at most one decimal -> per mille, in PERMILLE.
PERMILLE=""
permille() {
  [[ "$1" =~ ^([0-9]{1,3})(\.([0-9]))?$ ]] || die "loss '$1': a percentage 0..100 with at most one decimal"
  PERMILLE=$((10#${BASH_REMATCH[1]} * 10 + 10#${BASH_REMATCH[3]:-0}))
  [ "$PERMILLE" -le 1000 ] || die "loss '$1': must be 0..100"
}
check_ms() {
  [[ "$2" =~ ^[0-9]+(\.[0-9]+)?$ ]] || die "$1 '$2': milliseconds (a number >= 0)"
}

state_dir() { echo "$STATE_ROOT/atc-lan-$1"; }
ns_br() { echo "atc-$1-br"; }
ns_host() { echo "atc-$1-h$2"; }
ns_exists() { [ -e "/run/netns/$1" ]; }
# Namespaces of TAG: the state file's list and whatever `ip netns list` shows.
tag_namespaces() {
  local tag=$1 sd
  sd=$(state_dir "$tag")
  {
    [ -f "$sd/namespaces" ] && cat "$sd/namespaces"
    ip netns list 2>/dev/null | awk '{print $1}'
  } | grep -E "^atc-$tag-(br|h[0-9]+)$" | sort -u
}

# ---------------------------------------------------------------- options
HOSTS="" TAG="" HOST="" PERCENT="" DELAY="" JITTER="" OCTET=0 CMD=()
parse() {
  local sub=$1; shift
  while [ $# -gt 0 ]; do
    case "$1" in
      --hosts) [ $# -ge 2 ] || die "$1 needs a value"; HOSTS=$2; shift 2 ;;
      --tag) [ $# -ge 2 ] || die "$1 needs a value"; TAG=$2; shift 2 ;;
      --host) [ $# -ge 2 ] || die "$1 needs a value"; HOST=$2; shift 2 ;;
      --percent | --loss) [ $# -ge 2 ] || die "$1 needs a value"; PERCENT=$2; shift 2 ;;
      --delay) [ $# -ge 2 ] || die "$1 needs a value"; DELAY=$2; shift 2 ;;
      --jitter) [ $# -ge 2 ] || die "$1 needs a value"; JITTER=$2; shift 2 ;;
      --subnet-third-octet) [ $# -ge 2 ] || die "$1 needs a value"; OCTET=$2; shift 2 ;;
      -h | --help) usage; exit 0 ;;
      --) shift; CMD=("$@"); break ;;
      *) die "$sub: unknown argument '$1' (see $PROG --help)" ;;
    esac
  done
  local allowed
  case "$sub" in
    up) allowed="--hosts --tag --subnet-third-octet" ;;
    down) allowed="--tag" ;;
    exec) allowed="--tag --host --" ;;
    loss) allowed="--tag --host --percent --loss --delay --jitter" ;;
    run) allowed="--hosts --tag --subnet-third-octet --percent --loss --delay --jitter --" ;;
  esac
  [ -z "$HOSTS" ] || [[ " $allowed " == *" --hosts "* ]] || die "$sub: --hosts does not apply"
  [ -z "$HOST" ] || [[ " $allowed " == *" --host "* ]] || die "$sub: --host does not apply"
  [ -z "$PERCENT$DELAY$JITTER" ] || [[ " $allowed " == *" --delay "* ]] || die "$sub: --percent/--loss/--delay/--jitter do not apply"
  [ "$OCTET" = 0 ] || [[ " $allowed " == *" --subnet-third-octet "* ]] || die "$sub: --subnet-third-octet does not apply"
  [ ${#CMD[@]} -eq 0 ] || [[ " $allowed " == *" -- "* ]] || die "$sub: takes no command"
  check_octet "$OCTET"
  OCTET=$((10#$OCTET))
  [ -z "$DELAY" ] || check_ms --delay "$DELAY"
  [ -z "$JITTER" ] || check_ms --jitter "$JITTER"
  [ -z "$JITTER" ] || [ -n "$DELAY" ] || die "--jitter needs --delay"
}

# ---------------------------------------------------------------- down
# Stops every process in TAG's namespaces, deletes them and the state dir.
do_down() {
  local tag=$1 sd nss ns p pids=() alive=() i
  sd=$(state_dir "$tag")
  nss=$(tag_namespaces "$tag")
  for ns in $nss; do
    ns_exists "$ns" || continue
    for p in $(ip netns pids "$ns" 2>/dev/null); do [ "$p" != $$ ] && pids+=("$p"); done
  done
  # PIDs exec recorded: inside one of our namespaces, or still on their way
  # in (netns_lan.sh exec, then ip netns exec, both carrying the tag). An
  # exec that records itself after this read sees the closing mark and stops.
  if [ -d "$sd" ]; then
    : >"$sd/closing"
    [ -f "$sd/pids" ] && while read -r p; do
      [[ "$p" =~ ^[0-9]+$ ]] && [ "$p" != $$ ] && [ -e "/proc/$p" ] || continue
      if ip netns identify "$p" 2>/dev/null | tr ' ' '\n' | grep -qxF -f <(echo "$nss") 2>/dev/null ||
        tr '\0' '\n' 2>/dev/null <"/proc/$p/environ" | grep -qx "ATC_LAN_TAG=$tag" ||
        tr '\0' ' ' 2>/dev/null <"/proc/$p/cmdline" | grep -qE "(netns_lan\.sh exec .*--tag $tag( |$)|ip netns exec atc-$tag-h[0-9]+ )"; then
        pids+=("$p")
      fi
    done <"$sd/pids"
  fi
  if [ ${#pids[@]} -gt 0 ]; then
    kill -TERM "${pids[@]}" 2>/dev/null
    for ((i = 0; i < 30; i++)); do
      alive=()
      for p in "${pids[@]}"; do kill -0 "$p" 2>/dev/null && [ -e "/proc/$p/ns/net" ] && alive+=("$p"); done
      [ ${#alive[@]} -eq 0 ] && break
      sleep 0.1
    done
    for ns in $nss; do
      ns_exists "$ns" || continue
      for p in $(ip netns pids "$ns" 2>/dev/null); do [ "$p" != $$ ] && kill -KILL "$p" 2>/dev/null; done
    done
    for p in "${pids[@]}"; do kill -KILL "$p" 2>/dev/null; done
  fi
  # Hosts first, the bridge last (deleting a namespace deletes its veth ends,
  # and with them their peers).
  for ns in $(echo "$nss" | grep -v -- '-br$') $(echo "$nss" | grep -- '-br$'); do
    ns_exists "$ns" || continue
    ip netns del "$ns" 2>/dev/null || note "could not delete namespace $ns"
  done
  rm -rf "$sd"
  local left
  left=$(tag_namespaces "$tag" | while read -r ns; do ns_exists "$ns" && echo "$ns"; done)
  [ -z "$left" ] || { note "namespaces left: $left"; return 1; }
  return 0
}

# ---------------------------------------------------------------- up
UP_TAG=""  # set while up is in progress: its failure removes what it made
up_failed() { [ -n "$UP_TAG" ] && do_down "$UP_TAG" >/dev/null 2>&1; UP_TAG=""; }

# Runs a setup step; on failure removes everything and says which step.
step() {
  local out
  if ! out=$("$@" 2>&1); then
    up_failed
    die "setup failed: '$*': $out"
  fi
}

# IPv6 off in a namespace (the profiles are IPv4): no router solicitations,
# MLD or DAD chatter on the LAN. Set before the interfaces come in.
NO_IPV6='for f in /proc/sys/net/ipv6/conf/all/disable_ipv6 /proc/sys/net/ipv6/conf/default/disable_ipv6; do [ -w $f ] && echo 1 >$f; done; true'

do_up() {
  local tag=$1 n=$2 octet=$3 sd br k h
  sd=$(state_dir "$tag")
  br=$(ns_br "$tag")
  [ -z "$(tag_namespaces "$tag" | while read -r ns; do ns_exists "$ns" && echo "$ns"; done)" ] ||
    die "tag '$tag' is in use (namespaces $(tag_namespaces "$tag" | tr '\n' ' ')); '$PROG down --tag $tag' removes them"
  mkdir "$sd" 2>/dev/null || die "tag '$tag' is in use ($sd exists); '$PROG down --tag $tag' removes it"
  UP_TAG=$tag
  echo "$n" >"$sd/hosts"
  echo "10.201.$octet" >"$sd/subnet"
  : >"$sd/pids"
  echo "$br" >>"$sd/namespaces"
  step ip netns add "$br"
  step ip netns exec "$br" sh -c "$NO_IPV6"
  step ip -n "$br" link set lo up
  step ip -n "$br" link add br0 type bridge stp_state 0 mcast_snooping 0
  step ip -n "$br" link set br0 up
  for ((k = 1; k <= n; k++)); do
    h=$(ns_host "$tag" "$k")
    echo "$h" >>"$sd/namespaces"
    step ip netns add "$h"
    # Created in the bridge namespace with its peer directly in the host's:
    # neither end ever exists in the machine's own namespace.
    step ip -n "$br" link add "v$k" type veth peer name eth0 netns "$h"
    step ip -n "$br" link set "v$k" master br0
    step ip -n "$br" link set "v$k" up
    step ip netns exec "$h" sh -c "$NO_IPV6"
    step ip -n "$h" link set lo up
    step ip -n "$h" link set eth0 multicast on
    step ip -n "$h" addr add "10.201.$octet.$k/24" dev eth0
    step ip -n "$h" link set eth0 up
    step ip -n "$h" route add 224.0.0.0/4 dev eth0
  done
  UP_TAG=""
}

# ---------------------------------------------------------------- loss
# Sets HOST_NSS to the namespaces of host K (or of every host): no command
# substitution, so that a bad value stops the script.
HOST_NSS=()
host_namespaces() {  # tag host|all
  local tag=$1 host=$2 sd n k
  sd=$(state_dir "$tag")
  [ -f "$sd/hosts" ] || die "no LAN with tag '$tag' (no $sd; '$PROG up' makes one)"
  n=$(cat "$sd/hosts")
  HOST_NSS=()
  if [ "$host" = all ]; then
    for ((k = 1; k <= n; k++)); do HOST_NSS+=("$(ns_host "$tag" "$k")"); done
  else
    [[ "$host" =~ ^[0-9]+$ ]] && [ "$host" -ge 1 ] && [ "$host" -le "$n" ] || die "--host '$host': must be 1..$n or all"
    HOST_NSS=("$(ns_host "$tag" "$host")")
  fi
  for k in "${HOST_NSS[@]}"; do ns_exists "$k" || die "namespace $k does not exist ('$PROG down --tag $tag' clears a half-removed LAN)"; done
}

set_loss() {  # ns permille
  local ns=$1 pm=$2 match rules out
  if [ "$pm" -ge 1000 ]; then match="meta l4proto udp"; else match="meta l4proto udp numgen random mod 1000 < $pm"; fi
  if [ "$pm" -eq 0 ]; then
    rules=""
  else
    rules="table inet atc_lan {
  chain input { type filter hook input priority 0; policy accept; iifname \"eth0\" $match drop; }
  chain output { type filter hook output priority 0; policy accept; oifname \"eth0\" $match drop; }
}"
  fi
  # One transaction: the old rule goes and the new one comes at once.
  out=$(printf 'add table inet atc_lan\ndelete table inet atc_lan\n%s\n' "$rules" | ip netns exec "$ns" nft -f - 2>&1) ||
    die "nft in $ns failed: $out"
}

set_delay() {  # ns delay_ms jitter_ms
  local ns=$1 d=$2 j=${3:-0} out
  if [ "$d" = 0 ] || [ "$d" = 0.0 ]; then
    [ "$j" = 0 ] || die "--jitter needs a --delay above 0"
    ip netns exec "$ns" tc qdisc del dev eth0 root >/dev/null 2>&1
    return 0
  fi
  command -v tc >/dev/null 2>&1 || die "--delay/--jitter need tc (iproute2) and the kernel's netem qdisc; tc is not installed"
  if ! out=$(ip netns exec "$ns" tc qdisc replace dev eth0 root netem delay "${d}ms" "${j}ms" 2>&1); then
    die "--delay/--jitter need the kernel's netem qdisc (module sch_netem), which this kernel does not have (tc: ${out//$'\n'/ }). Delay and jitter cannot be emulated here; packet loss (--percent/--loss, nftables) works without netem"
  fi
}

apply_impairments() {  # tag host|all
  local ns pm=""
  [ -z "$PERCENT" ] || { permille "$PERCENT"; pm=$PERMILLE; }
  host_namespaces "$1" "$2"
  for ns in "${HOST_NSS[@]}"; do
    [ -z "$pm" ] || set_loss "$ns" "$pm"
    [ -z "$DELAY" ] || set_delay "$ns" "$DELAY" "${JITTER:-0}"
  done
}

# ---------------------------------------------------------------- run
RUN_TAG="" RUN_CHILD="" RUN_DONE=0
# PID and every descendant of it (the controller's processes on this side).
process_tree() {
  ps -e -o pid=,ppid= | awk -v root="$1" '
    { parent[$1] = $2 }
    END { keep[root] = 1; changed = 1
          while (changed) { changed = 0
            for (p in parent) if (!(p in keep) && (parent[p] in keep)) { keep[p] = 1; changed = 1 } }
          for (p in keep) print p }'
}
run_cleanup() {
  [ "$RUN_DONE" = 1 ] && return
  RUN_DONE=1
  local tree=() p running
  # CMD and whatever it started here (what it placed in the hosts, down stops).
  if [ -n "$RUN_CHILD" ]; then
    mapfile -t tree < <(process_tree "$RUN_CHILD")
  fi
  if [ ${#tree[@]} -gt 0 ] && kill -TERM "${tree[@]}" 2>/dev/null; then
    for _ in $(seq 1 30); do
      running=0
      for p in "${tree[@]}"; do [ -e "/proc/$p/ns/net" ] && running=1; done
      [ "$running" = 0 ] && break
      sleep 0.1
    done
    kill -KILL "${tree[@]}" 2>/dev/null
  fi
  [ -n "$RUN_TAG" ] && do_down "$RUN_TAG"
}
run_signal() {
  note "signal $1: stopping and removing the LAN '$RUN_TAG'"
  run_cleanup
  exit "$2"
}

random_tag() {
  local t
  for _ in $(seq 1 20); do
    t="r$(tr -dc 'a-z0-9' </dev/urandom | head -c 6)"
    [ ! -e "$(state_dir "$t")" ] && ! ns_exists "$(ns_br "$t")" && { echo "$t"; return; }
  done
  die "could not pick a free random tag"
}

# ---------------------------------------------------------------- main
[ $# -ge 1 ] || { usage >&2; exit 2; }
SUB=$1; shift
case "$SUB" in
  -h | --help | help) usage; exit 0 ;;
  up | down | exec | loss | run) ;;
  *) die "unknown subcommand '$SUB' (up, down, exec, loss, run; see $PROG --help)" ;;
esac
parse "$SUB" "$@"
need_root

case "$SUB" in
  up)
    need_cmds ip nft unshare
    check_tag "$TAG"; check_hosts "$HOSTS"
    trap 'up_failed' EXIT
    trap 'up_failed; exit 130' INT
    trap 'up_failed; exit 143' TERM
    do_up "$TAG" "$HOSTS" "$OCTET"
    trap - EXIT INT TERM
    echo "test LAN '$TAG' up: $HOSTS host(s) on 10.201.$OCTET.0/24, bridge in namespace $(ns_br "$TAG")"
    for ((k = 1; k <= HOSTS; k++)); do echo "  host $k: namespace $(ns_host "$TAG" "$k"), eth0 10.201.$OCTET.$k"; done
    ;;
  down)
    need_cmds ip
    check_tag "$TAG"
    do_down "$TAG" || exit 1
    ;;
  exec)
    need_cmds ip unshare
    check_tag "$TAG"
    [ -n "$HOST" ] || die "exec: --host K is required"
    [ ${#CMD[@]} -gt 0 ] || die "exec: no command (exec --tag TAG --host K -- CMD ...)"
    [ "$HOST" != all ] || die "exec: --host must be one host"
    host_namespaces "$TAG" "$HOST"
    ns=${HOST_NSS[0]}
    sd=$(state_dir "$TAG")
    subnet=$(cat "$sd/subnet")
    export ATC_LAN_TAG=$TAG ATC_LAN_HOST=$HOST ATC_LAN_ADDR=$subnet.$HOST
    # This PID becomes CMD's (every step below execs): recorded for down,
    # which marks the LAN closing before it reads the record.
    echo $$ 2>/dev/null >>"$sd/pids" || die "no LAN with tag '$TAG' (being removed)"
    [ ! -e "$sd/closing" ] || die "the LAN '$TAG' is being removed"
    exec ip netns exec "$ns" unshare -m sh -c \
      'mount --make-rprivate / && mount -t tmpfs -o mode=1777 tmpfs /dev/shm || exit 125; exec "$@"' sh "${CMD[@]}"
    ;;
  loss)
    need_cmds ip nft
    check_tag "$TAG"
    [ -n "$HOST" ] || die "loss: --host K|all is required"
    [ -n "$PERCENT$DELAY" ] || die "loss: give --percent P (and/or --delay MS)"
    apply_impairments "$TAG" "$HOST"
    ;;
  run)
    need_cmds ip nft unshare
    check_hosts "$HOSTS"
    [ ${#CMD[@]} -gt 0 ] || die "run: no command (run --hosts N -- CMD ...)"
    if [ -n "$TAG" ]; then check_tag "$TAG"; else TAG=$(random_tag) || exit 2; fi
    [ -z "$PERCENT" ] || permille "$PERCENT"
    trap 'run_cleanup' EXIT
    trap 'run_signal INT 130' INT
    trap 'run_signal TERM 143' TERM
    RUN_TAG=$TAG
    # up's own errors exit 2 through die; the EXIT trap removes the rest.
    if [ -e "$(state_dir "$TAG")" ] || [ -n "$(tag_namespaces "$TAG")" ]; then RUN_TAG=""; fi
    do_up "$TAG" "$HOSTS" "$OCTET"
    RUN_TAG=$TAG
    [ -z "$PERCENT$DELAY" ] || apply_impairments "$TAG" all
    export ATC_LAN=$SELF ATC_LAN_TAG=$TAG ATC_LAN_HOSTS=$HOSTS ATC_LAN_SUBNET="10.201.$OCTET"
    # In the background (stdin kept) so that a signal to this script is
    # handled at once, not after CMD ends.
    "${CMD[@]}" <&0 &
    RUN_CHILD=$!
    echo "$RUN_CHILD" >>"$(state_dir "$TAG")/pids"
    wait "$RUN_CHILD"
    rc=$?
    RUN_CHILD=""
    run_cleanup || { [ "$rc" -ne 0 ] || rc=1; }
    exit "$rc"
    ;;
esac
