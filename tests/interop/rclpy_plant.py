"""A simulated FR3 written with rclpy, behind a stand-in for one Cartesian impedance controller.

The plant: it steps at 1 kHz (--rate), publishing franka's external wrench best-effort,
depth 1, every step and the joints that realise the TCP (damped least-squares IK, peers.ik)
on /joint_states at 250 Hz (--joint-rate). Contact model: the
audio_socket object (housing disc r 10 mm, 10 mm high; hole r 1.75 mm, floor 5 mm up; table
elsewhere) with its hole centre at --hole X Y, the table at --base-height. The TCP follows the
controller's equilibrium in free space and stops on the surface; the force along +z is the
normal stiffness IN FORCE in the controller (after its filter, if it has one) times how far
the equilibrium lies below the surface.

The controller (--controller; the profiles of src/params/controller.rs), each with the
interface contract of its own source:
- generic: the pose on /cartesian_impedance_example_controller/equilibrium_pose (PoseStamped,
  reliable, 10), the stiffness in every /touch_locator/impedance_setpoint; 200 N/m until one
  arrives. A "call" is a setpoint whose stiffness differs from the one in force.
- franka_example: franka_ros2's CartesianImpedanceExampleController (frankarobotics/franka_ros2
  v3.4.0 and jazzy, franka_example_controllers/src/fr3/cartesian_impedance_example_controller.cpp,
  read for this): node <name>, `~/equilibrium_pose` with rclcpp::SystemDefaultsQoS() (the
  middleware's defaults: on Fast DDS the graph shows that reader best-effort, which a
  reliable writer matches), service
  `~/set_cartesian_stiffness` (franka_msgs/srv/SetCartesianStiffness, tests/interop/franka_msgs)
  that refuses any non-finite or negative value with success=false and its error text. Its
  stiffness starts at the parameters' defaults, translational_stiffness 150 N/m and
  rotational_stiffness 10 N·m/rad (on_init). Every 1 kHz cycle it filters the stiffness and the
  target: x = 0.005 target + 0.995 x (filter_params_), here applied as the equivalent over each
  plant step; the target starts at the pose it was activated in. It has no stiffness in the
  pose, so ~/impedance_setpoint is not read. (As shipped, its update() overwrites the target
  with a demo motion every cycle; ROS2-NOTES.md: the node must not depend on that, so the
  stand-in follows the equilibrium_pose topic as the controller's own callback does.)
- crisp: utiasDSL/crisp_controllers' cartesian_impedance_controller (src/cartesian_controller.cpp,
  src/cartesian_impedance_controller.yaml): node <name>, `target_pose` in its namespace with
  rclcpp::QoS(1) (reliable, keep last 1), a message ignored (throttled warning) while that topic
  has more than one publisher; stiffness from its parameters task.k_pos_{x,y,z} (default 500)
  and task.k_rot_{x,y,z} (default 30), bounds [0, 5000], read every cycle; the target is
  smoothed with an EMA: target = 0.9 new + 0.1 old each 1 kHz cycle (filter.target_pose 0.1).
- fzi_compliance: FZI cartesian_compliance_controller: node <name>, `~/target_frame` (reliable,
  depth 3); a target whose header.frame_id is not its robot_base_link (fr3_link0) is dropped
  with a warning; stiffness from parameters stiffness.trans_{x,y,z} (default 500) and
  stiffness.rot_{x,y,z} (default 50), read every cycle.
Parameter calls come through rclpy's own parameter services (rcl_interfaces/SetParameters,
which rclpy applies one parameter at a time); the stand-in counts a call per SetParameters
that sets the normal-axis (z) stiffness, and refuses non-finite, negative (crisp: > 5000)
values. --refuse-stiffness makes every stiffness call fail (service: success=false; parameters:
successful=false), for the negative tests.

With --summary PATH it keeps a JSON summary there (rewritten while it changes, and on exit,
SIGINT and SIGTERM included): the calls made and refused with their stiffness, each contact's
onset (the stiffness z in force and asked for at its first sample, its peak force) and the
peak contact force overall.

    python rclpy_plant.py --hole X Y --base-height Z [--controller P] [--controller-name /NAME]
                          [--summary PATH] [--refuse-stiffness] [--rate HZ] [--joint-rate HZ]
                          [--seconds S]
"""

import argparse
import json
import math
import os
import signal
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
import peers  # noqa: E402

