#!/usr/bin/env bash
# Makes a DDS-Security keystore for the runtime (one directory, SROS2-like):
#
#   KEYSTORE/public/identity_ca.cert.pem      the identity CAs every process trusts: the root
#                                             first, then the agent-minting CA of each host
#   KEYSTORE/public/permissions_ca.cert.pem   CA that signs governance and permissions
#   KEYSTORE/public/governance.xml, .p7s      one domain rule, signed
#   KEYSTORE/private/{identity,permissions}_ca.key.pem   the root keys: 0600, in a 0700 directory
#   KEYSTORE/enclaves/NAME/{cert.pem,key.pem,permissions.xml,permissions.p7s}
#   KEYSTORE/enclaves/{supervisor,launcher_H}/minting_ca.{cert,key}.pem   agent-minting CA
#   KEYSTORE/enclaves/aircraft_agent_N/permissions.{xml,p7s}              (and no key: minted)
#
# NAME is one identity per process kind (supervisor, airspace_sim, atc_view)
# and one per launcher host (launcher_H). Agents get theirs minted when they
# start (idl/wire/agent_minting.h): a fresh key and a certificate of a few
# hours from the minting CA of the supervisor or launcher that starts them,
# for subject CN=aircraft_agent_N,OU=agents,O=atc-doda, whose permissions
# (only aircraft N's advisory partition) are signed here, once per aircraft
# slot. A minting CA may only certify subjects under OU=agents,O=atc-doda.
#
#   deploy/security/make_keystore.sh --out KEYSTORE [--aircraft N] [--hosts h1,h2] \
#       [--protection SIGN|ENCRYPT] [--days D] [--minting-days D] [--premade-agents yes|no] \
#       [--agent-days D] [--force]
#   deploy/security/make_keystore.sh --out KEYSTORE --revoke NAME   # adds NAME to public/identity_crl.pem
#
# --premade-agents yes also makes a key and a certificate per aircraft slot
# (valid --agent-days), issued by the root, for agents started by hand or by
# an older launcher (default no: the supervisor and every launcher mint each
# agent's identity at start, and a long-lived key that exists can be stolen).
#
# Two root CAs, not one, both for an offline machine: a leaked identity-CA
# key lets an attacker pose as a process but never grant a role more than
# its document. The minting CAs are the only signing keys on the hosts, and
# can certify agents only (deploy/security/README.md, threat model).
set -euo pipefail

usage() { sed -n '2,/^[^#]/p' "$0" | grep '^#' | sed 's/^# \{0,1\}//'; }
die() { echo "make_keystore: $*" >&2; exit 2; }

OUT=""; REVOKE=""; AIRCRAFT=100; HOSTS=""; PROTECTION=ENCRYPT; DAYS=365; AGENT_DAYS=30; MINTING_DAYS=30; PREMADE=""; FORCE=0; EXTRA=""
while [ $# -gt 0 ]; do
  case "$1" in
    --out) OUT=${2:?--out needs a directory}; shift 2 ;;
    --aircraft) AIRCRAFT=${2:?}; shift 2 ;;
    --hosts) HOSTS=${2:?}; shift 2 ;;
    --protection) PROTECTION=${2:?}; shift 2 ;;
    --days) DAYS=${2:?}; shift 2 ;;
    --agent-days) AGENT_DAYS=${2:?}; shift 2 ;;
    --minting-days) MINTING_DAYS=${2:?}; shift 2 ;;
    --premade-agents) PREMADE=${2:?}; shift 2 ;;
    --extra) EXTRA=${2:?}; shift 2 ;;  # test identities: NAME:ROLE,... (ROLE: none = grants nothing)
    --force) FORCE=1; shift ;;
    --revoke) REVOKE=${2:?--revoke needs an identity name}; shift 2 ;;
    -h|--help) usage; exit 0 ;;
    *) die "unknown argument '$1' (see --help)" ;;
  esac
done
[ -n "$OUT" ] || die "--out KEYSTORE is required"
command -v openssl >/dev/null || die "openssl not found (apt-get install openssl)"

