"""Goal control and tuning from rclpy: cancel, one goal at a time, the parameter services.

Each test starts its own Rust sim and node on a ROS_DOMAIN_ID of its own.
"""

import re

import pytest

import peers

HOLE_RADIUS_M = 0.00175  # maps/audio_socket.yaml
TOP_FACE_M = 0.010  # the housing, the map's highest face
# The node's default `clearance`, from the bundled params file (a Rust test keeps it equal
# to the built-in defaults).
CLEARANCE_M = float(re.search(r"^\s*clearance:\s*([0-9.eE+-]+)", (peers.REPO_ROOT / "config" / "touch_locator.yaml").read_text(), re.M).group(1))
EQUILIBRIUM_TOPIC = "/cartesian_impedance_example_controller/equilibrium_pose"


@pytest.fixture
def sim_and_node(touch_locator_bin, start_process, ros_domain):
    """Starts the sim (seed 5) and the node; returns (peer, z0, node process)."""
    env = {"ROS_DOMAIN_ID": str(ros_domain)}
    z0, _ = peers.demo_goal_numbers()
    start_process(peers.sim_args(touch_locator_bin, 5, z0), env=env)
    node = start_process(peers.node_args(touch_locator_bin), env=env)
    peer = peers.peer_once_up(ros_domain, node)
    yield peer, z0, node
    peer.close()


def test_cancel_mid_search_retracts_then_ends_canceled(sim_and_node):
    from action_msgs.msg import GoalStatus
    from geometry_msgs.msg import PoseStamped
    from sensor_msgs.msg import JointState
    from touch_locator_msgs.action import LocateHole

    peer, z0, _ = sim_and_node
    safe_z = z0 + TOP_FACE_M + CLEARANCE_M
    equilibria = peers.subscribe(peer, PoseStamped, EQUILIBRIUM_TOPIC)
    joints = peers.subscribe(peer, JointState, "/joint_states", depth=10)
    feedback = []
    client = peers.action_client(peer)
    handle = peers.send_goal(peer, client, peers.make_goal(), feedback=feedback.append)
    assert handle.accepted
    # Cancel in the middle of a descent, after the first touch: the probe is then low.
    peer.spin_until(lambda: feedback, 60, "the first touch's feedback")
    seen = len(equilibria)
    peer.spin_until(lambda: any(p.pose.position.z < z0 + TOP_FACE_M - 0.002 for p in equilibria[seen:]), 30,
                    "a descent below the top face after the first touch")
    low_z = min(p.pose.position.z for p in equilibria[seen:])
    cancel = peer.wait(handle.cancel_goal_async(), 10, "the cancel response")
    assert cancel.return_code == 0, cancel  # ERROR_NONE
    assert [bytes(g.goal_id.uuid) for g in cancel.goals_canceling] == [bytes(handle.goal_id.uuid)]

    response = peer.wait(handle.get_result_async(), 30, "the result of the canceled goal")
    # What the arm was told and where it was when the result arrived.
    last_equilibrium_z = equilibria[-1].pose.position.z
    tcp_at_result_z = tcp_z(joints[-1])
    assert response.status == GoalStatus.STATUS_CANCELED, (response.status, response.result.message)
    assert response.result.outcome == LocateHole.Result.CANCELED, response.result.message
    assert low_z < z0 + TOP_FACE_M
    assert last_equilibrium_z >= safe_z - 0.001, (last_equilibrium_z, safe_z)
    # The node reports the retract done once the probe is within arrival_tolerance (1 mm) of
    # the safe height; the joint states this peer has processed may lag the node's by a few
    # samples on a loaded host (at 100 mm/s, 1 mm is 10 ms): 2 mm at the result ...
    assert tcp_at_result_z >= safe_z - 0.002, \
        f"at the result the probe was at z {tcp_at_result_z:.4f}, below the safe height {safe_z:.4f}"
    # ... and nothing moves it down again afterwards: it settles at the safe height.
    n = len(equilibria)
    peer.spin_for(0.5)
    assert all(p.pose.position.z >= safe_z - 0.001 for p in equilibria[n:])
    settled_z = tcp_z(joints[-1])
    assert settled_z >= safe_z - 0.0003, f"the probe settled at z {settled_z:.4f}, below the safe height {safe_z:.4f}"


def tcp_z(joint_state):
    q = [dict(zip(joint_state.name, joint_state.position))[n] for n in peers.JOINT_NAMES]
    return peers.fk(q)[2, 3]


