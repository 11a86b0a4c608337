"""A simulated FR3 written with rclpy, standing in for `touch_locator sim` in one test.

It speaks franka_ros2's topics: it follows the Cartesian impedance controller's
equilibrium pose, publishes the joints that realise the TCP (damped least-squares IK,
peers.ik) on /joint_states and the external wrench best-effort, depth 1. Contact model: the
audio_socket object (housing disc r 10 mm, 10 mm high; hole r 1.75 mm, floor 5 mm up;
table elsewhere) with its hole centre at --hole X Y, the table at --base-height. The TCP
follows the equilibrium in free space and stops on the surface; the force along +z is the
normal stiffness (from ImpedanceSetpoint, 200 N/m until one arrives) times how far the
equilibrium lies below the surface.

    python rclpy_plant.py --hole X Y --base-height Z [--rate HZ] [--seconds S]
"""

import argparse
import math
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
import peers  # noqa: E402

HOUSING_R_M, HOUSING_H_M = 0.010, 0.010
HOLE_R_M, HOLE_H_M = 0.00175, 0.005


def surface_height(x, y, hole_xy, base_m):
    r = math.hypot(x - hole_xy[0], y - hole_xy[1])
    if r <= HOLE_R_M:
        return base_m + HOLE_H_M
    if r <= HOUSING_R_M:
        return base_m + HOUSING_H_M
    return base_m


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--hole", type=float, nargs=2, required=True)
    ap.add_argument("--base-height", type=float, required=True)
    ap.add_argument("--rate", type=float, default=250.0)
    ap.add_argument("--seconds", type=float, default=300.0, help="stop after this long whatever happens")
    args = ap.parse_args()

    import rclpy
    from rclpy.qos import HistoryPolicy, QoSProfile, ReliabilityPolicy
    from geometry_msgs.msg import PoseStamped, WrenchStamped
    from sensor_msgs.msg import JointState
    from touch_locator_msgs.msg import ImpedanceSetpoint

    rclpy.init()  # ROS_DOMAIN_ID from the environment
    node = rclpy.create_node("rclpy_fr3_plant")
    log = node.get_logger()
    sensor = QoSProfile(reliability=ReliabilityPolicy.BEST_EFFORT, history=HistoryPolicy.KEEP_LAST, depth=1)
    reliable = QoSProfile(reliability=ReliabilityPolicy.RELIABLE, history=HistoryPolicy.KEEP_LAST, depth=10)
    wrench_pub = node.create_publisher(
        WrenchStamped, "/franka_robot_state_broadcaster/external_wrench_in_base_frame", sensor)
    joints_pub = node.create_publisher(JointState, "/joint_states", reliable)

    q = np.array(peers.READY_POSE)
    tcp = peers.fk(q)
    state = {"equilibrium": tcp.copy(), "stiffness_z": 200.0, "poses": 0, "ik_worst": 0.0}

    def on_pose(msg):
        p, o = msg.pose.position, msg.pose.orientation
        t = np.eye(4)
        t[:3, :3] = peers.quat_to_matrix(o.x, o.y, o.z, o.w)
        t[:3, 3] = (p.x, p.y, p.z)
        state["equilibrium"] = t
        state["poses"] += 1

    def on_setpoint(msg):
        state["stiffness_z"] = float(msg.stiffness[2])

    node.create_subscription(PoseStamped, "/cartesian_impedance_example_controller/equilibrium_pose", on_pose, reliable)
    node.create_subscription(ImpedanceSetpoint, "/touch_locator/impedance_setpoint", on_setpoint, reliable)
    log.info(f"rclpy plant: hole centre ({args.hole[0]:.5f}, {args.hole[1]:.5f}), base {args.base_height:.5f}")

    period = 1.0 / args.rate
    end = time.monotonic() + args.seconds
    next_t = time.monotonic()
    names = list(peers.JOINT_NAMES)
    try:
        while rclpy.ok() and time.monotonic() < end:
            # Take every command that arrived, then step once.
            rclpy.spin_once(node, timeout_sec=0.0)
            for _ in range(20):
                before = state["poses"]
                rclpy.spin_once(node, timeout_sec=0.0)
                if state["poses"] == before:
                    break
            eq = state["equilibrium"]
            x, y, z = eq[:3, 3]
            floor = surface_height(x, y, args.hole, args.base_height)
            target = eq.copy()
            target[2, 3] = max(z, floor)
            force_z = state["stiffness_z"] * max(0.0, floor - z)
            q, err = peers.ik(target, q, iterations=20)
            state["ik_worst"] = max(state["ik_worst"], err)
            stamp = node.get_clock().now().to_msg()
            w = WrenchStamped()
            w.header.stamp, w.header.frame_id = stamp, "fr3_link0"
            w.wrench.force.z = -force_z  # franka's sign: the force the robot applies to the environment
            wrench_pub.publish(w)
            js = JointState()
            js.header.stamp, js.header.frame_id = stamp, "fr3_link0"
            js.name, js.position = names, [float(v) for v in q]
            joints_pub.publish(js)
            next_t += period
            delay = next_t - time.monotonic()
            if delay > 0:
                time.sleep(delay)
            else:
                next_t = time.monotonic()
    except KeyboardInterrupt:
        pass
    finally:
        log.info(f"rclpy plant stopping: {state['poses']} equilibrium poses, worst IK residual {state['ik_worst']:.2e}")
        node.destroy_node()
        rclpy.try_shutdown()


if __name__ == "__main__":
    main()
