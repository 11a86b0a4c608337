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


class Processes:
    """Processes started for a test or a module, stopped (SIGINT, then SIGKILL) at teardown."""

    def __init__(self, log_dir):
        self.log_dir = Path(log_dir)
        self.started = []

    def start(self, args, env=None):
        log_path = self.log_dir / f"proc{len(self.started)}-{Path(str(args[0])).name}.log"
        log = open(log_path, "wb")
        proc = subprocess.Popen(
            [str(a) for a in args],
            env={**os.environ, **(env or {})},
            stdin=subprocess.DEVNULL,
            stdout=log,
            stderr=subprocess.STDOUT,
            start_new_session=True,
        )
        proc.log_path = log_path
        self.started.append((proc, log, log_path))
        return proc

    def stop_all(self):
        for proc, log, log_path in self.started:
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


@pytest.fixture
def start_process(tmp_path):
    """Start a process for the test; it is stopped (SIGINT, then SIGKILL) at teardown.

    `start_process(args, env=None) -> Popen`: `env` is merged over os.environ; output goes
    to a log file in the test's tmp_path (`proc.log_path`), printed when the test ends
    (shown on failure).
        node = start_process([touch_locator_bin, "node", "--ros-args", "-p", "n_d:=3"])
    """
    processes = Processes(tmp_path)
    yield processes.start
    processes.stop_all()


@pytest.fixture(scope="module")
def start_module_process(tmp_path_factory):
    """`start_process` for module-scoped fixtures: stopped when the module's tests are done."""
    processes = Processes(tmp_path_factory.mktemp("module-procs"))
    yield processes.start
    processes.stop_all()


_domains = iter(range(10, 200))


def _next_domain():
    return next(_domains)


@pytest.fixture
def ros_domain():
    """A ROS_DOMAIN_ID of this test's own, so tests cannot hear each other's nodes."""
    return _next_domain()


@pytest.fixture(scope="module")
def module_ros_domain():
    """A ROS_DOMAIN_ID shared by one module's tests and no other's."""
    return _next_domain()
