"""A Python task planner (rclpy) calls locate_hole on the Rust node against the Rust sim.

One search is run for the module (`search_run`) while rclpy subscribers record the node's
outputs; the tests judge that recording: the result against the sim's ground truth, the
feedback, and the Touch and equilibrium messages as an rclpy subscriber decodes them.
"""

import math
from dataclasses import dataclass, field

import pytest

import peers

SEED = 3
HOLE_RADIUS_M = 0.00175  # maps/audio_socket.yaml: the hole region's radius
FORCE_THRESHOLD_N = 3.0  # the node's default `force_threshold`


@dataclass
class SearchRun:
    z0: float
    result: object = None
    status: int = None
    feedback: list = field(default_factory=list)
    touches: list = field(default_factory=list)
    equilibria: list = field(default_factory=list)
    true_hole: list = field(default_factory=list)


@pytest.fixture(scope="module")
def search_run(touch_locator_bin, start_module_process, module_ros_domain):
    from geometry_msgs.msg import PointStamped, PoseStamped
    from touch_locator_msgs.msg import Touch

    env = {"ROS_DOMAIN_ID": str(module_ros_domain)}
    z0, _ = peers.demo_goal_numbers()
    start_module_process(peers.sim_args(touch_locator_bin, SEED, z0), env=env)
    node = start_module_process(peers.node_args(touch_locator_bin), env=env)
    peer = peers.peer_once_up(module_ros_domain, node)
    run = SearchRun(z0=z0)
    try:
        run.touches = peers.subscribe(peer, Touch, "/touch_locator/touches")
        run.equilibria = peers.subscribe(peer, PoseStamped, "/cartesian_impedance_example_controller/equilibrium_pose")
        run.true_hole = peers.latched(peer, PointStamped, "/touch_locator_sim/true_hole")
        client = peers.action_client(peer)
        handle = peers.send_goal(peer, client, peers.make_goal(),
                                 feedback=lambda m: run.feedback.append(m.feedback))
        assert handle.accepted, "the node rejected the goal"
        response = peer.wait(handle.get_result_async(), 240, "the locate_hole result")
        run.result, run.status = response.result, response.status
        # Feedback and touches travel on other writers than the result: let stragglers in.
        peer.spin_until(lambda: len(run.touches) >= run.result.touches and run.true_hole, 5,
                        "the last Touch message and the sim's true hole")
        peer.spin_for(0.5)
    finally:
        peer.close()
    return run


def test_goal_succeeds_inside_the_true_hole(search_run):
    from action_msgs.msg import GoalStatus
    from touch_locator_msgs.action import LocateHole

    r = search_run.result
    assert search_run.status == GoalStatus.STATUS_SUCCEEDED, r.message
    assert r.outcome == LocateHole.Result.SUCCEEDED, r.message
    truth = search_run.true_hole[-1].point
    error_m = peers.plane_distance(r.hole_position, truth)
    assert error_m <= HOLE_RADIUS_M, (
        f"hole_position {r.hole_position} is {error_m * 1e3:.2f} mm from the true hole {truth} in the map plane")
    assert r.touches >= 1
    assert r.elapsed_s > 0
    assert r.base_height == pytest.approx(search_run.z0, abs=1e-9)


def test_feedback_after_every_touch(search_run):
    fb = search_run.feedback
    assert len(fb) == search_run.result.touches, [f.touch for f in fb]
    assert [f.touch for f in fb] == list(range(1, len(fb) + 1))
    assert all(f.phase in ("height_estimation", "registration", "spiral", "moving") for f in fb), [f.phase for f in fb]
    # The last contact reported is the result's hole position.
    last = fb[-1].contact
    assert peers.plane_distance(last, search_run.result.hole_position) < 1e-9
    # The candidate area never grows.
    areas = [f.candidate_area for f in fb]
    assert all(b <= a + 1e-12 for a, b in zip(areas, areas[1:])), areas


def test_touch_messages(search_run):
    touches = search_run.touches
    assert [t.index for t in touches] == list(range(1, search_run.result.touches + 1))
    for t in touches:
        assert t.header.frame_id == "fr3_link0"
        assert t.contact_found, t
        assert t.region_name in ("table", "housing", "hole"), t.region_name
        assert t.region >= 0
        assert FORCE_THRESHOLD_N <= t.force_n <= FORCE_THRESHOLD_N + 1.5, [t.force_n for t in touches]
        # The contact height names the face: table z0, housing z0 + 10 mm, hole floor z0 + 5 mm.
        face = {"table": 0.0, "housing": 0.010, "hole": 0.005}[t.region_name]
        assert t.contact.z - search_run.z0 == pytest.approx(face, abs=0.001), (t.region_name, t.contact.z)
        assert t.header.stamp.sec > 0
    assert touches[-1].region_name == "hole"
    assert touches[-1].contact == search_run.result.hole_position


def test_equilibrium_poses(search_run):
    poses = search_run.equilibria
    assert len(poses) > 100, len(poses)
    for p in poses:
        assert p.header.frame_id == "fr3_link0"
        q = p.pose.orientation
        assert math.sqrt(q.x**2 + q.y**2 + q.z**2 + q.w**2) == pytest.approx(1.0, abs=1e-9)
        # The probe points down: the TCP z axis is -z of the base.
        r = peers.quat_to_matrix(q.x, q.y, q.z, q.w)
        assert r[2, 2] == pytest.approx(-1.0, abs=1e-6)
    stamps = [p.header.stamp.sec + p.header.stamp.nanosec * 1e-9 for p in poses]
    assert all(b >= a for a, b in zip(stamps, stamps[1:])), "stamps go backwards"
    # It pressed below the table (the contact stop needs force_threshold / 200 N/m) and never
    # rose above where it started, the ready pose.
    zs = [p.pose.position.z for p in poses]
    assert min(zs) < search_run.z0
    assert max(zs) <= peers.ready_tcp()[2] + 0.001
