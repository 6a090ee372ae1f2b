#!/usr/bin/env bash
# Regenerates the shipped one-host profiles clean.xml, noisy.xml and lossy.xml
# from profile_template.xml.in: they differ only in the surveillance
# properties of the sweep reader. LAN profiles: make_profile.py --transport lan.
set -euo pipefail
cd "$(dirname "$0")"
for s in clean noisy lossy; do ./make_profile.py --name "$s" --surveillance "$s" --out "$s.xml"; done
echo "wrote clean.xml noisy.xml lossy.xml"
