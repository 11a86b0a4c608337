#!/usr/bin/env bash
# The interop tests against real ROS 2 peers (rclpy on Fast DDS from the PyPI wheels):
# installs them (setup.sh, cached in tests/.cache), builds the colcon workspace of the node
# and msg/ (colcon.sh, reusing the cargo build in ${CARGO_TARGET_DIR:-target}), then runs
# pytest inside a private network namespace with loopback only, so no DDS traffic leaves
# this machine.
#   tests/interop/run.sh [PYTEST_ARGS...]     # needs root (unshare -n)
# tests/run.sh calls it after the cargo tests; pytest finding no test is an error here.
set -euo pipefail
cd "$(dirname "$0")/../.."

if [ "$(id -u)" != 0 ]; then
  echo "tests/interop/run.sh: needs root for the private network namespace (unshare -n)" >&2
  exit 2
fi
tests/interop/setup.sh
tests/interop/colcon.sh

echo "[interop] pytest tests/interop, inside a private network namespace with loopback only"
unshare -n bash -euo pipefail -c '
  ip link set lo up
  ip link set lo multicast on
  ip route add 224.0.0.0/4 dev lo
  . tests/.cache/env.sh
  rc=0
  python -m pytest tests/interop -q "$@" || rc=$?
  if [ "$rc" = 5 ]; then
    echo "tests/interop/run.sh: pytest collected no tests" >&2
    exit 1
  fi
  exit "$rc"
' interop "$@"
