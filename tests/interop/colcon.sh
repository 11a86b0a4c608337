#!/usr/bin/env bash
# The colcon workspace of the interop tests: the repository root (the ament_cargo package
# touch_locator: package.xml, Cargo.toml's [package.metadata.ros]) and msg/
# (touch_locator_msgs, ament_cmake) built with colcon into tests/.cache/colcon-ws/install,
# the way a ROS 2 user builds them, with no ROS install on the machine:
#   - colcon from PyPI into tests/.cache/colcon-venv (tests/interop/colcon-requirements.txt);
#   - `cargo ament-build` from crates.io into tests/.cache/cargo-tools;
#   - msg/ against the ROS 2 wheels of tests/.cache/venv (run tests/interop/setup.sh first);
#   - the node's cargo build REUSED: colcon runs cargo through tests/interop/colcon-cargo,
#     which points `cargo ament-build` at ${CARGO_TARGET_DIR:-target} (colcon-ros-cargo
#     would give it <build-base>/touch_locator), with the cargo arguments tests/run.sh
#     builds with. Other arguments are another build of the crate: the dev-dependencies'
#     features (tokio's test-util among them) unify into the crate's only under
#     --all-targets, so a plain `cargo build --release` is a different one. After one, say
#       TOUCH_LOCATOR_COLCON_CARGO_ARGS='--release --locked --offline' tests/interop/run.sh
# Idempotent; a second run is colcon finding both packages up to date (seconds). Fetches
# from PyPI and crates.io on its first run, so run it outside any private network namespace.
#   tests/interop/setup.sh && tests/interop/colcon.sh
set -euo pipefail
cd "$(dirname "$0")/../.."
root=$PWD
python=${PYTHON:-python3}
cargo_ament_build_version=0.1.11
cargo_args=${TOUCH_LOCATOR_COLCON_CARGO_ARGS:---release --locked --offline --all-targets}

step() { printf '[interop colcon] %s\n' "$*"; }
die() { printf '[interop colcon] error: %s\n' "$*" >&2; exit 1; }
hash_of() { sha256sum "$@" | sha256sum | cut -c1-16; }
# run_logged LOG WHAT CMD...: CMD's output to LOG; its tail and the log's name on failure.
run_logged() {
  local log=$1 what=$2
  shift 2
  if ! "$@" >"$log" 2>&1; then
    tail -n 60 "$log" >&2
    die "$what failed; full log: $log"
  fi
}

mkdir -p tests/.cache
# As setup.sh: tests/.cache may be a link; venvs and stamps name the real folder.
cache=$(cd tests/.cache && pwd -P)
ros_venv=$cache/venv
colcon_venv=$cache/colcon-venv
tools=$cache/cargo-tools
ws=$cache/colcon-ws
mkdir -p "${CARGO_TARGET_DIR:-$root/target}/release"
target=$(cd "${CARGO_TARGET_DIR:-$root/target}" && pwd -P)

[ -f "$cache/venv.stamp" ] && [ -x "$ros_venv/bin/cmake" ] ||
  die "no ROS 2 venv in $ros_venv: run tests/interop/setup.sh first"
command -v cargo >/dev/null || die "cargo not found"

# 1. colcon, from the pinned list, in a venv of its own (see colcon-requirements.txt).
colcon_key=$(printf '%s\n' "$colcon_venv" "$(command -v "$python")" \
  "$(hash_of tests/interop/colcon-requirements.txt)" | sha256sum | cut -c1-16)
colcon_stamp=$cache/colcon-venv.stamp
if [ -f "$colcon_stamp" ] && [ "$(cat "$colcon_stamp")" = "$colcon_key" ] &&
  [ -x "$colcon_venv/bin/colcon" ]; then
  step "colcon up to date ($colcon_venv)"
else
  step "creating venv $colcon_venv from tests/interop/colcon-requirements.txt"
  rm -rf "$colcon_venv" "$colcon_stamp"
  "$python" -m venv "$colcon_venv"
  "$colcon_venv/bin/python" -m pip install --quiet --no-deps -r tests/interop/colcon-requirements.txt
  # The one expected complaint: the PyPI wheel of cargo-ament-build, replaced by crates.io's.
  broken=$("$colcon_venv/bin/python" -m pip check 2>&1 |
    grep -v -e '^No broken requirements found\.$' \
      -e '^colcon-ros-cargo [0-9.]* requires cargo-ament-build, which is not installed\.$' || true)
  [ -z "$broken" ] || die "pip check in $colcon_venv: $broken"
  echo "$colcon_key" >"$colcon_stamp"
  step "colcon ready"
