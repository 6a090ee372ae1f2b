#!/usr/bin/env bash
# Makes a DDS-Security keystore for the runtime (one directory, SROS2-like):
#
#   KEYSTORE/public/identity_ca.cert.pem      CA of every process identity
#   KEYSTORE/public/permissions_ca.cert.pem   CA that signs governance and permissions
#   KEYSTORE/public/governance.xml, .p7s      one domain rule, signed
#   KEYSTORE/private/{identity,permissions}_ca.key.pem   0600, in a 0700 directory
#   KEYSTORE/enclaves/NAME/{cert.pem,key.pem,permissions.xml,permissions.p7s}
#
# NAME is one identity per process kind (supervisor, airspace_sim), one per
# aircraft slot (aircraft_agent_N: only it may advise aircraft N) and one per
# launcher host (launcher_H). Every enclave's key is 0600 in a 0700 directory.
#
#   deploy/security/make_keystore.sh --out KEYSTORE [--aircraft N] [--hosts h1,h2] \
#       [--protection SIGN|ENCRYPT] [--days D] [--agent-days D] [--force]
#   deploy/security/make_keystore.sh --out KEYSTORE --revoke NAME   # adds NAME to public/identity_crl.pem
#
# Two CAs, not one: the identity CA's key is used whenever a host or an
# aircraft slot is added; the permissions CA's key only when the policy
# changes, so it can be kept offline, and a leaked identity-CA key lets an
# attacker pose as a process but never grant a role more than its document.
set -euo pipefail

usage() { sed -n '2,20p' "$0" | sed 's/^# \{0,1\}//'; }
die() { echo "make_keystore: $*" >&2; exit 2; }

OUT=""; REVOKE=""; AIRCRAFT=100; HOSTS=""; PROTECTION=ENCRYPT; DAYS=365; AGENT_DAYS=30; FORCE=0; EXTRA=""
while [ $# -gt 0 ]; do
  case "$1" in
    --out) OUT=${2:?--out needs a directory}; shift 2 ;;
    --aircraft) AIRCRAFT=${2:?}; shift 2 ;;
    --hosts) HOSTS=${2:?}; shift 2 ;;
    --protection) PROTECTION=${2:?}; shift 2 ;;
    --days) DAYS=${2:?}; shift 2 ;;
    --agent-days) AGENT_DAYS=${2:?}; shift 2 ;;
    --extra) EXTRA=${2:?}; shift 2 ;;  # test identities: NAME:ROLE,... (ROLE: none = grants nothing)
    --force) FORCE=1; shift ;;
    --revoke) REVOKE=${2:?--revoke needs an identity name}; shift 2 ;;
    -h|--help) usage; exit 0 ;;
    *) die "unknown argument '$1' (see --help)" ;;
  esac
done
[ -n "$OUT" ] || die "--out KEYSTORE is required"
command -v openssl >/dev/null || die "openssl not found (apt-get install openssl)"

# Revocation: the identity CA's own small database (private/crl/) and the
# list every process reads (public/identity_crl.pem, checked before start
# and by Fast DDS in every handshake).
if [ -n "$REVOKE" ]; then
  cert=$OUT/enclaves/$REVOKE/cert.pem
  [ -f "$cert" ] || die "$cert: no such identity to revoke"
  [ -f "$OUT/private/identity_ca.key.pem" ] || die "$OUT/private/identity_ca.key.pem: the identity CA's key is needed to revoke"
  db=$OUT/private/crl
  umask 077; mkdir -p "$db"
  [ -f "$db/index.txt" ] || : >"$db/index.txt"
  [ -f "$db/crlnumber" ] || echo 01 >"$db/crlnumber"
  printf '[ca]\ndefault_ca=id\n[id]\ndatabase=%s/index.txt\ncrlnumber=%s/crlnumber\ndefault_md=sha256\ndefault_crl_days=%s\n' \
    "$db" "$db" "$DAYS" >"$db/ca.cnf"
  ca=(-config "$db/ca.cnf" -keyfile "$OUT/private/identity_ca.key.pem" -cert "$OUT/public/identity_ca.cert.pem")
  openssl ca "${ca[@]}" -revoke "$cert" 2>/dev/null || die "openssl could not revoke $cert (revoked already?)"
  openssl ca "${ca[@]}" -gencrl -out "$OUT/public/identity_crl.pem" 2>/dev/null || die "openssl could not write the CRL"
  chmod 644 "$OUT/public/identity_crl.pem"
  echo "revoked $REVOKE: $OUT/public/identity_crl.pem (copy it to every host)"
  exit 0
fi
[[ "$AIRCRAFT" =~ ^[0-9]+$ ]] && [ "$AIRCRAFT" -le 10000 ] || die "--aircraft must be 0..10000, got '$AIRCRAFT'"
[[ "$DAYS" =~ ^[1-9][0-9]*$ ]] || die "--days must be a positive integer, got '$DAYS'"
[[ "$AGENT_DAYS" =~ ^[1-9][0-9]*$ ]] || die "--agent-days must be a positive integer, got '$AGENT_DAYS'"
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
make_enclave() {  # name role days
  local dir="$OUT/enclaves/$1" spec pub sub
  mkdir -p "$dir"; chmod 700 "$dir"
  openssl ecparam -name prime256v1 -genkey -noout -out "$dir/key.pem" 2>/dev/null
  openssl req -new -sha256 -key "$dir/key.pem" -subj "/O=$ORG/CN=$1" -out "$dir/cert.csr"
  openssl x509 -req -sha256 -days "$3" -in "$dir/cert.csr" -CA "$OUT/public/identity_ca.cert.pem" \
    -CAkey "$OUT/private/identity_ca.key.pem" -set_serial "0x$(openssl rand -hex 8)" -out "$dir/cert.pem" 2>/dev/null
  rm -f "$dir/cert.csr"
  chmod 600 "$dir/key.pem"; chmod 644 "$dir/cert.pem"
  spec=$(role_topics "$2"); pub=${spec%%|*}; sub=${spec#*|}
  {
    cat <<EOF
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="omg_shared_ca_permissions.xsd">
  <permissions>
    <grant name="$1">
      <subject_name>CN=$1,O=$ORG</subject_name>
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
  chmod 755 "$dir"  # the key inside stays 0600; the rest is public
}

make_enclave supervisor supervisor "$DAYS"
make_enclave airspace_sim airspace_sim "$DAYS"
make_enclave atc_view atc_view "$DAYS"  # the live view: reads, publishes nothing
for ((n = 0; n < AIRCRAFT; ++n)); do make_enclave "aircraft_agent_$n" "aircraft_agent_$n" "$AGENT_DAYS"; done
IFS=, read -ra hs <<<"$HOSTS"
for h in "${hs[@]}"; do
  [[ "$h" =~ ^[A-Za-z0-9._-]+$ ]] || die "host name '$h' may hold only letters, digits, '.', '_', '-'"
  make_enclave "launcher_$h" "launcher_$h" "$DAYS"
done
IFS=, read -ra xs <<<"$EXTRA"
for x in "${xs[@]}"; do make_enclave "${x%%:*}" "${x#*:}" "$DAYS"; done
echo "keystore $OUT: identities $(ls "$OUT/enclaves" | wc -l), protection $PROTECTION, CA keys in $OUT/private (keep them off the hosts)"
