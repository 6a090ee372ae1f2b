# Functions for a distributed run across a test LAN of network namespaces
# (netns_lan.sh): per-host QoS profiles, an optional discovery server, one
# atc_launcher per host, the supervisor on host 1, and teardown of all of
# it by PID. Sourced by simulate_on_lan.sh and the LAN tests.
#
#   lan_start TAG N OCTET DISCOVERY DOMAIN DIR   # DISCOVERY: multicast | peers | server
#   lan_supervisor [supervisor options...]        # on host 1, foreground
#   lan_stop                                       # always (trap)
# After lan_start: LAN_PROFILE[K], LAUNCHER_PID[K], LAN_ADDR[K], LAN_DIR.
# LAN_CAPACITY=N, LAN_QUOTA=N: each launcher's --capacity (default 40) and
# --quota per supervisor (default half the capacity); LAN_LAUNCHER_OPTS: more
# launcher options (split at spaces), e.g. "--orphan-grace 5".
# LAN_KEYSTORE=DIR (deploy/security/make_keystore.sh --hosts h1,h2,...) runs
# launchers and supervisor with --secure DIR; without it they run --insecure.

LAN_SRC=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
LAN_SCRIPT=$LAN_SRC/deploy/lan/netns_lan.sh
LAN_BUILD=${LAN_BUILD:-$LAN_SRC/build}
# The programs: this build's, or installed ones (LAN_BIN=/usr/bin).
LAN_LAUNCHER_BIN=${LAN_BIN:+$LAN_BIN/atc_launcher}
LAN_LAUNCHER_BIN=${LAN_LAUNCHER_BIN:-$LAN_BUILD/supervisor/atc_launcher}
LAN_SUPERVISOR_BIN=${LAN_BIN:+$LAN_BIN/supervisor}
LAN_SUPERVISOR_BIN=${LAN_SUPERVISOR_BIN:-$LAN_BUILD/supervisor/supervisor}
declare -a LAUNCHER_PID LAN_PROFILE LAN_ADDR
LAN_TAG="" LAN_DS_PID="" LAN_UP=0

lan_log() { echo "lan: $*" >&2; }
lan_security() { LAN_SECURITY=(--insecure); [ -n "${LAN_KEYSTORE:-}" ] && LAN_SECURITY=(--secure "$LAN_KEYSTORE"); }

lan_start() {
  LAN_TAG=$1; local n=$2 octet=$3 discovery=$4; LAN_DOMAIN=$5; LAN_DIR=$6
  LAN_HOSTS=$n
  mkdir -p "$LAN_DIR/profiles" "$LAN_DIR/hosts"
  bash "$LAN_SCRIPT" up --hosts "$n" --tag "$LAN_TAG" --subnet-third-octet "$octet" >/dev/null || return 2
  LAN_UP=1
  local k peers=""
  for k in $(seq 1 "$n"); do LAN_ADDR[$k]=10.201.$octet.$k; peers+="${peers:+,}${LAN_ADDR[$k]}"; done
  local disc
  case $discovery in
    multicast) disc=multicast ;;
    peers) disc=peers:$peers ;;
    server)
      disc=server:${LAN_ADDR[1]}:11811
      # The binary itself: the `fastdds discovery` wrapper leaves it running on
      # SIGTERM. Its own profile: UDP on host 1's address, no shared memory.
      python3 "$LAN_SRC/deploy/qos/make_profile.py" --server "${LAN_ADDR[1]}:11811" --out "$LAN_DIR/profiles/server.xml" || return 2
      bash "$LAN_SCRIPT" exec --tag "$LAN_TAG" --host 1 -- fast-discovery-server -x "$LAN_DIR/profiles/server.xml" \
        >"$LAN_DIR/discovery_server.log" 2>&1 &
      LAN_DS_PID=$! ;;
    *) lan_log "unknown discovery '$discovery' (multicast, peers, server)"; return 2 ;;
  esac
  for k in $(seq 1 "$n"); do
    LAN_PROFILE[$k]=$LAN_DIR/profiles/h$k.xml
    python3 "$LAN_SRC/deploy/qos/make_profile.py" --name "lan-h$k" --surveillance "${LAN_SURVEILLANCE:-clean}" \
      --transport lan --interface "${LAN_ADDR[$k]}" --discovery "$disc" --out "${LAN_PROFILE[$k]}" || return 2
  done
  lan_security
  for k in $(seq 1 "$n"); do
    bash "$LAN_SCRIPT" exec --tag "$LAN_TAG" --host "$k" -- "$LAN_LAUNCHER_BIN" --host "h$k" "${LAN_SECURITY[@]}" \
      --capacity "${LAN_CAPACITY:-40}" ${LAN_QUOTA:+--quota "$LAN_QUOTA"} ${LAN_LAUNCHER_OPTS:-} --domain "$LAN_DOMAIN" --qos "${LAN_PROFILE[$k]}" \
      --log-dir "$LAN_DIR/hosts/h$k" >"$LAN_DIR/launcher_h$k.log" 2>&1 &
    LAUNCHER_PID[$k]=$!
  done
  lan_log "$n hosts (10.201.$octet.1-$n, discovery $discovery, domain $LAN_DOMAIN), launchers ${LAUNCHER_PID[*]}"
}

# Runs the supervisor inside host 1's namespace, with host 1's profile.
lan_supervisor() {
  bash "$LAN_SCRIPT" exec --tag "$LAN_TAG" --host 1 -- "$LAN_SUPERVISOR_BIN" --domain "$LAN_DOMAIN" \
    --qos "${LAN_PROFILE[1]}" --hosts "$LAN_HOSTS" "${LAN_SECURITY[@]}" "$@"
}

# Host K's launcher is down (killed or stopped) or up.
lan_launcher_alive() { kill -0 "${LAUNCHER_PID[$1]}" 2>/dev/null; }

lan_stop() {
  local k
  for k in "${!LAUNCHER_PID[@]}"; do kill -TERM "${LAUNCHER_PID[$k]}" 2>/dev/null; done
  [ -n "$LAN_DS_PID" ] && kill -TERM "$LAN_DS_PID" 2>/dev/null
  for _ in $(seq 1 50); do
    local alive=0
    for k in "${!LAUNCHER_PID[@]}"; do kill -0 "${LAUNCHER_PID[$k]}" 2>/dev/null && alive=1; done
    [ "$alive" -eq 0 ] && break
    sleep 0.1
  done
  for k in "${!LAUNCHER_PID[@]}"; do kill -KILL "${LAUNCHER_PID[$k]}" 2>/dev/null; done
  [ -n "$LAN_DS_PID" ] && kill -KILL "$LAN_DS_PID" 2>/dev/null
  # down stops whatever else still runs in the namespaces, then deletes them.
  [ "$LAN_UP" -eq 1 ] && bash "$LAN_SCRIPT" down --tag "$LAN_TAG" >/dev/null
  LAN_UP=0
  LAUNCHER_PID=()
  LAN_DS_PID=""
}