HOUSING_R_M, HOUSING_H_M = 0.010, 0.010
HOLE_R_M, HOLE_H_M = 0.00175, 0.005
BASE_LINK = "fr3_link0"
GENERIC_EQUILIBRIUM_TOPIC = "/cartesian_impedance_example_controller/equilibrium_pose"
GENERIC_SETPOINT_TOPIC = "/touch_locator/impedance_setpoint"

# The node name each profile's controller runs as by default (src/params/controller.rs
# `default_controller_name`); the generic profile is a plain plant.
DEFAULT_NAMES = {
    "generic": "/rclpy_fr3_plant",
    "franka_example": "/cartesian_impedance_example_controller",
    "crisp": "/cartesian_impedance_controller",
    "fzi_compliance": "/cartesian_compliance_controller",
}
PARAMETER_NAMES = {
    "crisp": ["task.k_pos_x", "task.k_pos_y", "task.k_pos_z", "task.k_rot_x", "task.k_rot_y", "task.k_rot_z"],
    "fzi_compliance": ["stiffness.trans_x", "stiffness.trans_y", "stiffness.trans_z",
                       "stiffness.rot_x", "stiffness.rot_y", "stiffness.rot_z"],
}
DEFAULT_STIFFNESS = {
    "generic": [200.0, 200.0, 200.0, 10.0, 10.0, 10.0],
    "franka_example": [150.0, 150.0, 150.0, 10.0, 10.0, 10.0],
    "crisp": [500.0, 500.0, 500.0, 30.0, 30.0, 30.0],
    "fzi_compliance": [500.0, 500.0, 500.0, 50.0, 50.0, 50.0],
}
CRISP_MAX_STIFFNESS = 5000.0  # its YAML: bounds<>: [0.0, 5000.0]
FRANKA_FILTER = 0.005  # filter_params_, per 1 kHz cycle
CRISP_TARGET_EMA = 0.1  # filter.target_pose: the old value's weight per 1 kHz cycle
REFUSED = "refused by the stand-in (--refuse-stiffness)"


def surface_height(x, y, hole_xy, base_m):
    r = math.hypot(x - hole_xy[0], y - hole_xy[1])
    if r <= HOLE_R_M:
        return base_m + HOLE_H_M
    if r <= HOUSING_R_M:
        return base_m + HOUSING_H_M
    return base_m


def matrix_to_quat(r):
    """(x, y, z, w) of a rotation matrix."""
    w = math.sqrt(max(0.0, 1 + r[0, 0] + r[1, 1] + r[2, 2])) / 2
    x = math.copysign(math.sqrt(max(0.0, 1 + r[0, 0] - r[1, 1] - r[2, 2])) / 2, r[2, 1] - r[1, 2])
    y = math.copysign(math.sqrt(max(0.0, 1 - r[0, 0] + r[1, 1] - r[2, 2])) / 2, r[0, 2] - r[2, 0])
    z = math.copysign(math.sqrt(max(0.0, 1 - r[0, 0] - r[1, 1] + r[2, 2])) / 2, r[1, 0] - r[0, 1])
    return np.array([x, y, z, w])


def slerp(q0, q1, t):
    """Eigen's Quaternion::slerp(t, q1) from q0, both (x, y, z, w)."""
    d = float(np.dot(q0, q1))
    if d < 0:
        q1, d = -q1, -d
    if d > 1 - 1e-9:
        q = q0 + t * (q1 - q0)
    else:
        a = math.acos(d)
        q = (math.sin((1 - t) * a) * q0 + math.sin(t * a) * q1) / math.sin(a)
    return q / np.linalg.norm(q)


def as_float(v):
    return float(v) if isinstance(v, (int, float)) else math.nan


def per_step(weight_per_cycle, dt_s):
    """The weight of the new value over dt_s of 1 kHz cycles that each give it weight_per_cycle."""
    return 1.0 - (1.0 - weight_per_cycle) ** max(0.0, dt_s * 1000.0)


