#!/usr/bin/env bash
# The live view of a secure run: supervisor --secure KS --view starts the
# viewer with the keystore's read-only identity atc_view, which hears the
# run's sweeps; a plain viewer attached to the same run (no certificate)
# hears nothing. No browser: the viewer's own count of sweeps tells.
source "$(dirname "$0")/../runtime/lib.sh"
DOMAIN=92
PORT=18092
KS=$TMP/keystore
bash "$(dirname "$0")/../../deploy/security/make_keystore.sh" --out "$KS" --aircraft 30 >"$TMP/ks.out" 2>&1 \
  && ok "keystore made: $(tail -1 "$TMP/ks.out")" || { fail "make_keystore: $(cat "$TMP/ks.out")"; finish; }
[ -f "$KS/enclaves/atc_view/permissions.p7s" ] && ! grep -q "<publish>" "$KS/enclaves/atc_view/permissions.xml" \
  && ok "the viewer's identity may publish nothing" || fail "atc_view enclave: $(ls "$KS/enclaves/atc_view" 2>&1)"
"$BUILD/tools/view/atc_view" --case B --domain $DOMAIN --listen 127.0.0.1:$((PORT + 1)) >"$TMP/plain_view.out" 2>&1 &
PLAIN=$!
STARTED_PIDS+=("$PLAIN")
"$SUPERVISOR" --case B --policy baseline --sims 1 --seed 2 --domain $DOMAIN --secure "$KS" --view 127.0.0.1:$PORT \
  --out "$TMP/run" --quiet >"$TMP/sup.out" 2>&1 || fail "secure supervisor --view: exit $? $(tail -3 "$TMP/sup.out")"
kill -TERM "$PLAIN" 2>/dev/null; wait "$PLAIN"
sweeps=$(grep -oE "sweeps [0-9]+" "$TMP/run/logs/view.log" | grep -oE "[0-9]+$")
[ "${sweeps:-0}" -gt 0 ] && ok "the secure run's viewer heard $sweeps sweeps" || fail "secure viewer: $(tail -3 "$TMP/run/logs/view.log")"
plain=$(grep -oE "sweeps [0-9]+" "$TMP/plain_view.out" | grep -oE "[0-9]+$")
[ "${plain:-x}" = 0 ] && ok "a viewer without a certificate heard nothing" || fail "plain viewer: $(tail -3 "$TMP/plain_view.out")"
[ -z "$(leftovers $DOMAIN)" ] && ok "no process left" || fail "processes left: $(leftovers $DOMAIN)"
finish
