#!/usr/bin/env bash
# ctest runs tests two at a time, so every test that starts DDS participants
# on this host's loopback needs a domain id of its own: two tests on one
# domain take each other's ports and samples (experiment.pipeline and a
# participant-id test once shared 108, and the latter failed). Lists the
# domain ids the tests' sources name and fails when one is in two files.
# (LAN tests run in network namespaces of their own and are exempt.)
set -u
TESTS=$(dirname "$0")
pairs=$(grep -rnoE --include='*.sh' --include='*.cc' -e '(--domain |domain: |kDomain = |DOMAIN=)[0-9]+' "$TESTS" \
  | grep -v '/lan_\|netns_lan\|domains_unique' \
  | sed -E 's/^([^:]+):[0-9]+:.*[^0-9]([0-9]+)$/\2 \1/' | sort -u)
[ -n "$pairs" ] || { echo "FAIL: no domain ids found (the pattern no longer matches the tests)"; exit 1; }
dups=$(echo "$pairs" | awk '{print $1}' | uniq -d)
echo "$pairs" | awk '{printf "domain %s: %s\n", $1, $2}'
if [ -n "$dups" ]; then
  for d in $dups; do echo "FAIL: domain $d is used by: $(echo "$pairs" | awk -v d="$d" '$1 == d {printf "%s ", $2}')"; done
  exit 1
fi
echo "ok   $(echo "$pairs" | wc -l) tests, each on its own domain"
