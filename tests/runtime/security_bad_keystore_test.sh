#!/usr/bin/env bash
# The keystore command and every way a keystore can be wrong, as a user
# meets it: keys 0600, no overwrite without --force, and one clear message
# naming the file and the reason before anything starts: a missing, expired,
# revoked or wrong-CA certificate, a key readable by others, a permissions
# document for another subject or one that does not grant the role; and a
# LAN run without --secure refused unless --insecure is said (then warned).
# Minted agent identities (idl/wire/agent_minting.h): an expired one, one
# for a slot with permissions only, a minting CA key readable by others, and
# after a revocation minted agents still verify unless their minter is the
# one revoked.
source "$(dirname "$0")/lib.sh"
MK="bash $(dirname "$0")/../../deploy/security/make_keystore.sh"
KS=$TMP/ks
# 2 CAs, supervisor and its minting CA, airspace_sim, atc_view, the extra one: 7 keys (agents are minted)
$MK --out "$KS" --aircraft 2 --extra aircraft_agent_7:none >/dev/null 2>&1 || { fail "make_keystore failed"; finish; }
bad=$(find "$KS" -name '*key.pem' \( -perm -g=r -o -perm -o=r \) | wc -l)
keys=$(find "$KS" -name '*key.pem' | wc -l)
[ "$keys" -eq 7 ] && [ "$bad" -eq 0 ] && [ "$(stat -c %a "$KS/private")" = 700 ] \
  && ok "$keys private keys, all 0600, CA keys in a 0700 directory" || fail "$keys keys, $bad readable by others"
$MK --out "$KS" >"$TMP/again.out" 2>&1 && fail "overwrote an existing keystore" \
  || { grep -q "not overwritten (give --force" "$TMP/again.out" && ok "refuses to overwrite: $(cat "$TMP/again.out")" || fail "$(cat "$TMP/again.out")"; }

# airspace_sim reads its identity before its participant exists: a check
# that fails must name FILE: reason and start nothing (nothing on the domain).
sim() { "$SIM" --case B --run-id 1 --domain 96 --linger 0 --secure "$1" >"$TMP/sim.out" 2>&1; }
expect() {  # keystore, words of the message, what was broken
  if sim "$1"; then fail "$3: airspace_sim ran"; return; fi
  grep -q -- "$2" "$TMP/sim.out" && ok "$3: $(grep -o 'security: .*' "$TMP/sim.out" | head -1)" || fail "$3: $(cat "$TMP/sim.out")"
}
variant() { rm -rf "$TMP/v"; cp -a "$KS" "$TMP/v"; echo "$TMP/v"; }

v=$(variant); rm "$v/enclaves/airspace_sim/cert.pem"
expect "$v" "enclaves/airspace_sim/cert.pem: missing" "missing certificate"
v=$(variant); chmod 644 "$v/enclaves/airspace_sim/key.pem"
expect "$v" "key.pem: private key readable by group or others" "key readable by others"
v=$(variant); $MK --out "$TMP/other" --aircraft 0 >/dev/null 2>&1; cp "$TMP/other/enclaves/airspace_sim/cert.pem" "$v/enclaves/airspace_sim/"
expect "$v" "cert.pem: not signed by the CA" "certificate of another CA"
v=$(variant)  # a certificate that expired: valid for 0 days
openssl req -new -key "$v/enclaves/airspace_sim/key.pem" -subj "/O=atc-doda/CN=airspace_sim" -out "$TMP/csr" 2>/dev/null
openssl x509 -req -days 0 -in "$TMP/csr" -CA "$v/public/identity_ca.cert.pem" -CAkey "$v/private/identity_ca.key.pem" \
  -set_serial 77 -out "$v/enclaves/airspace_sim/cert.pem" 2>/dev/null
sleep 1
expect "$v" "cert.pem: expired" "expired certificate"
v=$(variant); $MK --out "$v" --revoke airspace_sim >/dev/null 2>&1
expect "$v" "cert.pem: revoked" "revoked certificate"
v=$(variant); cp "$v/enclaves/supervisor/permissions.p7s" "$v/enclaves/airspace_sim/"
expect "$v" "permissions.p7s: no grant for the certificate's subject 'CN=airspace_sim,O=atc-doda'" "permissions of another subject"
v=$(variant); cp "$TMP/other/enclaves/airspace_sim/permissions.p7s" "$v/enclaves/airspace_sim/"
expect "$v" "permissions.p7s: signature does not verify" "permissions signed by another CA"
v=$(variant); chmod 666 "$v/public/governance.p7s"
expect "$v" "governance.p7s: writable by group or others" "governance writable by others"

"$AGENT" --aircraft-id 7 --run-id 1 --case B --policy hold --domain 96 --secure "$KS" >"$TMP/agent.out" 2>&1 && fail "agent 7 ran" \
  || { grep -q "does not allow role aircraft_agent_7 to publish atc/speed_advisory@aircraft_7" "$TMP/agent.out" \
       && ok "permissions that do not grant the role: $(grep -o 'security: .*' "$TMP/agent.out")" || fail "$(cat "$TMP/agent.out")"; }
