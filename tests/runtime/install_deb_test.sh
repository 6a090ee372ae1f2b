#!/usr/bin/env bash
# The Debian package on a second "host" with no checkout: CPack builds the
# .deb from this build; its Depends: are Debian packages installed here; dpkg
# installs it into a fresh root (dpkg --root: a real install, database and
# all, without touching this machine's own; the programs run from that root
# on this machine's libraries, as on a host with the Depends: installed);
# systemd-analyze verifies the launcher unit; then a 3-namespace LAN runs a
# simulation whose launchers, supervisor, airspace_sim and agents are the
# installed programs, with the checkout and the build directory hidden
# (an empty tmpfs over each, in the processes' own mount namespace), and the
# result equals the in-process one. Root only (namespaces).
source "$(dirname "$0")/lan_lib.sh"
SRC=$(cd "$(dirname "$0")/../.." && pwd)
BUILD=$(cd "$BUILD" && pwd)
for c in cpack dpkg-deb dpkg-shlibdeps; do command -v "$c" >/dev/null || lan_skip "'$c' not installed (dpkg-dev)"; done
case $TMP/ in "$SRC"/*|"$BUILD"/*) fail "the temp dir $TMP is inside the checkout or build dir"; finish ;; esac
"$RUNNER" --case B --policy baseline --aircraft 6 --sims 1 --seed 5 --out "$TMP/inproc" --quiet >/dev/null

# The package.
(cd "$BUILD" && cpack -G DEB -B "$TMP/pkg") >"$TMP/cpack.log" 2>&1 || { fail "cpack: $(tail -5 "$TMP/cpack.log")"; finish; }
deb=$(ls "$TMP"/pkg/atc-doda_*.deb 2>/dev/null | head -1)
[ -f "$deb" ] && ok "package $(basename "$deb") ($(du -k "$deb" | cut -f1) KB)" || { fail "no .deb in $TMP/pkg"; finish; }
depends=$(dpkg-deb -f "$deb" Depends)
for lib in libfastrtps libyaml-cpp libtinyxml2 libstdc++6; do
  echo "$depends" | grep -q "$lib" && ok "Depends: names $lib" || fail "Depends: lacks $lib ($depends)"
done
missing=""
for dep in $(echo "$depends" | tr ',' '\n' | sed 's/(.*//; s/|.*//; s/ //g'); do
  dpkg-query -W -f='${Status}' "$dep" 2>/dev/null | grep -q "install ok installed" || missing+=" $dep"
done
[ -z "$missing" ] && ok "every Depends: package is installed here" || fail "not installed here:$missing"

# A fresh root: an empty dpkg database, then the package into it.
ROOTDIR=$TMP/root
mkdir -p "$ROOTDIR"/var/lib/dpkg/{info,updates,triggers}
: >"$ROOTDIR/var/lib/dpkg/status"
# --force-depends: the Depends: live in this machine's root (checked above), not in the fresh one.
dpkg --root="$ROOTDIR" --force-depends -i "$deb" >"$TMP/dpkg.log" 2>&1 && ok "dpkg --root installed it" \
  || { fail "dpkg: $(tail -3 "$TMP/dpkg.log")"; finish; }
dpkg --root="$ROOTDIR" -s atc-doda 2>/dev/null | grep -q "^Status: install ok installed" && ok "dpkg database: atc-doda installed" \
  || fail "not in the fresh root's dpkg database"
for f in usr/bin/supervisor usr/bin/atc_launcher usr/bin/airspace_sim usr/bin/aircraft_agent usr/bin/atc_run \
    usr/share/atc-doda/qos/clean.xml usr/share/atc-doda/scenarios/case_b.yaml usr/share/atc-doda/models/d2mav_a_case_a.model \
    usr/share/atc-doda/plots/bars.gp usr/lib/systemd/system/atc-launcher.service usr/share/doc/atc-doda/README.md; do
  [ -e "$ROOTDIR/$f" ] || fail "not installed: /$f"
