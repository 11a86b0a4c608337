#!/usr/bin/env bash
# Re-records the bags committed in bags/ from demo runs (needs root: the demo makes its own
# private network namespace). Run it after a change that alters the node's outputs, then
# commit the new bags: tests/bags.rs replays every one of them.
set -euo pipefail
cd "$(dirname "$0")/.."
cargo build --release --locked
bin=target/release/touch_locator
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
record() {
  local name=$1; shift
  rm -rf "$tmp/rec" && mkdir -p "$tmp/rec"
  echo "== $name: demo $*"
  "$bin" demo --record-dir "$tmp/rec" "$@" || true   # fault and cancel runs end without a hole
  local bag
  bag=$(ls -t "$tmp"/rec/*.mcap | head -n 1)
  mv "$bag" "bags/$name.mcap"
  "$bin" replay "bags/$name.mcap"
}
record audio_socket_known --map audio_socket --seed 1
record taskboard_probe_known --map taskboard_probe --seed 2
record taskboard_connector_known --map taskboard_connector --seed 3
record audio_socket_unknown_height --map audio_socket --seed 4 --unknown-height
record audio_socket_probabilistic --map audio_socket --seed 5 --strategy probabilistic
record audio_socket_cancel --map audio_socket --seed 6 --cancel-after 3
record audio_socket_force_limit --map audio_socket --seed 7 --fault spike@2:40
record audio_socket_joint_missing --map audio_socket --seed 8 --fault nojoint@2:3
record audio_socket_centred --map audio_socket --seed 9 --param hole_tolerance:=0.0008
record taskboard_connector_spiral --map taskboard_connector --seed 3 --strategy spiral
record taskboard_connector_combined --map taskboard_connector --seed 3 --strategy combined
ls -l bags/
