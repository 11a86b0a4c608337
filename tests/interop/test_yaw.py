"""A Python task planner (rclpy) gives the node a yaw range for an object turned on its fixture.

The sim turns taskboard_connector 4° about its normal (seed 102: one where that turn moves an
edge under a touch, so the search with the yaw taken as known fails; tests/e2e.rs t23 shows
that). The planner's goal says `yaw_uncertainty` 10°: the search ends SUCCEEDED in the true
hole, the result's `map_yaw ± map_yaw_spread` holds the true yaw, `hole_pose` is turned by
`map_yaw` about the normal, and the feedback counts the yaw hypotheses. A strategy that does not
search yaw is refused naming the field.
"""

import math
from dataclasses import dataclass, field

import pytest

import peers

SEED = 102
MAP = "taskboard_connector"
TRUE_YAW = math.radians(4.0)
RANGE = math.radians(10.0)


@dataclass
class YawRun:
    result: object = None
    feedback: list = field(default_factory=list)
    true_hole: list = field(default_factory=list)
    refused: object = None


@pytest.fixture(scope="module")
def yaw_run(touch_locator_bin, start_module_process, module_ros_domain):
    from geometry_msgs.msg import PointStamped

    extra = ("--yaw-error", repr(TRUE_YAW))
    peer = peers.start_sim_and_node(touch_locator_bin, start_module_process, module_ros_domain, MAP, SEED, extra)
    run = YawRun()
    try:
        run.true_hole = peers.latched(peer, PointStamped, "/touch_locator_sim/true_hole")
        client = peers.action_client(peer)
        goal = peers.make_goal(MAP)
        goal.yaw_uncertainty = RANGE
        handle = peers.send_goal(peer, client, goal, feedback=lambda f: run.feedback.append(f.feedback))
        assert handle.accepted, "the node rejected the goal"
        run.result = peer.wait(handle.get_result_async(), 240, "the locate_hole result").result
        peer.spin_until(lambda: run.true_hole, 5, "the sim's true hole")
        bad = peers.make_goal(MAP, strategy="paper")
        bad.yaw_uncertainty = RANGE
        handle = peers.send_goal(peer, client, bad)
        run.refused = peer.wait(handle.get_result_async(), 30, "the refused goal's result").result if handle.accepted else None
    finally:
        peer.close()
    return run


def test_the_turned_object_is_found_in_the_true_hole(yaw_run):
    from touch_locator_msgs.action import LocateHole

    r = yaw_run.result
    assert r.outcome == LocateHole.Result.SUCCEEDED, r.message
    hole = yaw_run.true_hole[-1].point
    # The connector's socket: a 4 mm recess; the touch that found it lies inside.
    assert peers.plane_distance(r.hole_position, hole) < 0.002


def test_the_result_holds_the_true_yaw(yaw_run):
    r = yaw_run.result
    assert abs(r.map_yaw - TRUE_YAW) <= r.map_yaw_spread, (math.degrees(r.map_yaw), math.degrees(r.map_yaw_spread))
    assert 0 < r.map_yaw_spread <= 2 * RANGE + 0.01
    # Identity map orientation: hole_pose is a turn by map_yaw about z.
    q = r.hole_pose.pose.orientation
    assert abs(q.x) < 1e-12 and abs(q.y) < 1e-12
    assert math.isclose(2 * math.atan2(q.z, q.w), r.map_yaw, abs_tol=1e-9)


def test_the_feedback_counts_the_yaw_hypotheses(yaw_run):
    counts = [f.yaw_hypotheses for f in yaw_run.feedback]
    assert counts and all(c > 1 for c in counts), counts
    assert counts == sorted(counts, reverse=True), counts


def test_a_strategy_that_does_not_search_yaw_is_refused(yaw_run):
    from touch_locator_msgs.action import LocateHole

    r = yaw_run.refused
    assert r is not None and r.outcome == LocateHole.Result.INVALID_GOAL, r
    assert "yaw_uncertainty" in r.message and "paper" in r.message, r.message
