#!/usr/bin/env bash
# Bad input to atc_view and to supervisor --view is refused before anything
# starts, with a message naming what is wrong: exit 2 (configuration), or
# CLI11's 105 for an option value its check refuses.
set -u
BUILD=$1
source "$(dirname "$0")/../runtime/check.sh"
VIEW=$BUILD/tools/view/atc_view
SUPERVISOR=$BUILD/supervisor/supervisor
TMP=$(mktemp -d "${TMPDIR:-/tmp}/atc-view-bad.XXXXXX")
trap 'rm -rf "$TMP"' EXIT
refused() {  # expected message, then the command
  local want=$1; shift
  "$@" >"$TMP/out" 2>&1
  local code=$?
  if { [ "$code" -eq 2 ] || [ "$code" -eq 105 ]; } && grep -q -- "$want" "$TMP/out"; then ok "exit $code, '$want': $*"; else fail "exit $code for $* (wanted 2 or 105 and '$want'): $(head -c 300 "$TMP/out")"; fi
}
refused "port must be a whole number" "$VIEW" --replay "$TMP" --listen 127.0.0.1:99999
refused "is not an IP address" "$VIEW" --replay "$TMP" --listen localhost:8080
refused "needs --case" "$VIEW" --listen 0
refused "tracks.csv: not found" "$VIEW" --replay "$TMP" --case B --listen 0
refused "not a run directory" "$VIEW" --replay "$TMP/none" --listen 0
mkdir -p "$TMP/run"
printf '# x\nsim,step,aircraft,route,x_nm,y_nm,lat_deg,lon_deg,tas_kts\n0,1,2,9,0,0,0,0,400\n' >"$TMP/run/tracks.csv"
refused "tracks.csv:3: route 9 is not a route" "$VIEW" --replay "$TMP/run" --case B --listen 0
printf '# x\nsim,step,aircraft,route,x_nm,y_nm,lat_deg,lon_deg,tas_kts\n0,1,2,0,zero,0,0,0,400\n' >"$TMP/run/tracks.csv"
refused "tracks.csv:3: x_nm is not a number" "$VIEW" --replay "$TMP/run" --case B --listen 0
refused "no control characters" "$VIEW" --replay "$TMP/run" --policy "$(printf 'a\tb')"
refused "expected \[ADDR:\]PORT with PORT 1..65535" "$SUPERVISOR" --case B --policy hold --out "$TMP/sup" --view 0
refused "is not an IP address" "$SUPERVISOR" --case B --policy hold --out "$TMP/sup" --view example.org:8080
[ ! -e "$TMP/sup" ] && ok "the refused supervisor wrote nothing" || fail "the refused supervisor made $TMP/sup"
finish
