"""The node against a plant of rclpy's (rclpy_plant.py) instead of the Rust sim.

The plant is a different implementation from the sim (Python IK, its own contact model) on
another DDS stack (Fast DDS), so a search that completes here does not lean on anything the
sim and the node happen to share.
"""

import sys
from pathlib import Path

import numpy as np

import peers

PLANT = Path(__file__).resolve().parent / "rclpy_plant.py"
HOLE_RADIUS_M = 0.00175
# Where the hole truly is relative to the initial guess: the guess lands on the housing.
HOLE_FROM_GUESS_M = np.array([0.004, -0.006])


def test_kinematics_helpers_reproduce_the_ready_tcp():
    # The TCP that src/kinematics's own test pins for the ready pose.
    assert np.allclose(peers.ready_tcp(), [0.306890567, 0.0, 0.486882052], atol=1e-8)
    target = peers.fk(peers.READY_POSE)
    target[:3, 3] += [0.01, -0.02, -0.05]
    q, err = peers.ik(target, peers.READY_POSE)
    assert err < 1e-8 and np.allclose(peers.fk(q), target, atol=1e-8)


def test_search_completes_against_an_rclpy_plant(touch_locator_bin, start_process, ros_domain):
    from action_msgs.msg import GoalStatus
    from sensor_msgs.msg import JointState
    from touch_locator_msgs.action import LocateHole

    env = {"ROS_DOMAIN_ID": str(ros_domain)}
    z0, guess = peers.demo_goal_numbers()
    hole = guess[:2] + HOLE_FROM_GUESS_M
    plant = start_process([sys.executable, PLANT, "--hole", *(repr(float(v)) for v in hole), "--base-height", repr(float(z0)),
                           "--seconds", "200"], env=env)
    node = start_process(peers.node_args(touch_locator_bin), env=env)
    peer = peers.peer_once_up(ros_domain, node)
    try:
        # A goal sent before the node hears the plant is refused SENSOR_FAULT (rightly): wait
        # until the plant streams and the node's joint-state subscription is in the graph.
        joints = peers.subscribe(peer, JointState, "/joint_states", depth=1)
        heard = lambda: joints and peer.node.count_subscribers("/joint_states") >= 2  # noqa: E731
        peer.spin_until(lambda: plant.poll() is not None or heard(), 30,
                        "the plant's joint states and the node's subscription to them")
        assert plant.poll() is None, "the plant stopped"
        peer.spin_for(1.0)
        client = peers.action_client(peer)
        handle = peers.send_goal(peer, client, peers.make_goal())
        assert handle.accepted
        response = peer.wait(handle.get_result_async(), 180, "the result against the rclpy plant")
    finally:
        peer.close()
    r = response.result
    assert response.status == GoalStatus.STATUS_SUCCEEDED, f"{r.outcome}: {r.message}"
    assert r.outcome == LocateHole.Result.SUCCEEDED
    error_m = np.hypot(r.hole_position.x - hole[0], r.hole_position.y - hole[1])
    assert error_m <= HOLE_RADIUS_M, f"hole_position {r.hole_position} is {error_m * 1e3:.2f} mm from the placed hole"
    assert abs(r.hole_position.z - (z0 + 0.005)) < 0.001, "the contact is not on the hole's floor"
    assert plant.poll() is None, "the plant died during the search"
    assert node.poll() is None
