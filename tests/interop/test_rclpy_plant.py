"""The node against a plant of rclpy's (rclpy_plant.py) instead of the Rust sim, once per
controller profile, the plant behind a stand-in for that profile's controller.

The plant is a different implementation from the sim (Python IK, its own contact model) on
another DDS stack (Fast DDS), so a search that completes here does not lean on anything the
sim and the node happen to share. Each stand-in keeps its controller's interface contract
(topic, QoS, frame rule, single-publisher rule, stiffness call and filter; rclpy_plant.py
names the sources) and presses with the stiffness in force in it, whose defaults are the
controller's own: a stiffness call the node never made shows as a contact at the wrong
stiffness, and the stand-in counts the calls.
"""

import itertools
import json
import os
import signal
import subprocess
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pytest

import peers

PLANT = Path(__file__).resolve().parent / "rclpy_plant.py"
HOLE_RADIUS_M = 0.00175
# Where the hole truly is relative to the initial guess: the guess lands on the housing.
HOLE_FROM_GUESS_M = np.array([0.004, -0.006])
PROFILES = ["generic", "franka_example", "crisp", "fzi_compliance"]
# A real FR3's /joint_states: franka's launch merges them at about 30 Hz; a loaded link loses
# some. Every profile's search runs so, on the node's default parameters.
FR3_JOINTS = ["--joint-rate", "30", "--lose-every", "15"]
# Profiles whose stiffness the node sets by a call it waits for (src/params/controller.rs).
CALLED = {"franka_example", "crisp", "fzi_compliance"}
FRANKA_SERVICE = "/cartesian_impedance_example_controller/set_cartesian_stiffness"
# franka's filter leaves 0.995^1000 = 0.7 % of a stiffness step after the node's 1 s settle.
FRANKA_SETTLED_REL = 0.01
REFUSED = "refused by the stand-in (--refuse-stiffness)"
# Domains of this module's own (conftest hands out 10..199).
_domains = itertools.count(200)


@dataclass
class Run:
    profile: str
    z0: float
    hole: np.ndarray
    params: dict = field(default_factory=dict)
    result: object = None
    status: int = None
    accepted: bool = None
    touches: list = field(default_factory=list)
    feedback: list = field(default_factory=list)
    summary: dict = None
    search_s: float = None


def stop(proc, timeout_s=10.0):
    """SIGINT, then SIGKILL: the stand-in writes its final summary on SIGINT."""
    if proc.poll() is None:
        proc.send_signal(signal.SIGINT)
        try:
            proc.wait(timeout=timeout_s)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()


def plant_args(hole, z0, controller, summary, *extra):
    return [sys.executable, PLANT, "--hole", *(repr(float(v)) for v in hole), "--base-height", repr(float(z0)),
            "--controller", controller, "--summary", summary, "--seconds", "200", *extra]


def wait_until_streaming(peer, plant):
    """A goal sent before the node hears the plant is refused SENSOR_FAULT (rightly): wait
    until the plant streams and the node's joint-state subscription is in the graph."""
    from sensor_msgs.msg import JointState

    joints = peers.subscribe(peer, JointState, "/joint_states", depth=1)
    heard = lambda: joints and peer.node.count_subscribers("/joint_states") >= 2  # noqa: E731
    peer.spin_until(lambda: plant.poll() is not None or heard(), 30,
                    "the plant's joint states and the node's subscription to them")
    assert plant.poll() is None, "the plant stopped"


def wait_for_stiffness_client(peer, profile, controller_name=""):
    """The node's stiffness client matched on the stand-in's service (a call made before
    discovery matched it would go unanswered and the goal would end SENSOR_FAULT)."""
    if profile not in CALLED:
        return
    from rclpy_plant import DEFAULT_NAMES

    name = controller_name or DEFAULT_NAMES[profile]
    service = f"{name}/set_cartesian_stiffness" if profile == "franka_example" else f"{name}/set_parameters"
    peer.spin_until(lambda: peer.node.count_clients(service) >= 1, 30, f"the node's client of {service}")


def node_params(peer, names):
    """The node's own values of these parameters (its parameter services)."""
    client = peers.parameter_client(peer)
    values = peer.wait(client.get_parameters(names), 15, "the node's parameters").values
    return {n: v.double_value for n, v in zip(names, values)}


def read_summary(path):
    return json.loads(Path(path).read_text())


