#!/usr/bin/env bash
# deploy/lan/netns_lan.sh (no DDS): a 3-host test LAN from network
# namespaces. Unicast and SPDP-style multicast reach the other hosts, no route
# leads out, every host has its own empty /dev/shm, `exec` hands back CMD's
# own PID, nftables loss (partial, 100%, 0%) works per host, errors are clear,
# and `down` and `run` (also when its command fails or it gets SIGTERM) leave
# no namespace, interface, process or state directory. Needs root: exits 77
# (skipped) otherwise. An optional first argument (the build dir) is ignored.
set -u
HERE=$(cd "$(dirname "$0")" && pwd)
LAN=$(cd "$HERE/../../deploy/lan" && pwd)/netns_lan.sh

skip() { echo "SKIP: $*"; exit 77; }
[ "$(id -u)" -eq 0 ] || skip "needs root (network namespaces)"
for c in ip nft unshare python3; do command -v "$c" >/dev/null 2>&1 || skip "'$c' not installed"; done
unshare -n true 2>/dev/null || skip "cannot create a network namespace here"

source "$HERE/check.sh"

PY=$(python3 -c 'import sys; print(sys.executable)')  # not the pyenv shim: faster
RND=$(tr -dc 'a-z0-9' </dev/urandom | head -c 6)
TAG=t$RND       # 7 characters
RTAG=${TAG}r    # for `run` (8)
TMP=$(mktemp -d "${TMPDIR:-/tmp}/atc-lan-test.XXXXXX")
STARTED_PIDS=()
cleanup() {
  for p in "${STARTED_PIDS[@]}"; do kill -KILL "$p" 2>/dev/null; done
  "$LAN" down --tag "$TAG" >/dev/null 2>&1
  "$LAN" down --tag "$RTAG" >/dev/null 2>&1
  rm -rf "$TMP"
}
trap cleanup EXIT
trap 'exit 130' INT
trap 'exit 143' TERM

# ICMP echo (no ping here), UDP send and receive, multicast join.
cat >"$TMP/probe.py" <<'EOF'
import os, socket, struct, sys, time