class Record:
    """What the stand-in saw, for the summary."""

    def __init__(self, controller, node_name, default_k):
        self.data = {
            "controller": controller,
            "node": node_name,
            "default_stiffness": list(default_k),
            "calls": 0,  # stiffness calls taken
            "refused": 0,  # stiffness calls refused
            "call_log": [],  # {t, stiffness, ok, reason}
            "parameter_sets": 0,  # single-parameter sets of the stiffness names (parameter profiles)
            # {t, x, y, floor, kz, kz_target, peak_n, peak_ms, up_ms, force_at_up_n}: ms after
            # the onset; up: the first target above the one before (the node's stop arriving)
            "contacts": [],
            "peak_force_n": 0.0,
            "targets": 0,  # target poses taken
            "targets_dropped": 0,  # fzi: in another frame than robot_base_link
            "targets_ignored": 0,  # crisp: while the topic had more than one publisher
            "steps": 0,
            "rate_hz": 0.0,  # plant steps per second achieved
            "joint_states": 0,
            "ik_worst": 0.0,
            "finished": False,
        }
        self.t0 = time.monotonic()
        self.dirty = True

    def now(self):
        return round(time.monotonic() - self.t0, 4)

    def call(self, k, ok, reason=""):
        d = self.data
        d["calls" if ok else "refused"] += 1
        d["call_log"].append({"t": self.now(), "stiffness": [float(v) for v in k], "ok": ok, "reason": reason})
        self.dirty = True

    def bump(self, key, by=1):
        self.data[key] += by
        self.dirty = True

    def write(self, path):
        if not path:
            return
        tmp = f"{path}.tmp"
        with open(tmp, "w") as f:
            json.dump(self.data, f)
        os.replace(tmp, path)
        self.dirty = False


class Controller:
    """The profile's inputs (target, stiffness) and its filter: `step` gives the equilibrium
    (position, quaternion x y z w) and the stiffness in force for this plant step."""

    def __init__(self, node, args, rec, start_pose):
        self.node, self.args, self.rec, self.log = node, args, rec, node.get_logger()
        self.events = 0  # callbacks run (the spin loop drains until none runs)
        self.target_p = start_pose[:3, 3].copy()
        self.target_q = matrix_to_quat(start_pose[:3, :3])
        self.eq_p, self.eq_q = self.target_p.copy(), self.target_q.copy()
        self.k_target = list(DEFAULT_STIFFNESS[args.controller])
        self.k = list(self.k_target)
        self.subs = []

    def subscribe(self, msg_type, topic, callback, qos):
        """A subscription `drain` reads directly, besides the executor."""
        sub = self.node.create_subscription(msg_type, topic, callback, qos)
        self.subs.append((sub, callback))
        return sub

    def drain(self):
        """Runs the callbacks of every message waiting on the subscriptions. Taken straight
        from rclpy's subscription handle (as its executor does, executors.py
        `_take_subscription`): an executor spin per message costs more than the 1 ms the node
        sends them at, and a plant that lags its commands lags its contact force."""
        for sub, callback in self.subs:
            for _ in range(1000):
                with sub.handle:
                    got = sub.handle.take_message(sub.msg_type, False)
                if got is None:
                    break
                callback(got[0])

    def take_pose(self, msg):
        p, o = msg.pose.position, msg.pose.orientation
        q = np.array([o.x, o.y, o.z, o.w], dtype=float)
        n = float(np.linalg.norm(q))
        if not (n > 1e-6 and all(math.isfinite(v) for v in (p.x, p.y, p.z))):
            self.log.warn("Discarding target pose: degenerate quaternion or non-finite position")
            return
        self.target_p = np.array([p.x, p.y, p.z])
        self.target_q = q / n
        self.rec.bump("targets")

    def step(self, dt_s):
        self.eq_p, self.eq_q = self.target_p, self.target_q
        return self.eq_p, self.eq_q, self.k


class Generic(Controller):
    def __init__(self, node, args, rec, start_pose):
        super().__init__(node, args, rec, start_pose)
        from geometry_msgs.msg import PoseStamped
        from rclpy.qos import HistoryPolicy, QoSProfile, ReliabilityPolicy
        from touch_locator_msgs.msg import ImpedanceSetpoint

        reliable = QoSProfile(reliability=ReliabilityPolicy.RELIABLE, history=HistoryPolicy.KEEP_LAST, depth=10)
        self.subscribe(PoseStamped, GENERIC_EQUILIBRIUM_TOPIC, self.on_pose, reliable)
        self.subscribe(ImpedanceSetpoint, GENERIC_SETPOINT_TOPIC, self.on_setpoint, reliable)
        self.setpoint_k = None

    def on_pose(self, msg):
        self.events += 1
        self.take_pose(msg)

    def on_setpoint(self, msg):
        self.events += 1
        k = [float(v) for v in msg.stiffness]
        if k != self.setpoint_k:
            self.setpoint_k = k
            ok = not self.args.refuse_stiffness and all(math.isfinite(v) and v >= 0 for v in k)
            self.rec.call(k, ok, "" if ok else REFUSED)
            if ok:
                self.k_target = self.k = k


