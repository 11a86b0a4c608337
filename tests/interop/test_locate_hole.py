"""A Python task planner (rclpy) calls locate_hole on the Rust node against the Rust sim.

One search is run for the module (`search_run`) while rclpy subscribers record the node's
outputs; the tests judge that recording: the result (hole_position and hole_pose) against
the sim's ground truth, the feedback, the Touch and equilibrium messages as an rclpy
subscriber decodes them, the ~/markers arrays (transient local, all of them kept) and the
last /tf_static message as a subscriber made after the result receives it (tf2's latched
static frames: touch_locator/object and touch_locator/hole under fr3_link0).
"""

import math
from dataclasses import dataclass, field

import pytest

import peers

SEED = 3
HOLE_RADIUS_M = 0.00175  # maps/audio_socket.yaml: the hole region's radius
FORCE_THRESHOLD_N = 3.0  # the node's default `force_threshold`
BASE_FRAME, OBJECT_FRAME, HOLE_FRAME = peers.BASE_FRAME, peers.OBJECT_FRAME, peers.HOLE_FRAME
DELETEALL, CUBE_LIST, SPHERE = peers.DELETEALL, peers.CUBE_LIST, peers.SPHERE


@dataclass
class SearchRun:
    z0: float
    goal: object = None
    result: object = None
    status: int = None
    feedback: list = field(default_factory=list)
    touches: list = field(default_factory=list)
    equilibria: list = field(default_factory=list)
    true_hole: list = field(default_factory=list)
    markers: list = field(default_factory=list)  # every MarkerArray received, in order
    markers_at_goal: int = None  # len(markers) right before the goal was sent
    tf_static: list = field(default_factory=list)  # what the late /tf_static subscriber got


@pytest.fixture(scope="module")
def search_run(touch_locator_bin, start_module_process, module_ros_domain):
    from geometry_msgs.msg import PointStamped, PoseStamped
    from tf2_msgs.msg import TFMessage
    from touch_locator_msgs.msg import Touch
    from visualization_msgs.msg import MarkerArray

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
        run.markers = peers.latched(peer, MarkerArray, "/touch_locator/markers", depth=10)
        client = peers.action_client(peer)
        run.goal = peers.make_goal()

        def mark():
            run.markers_at_goal = len(run.markers)

        handle = peers.send_goal(peer, client, run.goal, before_send=mark,
                                 feedback=lambda m: run.feedback.append(m.feedback))
        assert handle.accepted, "the node rejected the goal"
        response = peer.wait(handle.get_result_async(), 240, "the locate_hole result")
        run.result, run.status = response.result, response.status
        # Feedback and touches travel on other writers than the result: let stragglers in.
        peer.spin_until(lambda: len(run.touches) >= run.result.touches and run.true_hole, 5,
                        "the last Touch message and the sim's true hole")
        # The end's marker array too; not waited for with a failure here, so that a missing
        # one fails test_markers_follow_the_search only.
        peer.spin_until_or_timeout(
            lambda: run.markers and len(peers.markers_of(run.markers[-1], "touches")) >= run.result.touches, 5)
        # A late subscriber: made now, it gets the writer's last /tf_static message only.
        run.tf_static = peers.latched(peer, TFMessage, "/tf_static")
        peer.spin_until_or_timeout(lambda: run.tf_static, 10)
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


# --- /tf_static, hole_pose and ~/markers ------------------------------------------------

def test_tf_static_names_the_object_and_the_hole(search_run):
    frames = peers.final_transforms(search_run.tf_static)
    for child in (OBJECT_FRAME, HOLE_FRAME):
        assert child in frames, f"the last /tf_static message lacks {child}: it has {sorted(frames)}"
        assert frames[child].header.frame_id == BASE_FRAME, (
            f"{child}'s parent is {frames[child].header.frame_id!r}, not {BASE_FRAME!r}")
        peers.assert_rotation(frames[child].transform.rotation, peers.goal_rotation(search_run.goal), child)
    hole = frames[HOLE_FRAME].transform.translation
    peers.assert_same_point(hole, search_run.result.hole_pose.pose.position,
                            f"{HOLE_FRAME}'s translation against the result's hole_pose")
    # Without hole_tolerance the hole frame is the touch that found the hole: inside the true
    # hole (test_hole_frame.py centres it to a millimetre).
    assert search_run.true_hole, "the sim published no true hole"
    truth = search_run.true_hole[-1].point
    error_m = peers.plane_distance(hole, truth)
    assert error_m <= HOLE_RADIUS_M, (
        f"{HOLE_FRAME} at ({hole.x}, {hole.y}) is {error_m * 1e3:.3f} mm from the true hole "
        f"({truth.x}, {truth.y}) in the map plane, outside its {HOLE_RADIUS_M * 1e3:.2f} mm radius")


