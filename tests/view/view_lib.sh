# Helpers of the browser tests: chromium, the DevTools driver, where the
# screenshots go (kept after the test: build/tests/view/output/), and the
# result-file counts the page's report is checked against.
command -v chromium >/dev/null || { echo "SKIP: no chromium (deploy/test.sh installs it)"; exit 77; }
VIEW=$BUILD/tools/view/atc_view
CDP="python3 $(dirname "${BASH_SOURCE[0]}")/cdp.py --chromium chromium"
SHOTS=$BUILD/tests/view/output
mkdir -p "$SHOTS"
# Waits (up to $2 s) for a line with the page's URL in file $1; prints the URL.
wait_url() {
  local i
  for ((i = 0; i < $2 * 10; i++)); do
    grep -qoE 'http://[0-9.]+:[0-9]+/' "$1" 2>/dev/null && { grep -oE 'http://[0-9.]+:[0-9]+/' "$1" | head -1; return 0; }
    sleep 0.1
  done
  return 1
}