class FrankaExample(Controller):
    def __init__(self, node, args, rec, start_pose):
        super().__init__(node, args, rec, start_pose)
        from franka_msgs.srv import SetCartesianStiffness
        from geometry_msgs.msg import PoseStamped
        from rclpy.qos import qos_profile_system_default

        # rclcpp::SystemDefaultsQoS() is rmw_qos_profile_system_default: the middleware's own.
        self.subscribe(PoseStamped, "~/equilibrium_pose", self.on_pose, qos_profile_system_default)
        node.create_service(SetCartesianStiffness, "~/set_cartesian_stiffness", self.on_set_stiffness)

    def on_pose(self, msg):
        self.events += 1
        self.take_pose(msg)

    def on_set_stiffness(self, request, response):
        self.events += 1
        k = [float(v) for v in request.cartesian_stiffness]
        if self.args.refuse_stiffness:
            response.success, response.error = False, REFUSED
        elif not all(math.isfinite(v) and v >= 0.0 for v in k):
            response.success = False
            response.error = "Cartesian stiffness must contain 6 finite, non-negative values."
        else:
            response.success, response.error = True, ""
            self.k_target = k
        self.rec.call(k, response.success, response.error)
        return response

    def step(self, dt_s):
        a = per_step(FRANKA_FILTER, dt_s)
        self.k = [a * t + (1 - a) * k for t, k in zip(self.k_target, self.k)]
        self.eq_p = a * self.target_p + (1 - a) * self.eq_p
        self.eq_q = slerp(self.eq_q, self.target_q, a)
        return self.eq_p, self.eq_q, self.k


class ParameterController(Controller):
    """Stiffness from six declared double parameters, read every cycle."""

    max_k = math.inf

    def __init__(self, node, args, rec, start_pose):
        super().__init__(node, args, rec, start_pose)
        from rclpy.parameter import Parameter

        self.names = PARAMETER_NAMES[args.controller]
        for name, k in zip(self.names, DEFAULT_STIFFNESS[args.controller]):
            node.declare_parameter(name, float(k))
        node.add_on_set_parameters_callback(self.on_set_parameters)
        self.parameter_type = Parameter.Type.DOUBLE

    def on_set_parameters(self, params):
        from rcl_interfaces.msg import SetParametersResult

        self.events += 1
        ours = [p for p in params if p.name in self.names]
        if not ours:
            return SetParametersResult(successful=True)
        self.rec.bump("parameter_sets", len(ours))
        reason = ""
        for p in ours:
            v = p.value
            if p.type_ != self.parameter_type:
                reason = f"{p.name}: a double is required"
            elif not (math.isfinite(v) and 0.0 <= v <= self.max_k):
                reason = f"{p.name}: {v} is not within [0, {self.max_k}]"
        if self.args.refuse_stiffness:
            reason = REFUSED
        ok = not reason
        # One SetParameters call sets all six, one at a time (rclpy's parameter service):
        # the normal axis (z) stands for the call.
        # The logged stiffness: the values in force with this set applied (x and y of the
        # same call are in already; the rotational ones still have their values before it).
        z = self.names[2]
        if any(p.name == z for p in ours):
            new = {p.name: p.value for p in ours}
            k = [as_float(new.get(n, self.node.get_parameter(n).value)) for n in self.names]
            self.rec.call(k, ok, reason)
        return SetParametersResult(successful=ok, reason=reason)

    def read_stiffness(self):
        self.k = self.k_target = [float(self.node.get_parameter(n).value) for n in self.names]