done
ls "$ROOTDIR"/usr/share/atc-doda/models | grep -qv '\.model$' && fail "models/ holds more than .model files" || ok "shipped models only"
named=$(grep -rlF -e "$SRC/" -e "$BUILD/" "$ROOTDIR/usr" 2>/dev/null)
[ -z "$named" ] && ok "no installed file names the checkout or the build dir" || fail "these name it: $named"
unit=$ROOTDIR/usr/lib/systemd/system/atc-launcher.service
grep -q "^ExecStart=/usr/bin/atc_launcher " "$unit" && ok "unit starts /usr/bin/atc_launcher" || fail "unit: $(grep ExecStart "$unit")"
if command -v systemd-analyze >/dev/null; then
  # The installed unit with its programs in the fresh root (--root would
  # need a whole systemd there); any warning (an unknown key) is a failure too.
  sed "s|=/usr/bin/|=$ROOTDIR/usr/bin/|" "$unit" >"$TMP/atc-launcher.service"
  systemd-analyze verify "$TMP/atc-launcher.service" >"$TMP/verify.log" 2>&1 && [ ! -s "$TMP/verify.log" ] \
    && ok "systemd-analyze verify: no complaint" || fail "systemd-analyze verify: $(cat "$TMP/verify.log")"
else
  echo "note: systemd-analyze missing, unit not verified"
fi

# The LAN with the installed programs and no checkout in sight.
mkdir -p "$TMP/hide"
for p in atc_launcher supervisor; do
  cat >"$TMP/hide/$p" <<SH
#!/bin/sh
# Runs in netns_lan.sh's private mount namespace: hide the build, then the checkout (the
# build first: when it lies inside the checkout, as deploy/setup.sh makes it, it is
# gone once the checkout is hidden), then the installed program.
mount -t tmpfs -o size=64k,mode=0555 atc-hidden "$BUILD" && mount -t tmpfs -o size=64k,mode=0555 atc-hidden "$SRC" || exit 97
[ -e "$SRC/CMakeLists.txt" ] && exit 98
unset ATC_DATA_DIR ATC_QOS_PROFILE ATC_DDS_PORTS
exec "$ROOTDIR/usr/bin/$p" "\$@"
SH
  chmod +x "$TMP/hide/$p"
done
LAN_LAUNCHER_BIN=$TMP/hide/atc_launcher
LAN_SUPERVISOR_BIN=$TMP/hide/supervisor
lan_start "$(lan_tag i)" 3 122 peers 3 "$TMP/lan" || { fail "LAN not started"; finish; }
lan_supervisor --sim-host h2 --case B --policy baseline --aircraft 6 --sims 1 --seed 5 --out "$TMP/run" --quiet \
  >"$TMP/sup.out" 2>&1; code=$?
[ "$code" -eq 0 ] && ok "installed supervisor finished" || { fail "supervisor exit $code"; tail -5 "$TMP/sup.out"; }
grep -q "started airspace_sim" "$LAN_DIR/launcher_h2.log" && ok "installed airspace_sim ran on h2" || fail "no airspace_sim on h2"
hosts_used=0
for k in 1 2 3; do [ "$(lan_keys_on $k | wc -l)" -gt 0 ] && hosts_used=$((hosts_used + 1)); done
[ "$hosts_used" -ge 2 ] && ok "agents on $hosts_used hosts" || fail "agents on $hosts_used hosts"
grep -q "DDS ports: RTPS standard" "$TMP/sup.out" && ok "summary: $(grep -o 'DDS ports: RTPS standard[^)]*)' "$TMP/sup.out" | head -1)" \
  || fail "summary states no standard ports"
cmp -s <(body "$TMP/run/aircraft.csv") <(body "$TMP/inproc/aircraft.csv") && ok "equals the in-process run" \
  || fail "result differs from the in-process run"
lan_stop
[ "$(lan_namespaces_left "$(lan_tag i)")" -eq 0 ] && ok "LAN removed" || fail "namespaces left"
[ -e "$SRC/CMakeLists.txt" ] && ok "checkout untouched outside" || fail "checkout hidden outside the test's namespaces"
finish