# The identity bundle every process trusts: the root identity CA first
# (Fast DDS names the CA by its first certificate), then the minting CA of
# every host not revoked. After a revocation every CA in it also carries its
# CRL: Fast DDS then checks each certificate against its issuer's CRL, and a
# minted certificate without one would be refused.
write_identity_bundle() {
  local b=$OUT/public/identity_ca.cert.pem.new m name
  openssl x509 -in "$OUT/private/identity_root_ca.cert.pem" >"$b"
  for m in "$OUT"/enclaves/*/minting_ca.cert.pem; do
    [ -f "$m" ] || continue
    name=$(basename "$(dirname "$m")")
    [ -f "$OUT/private/crl/revoked_$name" ] && continue
    openssl x509 -in "$m" >>"$b"
    if [ -f "$OUT/private/crl/minting_$name/crl.pem" ]; then cat "$OUT/private/crl/minting_$name/crl.pem" >>"$b"; fi
  done
  chmod 644 "$b"; mv "$b" "$OUT/public/identity_ca.cert.pem"
}
# `openssl ca` over a small database in private/crl/NAME: prints the options.
ca_db() {  # name key cert
  local db=$OUT/private/crl/$1
  mkdir -p "$db"
  [ -f "$db/index.txt" ] || : >"$db/index.txt"
  [ -f "$db/crlnumber" ] || echo 01 >"$db/crlnumber"
  printf '[ca]\ndefault_ca=id\n[id]\ndatabase=%s/index.txt\ncrlnumber=%s/crlnumber\ndefault_md=sha256\ndefault_crl_days=%s\n' \
    "$db" "$db" "$DAYS" >"$db/ca.cnf"
  echo "-config $db/ca.cnf -keyfile $2 -cert $3"
}

# Revocation: the identity CA's own small database (private/crl/) and the
# list every process reads (public/identity_crl.pem, checked before start
# and by Fast DDS in every handshake). Revoking a supervisor or launcher
# also takes its minting CA out of the bundle: what it minted is refused.
if [ -n "$REVOKE" ]; then
  cert=$OUT/enclaves/$REVOKE/cert.pem
  [ -f "$cert" ] || die "$cert: no such identity to revoke"
  [ -f "$OUT/private/identity_ca.key.pem" ] || die "$OUT/private/identity_ca.key.pem: the identity CA's key is needed to revoke"
  umask 077; mkdir -p "$OUT/private/crl"
  [ -f "$OUT/private/identity_root_ca.cert.pem" ] \
    || openssl x509 -in "$OUT/public/identity_ca.cert.pem" -out "$OUT/private/identity_root_ca.cert.pem"
  read -ra ca <<<"$(ca_db root "$OUT/private/identity_ca.key.pem" "$OUT/private/identity_root_ca.cert.pem")"
  openssl ca "${ca[@]}" -revoke "$cert" 2>/dev/null || die "openssl could not revoke $cert (revoked already?)"
  if [ -f "$OUT/enclaves/$REVOKE/minting_ca.cert.pem" ]; then
    openssl ca "${ca[@]}" -revoke "$OUT/enclaves/$REVOKE/minting_ca.cert.pem" 2>/dev/null || true
    : >"$OUT/private/crl/revoked_$REVOKE"
  fi
  openssl ca "${ca[@]}" -gencrl -out "$OUT/public/identity_crl.pem" 2>/dev/null || die "openssl could not write the CRL"
  chmod 644 "$OUT/public/identity_crl.pem"
  for m in "$OUT"/enclaves/*/minting_ca.cert.pem; do
    [ -f "$m" ] || continue
    name=$(basename "$(dirname "$m")")
    read -ra mca <<<"$(ca_db "minting_$name" "$(dirname "$m")/minting_ca.key.pem" "$m")"
    openssl ca "${mca[@]}" -gencrl -out "$OUT/private/crl/minting_$name/crl.pem" 2>/dev/null \
      || die "openssl could not write the CRL of the minting CA $m"
  done
  write_identity_bundle
  echo "revoked $REVOKE: $OUT/public/identity_crl.pem and identity_ca.cert.pem (copy both to every host)"
  exit 0
fi
[[ "$AIRCRAFT" =~ ^[0-9]+$ ]] && [ "$AIRCRAFT" -le 10000 ] || die "--aircraft must be 0..10000, got '$AIRCRAFT'"
[[ "$DAYS" =~ ^[1-9][0-9]*$ ]] || die "--days must be a positive integer, got '$DAYS'"
[[ "$AGENT_DAYS" =~ ^[1-9][0-9]*$ ]] || die "--agent-days must be a positive integer, got '$AGENT_DAYS'"
[[ "$MINTING_DAYS" =~ ^[1-9][0-9]*$ ]] || die "--minting-days must be a positive integer, got '$MINTING_DAYS'"
[ -n "$PREMADE" ] || PREMADE=no
case "$PREMADE" in yes|no) ;; *) die "--premade-agents must be yes or no, got '$PREMADE'" ;; esac
case "$PROTECTION" in SIGN|ENCRYPT) ;; *) die "--protection must be SIGN or ENCRYPT, got '$PROTECTION'" ;; esac
if [ -e "$OUT" ] && [ -n "$(ls -A "$OUT" 2>/dev/null)" ]; then
  [ "$FORCE" -eq 1 ] || die "$OUT exists and is not empty: not overwritten (give --force to replace it)"
  rm -rf "$OUT"