class Crisp(ParameterController):
    max_k = CRISP_MAX_STIFFNESS

    def __init__(self, node, args, rec, start_pose):
        super().__init__(node, args, rec, start_pose)
        from geometry_msgs.msg import PoseStamped
        from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy

        # rclcpp::QoS(1): keep last 1, reliable, volatile.
        qos = QoSProfile(reliability=ReliabilityPolicy.RELIABLE, durability=DurabilityPolicy.VOLATILE,
                         history=HistoryPolicy.KEEP_LAST, depth=1)
        self.sub = self.subscribe(PoseStamped, "target_pose", self.on_pose, qos)
        self.topic = self.sub.topic_name
        self.warned_s = -math.inf

    def on_pose(self, msg):
        self.events += 1
        publishers = self.node.count_publishers(self.topic)
        if publishers > 1:
            self.rec.bump("targets_ignored")
            now = time.monotonic()
            if now - self.warned_s >= 1.0:
                self.warned_s = now
                self.log.warn(f"Topic '{self.topic}' has {publishers} publishers (expected max: 1). "
                              "Ignoring target_pose message due to multiple publishers detected!")
            return
        self.take_pose(msg)

    def step(self, dt_s):
        self.read_stiffness()
        a = per_step(1.0 - CRISP_TARGET_EMA, dt_s)
        self.eq_p = a * self.target_p + (1 - a) * self.eq_p
        self.eq_q = slerp(self.eq_q, self.target_q, a)
        return self.eq_p, self.eq_q, self.k


class FziCompliance(ParameterController):
    def __init__(self, node, args, rec, start_pose):
        super().__init__(node, args, rec, start_pose)
        from geometry_msgs.msg import PoseStamped
        from rclpy.qos import HistoryPolicy, QoSProfile, ReliabilityPolicy

        node.declare_parameter("robot_base_link", BASE_LINK)
        qos = QoSProfile(reliability=ReliabilityPolicy.RELIABLE, history=HistoryPolicy.KEEP_LAST, depth=3)
        self.subscribe(PoseStamped, "~/target_frame", self.on_pose, qos)

    def on_pose(self, msg):
        self.events += 1
        base = self.node.get_parameter("robot_base_link").value
        if msg.header.frame_id != base:
            self.rec.bump("targets_dropped")
            self.log.warn(f"Got target pose in wrong reference frame. Expected: {base} but got {msg.header.frame_id}",
                          throttle_duration_sec=1.0)
            return
        self.take_pose(msg)

    def step(self, dt_s):
        self.read_stiffness()
        return super().step(dt_s)


CONTROLLERS = {"generic": Generic, "franka_example": FrankaExample, "crisp": Crisp, "fzi_compliance": FziCompliance}


