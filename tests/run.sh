#!/usr/bin/env bash
# The one test command: builds everything, then runs every test inside a private network
# namespace (loopback only) so that no DDS traffic can leave this machine: the cargo tests,
# then the interop tests against real ROS 2 peers (tests/interop/run.sh: rclpy from the
# PyPI wheels, installed once into tests/.cache).
#   tests/run.sh            # from anywhere; needs root for the namespace (unshare -n)
set -euo pipefail
cd "$(dirname "$0")/.."
export CARGO_TERM_COLOR=never

step() { printf '\n== %s\n' "$*"; }

step "build (fetches crates; nothing is fetched inside the namespace)"
cargo build --release --locked --all-targets
cargo test --release --locked --no-run

step "lint: cargo fmt --check, cargo clippy -D warnings"
cargo fmt --check
cargo clippy --release --locked --all-targets -- -D warnings

step "tests, inside a private network namespace with loopback only"
if [ "$(id -u)" != 0 ]; then
  echo "tests/run.sh: needs root for the private network namespace (unshare -n)" >&2
  exit 2
fi
unshare -n bash -euo pipefail -c '
  ip link set lo up
  ip link set lo multicast on
  ip route add 224.0.0.0/4 dev lo
  cargo test --release --locked --offline
  echo "== soak: 6 goals through the action with random faults, cancels and second goals, a CPU hog on the other core (the full run: touch_locator soak --goals 200 --hog)"
  "${CARGO_TARGET_DIR:-target}/release/touch_locator" soak --goals 6 --seed 1 --hog --out "${CARGO_TARGET_DIR:-target}/soak"
'

step "interop tests: rclpy peers against the node and the sim (tests/interop/run.sh)"
interop_start=$SECONDS
TOUCH_LOCATOR_BIN=$(cd "${CARGO_TARGET_DIR:-target}" && pwd)/release/touch_locator tests/interop/run.sh
echo "tests/run.sh: the interop tests took $((SECONDS - interop_start)) s"