fi

umask 077
mkdir -p "$OUT/public" "$OUT/private" "$OUT/enclaves"
chmod 755 "$OUT" "$OUT/public" "$OUT/enclaves"
chmod 700 "$OUT/private"
ORG="atc-doda"
NOW=$(date -u -d "-1 hour" +%Y-%m-%dT%H:%M:%S)  # an hour back: hosts whose clocks differ a little
until_days() { date -u -d "+$1 days" +%Y-%m-%dT%H:%M:%S; }

# A self-signed ECDSA P-256 CA.
make_ca() {  # name
  openssl ecparam -name prime256v1 -genkey -noout -out "$OUT/private/$1.key.pem" 2>/dev/null
  openssl req -new -x509 -sha256 -days "$DAYS" -key "$OUT/private/$1.key.pem" -subj "/O=$ORG/CN=$ORG $1" \
    -addext basicConstraints=critical,CA:TRUE -addext keyUsage=critical,keyCertSign,cRLSign,digitalSignature \
    -out "$OUT/public/$1.cert.pem"
  chmod 600 "$OUT/private/$1.key.pem"; chmod 644 "$OUT/public/$1.cert.pem"
}
make_ca identity_ca
cp "$OUT/public/identity_ca.cert.pem" "$OUT/private/identity_root_ca.cert.pem"  # the bundle replaces the public one
make_ca permissions_ca

# S/MIME-signs a document with the permissions CA (what Access-Permissions checks).
sign() {  # xml p7s
  openssl smime -sign -text -in "$1" -out "$2" -signer "$OUT/public/permissions_ca.cert.pem" \
    -inkey "$OUT/private/permissions_ca.key.pem"
  chmod 644 "$1" "$2"
}