def split_name(fq):
    """(namespace, node name) of a fully qualified node name."""
    fq = "/" + fq.strip("/")
    ns, _, name = fq.rpartition("/")
    return ns or "/", name


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--hole", type=float, nargs=2, required=True)
    ap.add_argument("--base-height", type=float, required=True)
    ap.add_argument("--controller", choices=sorted(CONTROLLERS), default="generic")
    ap.add_argument("--controller-name", default="", help="fully qualified node name; '' = the profile's default")
    ap.add_argument("--summary", default="", help="keep a JSON summary at this path")
    ap.add_argument("--refuse-stiffness", action="store_true", help="refuse every stiffness call")
    ap.add_argument("--rate", type=float, default=1000.0, help="plant steps and wrench samples per second")
    ap.add_argument("--joint-rate", type=float, default=250.0, help="joint states per second (at most one a step)")
    ap.add_argument("--lose-every", type=int, default=0,
                    help="do not publish every Nth joint state (a lossy link; 0 = lose none)")
    ap.add_argument("--seconds", type=float, default=300.0, help="stop after this long whatever happens")
    args = ap.parse_args()

    import rclpy
    from rclpy.qos import HistoryPolicy, QoSProfile, ReliabilityPolicy
    from rclpy.signals import SignalHandlerOptions
    from geometry_msgs.msg import WrenchStamped
    from sensor_msgs.msg import JointState

    stop = []
    for sig in (signal.SIGINT, signal.SIGTERM):
        signal.signal(sig, lambda signum, frame: stop.append(signum))

    rclpy.init(signal_handler_options=SignalHandlerOptions.NO)  # ROS_DOMAIN_ID from the environment
    namespace, name = split_name(args.controller_name or DEFAULT_NAMES[args.controller])
    node = rclpy.create_node(name, namespace=namespace)
    log = node.get_logger()
    sensor = QoSProfile(reliability=ReliabilityPolicy.BEST_EFFORT, history=HistoryPolicy.KEEP_LAST, depth=1)
    reliable = QoSProfile(reliability=ReliabilityPolicy.RELIABLE, history=HistoryPolicy.KEEP_LAST, depth=10)
    wrench_pub = node.create_publisher(
        WrenchStamped, "/franka_robot_state_broadcaster/external_wrench_in_base_frame", sensor)
    joints_pub = node.create_publisher(JointState, "/joint_states", reliable)

    q = np.array(peers.READY_POSE)
    rec = Record(args.controller, node.get_fully_qualified_name(), DEFAULT_STIFFNESS[args.controller])
    ctl = CONTROLLERS[args.controller](node, args, rec, peers.fk(q))
    log.info(f"rclpy stand-in {args.controller} as {node.get_fully_qualified_name()}: hole centre "
             f"({args.hole[0]:.5f}, {args.hole[1]:.5f}), base {args.base_height:.5f}")
    rec.write(args.summary)

    period = 1.0 / args.rate
    end = time.monotonic() + args.seconds
    next_t = last_t = started = next_joints_t = time.monotonic()
    last_write = 0.0
    names = list(peers.JOINT_NAMES)
    contact = None  # the contact in progress (a dict of rec.data["contacts"])
    onset_s, last_target_z = 0.0, ctl.target_p[2]
    try:
        while not stop and rclpy.ok() and time.monotonic() < end:
            # Take every command that arrived and answer the calls, then step once.
            ctl.drain()
            for _ in range(10):
                before = ctl.events
                rclpy.spin_once(node, timeout_sec=0.0)
                if ctl.events == before:
                    break
            now = time.monotonic()
            p, quat, k = ctl.step(now - last_t)
            last_t = now
            eq = np.eye(4)
            eq[:3, :3] = peers.quat_to_matrix(*quat)
            eq[:3, 3] = p
            x, y, z = p
            floor = surface_height(x, y, args.hole, args.base_height)
            target = eq.copy()
            target[2, 3] = max(z, floor)
            penetration = floor - z
            force_z = k[2] * max(0.0, penetration)
            d = rec.data
            if penetration > 0:
                if contact is None:
                    contact = {"t": rec.now(), "x": float(x), "y": float(y), "floor": float(floor),
                               "kz": float(k[2]), "kz_target": float(ctl.k_target[2]), "peak_n": 0.0}
                    d["contacts"].append(contact)
                    onset_s = now
                ms = round((now - onset_s) * 1000, 1)
                if force_z > contact["peak_n"]:
                    contact["peak_n"], contact["peak_ms"] = float(force_z), ms
                if "up_ms" not in contact and ctl.target_p[2] > last_target_z + 1e-7:
                    # The first target above the one before: the node's stop reached the controller.
                    contact["up_ms"], contact["force_at_up_n"] = ms, float(force_z)
                d["peak_force_n"] = max(d["peak_force_n"], float(force_z))
                rec.dirty = True
            else:
                contact = None
            last_target_z = ctl.target_p[2]
            stamp = node.get_clock().now().to_msg()
            w = WrenchStamped()
            w.header.stamp, w.header.frame_id = stamp, BASE_LINK
            w.wrench.force.z = -force_z  # franka's sign: the force the robot applies to the environment
            wrench_pub.publish(w)
            if now >= next_joints_t:
                next_joints_t = max(next_joints_t + 1.0 / args.joint_rate, now)
                q, err = peers.ik(target, q, iterations=20)
                d["ik_worst"] = max(d["ik_worst"], float(err))
                js = JointState()
                js.header.stamp, js.header.frame_id = stamp, BASE_LINK
                js.name, js.position = names, [float(v) for v in q]
                d["joint_states"] += 1
                if args.lose_every > 0 and d["joint_states"] % args.lose_every == 0:
                    d["joint_states_lost"] = d.get("joint_states_lost", 0) + 1
                else:
                    joints_pub.publish(js)
            d["steps"] += 1
            d["rate_hz"] = round(d["steps"] / max(1e-9, now - started), 1)
            if rec.dirty and now - last_write >= 0.25:
                rec.write(args.summary)
                last_write = now
            next_t += period
            delay = next_t - time.monotonic()
            if delay > 0:
                time.sleep(delay)
            else:
                next_t = time.monotonic()
    finally:
        rec.data["finished"] = True
        rec.write(args.summary)
        d = rec.data
        log.info(f"rclpy stand-in stopping: {d['targets']} targets, {d['calls']} stiffness calls "
                 f"({d['refused']} refused), {len(d['contacts'])} contacts, peak {d['peak_force_n']:.2f} N, "
                 f"worst IK residual {d['ik_worst']:.2e}")
        node.destroy_node()
        rclpy.try_shutdown()


if __name__ == "__main__":
    main()