"$AGENT" --aircraft-id 5 --run-id 1 --case B --policy hold --domain 96 --secure "$KS" >"$TMP/agent.out" 2>&1 && fail "agent 5 ran" \
  || { grep -q "enclaves/aircraft_agent_5: no identity 'aircraft_agent_5'" "$TMP/agent.out" \
       && ok "no identity for the aircraft: $(grep -o 'security: .*' "$TMP/agent.out")" || fail "$(cat "$TMP/agent.out")"; }

"$AGENT" --aircraft-id 1 --run-id 1 --case B --policy hold --domain 96 --secure "$KS" >"$TMP/agent.out" 2>&1 && fail "agent 1 ran" \
  || { grep -q "enclaves/aircraft_agent_1: holds only the permissions of aircraft slot" "$TMP/agent.out" \
       && ok "a slot without a minted identity: $(grep -o 'security: .*' "$TMP/agent.out")" || fail "$(cat "$TMP/agent.out")"; }
MINT=$BUILD/tests/atc_mint
"$MINT" --keystore "$KS" --aircraft 1 --run 1 --shift-s -10800 --out "$TMP/expired" >/dev/null 2>&1 || fail "atc_mint failed"
"$AGENT" --aircraft-id 1 --run-id 1 --case B --policy hold --domain 96 --secure "$TMP/expired" >"$TMP/agent.out" 2>&1 \
  && fail "an agent ran with an expired minted identity" \
  || { grep -q "aircraft_agent_1/cert.pem: expired: a minted agent identity" "$TMP/agent.out" \
       && ok "expired minted identity: $(grep -o 'security: .*' "$TMP/agent.out")" || fail "$(cat "$TMP/agent.out")"; }
v=$(variant); chmod 644 "$v/enclaves/supervisor/minting_ca.key.pem"
"$SUPERVISOR" --case B --policy hold --sims 1 --domain 96 --secure "$v" --out "$TMP/mintkey" >"$TMP/mintkey.out" 2>&1 \
  && fail "a supervisor minted with a key readable by others" \
  || { grep -q "minting_ca.key.pem: private key readable by group or others" "$TMP/mintkey.out" \
       && ok "minting CA key readable by others: $(grep -o 'security: .*' "$TMP/mintkey.out" | head -1)" \
       || fail "$(tail -3 "$TMP/mintkey.out")"; }
[ -z "$(find "$TMP/mintkey" -name key.pem 2>/dev/null)" ] && ok "that run left no key" || fail "keys left: $(find "$TMP/mintkey" -name key.pem)"
# After a revocation Fast DDS checks every certificate against its issuer's
# CRL (X509_V_FLAG_CRL_CHECK): a minted agent still verifies through its
# minting CA's CRL in the bundle; revoking the supervisor drops its minting CA.
v=$(variant); $MK --out "$v" --revoke airspace_sim >/dev/null 2>&1 || fail "revoke failed"
"$MINT" --keystore "$v" --aircraft 0 --run 1 --out "$TMP/after_revoke" >/dev/null 2>&1 || fail "atc_mint failed"
openssl verify -crl_check -policy_check -check_ss_sig -CAfile "$v/public/identity_ca.cert.pem" -CRLfile "$v/public/identity_crl.pem" \
  "$TMP/after_revoke/enclaves/aircraft_agent_0/cert.pem" >"$TMP/verify.out" 2>&1 \
  && ok "after a revocation a minted agent still verifies with CRL checks" || fail "minted after revoke: $(cat "$TMP/verify.out")"
$MK --out "$v" --revoke supervisor >/dev/null 2>&1 || fail "revoke supervisor failed"
openssl verify -crl_check -CAfile "$v/public/identity_ca.cert.pem" -CRLfile "$v/public/identity_crl.pem" \
  "$TMP/after_revoke/enclaves/aircraft_agent_0/cert.pem" >"$TMP/verify.out" 2>&1 \
  && fail "an agent minted by a revoked supervisor verifies" \
  || ok "revoking the supervisor refuses what it minted: $(grep -m1 error "$TMP/verify.out")"

"$SUPERVISOR" --case B --policy hold --sims 1 --hosts 1 --domain 96 --out "$TMP/lan" >"$TMP/lan.out" 2>&1 && fail "a LAN run without --secure ran" \
  || { grep -q "a LAN run needs --secure KEYSTORE" "$TMP/lan.out" && ok "LAN run without --secure refused" || fail "$(cat "$TMP/lan.out")"; }
"$BUILD/supervisor/atc_launcher" --host h1 --domain 96 >"$TMP/launcher.out" 2>&1 && fail "a launcher without --secure ran" \
  || { grep -q "a LAN run needs --secure KEYSTORE" "$TMP/launcher.out" && ok "launcher without --secure refused" || fail "$(cat "$TMP/launcher.out")"; }
timeout 3 "$SUPERVISOR" --case B --policy hold --sims 1 --hosts 1 --insecure --wait-hosts 0.5 --domain 96 --out "$TMP/lan" >"$TMP/lan.out" 2>&1
grep -q "warning: --insecure: DDS-Security is off" "$TMP/lan.out" && ok "--insecure warns" || fail "no warning: $(cat "$TMP/lan.out")"
[ -z "$(leftovers 96)" ] && ok "no process left" || fail "processes left: $(leftovers 96)"
finish