def run_search(profile, binary, start, tmp, goal_kwargs=None, node_profile=None, plant_extra=()):
    """One locate_hole goal against `profile`'s stand-in (the node told `node_profile`,
    default the same); stops both and returns what was seen."""
    domain = next(_domains)
    env = {"ROS_DOMAIN_ID": str(domain)}
    z0, guess = peers.demo_goal_numbers()
    run = Run(profile=profile, z0=z0, hole=guess[:2] + HOLE_FROM_GUESS_M)
    summary = tmp / f"{profile}-summary.json"
    plant = start(plant_args(run.hole, z0, profile, summary, *plant_extra), env=env)
    node = start(peers.node_args(binary, [f"controller:={node_profile or profile}"]), env=env)
    peer = peers.peer_once_up(domain, node)
    try:
        from touch_locator_msgs.msg import Touch

        wait_until_streaming(peer, plant)
        if node_profile in (None, profile):
            wait_for_stiffness_client(peer, profile)
        run.params = node_params(peer, ["force_threshold", "normal_stiffness", "lateral_stiffness"])
        run.touches = peers.subscribe(peer, Touch, "/touch_locator/touches")
        peer.spin_for(0.5)
        client = peers.action_client(peer)
        t0 = time.monotonic()
        handle = peers.send_goal(peer, client, peers.make_goal(**(goal_kwargs or {})),
                                 feedback=lambda m: run.feedback.append(m.feedback))
        run.accepted = handle.accepted
        if handle.accepted:
            response = peer.wait(handle.get_result_async(), 180, f"the result against the {profile} stand-in")
            run.search_s = time.monotonic() - t0
            run.result, run.status = response.result, response.status
            peer.spin_until(lambda: len(run.touches) >= run.result.touches, 5, "the last Touch message")
        assert plant.poll() is None, "the plant died during the search"
        assert node.poll() is None, "the node died during the search"
    finally:
        peer.close()
        stop(plant)
        stop(node)
    run.summary = read_summary(summary)
    assert run.summary["finished"], "the stand-in did not write its final summary"
    return run


def figures(run):
    s = run.summary
    r = run.result
    return (f"{run.profile}: {r.touches if r else '-'} touches, {s['calls']} stiffness calls "
            f"({s['refused']} refused), {len(s['contacts'])} contacts, peak {s['peak_force_n']:.2f} N, "
            f"search {run.search_s or 0:.1f} s (elapsed_s {r.elapsed_s if r else 0:.1f}), "
            f"plant {s['rate_hz']:.0f} Hz, {s['joint_states']} joint states ({s.get('joint_states_lost', 0)} lost)")


# --- The judgements, shared by the searches and the negative tests ----------------------

def call_problems(run):
    """Stiffness set before every descent: the soft one before each contact, the stiff one
    between contacts, and (profiles that call) exactly the calls src/touch/machine.rs makes:
    one stiff call as a goal's first touch starts (its machine has no stiffness applied), then
    per touch the soft one before its descent (`to_descent` → `Phase::Stiffen`) and the stiff
    one before the retract after a contact; after no contact the retract makes none and the next
    touch's start does. Hence 2 per touch, + 1, − 1 when the last touch found nothing."""
    s, r = run.summary, run.result
    soft, stiff = run.params["normal_stiffness"], run.params["lateral_stiffness"]
    problems = []
    n = r.touches if r is not None else 0
    if s["calls"] < 2 * n:
        problems.append(f"{s['calls']} stiffness calls for {n} touches (want >= {2 * n})")
    pauses = run.feedback[-1].sensor_pauses if run.feedback else 0
    if run.profile in CALLED and n and len(run.touches) == n and pauses == 0:
        want = 1 + 2 * n - (0 if run.touches[-1].contact_found else 1)
        if s["calls"] != want:
            problems.append(f"{s['calls']} stiffness calls for {n} touches, the node makes {want}")
    calls = [c for c in s["call_log"] if c["ok"]]
    prev_t = -1.0
    for i, c in enumerate(s["contacts"]):
        before = [k for k in calls if k["t"] <= c["t"]]
        if not before or before[-1]["stiffness"][2] != soft:
            got = before[-1]["stiffness"][2] if before else None
            problems.append(f"contact {i + 1} at {c['t']} s: the last stiffness call before it set k_z {got}, "
                            f"not the soft {soft}")
        between = [k["stiffness"][2] for k in before if k["t"] > prev_t]
        if i > 0 and stiff not in between:
            problems.append(f"contact {i + 1}: no stiff ({stiff}) call since contact {i}")
        prev_t = c["t"]
    return problems


