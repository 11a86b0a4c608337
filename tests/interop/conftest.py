"""Shared pieces of the interop tests: the network guard, the node binary, processes.

Run through tests/interop/run.sh, which installs the ROS 2 wheels (setup.sh) and runs
pytest inside a private, loopback-only network namespace.
"""

import os
import signal
import subprocess
from pathlib import Path

import pytest

REPO_ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="session", autouse=True)
def private_network_namespace():
    """Refuse to run where DDS traffic could leave the machine.

    Every interop test may open a DDS participant, so the whole session requires a
    network namespace whose only interface is loopback (tests/interop/run.sh or
    /work/shared/bin/netns-run make one).
    """
    # /proc/net follows the calling process's namespace (/sys/class/net does not).
    with open("/proc/net/dev") as dev:
        interfaces = sorted(line.split(":")[0].strip() for line in dev if ":" in line)
    if interfaces != ["lo"]:
        pytest.exit(
            f"network interfaces {interfaces}: run the interop tests in a private "
            "loopback-only namespace (tests/interop/run.sh)",
            returncode=2,
        )


@pytest.fixture(scope="session")
def touch_locator_bin() -> Path:
    """The node binary built by `cargo build --release` (TOUCH_LOCATOR_BIN overrides)."""
    path = Path(os.environ.get("TOUCH_LOCATOR_BIN", REPO_ROOT / "target/release/touch_locator"))
    if not os.access(path, os.X_OK):
        pytest.fail(f"{path} is missing: run `cargo build --release` first (tests/run.sh does)")
    return path


@pytest.fixture
def start_process(tmp_path):
    """Start a process for the test; it is stopped (SIGINT, then SIGKILL) at teardown.

    `start_process(args, env=None) -> Popen`: `env` is merged over os.environ; output goes
    to a log file in the test's tmp_path, printed when the test ends (shown on failure).
        node = start_process([touch_locator_bin, "node", "--ros-args", "-p", "n_d:=3"])
    """
    started = []

    def start(args, env=None):
        log_path = tmp_path / f"proc{len(started)}-{Path(str(args[0])).name}.log"
        log = open(log_path, "wb")
        proc = subprocess.Popen(
            [str(a) for a in args],
            env={**os.environ, **(env or {})},
            stdin=subprocess.DEVNULL,
            stdout=log,
            stderr=subprocess.STDOUT,
            start_new_session=True,
        )
        started.append((proc, log, log_path))
        return proc

    yield start

    for proc, log, log_path in started:
        if proc.poll() is None:
            proc.send_signal(signal.SIGINT)
            try:
                proc.wait(timeout=5)
            except subprocess.TimeoutExpired:
                proc.kill()
                proc.wait()
        log.close()
        print(f"--- {log_path.name} (exit {proc.returncode}) ---")
        print(log_path.read_text(errors="replace")[-4000:])