# Governance: nobody unauthenticated joins; discovery, liveliness and every
# topic's submessages are protected by $PROTECTION; the launch and roster
# topics (small, rare, they start processes) are always encrypted.
topic_rule() {  # expression kind
  cat <<EOF
        <topic_rule>
          <topic_expression>$1</topic_expression>
          <enable_discovery_protection>true</enable_discovery_protection>
          <enable_liveliness_protection>true</enable_liveliness_protection>
          <enable_read_access_control>true</enable_read_access_control>
          <enable_write_access_control>true</enable_write_access_control>
          <metadata_protection_kind>$2</metadata_protection_kind>
          <data_protection_kind>NONE</data_protection_kind>
        </topic_rule>
EOF
}
{
  cat <<EOF
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      <domains><id_range><min>0</min><max>230</max></id_range></domains>
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>$PROTECTION</discovery_protection_kind>
      <liveliness_protection_kind>$PROTECTION</liveliness_protection_kind>
      <rtps_protection_kind>NONE</rtps_protection_kind>
      <topic_access_rules>
EOF
  for t in atc/launch_request atc/agent_roster atc/host_announce atc/launch_status; do topic_rule "$t" ENCRYPT; done
  topic_rule '*' "$PROTECTION"
  cat <<EOF
      </topic_access_rules>
    </domain_rule>
  </domain_access_rules>
</dds>
EOF
} >"$OUT/public/governance.xml"
sign "$OUT/public/governance.xml" "$OUT/public/governance.p7s"

