#!/usr/bin/env bash
# Runs a command (a gtest binary with DDS tests) in a network namespace of
# its own, as isolate_net.sh does for the shell tests.
source "$(dirname "$0")/isolate_net.sh"
exec "$@"