def csum(b):
    if len(b) % 2: b += b"\0"
    s = sum(struct.unpack("!%dH" % (len(b) // 2), b))
    s = (s >> 16) + (s & 0xffff); s += s >> 16
    return ~s & 0xffff

def ping(dst, timeout=3.0):
    s = socket.socket(socket.AF_INET, socket.SOCK_RAW, socket.IPPROTO_ICMP)
    ident = os.getpid() & 0xffff
    hdr = struct.pack("!BBHHH", 8, 0, 0, ident, 1) + b"atc-lan"
    pkt = hdr[:2] + struct.pack("!H", csum(hdr)) + hdr[4:]
    s.sendto(pkt, (dst, 0))
    end = time.time() + timeout
    while time.time() < end:
        s.settimeout(max(0.01, end - time.time()))
        try: data, addr = s.recvfrom(2048)
        except socket.timeout: break
        ihl = (data[0] & 0x0f) * 4
        t, _, _, i, _ = struct.unpack("!BBHHH", data[ihl:ihl + 8])
        if t == 0 and i == ident and addr[0] == dst: return 0
    return 1

def recv(bind, port, timeout, ready, group=None, iface=None, idle=0.5):
    # Counts datagrams: until `timeout`, or `idle` s after the last one.
    s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    s.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
    s.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 1 << 20)
    s.bind((bind, port))
    if group:
        s.setsockopt(socket.IPPROTO_IP, socket.IP_ADD_MEMBERSHIP,
                     socket.inet_aton(group) + socket.inet_aton(iface))
    open(ready, "w").close()
    n, end = 0, time.time() + timeout
    while True:
        left = end - time.time()
        if n: left = min(left, idle)
        if left <= 0: break
        s.settimeout(left)
        try: s.recvfrom(2048); n += 1
        except socket.timeout: break
    print(n)

def send(src, dst, port, count, interval):
    s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    s.bind((src, 0))
    if dst.startswith("239."):
        s.setsockopt(socket.IPPROTO_IP, socket.IP_MULTICAST_IF, socket.inet_aton(src))
        s.setsockopt(socket.IPPROTO_IP, socket.IP_MULTICAST_TTL, 1)
    for i in range(count):
        try: s.sendto(b"atc-lan %d" % i, (dst, port))
        except OSError: pass  # EPERM: dropped by nftables on output
        if interval: time.sleep(interval)

cmd, a = sys.argv[1], sys.argv[2:]
if cmd == "ping": sys.exit(ping(a[0]))
if cmd == "recv": recv(a[0], int(a[1]), float(a[2]), a[3], *(a[4:6] if len(a) > 4 else []))
if cmd == "send": send(a[0], a[1], int(a[2]), int(a[3]), float(a[4]))
EOF

NET=10.201.0
lanexec() { local k=$1; shift; "$LAN" exec --tag "$TAG" --host "$k" -- "$@"; }
# udp_count FROM_HOST TO_HOST COUNT [INTERVAL] [TO_ADDR]: datagrams host TO_HOST
# received of COUNT that FROM_HOST sent to it.
udp_count() {
  local from=$1 to=$2 count=$3 interval=${4:-0.02} dst=${5:-$NET.$2} ready=$TMP/ready.$RANDOM rp
  local bind=$dst
  [[ "$dst" == 239.* ]] && bind=0.0.0.0
  [ "$dst" = 127.0.0.1 ] && bind=127.0.0.1
  lanexec "$to" "$PY" "$TMP/probe.py" recv "$bind" 9000 "${RECV_TIMEOUT:-10}" "$ready" >"$ready.out" 2>&1 &
  rp=$!
  for _ in $(seq 1 600); do [ -e "$ready" ] && break; sleep 0.05; done
  local src=$NET.$from
  [ "$dst" = 127.0.0.1 ] && src=127.0.0.1
  lanexec "$from" "$PY" "$TMP/probe.py" send "$src" "$dst" 9000 "$count" "$interval"
  wait "$rp"
  cat "$ready.out"
}
# mcast_count FROM TO COUNT: multicast 239.255.0.1:7400 sent from FROM, received on TO.
mcast_count() {
  local from=$1 to=$2 count=$3 ready=$TMP/mready.$RANDOM rp
  lanexec "$to" "$PY" "$TMP/probe.py" recv 239.255.0.1 7400 10 "$ready" 239.255.0.1 "$NET.$to" >"$ready.out" 2>&1 &
  rp=$!
  for _ in $(seq 1 600); do [ -e "$ready" ] && break; sleep 0.05; done
  lanexec "$from" "$PY" "$TMP/probe.py" send "$NET.$from" 239.255.0.1 7400 "$count" 0.02
  wait "$rp"
  cat "$ready.out"
}
links() { ip -o link show | awk -F': ' '{print $2}' | sort; }
our_namespaces() { ip netns list | awk '{print $1}' | grep -E "^atc-($TAG|$RTAG)-" ; }

links_before=$(links)

# ---- errors
"$LAN" frobnicate >"$TMP/e.out" 2>&1; code=$?
[ "$code" -eq 2 ] && grep -q "unknown subcommand 'frobnicate'" "$TMP/e.out" && ok "unknown subcommand: exit 2, named" || fail "unknown subcommand: exit $code, $(cat "$TMP/e.out")"
for n in 0 17 x; do
  "$LAN" up --hosts "$n" --tag "$TAG" >"$TMP/e.out" 2>&1; code=$?
  [ "$code" -eq 2 ] && grep -q -- "--hosts '$n': must be 1..16" "$TMP/e.out" || fail "--hosts $n: exit $code, $(cat "$TMP/e.out")"
done
ok "bad --hosts refused"
"$LAN" up --hosts 2 --tag "Bad-Tag" >"$TMP/e.out" 2>&1; code=$?
[ "$code" -eq 2 ] && grep -q "\[a-z0-9\]" "$TMP/e.out" && ok "bad tag refused" || fail "bad tag: exit $code"
"$LAN" up --hosts 2 --tag "abcdefghi" >/dev/null 2>&1 && fail "9-character tag accepted" || ok "9-character tag refused"
if command -v setpriv >/dev/null; then
  setpriv --reuid=65534 --regid=65534 --clear-groups "$LAN" up --hosts 2 --tag "$TAG" >"$TMP/e.out" 2>&1; code=$?
  [ "$code" -eq 2 ] && grep -q "must run as root" "$TMP/e.out" && ok "not root: refused" || fail "not root: exit $code, $(cat "$TMP/e.out")"
fi
"$LAN" --help | grep -q "netns_lan.sh run" && ok "--help" || fail "--help"
[ -z "$(our_namespaces)" ] && [ ! -e "/tmp/atc-lan-$TAG" ] && ok "refused commands made nothing" || fail "refused commands left $(our_namespaces)"

# ---- up
if "$LAN" up --hosts 3 --tag "$TAG" >"$TMP/up.out" 2>&1; then ok "up 3 hosts (tag $TAG)"; else fail "up: $(cat "$TMP/up.out")"; finish; fi
[ "$(our_namespaces | sort | tr '\n' ' ')" = "atc-$TAG-br atc-$TAG-h1 atc-$TAG-h2 atc-$TAG-h3 " ] && ok "namespaces atc-$TAG-{br,h1,h2,h3}" || fail "namespaces: $(our_namespaces)"
[ -d "/tmp/atc-lan-$TAG" ] && ok "state dir /tmp/atc-lan-$TAG" || fail "no state dir"
[ "$(links)" = "$links_before" ] && ok "no interface added to the machine's namespace" || fail "machine's interfaces changed: $(diff <(echo "$links_before") <(links))"
"$LAN" up --hosts 2 --tag "$TAG" >"$TMP/e.out" 2>&1; code=$?
[ "$code" -eq 2 ] && grep -q "in use" "$TMP/e.out" && ok "tag in use: refused" || fail "tag in use: exit $code, $(cat "$TMP/e.out")"
[ "$(our_namespaces | wc -l)" -eq 4 ] && ip -n "atc-$TAG-h2" -4 addr show eth0 | grep -q "$NET.2/24" && ok "refused up left the LAN intact" || fail "refused up damaged the LAN"
ip -n "atc-$TAG-h2" -4 -o addr | grep -v ' lo ' | grep -q "inet $NET.2/24" && ok "h2 eth0 = $NET.2/24" || fail "h2 address: $(ip -n "atc-$TAG-h2" -4 -o addr)"
ip -n "atc-$TAG-br" -d link show br0 | grep -q "mcast_snooping 0" && ok "bridge mcast_snooping 0" || fail "bridge snooping on"
ip -n "atc-$TAG-h1" route get 192.0.2.1 >/dev/null 2>&1 && fail "h1 has a route out of the LAN" || ok "no route out of the LAN (192.0.2.1 unreachable from h1)"
[ -z "$(ip -n "atc-$TAG-h1" route show default)" ] && ok "no default route" || fail "default route in h1"

# ---- exec: $! is CMD itself, inside the host's namespace
"$LAN" exec --tag "$TAG" --host 2 -- sleep 100 &
SP=$!
STARTED_PIDS+=("$SP")
comm=""
for _ in $(seq 1 400); do comm=$(cat /proc/$SP/comm 2>/dev/null); [ "$comm" = sleep ] && break; sleep 0.05; done
[ "$comm" = sleep ] && ok "exec ... & : \$! is CMD's PID (comm sleep)" || fail "exec: /proc/\$!/comm is '$comm'"
[ "$(ip netns identify "$SP")" = "atc-$TAG-h2" ] && ok "exec'd process is in atc-$TAG-h2" || fail "exec'd process in '$(ip netns identify "$SP")'"
out=$(lanexec 1 echo hello 2>&1)
[ "$out" = hello ] && ok "exec prints nothing of its own" || fail "exec output: '$out'"
lanexec 1 sh -c 'exit 7'; code=$?
[ "$code" -eq 7 ] && ok "exec returns CMD's status" || fail "exec status $code"

# ---- reachability
for k in 2 3; do
  lanexec 1 "$PY" "$TMP/probe.py" ping "$NET.$k" && ok "h1 pings $NET.$k" || fail "h1 cannot ping $NET.$k"
done
n=$(udp_count 1 2 5); [ "${n:-0}" -ge 1 ] && ok "UDP h1 -> h2 ($n/5)" || fail "UDP h1 -> h2: $n"
n=$(mcast_count 1 3 5); [ "${n:-0}" -ge 1 ] && ok "multicast 239.255.0.1:7400 h1 -> h3 ($n/5)" || fail "multicast h1 -> h3: $n"

# ---- /dev/shm: private and empty per host
probe=atc_lan_probe_$TAG
shm1=$(lanexec 1 sh -c "ls -A /dev/shm; touch /dev/shm/$probe; ls -A /dev/shm")
[ "$shm1" = "$probe" ] && ok "h1: /dev/shm empty, then holds its own file" || fail "h1 /dev/shm: '$shm1'"
shm2=$(lanexec 2 ls -A /dev/shm)
[ -z "$shm2" ] && ok "h2: /dev/shm empty (h1's file not visible)" || fail "h2 /dev/shm: '$shm2'"
[ ! -e "/dev/shm/$probe" ] && ok "the machine's /dev/shm does not see it" || fail "/dev/shm/$probe on the machine"
lanexec 3 sh -c "grep -q ' /dev/shm tmpfs' /proc/self/mounts" && ok "h3: /dev/shm is a tmpfs" || fail "h3: no tmpfs on /dev/shm"

# ---- loss
"$LAN" loss --tag "$TAG" --host 2 --percent 50 || fail "loss 50"
n=$(udp_count 1 2 300 0.002)
[ "${n:-0}" -ge 100 ] && [ "${n:-0}" -le 200 ] && ok "50% loss on h2: $n/300 arrived" || fail "50% loss on h2: $n/300 arrived"
"$LAN" loss --tag "$TAG" --host 2 --percent 100 || fail "loss 100"
n=$(RECV_TIMEOUT=1.5 udp_count 1 2 20); [ "${n:-1}" -eq 0 ] && ok "100% on h2: UDP h1 -> h2 blocked" || fail "100% on h2: $n/20 arrived"
n=$(RECV_TIMEOUT=1.5 udp_count 2 3 20); [ "${n:-1}" -eq 0 ] && ok "100% on h2: UDP h2 -> h3 blocked" || fail "100% on h2: h2 -> h3 $n/20"
n=$(udp_count 1 3 5); [ "${n:-0}" -ge 1 ] && ok "100% on h2: h1 -> h3 unaffected" || fail "h1 -> h3 during h2 partition: $n"
n=$(udp_count 2 2 5 0.02 127.0.0.1); [ "${n:-0}" -eq 5 ] && ok "100% on h2: h2's own loopback unaffected" || fail "h2 loopback during partition: $n/5"
"$LAN" loss --tag "$TAG" --host 2 --percent 0 || fail "loss 0"
n=$(udp_count 1 2 5); [ "${n:-0}" -eq 5 ] && ok "0% on h2: UDP h1 -> h2 restored" || fail "0% on h2: $n/5"
ip netns exec "atc-$TAG-h2" nft list tables | grep -q atc_lan && fail "loss 0 left the nft table" || ok "loss 0 removed the nft table"
"$LAN" loss --tag "$TAG" --host 4 --percent 5 >/dev/null 2>&1 && fail "loss on host 4 of 3 accepted" || ok "loss --host 4 refused"
"$LAN" loss --tag "$TAG" --host 1 --percent 101 >/dev/null 2>&1 && fail "101% accepted" || ok "101% refused"
# Delay: netem if the kernel has it, else a clear refusal.
"$LAN" loss --tag "$TAG" --host 1 --delay 20 --jitter 5 >"$TMP/d.out" 2>&1; code=$?
if [ "$code" -eq 0 ]; then
  ip netns exec "atc-$TAG-h1" tc qdisc show dev eth0 | grep -q netem && ok "--delay: netem on h1 eth0" || fail "--delay: no netem qdisc"
  "$LAN" loss --tag "$TAG" --host 1 --delay 0 || fail "--delay 0"
else
  [ "$code" -eq 2 ] && grep -q "netem" "$TMP/d.out" && ok "--delay without netem: refused, names netem" || fail "--delay: exit $code, $(cat "$TMP/d.out")"
fi

# ---- down
"$LAN" exec --tag "$TAG" --host 3 -- sleep 100 &
SP3=$!
STARTED_PIDS+=("$SP3")
for _ in $(seq 1 400); do [ "$(cat /proc/$SP3/comm 2>/dev/null)" = sleep ] && break; sleep 0.05; done
"$LAN" down --tag "$TAG" && ok "down" || fail "down exit $?"
{ wait "$SP"; wait "$SP3"; } 2>/dev/null
! kill -0 "$SP" 2>/dev/null && ! kill -0 "$SP3" 2>/dev/null && ok "down stopped the processes in the hosts" || fail "processes survived down"
[ -z "$(our_namespaces)" ] && ok "no namespace left" || fail "namespaces left: $(our_namespaces)"
[ ! -e "/tmp/atc-lan-$TAG" ] && ok "state dir removed" || fail "state dir left"
"$LAN" down --tag "$TAG" && ok "down again: idempotent" || fail "second down exit $?"

# ---- run: always cleans up
"$LAN" run --hosts 2 --tag "$RTAG" -- false; code=$?
[ "$code" -ne 0 ] && ok "run -- false exits $code" || fail "run -- false exited 0"
[ -z "$(our_namespaces)" ] && [ ! -e "/tmp/atc-lan-$RTAG" ] && ok "failed run left nothing" || fail "failed run left $(our_namespaces)"
# A controller that places a process with exec and checks the environment.
"$LAN" run --hosts 2 --tag "$RTAG" --loss 1 -- bash -c '
  "$ATC_LAN" exec --tag "$ATC_LAN_TAG" --host 2 -- sleep 100 &
  echo $! >"'"$TMP"'/run_child"
  [ "$ATC_LAN_HOSTS" = 2 ] && [ "$ATC_LAN_SUBNET" = 10.201.0 ] && ip netns list | grep -q "^atc-$ATC_LAN_TAG-h2"' ; code=$?
[ "$code" -eq 0 ] && ok "run: controller ran with ATC_LAN_* set" || fail "run: exit $code"
rc_pid=$(cat "$TMP/run_child" 2>/dev/null)
# SIGTERM'd by run's cleanup; under load it may take a moment to die.
for _ in $(seq 1 100); do [ -n "$rc_pid" ] && ! [ -e "/proc/$rc_pid/ns/net" ] && break; sleep 0.05; done
[ -n "$rc_pid" ] && ! [ -e "/proc/$rc_pid/ns/net" ] && ok "run: the process it placed is gone" || fail "run: placed process $rc_pid survived"
[ -z "$(our_namespaces)" ] && [ ! -e "/tmp/atc-lan-$RTAG" ] && ok "successful run left nothing" || fail "run left $(our_namespaces)"
# SIGTERM to run while its command runs: the command, what it started on the
# machine and what it placed in a host all end.
"$LAN" run --hosts 2 --tag "$RTAG" -- bash -c '
  "$ATC_LAN" exec --tag "$ATC_LAN_TAG" --host 1 -- sleep 100 &
  echo $! >"'"$TMP"'/term_placed"
  sleep 60 &
  echo $! >"'"$TMP"'/term_local"
  wait' >/dev/null 2>&1 &
RP=$!
STARTED_PIDS+=("$RP")
# The run's pids file too: read before it is written, the command's PID is
# empty (seen once under load).
for _ in $(seq 1 600); do [ -s "$TMP/term_local" ] && [ -s "$TMP/term_placed" ] && [ -s "/tmp/atc-lan-$RTAG/pids" ] && break; sleep 0.05; done
run_cmd=$(head -1 "/tmp/atc-lan-$RTAG/pids" 2>/dev/null)
placed=$(cat "$TMP/term_placed" 2>/dev/null); local_child=$(cat "$TMP/term_local" 2>/dev/null)
for _ in $(seq 1 400); do [ "$(cat /proc/$placed/comm 2>/dev/null)" = sleep ] && break; sleep 0.05; done
kill -TERM "$RP"
{ wait "$RP"; } 2>/dev/null; code=$?
[ "$code" -eq 143 ] && ok "run: SIGTERM -> exit 143" || fail "run: SIGTERM -> exit $code"
[ -z "$(our_namespaces)" ] && [ ! -e "/tmp/atc-lan-$RTAG" ] && ok "SIGTERM'd run left nothing" || fail "SIGTERM'd run left $(our_namespaces)"
gone() { [ -n "$1" ] && ! [ -e "/proc/$1/ns/net" ]; }
gone "$run_cmd" && gone "$local_child" && gone "$placed" && ok "SIGTERM'd run stopped its command ($run_cmd), its child ($local_child) and the placed process ($placed)" \
  || fail "after SIGTERM: command $run_cmd, child $local_child, placed $placed (empty or still running)"
for p in "$run_cmd" "$local_child" "$placed"; do [ -n "$p" ] && STARTED_PIDS+=("$p"); done

# ---- nothing left on the machine
[ "$(links)" = "$links_before" ] && ok "machine's interfaces as before" || fail "interfaces differ: $(diff <(echo "$links_before") <(links))"
compgen -G "/dev/shm/*$TAG*" >/dev/null && fail "/dev/shm holds a $TAG entry" || ok "nothing of ours in /dev/shm"
compgen -G "/tmp/atc-lan-$TAG*" >/dev/null && fail "state dirs left in /tmp" || ok "no state dir in /tmp"
finish
