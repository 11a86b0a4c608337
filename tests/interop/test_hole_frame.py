"""The located hole as a tf2 frame an rclpy node can use, to a millimetre.

One search with `hole_tolerance:=0.0008` (the node centres on the hole once a touch has
found it) while an rclpy node listens as the next node in a cell would: after the result, a
new transient-local subscriber to /tf_static gets the hole frame, which must lie within
1 mm of the sim's true hole, equal the result's hole_pose, and sit under fr3_link0 beside
the object frame. Without centring (test_locate_hole.py) the frame is the touch that found
the hole, anywhere in it.
"""

from dataclasses import dataclass, field

import pytest

import peers

SEED = 5
TOLERANCE_M = 0.0008
ACCURACY_M = 0.001  # the hole frame within 1 mm of the true hole
HOLE_RADIUS_M = 0.00175  # maps/audio_socket.yaml: the hole region's radius


@dataclass
class CentredRun:
    goal: object = None
    result: object = None
    touches: list = field(default_factory=list)
    true_hole: list = field(default_factory=list)
    tf_static: list = field(default_factory=list)


@pytest.fixture(scope="module")
def centred(touch_locator_bin, start_module_process, module_ros_domain):
    from geometry_msgs.msg import PointStamped
    from tf2_msgs.msg import TFMessage
    from touch_locator_msgs.msg import Touch

    params = (f"hole_tolerance:={TOLERANCE_M}",)
    peer = peers.start_sim_and_node(
        touch_locator_bin, start_module_process, module_ros_domain, "audio_socket", SEED, node_params=params
    )
    run = CentredRun()
    try:
        run.touches = peers.subscribe(peer, Touch, "/touch_locator/touches")
        run.true_hole = peers.latched(peer, PointStamped, "/touch_locator_sim/true_hole")
        client = peers.action_client(peer)
        run.goal = peers.make_goal()
        handle = peers.send_goal(peer, client, run.goal)
        assert handle.accepted, "the node rejected the goal"
        response = peer.wait(handle.get_result_async(), 240, "the locate_hole result")
        run.result = response.result
        peer.spin_until(lambda: len(run.touches) >= run.result.touches and run.true_hole, 5,
                        "the last Touch message and the sim's true hole")
        # The next node in the cell starts now: it gets the last /tf_static message only.
        run.tf_static = peers.latched(peer, TFMessage, "/tf_static")
        peer.spin_until(lambda: run.tf_static, 10, "the latched /tf_static message")
    finally:
        peer.close()
    return run


def test_the_hole_frame_is_within_a_millimetre_of_the_true_hole(centred):
    from touch_locator_msgs.action import LocateHole

    r = centred.result
    assert r.outcome == LocateHole.Result.SUCCEEDED, r.message
    assert "centred on it" in r.message, r.message
    frames = peers.final_transforms(centred.tf_static)
    assert set(frames) >= {peers.OBJECT_FRAME, peers.HOLE_FRAME}, sorted(frames)
    for child in (peers.OBJECT_FRAME, peers.HOLE_FRAME):
        assert frames[child].header.frame_id == peers.BASE_FRAME, frames[child].header
        peers.assert_rotation(frames[child].transform.rotation, peers.goal_rotation(centred.goal), child)
    hole = frames[peers.HOLE_FRAME].transform.translation
    truth = centred.true_hole[-1].point
    error_m = peers.plane_distance(hole, truth)
    assert error_m <= ACCURACY_M, (
        f"the hole frame ({hole.x}, {hole.y}) is {error_m * 1e3:.3f} mm from the true hole ({truth.x}, {truth.y})")
    # hole_pose is the same point; hole_position stays the touch that found the hole.
    peers.assert_same_point(r.hole_pose.pose.position, hole, "hole_pose against the hole frame")
    assert r.hole_pose.header.frame_id == peers.BASE_FRAME
    found = [t for t in centred.touches if t.region_name == "hole"]
    assert found, [t.region_name for t in centred.touches]
    assert any(t.contact == r.hole_position for t in found), "hole_position is not a touch on the hole"
    assert peers.plane_distance(r.hole_position, truth) <= HOLE_RADIUS_M


def test_centring_took_touches_after_the_hole_was_found(centred):
    r = centred.result
    first_hole = next(t.index for t in centred.touches if t.region_name == "hole")
    assert r.touches > first_hole, f"the search ended at touch {r.touches}, the hole was found at {first_hole}"
    assert [t.index for t in centred.touches] == list(range(1, r.touches + 1))
