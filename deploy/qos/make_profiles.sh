#!/usr/bin/env bash
# Regenerates clean.xml, noisy.xml and lossy.xml from profile_template.xml.in:
# they differ only in the surveillance properties of the state reader.
set -euo pipefail
cd "$(dirname "$0")"
prop() { printf '          <property><name>atc.surveillance.%s</name><value>%s</value></property>\n' "$1" "$2"; }
make_one() {  # name summary then name=value pairs
  local name=$1 summary=$2; shift 2
  local props=""
  for kv in "$@"; do props+=$(prop "${kv%%=*}" "${kv#*=}")$'\n'; done
  props=${props%$'\n'}
  python3 - "$name" "$summary" "$props" <<'PY'
import sys
name, summary, props = sys.argv[1:4]
t = open("profile_template.xml.in").read()
t = t.replace("@NAME@", name).replace("@SUMMARY@", summary).replace("@SURVEILLANCE@", props)
t = t.replace("-\\-qos", "--qos")
open(name + ".xml", "w").write(t)
PY
}
make_one clean "perfect surveillance; every packet stays on this host." \
  position_sigma_m=0 speed_sigma_mps=0 loss_probability=0 delay_updates=0 max_coast_updates=5 seed=0
make_one noisy "radar-like measurement errors: 500 m position and 2.5 m/s speed (1 sigma); every packet stays on this host." \
  position_sigma_m=500 speed_sigma_mps=2.5 loss_probability=0 delay_updates=0 max_coast_updates=5 seed=1
make_one lossy "20% of radar updates lost (tracks coast up to 5 updates) and every report one update (12 s) late; every packet stays on this host." \
  position_sigma_m=0 speed_sigma_mps=0 loss_probability=0.2 delay_updates=1 max_coast_updates=5 seed=2
echo "wrote clean.xml noisy.xml lossy.xml"