def test_second_goal_is_rejected_while_one_runs(sim_and_node):
    from action_msgs.msg import GoalStatus

    peer, _, _ = sim_and_node
    feedback = []
    client = peers.action_client(peer)
    first = peers.send_goal(peer, client, peers.make_goal(), feedback=feedback.append)
    assert first.accepted
    peer.spin_until(lambda: feedback, 60, "the first goal's first touch")
    second = peers.send_goal(peer, client, peers.make_goal(), timeout_s=10)
    assert not second.accepted, "a second goal was accepted while the first runs"
    response = peer.wait(first.get_result_async(), 240, "the first goal's result")
    assert response.status == GoalStatus.STATUS_SUCCEEDED, response.result.message
    assert response.result.outcome == 0, response.result.message


# SPEC.md, Parameters, plus the topic names and the node's other settings.
SPEC_PARAMETERS = {
    "sigma_d", "n_d", "strategy", "max_touches", "force_threshold", "max_force", "approach_speed",
    "travel_speed", "clearance", "normal_stiffness", "lateral_stiffness", "wrench_timeout",
    "workspace_min", "workspace_max", "delta_r", "gamma", "delta_min", "wrench_topic",
    "joint_states_topic", "equilibrium_pose_topic", "setpoint_topic", "touches_topic",
}


def test_parameters_through_the_parameter_services(sim_and_node):
    from action_msgs.msg import GoalStatus
    from geometry_msgs.msg import PointStamped
    from rcl_interfaces.msg import ParameterType
    from rclpy.parameter import Parameter

    peer, _, node = sim_and_node
    params = peers.parameter_client(peer)

    names = peer.wait(params.list_parameters(), 10, "list_parameters").result.names
    assert SPEC_PARAMETERS <= set(names), f"missing: {sorted(SPEC_PARAMETERS - set(names))}"

    def get(name):
        values = peer.wait(params.get_parameters([name]), 10, f"get {name}").values
        assert len(values) == 1
        return values[0]

    def set_(name, value):
        results = peer.wait(params.set_parameters([Parameter(name, value=value)]), 10, f"set {name}").results
        assert len(results) == 1
        return results[0]

    assert get("sigma_d").double_value == pytest.approx(0.2)
    ok = set_("sigma_d", 0.3)
    assert ok.successful, ok.reason
    v = get("sigma_d")
    assert v.type == ParameterType.PARAMETER_DOUBLE and v.double_value == 0.3

    refused = set_("n_d", 0)
    assert not refused.successful
    assert refused.reason.strip(), "a refusal without a reason"
    v = get("n_d")
    assert v.type == ParameterType.PARAMETER_INTEGER and v.integer_value == 20

    refused = set_("sigma_d", "abc")
    assert not refused.successful
    assert refused.reason.strip(), "a refusal without a reason"
    v = get("sigma_d")
    assert v.type == ParameterType.PARAMETER_DOUBLE and v.double_value == 0.3

    truth = peers.latched(peer, PointStamped, "/touch_locator_sim/true_hole")
    client = peers.action_client(peer)
    handle = peers.send_goal(peer, client, peers.make_goal(strategy="probabilistic"))
    assert handle.accepted
    response = peer.wait(handle.get_result_async(), 240, "the probabilistic goal's result")
    assert response.status == GoalStatus.STATUS_SUCCEEDED, response.result.message
    peer.spin_until(lambda: truth, 5, "the sim's true hole")
    error_m = peers.plane_distance(response.result.hole_position, truth[-1].point)
    assert error_m <= HOLE_RADIUS_M, f"{error_m * 1e3:.2f} mm from the true hole"

    # The node took the new value, and only that one.
    log = node.log_path.read_text(errors="replace")
    assert "parameter sigma_d = 0.3" in log
    assert "parameter n_d =" not in log
    assert 'parameter sigma_d = "abc"' not in log


def test_a_goals_own_budget_holds_while_the_parameter_changes(sim_and_node):
    """A goal with `max_touches: 2` ends after at most 2 touches, even when an operator sets
    the node's `max_touches` parameter while it runs (the parameter is for goals that leave
    the field 0; the node once overwrote the goal's budget with it every tick)."""
    from rclpy.parameter import Parameter
    from touch_locator_msgs.action import LocateHole

    peer, _, _ = sim_and_node
    params = peers.parameter_client(peer)
    feedback = []
    client = peers.action_client(peer)
    handle = peers.send_goal(peer, client, peers.make_goal(strategy="paper", max_touches=2), feedback=feedback.append)
    assert handle.accepted
    peer.spin_until(lambda: feedback, 60, "the first touch's feedback")
    results = peer.wait(params.set_parameters([Parameter("max_touches", value=50)]), 10, "set max_touches").results
    assert results[0].successful, results[0].reason
    response = peer.wait(handle.get_result_async(), 120, "the result of the 2-touch goal")
    r = response.result
    assert r.touches <= 2, f"{r.touches} touches: {r.message}"
    assert r.outcome in (LocateHole.Result.NOT_FOUND, LocateHole.Result.SUCCEEDED), r.message
    assert max(f.feedback.touch for f in feedback) <= 2
