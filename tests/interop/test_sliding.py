"""A Python task planner (rclpy) asks for the sliding searches of the paper's Sec. 4.3.

The sim places the connector board (seed 3) and the planner sends `strategy: spiral`, then
`strategy: combined`, as a connector user would: both end SUCCEEDED in the true socket, the
feedback is in phase `spiral` with the path slid so far, and combined slides less than the
spiral (tests/e2e.rs t24 and tests/slide.rs measure the same over 20 placements). Then an
operator sets `hole_tolerance` and combined reports the socket's centre, felt between its
walls.
"""

import re
from dataclasses import dataclass, field

import pytest

import peers

SEED = 3
MAP = "taskboard_connector"


@dataclass
class SlideRun:
    results: dict = field(default_factory=dict)
    feedback: dict = field(default_factory=dict)
    true_hole: list = field(default_factory=list)


@pytest.fixture(scope="module")
def slide_run(touch_locator_bin, start_module_process, module_ros_domain):
    from geometry_msgs.msg import PointStamped

    peer = peers.start_sim_and_node(touch_locator_bin, start_module_process, module_ros_domain, MAP, SEED)
    run = SlideRun()
    try:
        run.true_hole = peers.latched(peer, PointStamped, "/touch_locator_sim/true_hole")
        client = peers.action_client(peer)
        for strategy in ("spiral", "combined"):
            feedback = run.feedback.setdefault(strategy, [])
            goal = peers.make_goal(MAP, strategy=strategy)
            handle = peers.send_goal(peer, client, goal, feedback=lambda f, fb=feedback: fb.append(f.feedback))
            assert handle.accepted, f"the node rejected the {strategy} goal"
            run.results[strategy] = peer.wait(handle.get_result_async(), 240, f"the {strategy} result").result
        # An operator asks for the hole's centre (`ros2 param set ... hole_tolerance 0.001`):
        # combined then feels the socket's walls after the drop.
        from rclpy.parameter import Parameter

        params = peers.parameter_client(peer)
        set_tol = params.set_parameters([Parameter("hole_tolerance", value=0.001)])
        assert peer.wait(set_tol, 10, "set hole_tolerance").results[0].successful
        handle = peers.send_goal(peer, client, peers.make_goal(MAP, strategy="combined"))
        assert handle.accepted, "the node rejected the centring goal"
        run.results["centred"] = peer.wait(handle.get_result_async(), 240, "the centring result").result
        peer.spin_until(lambda: run.true_hole, 5, "the sim's true hole")
    finally:
        peer.close()
    return run


@pytest.mark.parametrize("strategy", ["spiral", "combined"])
def test_the_sliding_search_ends_in_the_true_socket(slide_run, strategy):
    from touch_locator_msgs.action import LocateHole

    r = slide_run.results[strategy]
    assert r.outcome == LocateHole.Result.SUCCEEDED, r.message
    hole = slide_run.true_hole[-1].point
    # The socket's goal region: plug centres within 2 mm of the socket's centre.
    assert peers.plane_distance(r.hole_position, hole) < 0.0021, r.hole_position
    # The message tells the path slid, as the feedback counted it, and the lift at the end.
    slid_mm = float(re.search(r"slid ([0-9.]+) mm", r.message).group(1))
    assert abs(slid_mm - slide_run.feedback[strategy][-1].path_length * 1e3) < 0.11, r.message
    assert "lifted to the safe height" in r.message, r.message


@pytest.mark.parametrize("strategy", ["spiral", "combined"])
def test_the_feedback_shows_the_spiral_and_the_path(slide_run, strategy):
    fb = slide_run.feedback[strategy]
    assert any(f.phase == "spiral" for f in fb), [f.phase for f in fb]
    paths = [f.path_length for f in fb]
    assert paths == sorted(paths) and paths[-1] > 0.001, paths[-5:]


def test_combined_slides_less_than_the_spiral(slide_run):
    spiral = slide_run.feedback["spiral"][-1].path_length
    combined = slide_run.feedback["combined"][-1].path_length
    assert combined < spiral, (combined, spiral)


def test_with_hole_tolerance_combined_centres_between_the_socket_walls(slide_run):
    """hole_pose is the midpoint of the socket's walls, felt from its floor after the drop:
    within 1 mm of the true socket centre (the drop, hole_position, may be 2 mm off)."""
    from touch_locator_msgs.action import LocateHole

    r = slide_run.results["centred"]
    assert r.outcome == LocateHole.Result.SUCCEEDED, r.message
    assert "centred between its walls" in r.message, r.message
    hole = slide_run.true_hole[-1].point
    assert peers.plane_distance(r.hole_pose.pose.position, hole) < 0.001, (r.hole_pose.pose.position, hole)
    assert peers.plane_distance(r.hole_position, hole) < 0.0021, r.hole_position
