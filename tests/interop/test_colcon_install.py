"""The node as colcon installs it: the workspace of tests/interop/colcon.sh (the repository
root, an ament_cargo package, and msg/), found the way `ros2 run` finds it, runs a search.

tests/interop/run.sh builds the workspace before pytest starts; a missing install fails
these tests (it is never skipped). The search runs the installed node with the source tree
hidden (a tmpfs over it, in a mount namespace of the node's own) from an empty working
directory, so its URDF and the goal's map, both given by bundled name, can only come from
the install's share/touch_locator/.
"""

import os
import subprocess
from pathlib import Path

import pytest

import peers
from conftest import REPO_ROOT

INSTALL = Path(os.environ.get("TOUCH_LOCATOR_COLCON_INSTALL", REPO_ROOT / "tests/.cache/colcon-ws/install"))
PACKAGE = "touch_locator"
SEED = 3
HOLE_RADIUS_M = 0.00175  # maps/audio_socket.yaml: the hole region's radius


@pytest.fixture(scope="module")
def sourced_env():
    """os.environ after `. install/setup.sh`, as a user's shell has it before `ros2 run`."""
    setup = INSTALL / "setup.sh"
    if not setup.is_file():
        pytest.fail(f"{setup} is missing: build the colcon workspace with tests/interop/colcon.sh "
                    "(tests/interop/run.sh does)")
    out = subprocess.run(["sh", "-c", '. "$1" && env -0', "sh", str(setup)],
                         check=True, capture_output=True).stdout
    return dict(item.split("=", 1) for item in out.decode().split("\0") if "=" in item)


@pytest.fixture
def ament_env(sourced_env, monkeypatch):
    """ament_index_python looking where the sourced install space says."""
    monkeypatch.setenv("AMENT_PREFIX_PATH", sourced_env.get("AMENT_PREFIX_PATH", ""))
    return sourced_env


def ros2_run_executable(package, executable):
    """The file `ros2 run PACKAGE EXECUTABLE` starts (ros2run.api.get_executable_path): the
    package's prefix from the ament index, then the executables under <prefix>/lib/<package>."""
    from ament_index_python.packages import get_package_prefix

    base = Path(get_package_prefix(package)) / "lib" / package
    found = []
    for dirpath, dirnames, filenames in os.walk(base):
        dirnames[:] = sorted(d for d in dirnames if d[0] not in "._")
        found += [Path(dirpath) / f for f in sorted(filenames) if os.access(Path(dirpath) / f, os.X_OK)]
    matches = [p for p in found if p.name == executable]
    assert len(matches) == 1, f"executables of {package}: {found}"
    return matches[0]


def test_found_like_ros2_run(ament_env):
    from ament_index_python.packages import get_package_prefix

    prefix = Path(get_package_prefix(PACKAGE))
    assert prefix.resolve() == (INSTALL / PACKAGE).resolve(), ament_env.get("AMENT_PREFIX_PATH")
    assert (prefix / "share/ament_index/resource_index/packages" / PACKAGE).is_file()
    exe = ros2_run_executable(PACKAGE, "touch_locator")
    assert exe == prefix / "lib/touch_locator/touch_locator"
    assert os.access(exe, os.X_OK)
    # The interfaces came from the same workspace.
    assert Path(get_package_prefix("touch_locator_msgs")).resolve() == (INSTALL / "touch_locator_msgs").resolve()


def test_share_holds_package_xml_config_and_maps(ament_env):
    from ament_index_python.packages import get_package_share_directory

    share = Path(get_package_share_directory(PACKAGE))
    assert (share / "package.xml").read_bytes() == (REPO_ROOT / "package.xml").read_bytes()
    for folder in ("config", "maps"):
        source = sorted(p.relative_to(REPO_ROOT / folder) for p in (REPO_ROOT / folder).rglob("*") if p.is_file())
        installed = sorted(p.relative_to(share / folder) for p in (share / folder).rglob("*") if p.is_file())
        assert installed == source, folder
        for rel in source:
            assert (share / folder / rel).read_bytes() == (REPO_ROOT / folder / rel).read_bytes(), rel


def hidden_source_tree(args, cwd, prefix, source):
    """`args` run with the install prefix bind-mounted at `prefix`'s stand-in, then the source
    tree covered by an empty tmpfs, in a private mount namespace; from the empty `cwd`.
    args[0] is the executable under the prefix; the caller's mounts are not touched."""
    exe = Path(args[0])
    stand_in = cwd.parent / "prefix"
    stand_in.mkdir()
    moved = stand_in / exe.relative_to(prefix)
    script = (
        'set -e; mount --bind "$1" "$2"; mount -t tmpfs -o ro,size=1m none "$3"; '
        # Nothing of the source tree is left to fall back on.
        '[ -z "$(ls -A "$3")" ] || { echo "source tree still visible" >&2; exit 3; }; '
        'cd "$4"; shift 4; exec "$@"'
    )
    return ["unshare", "--mount", "--propagation", "private", "sh", "-c", script, "sh",
            str(prefix.resolve()), str(stand_in), str(source), str(cwd), str(moved), *map(str, args[1:])]


def test_installed_node_completes_a_search(ament_env, touch_locator_bin, start_process, ros_domain, tmp_path):
    from action_msgs.msg import GoalStatus
    from geometry_msgs.msg import PointStamped
    from touch_locator_msgs.action import LocateHole
    from ament_index_python.packages import get_package_prefix

    if os.geteuid() != 0:
        pytest.fail("needs root for a mount namespace (unshare -m): run tests/interop/run.sh")
    exe = ros2_run_executable(PACKAGE, "touch_locator")
    # The binary's source-tree fallback is the crate folder it was compiled in: the
    # repository colcon built (colcon-ros-cargo gives cargo the resolved manifest path).
    source = REPO_ROOT.resolve()
    cwd = tmp_path / "cwd"
    cwd.mkdir()
    env = {"ROS_DOMAIN_ID": str(ros_domain)}
    z0, _ = peers.demo_goal_numbers()
    start_process(peers.sim_args(touch_locator_bin, SEED, z0), env=env)
    # No --urdf and no maps_dir: the defaults config/fr3.urdf and maps, found in share.
    node_cmd = [exe, "node", "--loopback", "--ros-args"]
    for p in peers.SIM_PARAMS:
        node_cmd += ["-p", p]
    node = start_process(hidden_source_tree(node_cmd, cwd, Path(get_package_prefix(PACKAGE)), source), env=env)
    peer = peers.peer_once_up(ros_domain, node)
    try:
        true_hole = peers.latched(peer, PointStamped, "/touch_locator_sim/true_hole")
        client = peers.action_client(peer)
        handle = peers.send_goal(peer, client, peers.make_goal("audio_socket"))
        assert handle.accepted, "the installed node rejected the goal"
        response = peer.wait(handle.get_result_async(), 240, "the locate_hole result")
        peer.spin_until(lambda: true_hole, 5, "the sim's true hole")
    finally:
        peer.close()
    r = response.result
    assert response.status == GoalStatus.STATUS_SUCCEEDED, r.message
    assert r.outcome == LocateHole.Result.SUCCEEDED, r.message
    error_m = peers.plane_distance(r.hole_position, true_hole[-1].point)
    assert error_m <= HOLE_RADIUS_M, f"{error_m * 1e3:.2f} mm from the true hole"
    assert node.poll() is None, "the installed node exited"
