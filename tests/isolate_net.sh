# Sourced at the top of a DDS test: as root, the test re-runs itself in a
# network namespace of its own (a private loopback, removed by the kernel
# when its last process ends), so two test runs on one host (two build
# directories, two CI jobs) cannot hear each other even on the same domain
# ids. The profiles use UDP on 127.0.0.1 only (no shared memory), so the
# namespace isolates every packet. Not root: the test runs on the host's
# loopback, and parallel runs must not share a machine.
# Tests that build their own namespaces (lan.*, soak) do not source it.
if [ -z "${ATC_TEST_NETNS:-}" ] && [ "$(id -u)" -eq 0 ] && command -v unshare >/dev/null && command -v ip >/dev/null; then
  export ATC_TEST_NETNS=$$
  exec unshare --net -- bash -c 'ip link set lo up && exec bash "$@"' _ "$0" "$@"
fi