def onset_problems(run):
    """The soft normal stiffness in force in the controller at the first sample of every contact."""
    s = run.summary
    soft = run.params["normal_stiffness"]
    rel = FRANKA_SETTLED_REL if run.profile == "franka_example" else 1e-9
    problems = [] if s["contacts"] else ["the stand-in saw no contact"]
    for i, c in enumerate(s["contacts"]):
        if abs(c["kz"] - soft) > rel * soft:
            problems.append(f"contact {i + 1} at {c['t']} s: k_z {c['kz']:.1f} N/m in force "
                            f"(asked {c['kz_target']:.1f}), not the soft {soft}")
    return problems


def peak_problems(run):
    limit = run.params["force_threshold"] + 1.0
    peak = run.summary["peak_force_n"]
    return [] if peak <= limit else [f"peak contact force {peak:.2f} N > force_threshold + 1 N = {limit:.2f} N"]


# --- One search per profile -------------------------------------------------------------

@pytest.fixture(scope="module", params=PROFILES)
def search(request, touch_locator_bin, tmp_path_factory):
    """One full search against the profile's stand-in; its processes are stopped (logs
    printed) before the tests judge, so the next profile starts on an idle machine."""
    log_dir = tmp_path_factory.mktemp(f"standin-{request.param}")
    procs = []

    def start(args, env):
        name = Path(str(args[1] if args[0] == sys.executable else args[0])).name
        log = open(log_dir / f"proc{len(procs)}-{name}.log", "wb")
        proc = subprocess.Popen([str(a) for a in args], env={**os.environ, **env}, stdin=subprocess.DEVNULL,
                                stdout=log, stderr=subprocess.STDOUT, start_new_session=True)
        proc.log_path = log.name
        procs.append((proc, log))
        return proc

    try:
        run = run_search(request.param, touch_locator_bin, start, log_dir, plant_extra=FR3_JOINTS)
    finally:
        for proc, log in procs:
            stop(proc)
            log.close()
            print(f"--- {Path(log.name).name} (exit {proc.returncode}) ---")
            print(Path(log.name).read_text(errors="replace")[-3000:])
    print(figures(run))
    return run


def test_kinematics_helpers_reproduce_the_ready_tcp():
    # The TCP that src/kinematics's own test pins for the ready pose.
    assert np.allclose(peers.ready_tcp(), [0.306890567, 0.0, 0.486882052], atol=1e-8)
    target = peers.fk(peers.READY_POSE)
    target[:3, 3] += [0.01, -0.02, -0.05]
    q, err = peers.ik(target, peers.READY_POSE)
    assert err < 1e-8 and np.allclose(peers.fk(q), target, atol=1e-8)


def test_search_succeeds_in_the_true_hole(search):
    from action_msgs.msg import GoalStatus
    from touch_locator_msgs.action import LocateHole

    r = search.result
    assert search.accepted, "the node rejected the goal"
    assert search.status == GoalStatus.STATUS_SUCCEEDED, f"{r.outcome}: {r.message} ({figures(search)})"
    assert r.outcome == LocateHole.Result.SUCCEEDED
    error_m = np.hypot(r.hole_position.x - search.hole[0], r.hole_position.y - search.hole[1])
    assert error_m <= HOLE_RADIUS_M, f"hole_position {r.hole_position} is {error_m * 1e3:.2f} mm from the placed hole"
    assert abs(r.hole_position.z - (search.z0 + 0.005)) < 0.001, "the contact is not on the hole's floor"
    s = search.summary
    assert s["targets"] > 0, "the stand-in took no target pose"
    assert s["targets_dropped"] == 0, f"{s['targets_dropped']} targets in another frame than fr3_link0"
    assert s["targets_ignored"] == 0, f"{s['targets_ignored']} targets ignored for a second publisher"
    assert s.get("joint_states_lost", 0) >= 1, "the plant lost no joint state: the 30 Hz lossy link was not run"


def test_stiffness_is_set_before_every_descent(search):
    problems = call_problems(search)
    assert not problems, f"{problems} ({figures(search)}; calls {search.summary['call_log']})"