def test_result_hole_pose(search_run):
    r = search_run.result
    frame = r.hole_pose.header.frame_id
    assert frame == BASE_FRAME, f"hole_pose in {frame!r}, not {BASE_FRAME!r}"
    peers.assert_same_point(r.hole_pose.pose.position, r.hole_position, "hole_pose's position against hole_position")
    peers.assert_rotation(r.hole_pose.pose.orientation, peers.goal_rotation(search_run.goal), "hole_pose's orientation")


def test_markers_follow_the_search(search_run):
    r = search_run.result
    assert search_run.markers_at_goal is not None, "the goal was never sent"
    arrays = search_run.markers[search_run.markers_at_goal:]
    assert arrays, "no ~/markers array after the goal was sent"
    first = [(m.ns, m.action) for m in arrays[0].markers]
    assert len(first) == 1 and first[0][1] == DELETEALL, (
        f"the first array after the goal started is not a lone DELETEALL: {first}")
    for i, a in enumerate(arrays):
        assert a.markers and a.markers[0].action == DELETEALL, (
            f"array {i} after the goal does not begin with DELETEALL: {[(m.ns, m.action) for m in a.markers[:3]]}")
    full = [a for a in arrays if peers.markers_of(a, "faces")]
    assert len(full) >= r.touches, f"{len(full)} full marker arrays for {r.touches} touches"

    last = arrays[-1]
    assert peers.markers_of(last, "faces"), (
        f"the last array is not a full state array: {[(m.ns, m.action) for m in last.markers]}")
    # The touches: one sphere per touch, at the Touch message's contact.
    touches = sorted(peers.markers_of(last, "touches"), key=lambda m: m.id)
    assert [m.id for m in touches] == list(range(1, r.touches + 1)), (
        f"touch marker ids {[m.id for m in touches]} for {r.touches} touches")
    contacts = {t.index: t.contact for t in search_run.touches}
    for m in touches:
        assert m.type == SPHERE, f"touch marker {m.id} is of type {m.type}, not SPHERE ({SPHERE})"
        assert m.header.frame_id == BASE_FRAME, f"touch marker {m.id} in {m.header.frame_id!r}, not {BASE_FRAME!r}"
        assert m.id in contacts, f"no Touch message with index {m.id}"
        peers.assert_same_point(m.pose.position, contacts[m.id], f"touch marker {m.id} against its Touch contact")
    # The faces and the goal region, drawn in the map frame at the estimated placement: the
    # final /tf_static's object frame.
    obj = peers.final_transforms(search_run.tf_static).get(OBJECT_FRAME)
    assert obj is not None, f"the last /tf_static message lacks {OBJECT_FRAME}"
    for ns in ("faces", "goal"):
        found = peers.markers_of(last, ns)
        assert len(found) == 1, f"{len(found)} markers of ns {ns!r} in the last array"
        m = found[0]
        assert m.type == CUBE_LIST, f"{ns} marker of type {m.type}, not CUBE_LIST ({CUBE_LIST})"
        assert m.header.frame_id == BASE_FRAME, f"{ns} marker in {m.header.frame_id!r}, not {BASE_FRAME!r}"
        assert len(m.points) > 0, f"{ns}: no points"
        assert len(m.colors) == len(m.points), f"{ns}: {len(m.colors)} colors for {len(m.points)} points"
        peers.assert_same_point(m.pose.position, obj.transform.translation, f"{ns} marker's position against {OBJECT_FRAME}")
        q, t = m.pose.orientation, obj.transform.rotation
        off = max(abs(q.x - t.x), abs(q.y - t.y), abs(q.z - t.z), abs(q.w - t.w))
        assert off <= 1e-9, f"{ns} marker's orientation {q} is not {OBJECT_FRAME}'s rotation {t}"
    estimate = peers.markers_of(last, "estimate")
    assert len(estimate) == 1, f"{len(estimate)} estimate markers in the last array"
    assert estimate[0].type == SPHERE, f"estimate marker of type {estimate[0].type}, not SPHERE ({SPHERE})"
    assert estimate[0].header.frame_id == BASE_FRAME, (
        f"estimate marker in {estimate[0].header.frame_id!r}, not {BASE_FRAME!r}")