fi

# 2. cargo ament-build from crates.io. Its own --target-dir, never the project's (nor a
# CARGO_TARGET_DIR the caller exported).
tools_key=$(printf '%s\n' "$tools" "$cargo_ament_build_version" | sha256sum | cut -c1-16)
tools_stamp=$cache/cargo-tools.stamp
if [ -f "$tools_stamp" ] && [ "$(cat "$tools_stamp")" = "$tools_key" ] &&
  "$tools/bin/cargo-ament-build" --help >/dev/null 2>&1; then
  step "cargo-ament-build $cargo_ament_build_version up to date ($tools)"
else
  step "cargo install cargo-ament-build $cargo_ament_build_version into $tools (a minute)"
  rm -rf "$tools" "$tools_stamp"
  run_logged "$cache/cargo-tools.log" "cargo install cargo-ament-build" \
    cargo install cargo-ament-build --locked --version "$cargo_ament_build_version" \
    --root "$tools" --target-dir "$cache/cargo-tools-build"
  rm -rf "$cache/cargo-tools-build"
  echo "$tools_key" >"$tools_stamp"
  step "cargo-ament-build installed"
fi

# 3. The workspace: src/ links to the two packages. colcon's crawl does not descend into a
# package it identified, so the link to the repository root (which holds tests/.cache, this
# workspace included, and tests/interop/franka_msgs) finds that one package and loops nowhere.
mkdir -p "$ws/src"
ln -sfn "$root" "$ws/src/touch_locator"
ln -sfn "$root/msg" "$ws/src/touch_locator_msgs"

# 4. colcon build. msg/ as setup.sh builds it (the venv's CMake packages and Python); the node
# with `cargo ament-build --install-base … -- --manifest-path <root>/Cargo.toml --target-dir
# <target> <cargo_args>`, which also installs package.xml and [package.metadata.ros]'s folders.
# colcon takes an argument that looks like an option only with a space before it.
read -ra words <<<"$cargo_args"
spaced=()
for w in "${words[@]}"; do spaced+=(" $w"); done
# cargo ament-build copies the folders over what is there: start them afresh, so a file
# removed from config/ or maps/ is gone from the install too.
rm -rf "$ws/install/touch_locator/share/touch_locator/config" "$ws/install/touch_locator/share/touch_locator/maps"
bin=$target/release/touch_locator
before=$(stat -c %Y.%i "$bin" 2>/dev/null || echo none)
step "colcon build in $ws (cargo $cargo_args, target $target)"
start=$SECONDS
run_logged "$cache/colcon-build.log" "colcon build" \
  env -C "$ws" PATH="$tools/bin:$ros_venv/bin:$PATH" \
  CARGO_COMMAND="$root/tests/interop/colcon-cargo" TOUCH_LOCATOR_TARGET_DIR="$target" \
  CMAKE_PREFIX_PATH="$ros_venv" AMENT_PREFIX_PATH="$ros_venv" \
  "$colcon_venv/bin/colcon" build --base-paths src \
  --event-handlers console_direct+ \
  --cmake-args " -DPython3_EXECUTABLE=$ros_venv/bin/python" " -DBUILD_TESTING=OFF" \
  --cargo-args "${spaced[@]}"
after=$(stat -c %Y.%i "$bin" 2>/dev/null || echo none)
compiled=$(sed -n 's/^ *Compiling \([A-Za-z0-9_-]*\) v[0-9].*/\1/p' "$cache/colcon-build.log" | sort -u | tr '\n' ' ')
if [ -z "$compiled" ] && [ "$before" = "$after" ]; then
  reuse="cargo's build reused: nothing compiled, $bin unchanged"
else
  reuse="cargo compiled: ${compiled:-nothing (relinked $bin)}"
fi
step "colcon build done in $((SECONDS - start)) s; $reuse (log: $cache/colcon-build.log)"

# 5. Check: what the interop tests rely on is there.
installed=$ws/install/touch_locator
[ -x "$installed/lib/touch_locator/touch_locator" ] || die "no $installed/lib/touch_locator/touch_locator"
[ -f "$installed/share/touch_locator/maps/audio_socket.yaml" ] &&
  [ -f "$installed/share/touch_locator/config/fr3.urdf" ] ||
  die "$installed/share/touch_locator lacks maps/ or config/ (Cargo.toml [package.metadata.ros])"
step "ok: $ws/install (touch_locator, touch_locator_msgs)"