# Topics each role publishes and subscribes (least privilege, README.md).
# An entry TOPIC@PARTITION limits it to that partition.
role_topics() {  # role -> "publish|subscribe"
  case "$1" in
    supervisor) echo "atc/launch_request atc/agent_roster|atc/aircraft_lifecycle atc/separation_event atc/sim_clock atc/speed_advisory@aircraft_* atc/radar_sweep atc/host_announce@host_* atc/launch_status@host_*" ;;
    airspace_sim) echo "atc/radar_sweep atc/aircraft_state atc/sim_clock atc/aircraft_lifecycle atc/separation_event|atc/speed_advisory@aircraft_* atc/agent_roster" ;;
    aircraft_agent_*) echo "atc/speed_advisory@aircraft_${1#aircraft_agent_}|atc/radar_sweep" ;;
    launcher_*) echo "atc/host_announce@host_${1#launcher_} atc/launch_status@host_${1#launcher_}|atc/launch_request" ;;
    observer) echo "|atc/aircraft_state atc/sim_clock" ;;
    atc_view) echo "|atc/radar_sweep atc/separation_event atc/aircraft_lifecycle atc/sim_clock" ;;
    none) echo "|" ;;
    *) die "unknown role $1" ;;
  esac
}
criteria() {  # "topic[@partition] ..."
  local t
  for t in $1; do
    echo "          <topics><topic>${t%@*}</topic></topics>"
    if [[ "$t" == *@* ]]; then echo "          <partitions><partition>${t#*@}</partition></partitions>"; fi
  done
}
# A key and a certificate of the root identity CA.
make_identity() {  # name days subject
  local dir="$OUT/enclaves/$1"
  mkdir -p "$dir"; chmod 700 "$dir"
  openssl ecparam -name prime256v1 -genkey -noout -out "$dir/key.pem" 2>/dev/null
  openssl req -new -sha256 -key "$dir/key.pem" -subj "$3" -out "$dir/cert.csr"
  openssl x509 -req -sha256 -days "$2" -in "$dir/cert.csr" -CA "$OUT/private/identity_root_ca.cert.pem" \
    -CAkey "$OUT/private/identity_ca.key.pem" -set_serial "0x$(openssl rand -hex 8)" -out "$dir/cert.pem" 2>/dev/null
  rm -f "$dir/cert.csr"
  chmod 600 "$dir/key.pem"; chmod 644 "$dir/cert.pem"
}
# The signed permissions document of one identity: its role's topics only.
make_permissions() {  # name role days subject-in-RFC-2253-order
  local dir="$OUT/enclaves/$1" spec pub sub
  mkdir -p "$dir"
  spec=$(role_topics "$2"); pub=${spec%%|*}; sub=${spec#*|}
  {
    cat <<EOF
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="omg_shared_ca_permissions.xsd">
  <permissions>
    <grant name="$1">
      <subject_name>$4</subject_name>
      <validity><not_before>$NOW</not_before><not_after>$(until_days "$3")</not_after></validity>
      <allow_rule>
        <domains><id_range><min>0</min><max>230</max></id_range></domains>
EOF
    for t in $pub; do echo "        <publish>"; criteria "$t"; echo "        </publish>"; done
    for t in $sub; do echo "        <subscribe>"; criteria "$t"; echo "        </subscribe>"; done
    cat <<EOF
      </allow_rule>
      <default>DENY</default>
    </grant>
  </permissions>
</dds>
EOF
  } >"$dir/permissions.xml"
  sign "$dir/permissions.xml" "$dir/permissions.p7s"
  chmod 755 "$dir"  # a key inside stays 0600; the rest is public
}
make_enclave() {  # name role days
  make_identity "$1" "$3" "/O=$ORG/CN=$1"
  make_permissions "$1" "$2" "$3" "CN=$1,O=$ORG"
}
# The agent-minting CA of the process that starts agents (supervisor,
# launcher_H), issued by the root identity CA. It may certify only subjects
# under OU=agents,O=atc-doda (name constraints, which OpenSSL checks in
# every handshake), so its key, which has to live on that host, mints agents
# and nothing else; and what an agent may do is in its aircraft slot's
# permissions, signed here with the offline permissions CA.
make_minting_ca() {  # enclave
  local dir="$OUT/enclaves/$1"
  openssl ecparam -name prime256v1 -genkey -noout -out "$dir/minting_ca.key.pem" 2>/dev/null
  chmod 600 "$dir/minting_ca.key.pem"
  openssl req -new -sha256 -key "$dir/minting_ca.key.pem" -subj "/O=$ORG/OU=minting/CN=agent minting CA of $1" \
    -out "$dir/minting_ca.csr"
  printf '%s\n' "basicConstraints=critical,CA:TRUE,pathlen:0" "keyUsage=critical,keyCertSign,cRLSign" \
    "nameConstraints=critical,permitted;dirName:agents_dn" "subjectKeyIdentifier=hash" \
    "authorityKeyIdentifier=keyid" "[agents_dn]" "O=$ORG" "OU=agents" >"$dir/minting_ca.ext"
  openssl x509 -req -sha256 -days "$MINTING_DAYS" -in "$dir/minting_ca.csr" -CA "$OUT/private/identity_root_ca.cert.pem" \
    -CAkey "$OUT/private/identity_ca.key.pem" -set_serial "0x$(openssl rand -hex 8)" -extfile "$dir/minting_ca.ext" \
    -out "$dir/minting_ca.cert.pem" 2>/dev/null
  rm -f "$dir/minting_ca.csr" "$dir/minting_ca.ext"
  chmod 644 "$dir/minting_ca.cert.pem"
}

make_enclave supervisor supervisor "$DAYS"
make_minting_ca supervisor
make_enclave airspace_sim airspace_sim "$DAYS"
make_enclave atc_view atc_view "$DAYS"  # the live view: reads, publishes nothing
for ((n = 0; n < AIRCRAFT; ++n)); do
  a="aircraft_agent_$n"
  make_permissions "$a" "$a" "$AGENT_DAYS" "CN=$a,OU=agents,O=$ORG"
  if [ "$PREMADE" = yes ]; then make_identity "$a" "$AGENT_DAYS" "/O=$ORG/OU=agents/CN=$a"; chmod 755 "$OUT/enclaves/$a"; fi
done
IFS=, read -ra hs <<<"$HOSTS"
for h in "${hs[@]}"; do
  [[ "$h" =~ ^[A-Za-z0-9._-]+$ ]] || die "host name '$h' may hold only letters, digits, '.', '_', '-'"
  make_enclave "launcher_$h" "launcher_$h" "$DAYS"
  make_minting_ca "launcher_$h"
done
IFS=, read -ra xs <<<"$EXTRA"
for x in "${xs[@]}"; do make_enclave "${x%%:*}" "${x#*:}" "$DAYS"; done
write_identity_bundle
echo "keystore $OUT: identities $(ls "$OUT/enclaves" | wc -l), protection $PROTECTION," \
  "agents minted at start$([ "$PREMADE" = yes ] && echo ' (and pre-made)'), root CA keys in $OUT/private (keep them off the hosts)"