def test_soft_stiffness_is_in_force_at_every_contact(search):
    problems = onset_problems(search)
    assert not problems, f"{problems} ({figures(search)})"


def test_peak_contact_force_within_threshold_plus_1n(search):
    problems = peak_problems(search)
    assert not problems, f"{problems} ({figures(search)}; contacts {search.summary['contacts']})"


# --- The checks are real ----------------------------------------------------------------

def test_a_stiffness_never_set_is_caught(touch_locator_bin, start_process, tmp_path):
    """The node told `generic` drives a franka_example stand-in: it never calls the service,
    so the controller presses at its own default (150 N/m), and the checks above say so."""
    run = run_search("franka_example", touch_locator_bin, start_process, tmp_path,
                     goal_kwargs={"max_touches": 1}, node_profile="generic")
    print(figures(run))
    s = run.summary
    assert s["calls"] == 0 and s["refused"] == 0, s["call_log"]
    assert s["contacts"], "the stand-in saw no contact"
    problems = call_problems(run) + onset_problems(run)
    assert any("stiffness calls for 1 touches" in p for p in problems), problems
    assert any("k_z 150.0 N/m in force" in p for p in problems), problems


def test_a_refused_stiffness_call_ends_the_goal_sensor_fault_naming_the_service(
        touch_locator_bin, start_process, tmp_path):
    from touch_locator_msgs.action import LocateHole

    run = run_search("franka_example", touch_locator_bin, start_process, tmp_path, plant_extra=["--refuse-stiffness"])
    print(figures(run))
    r = run.result
    print(f"refused stiffness: outcome {r.outcome}: {r.message}")
    assert run.accepted
    assert r.outcome == LocateHole.Result.SENSOR_FAULT, f"{r.outcome}: {r.message}"
    assert FRANKA_SERVICE in r.message and REFUSED in r.message, r.message
    s = run.summary
    assert s["refused"] == 1 and s["calls"] == 0, s["call_log"]
    assert not s["contacts"], "the probe touched though the stiffness was refused"


def test_crisp_goal_refused_while_another_node_publishes_on_target_pose(touch_locator_bin, start_process, tmp_path):
    """crisp ignores target_pose while the topic has more than one publisher: the node must
    not start a search it could not steer, and must say who else publishes there."""
    from geometry_msgs.msg import PoseStamped
    from touch_locator_msgs.action import LocateHole

    domain = next(_domains)
    env = {"ROS_DOMAIN_ID": str(domain)}
    z0, guess = peers.demo_goal_numbers()
    hole = guess[:2] + HOLE_FROM_GUESS_M
    summary = tmp_path / "crisp-summary.json"
    plant = start_process(plant_args(hole, z0, "crisp", summary), env=env)
    node = start_process(peers.node_args(touch_locator_bin, ["controller:=crisp"]), env=env)
    peer = peers.peer_once_up(domain, node)
    import rclpy

    other = rclpy.create_node("second_commander", context=peer.context)
    peer.executor.add_node(other)
    try:
        wait_until_streaming(peer, plant)
        wait_for_stiffness_client(peer, "crisp")
        other.create_publisher(PoseStamped, "/target_pose", 1)
        peer.spin_until(lambda: peer.node.count_publishers("/target_pose") >= 2, 15,
                        "the node's and second_commander's publishers on /target_pose")
        peer.spin_for(1.0)
        client = peers.action_client(peer)
        handle = peers.send_goal(peer, client, peers.make_goal())
        assert handle.accepted, "the goal was rejected outright: no result message can name the other publisher"
        response = peer.wait(handle.get_result_async(), 60, "the result with a second /target_pose publisher")
    finally:
        peer.executor.remove_node(other)
        other.destroy_node()
        peer.close()
        stop(plant)
    r = response.result
    print(f"crisp with a second publisher: outcome {r.outcome}: {r.message}")
    assert r.outcome == LocateHole.Result.INVALID_GOAL, f"{r.outcome}: {r.message}"
    assert "second_commander" in r.message and "/target_pose" in r.message, f"{r.outcome}: {r.message}"
    assert r.touches == 0, f"{r.touches} touches made with a second publisher on /target_pose"
    s = read_summary(summary)
    assert not s["contacts"], "the probe touched with a second publisher on /target_pose"
