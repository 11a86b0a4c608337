"""What the interop tests share: FR3 kinematics, the demo's goal arithmetic, an rclpy peer.

Nothing here opens a DDS participant at import time; `Peer` does, on the domain it is given.
Every wait is bounded by an explicit deadline (pytest-timeout is not installed).
"""

import math
import re
import time
from pathlib import Path

import numpy as np
import yaml

REPO_ROOT = Path(__file__).resolve().parents[2]
MAPS_DIR = REPO_ROOT / "maps"
URDF = REPO_ROOT / "config/fr3.urdf"

# --- FR3 kinematics (SPEC.md: Franka's modified-DH table, then the Franka Hand TCP) -------

# a_{i-1}, d_i, alpha_{i-1} per joint (Craig's convention).
FR3_DH = [
    (0.0, 0.333, 0.0),
    (0.0, 0.0, -math.pi / 2),
    (0.0, 0.316, math.pi / 2),
    (0.0825, 0.0, math.pi / 2),
    (-0.0825, 0.384, -math.pi / 2),
    (0.0, 0.0, math.pi / 2),
    (0.088, 0.0, math.pi / 2),
]
FLANGE_D = 0.107
HAND_YAW = -math.pi / 4
HAND_TCP_D = 0.1034
READY_POSE = [0.0, -math.pi / 4, 0.0, -3 * math.pi / 4, 0.0, math.pi / 2, math.pi / 4]
JOINT_NAMES = [f"fr3_joint{i}" for i in range(1, 8)]
# franka_description's position limits (ROS2-NOTES.md).
JOINT_LIMITS = np.array([
    (-2.7437, 2.7437), (-1.7837, 1.7837), (-2.9007, 2.9007), (-3.0421, -0.1518),
    (-2.8065, 2.8065), (0.5445, 4.5169), (-3.0159, 3.0159),
])


def _rot_x(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[1, 0, 0, 0], [0, c, -s, 0], [0, s, c, 0], [0, 0, 0, 1.0]])


def _rot_z(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, -s, 0, 0], [s, c, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1.0]])


def _trans(x=0.0, y=0.0, z=0.0):
    t = np.eye(4)
    t[:3, 3] = (x, y, z)
    return t


def fk_frames(q):
    """Base-frame transforms of joint frames 1..7 (before their rotation) and the TCP."""
    t = np.eye(4)
    frames = []
    for (a, d, alpha), qi in zip(FR3_DH, q):
        t = t @ _rot_x(alpha) @ _trans(x=a)
        frames.append(t.copy())  # its z axis is joint i's axis
        t = t @ _rot_z(qi) @ _trans(z=d)
    t = t @ _trans(z=FLANGE_D) @ _rot_z(HAND_YAW) @ _trans(z=HAND_TCP_D)
    return frames, t


def fk(q):
    """The TCP pose in the base frame (4x4)."""
    return fk_frames(q)[1]


def _rotation_vector(r):
    """Axis times angle of rotation matrix r."""
    cos = max(-1.0, min(1.0, (np.trace(r) - 1) / 2))
    angle = math.acos(cos)
    w = np.array([r[2, 1] - r[1, 2], r[0, 2] - r[2, 0], r[1, 0] - r[0, 1]])
    if angle < 1e-9:
        return w / 2
    if math.pi - angle < 1e-6:  # near pi: axis from the symmetric part
        axis = np.sqrt(np.maximum((np.diag(r) + 1) / 2, 0))
        return axis * angle
    return w * (angle / (2 * math.sin(angle)))


def ik(target, q0, iterations=50, damping=0.01, tolerance=1e-9):
    """Damped least squares from q0 to the TCP pose `target` (4x4): joints, residual norm."""
    q = np.array(q0, dtype=float)
    err = np.inf
    for _ in range(iterations):
        frames, tcp = fk_frames(q)
        e = np.concatenate([target[:3, 3] - tcp[:3, 3], _rotation_vector(target[:3, :3] @ tcp[:3, :3].T)])
        err = float(np.linalg.norm(e))
        if err < tolerance:
            break
        jac = np.zeros((6, 7))
        for i, f in enumerate(frames):
            z, p = f[:3, 2], f[:3, 3]
            jac[:3, i] = np.cross(z, tcp[:3, 3] - p)
            jac[3:, i] = z
        dq = jac.T @ np.linalg.solve(jac @ jac.T + damping**2 * np.eye(6), e)
        q = np.clip(q + dq, JOINT_LIMITS[:, 0], JOINT_LIMITS[:, 1])
    return q, err


def quat_to_matrix(x, y, z, w):
    n = math.sqrt(x * x + y * y + z * z + w * w)
    x, y, z, w = x / n, y / n, z / n, w / n
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
        [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
        [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
    ])


# --- The demo's goal, computed as src/sim/node.rs computes its defaults ------------------

def sim_constant(name):
    """A `pub const NAME: f64 = …;` of src/sim/node.rs, read at test time so it cannot drift."""
    text = (REPO_ROOT / "src/sim/node.rs").read_text()
    m = re.search(rf"pub const {name}: f64 = ([0-9.eE+-]+);", text)
    assert m, f"src/sim/node.rs: no `pub const {name}: f64`"
    return float(m.group(1))


def map_top_height(name):
    regions = yaml.safe_load((MAPS_DIR / f"{name}.yaml").read_text())["regions"]
    return max(0.0, *(r["height"] for r in regions))


def ready_tcp():
    return fk(READY_POSE)[:3, 3]


def demo_goal_numbers(map_name="audio_socket"):
    """(base height z0, initial guess) of the sim's defaults for a map with identity R0:
    `default_base_height_m` and `default_initial_guess` of src/sim/node.rs."""
    top = map_top_height(map_name)
    tcp = ready_tcp()
    z0 = tcp[2] - top - sim_constant("READY_ABOVE_TOP_M")
    guess = np.array([tcp[0], tcp[1], z0 + top + sim_constant("GUESS_ABOVE_TOP_M")])
    return z0, guess


def make_goal(map_name="audio_socket", strategy="", max_touches=0, guess=None, base_height=None):
    from touch_locator_msgs.action import LocateHole

    z0, default_guess = demo_goal_numbers(map_name)
    g = default_guess if guess is None else guess
    goal = LocateHole.Goal(map=map_name, strategy=strategy, max_touches=max_touches)
    goal.initial_guess.x, goal.initial_guess.y, goal.initial_guess.z = (float(v) for v in g)
    # All zeros: identity (the map file has no orientation), as demo_goal sends it.
    goal.map_orientation.x = goal.map_orientation.y = goal.map_orientation.z = goal.map_orientation.w = 0.0
    goal.base_height_known = True
    goal.base_height = float(z0 if base_height is None else base_height)
    return goal


# --- Processes --------------------------------------------------------------------------

# The node runs at its default motion (travel 0.1 m/s, approach 0.025 m/s). The simulated arm shares two cores with the node and the tests and is not real time: give
# the staleness guard 250 ms (50 ms is the default, for a real FR3 streaming at 1 kHz).
SIM_PARAMS = ["wrench_timeout:=0.25", "pose_timeout:=0.25"]


def node_args(binary, params=()):
    args = [binary, "node", "--loopback", "--urdf", URDF, "--ros-args", "-p", f"maps_dir:={MAPS_DIR}"]
    for p in [*SIM_PARAMS, *params]:
        args += ["-p", p]
    return args


def sim_args(binary, seed, base_height, map_name="audio_socket", extra=()):
    return [binary, "sim", "--map", map_name, "--maps-dir", MAPS_DIR, "--seed", seed,
            "--base-height", repr(float(base_height)), "--urdf", URDF, *extra]


# --- An rclpy peer ----------------------------------------------------------------------

class Peer:
    """One rclpy context on `domain_id` with one node and a single-threaded executor."""

    def __init__(self, domain_id, name="interop_planner"):
        import rclpy
        from rclpy.executors import SingleThreadedExecutor

        self.context = rclpy.Context()
        rclpy.init(context=self.context, domain_id=domain_id)
        self.node = rclpy.create_node(name, context=self.context)
        self.executor = SingleThreadedExecutor(context=self.context)
        self.executor.add_node(self.node)

    def spin_until(self, done, timeout_s, what):
        """Spins until done() is true; fails the test with `what` after timeout_s."""
        deadline = time.monotonic() + timeout_s
        while not done():
            if time.monotonic() > deadline:
                raise AssertionError(f"timed out after {timeout_s} s waiting for {what}")
            self.executor.spin_once(timeout_sec=0.02)

    def spin_until_or_timeout(self, done, timeout_s):
        """Spins until done() is true or timeout_s passed, without failing: done()'s value.
        For waits whose failure a test, not the fixture, should report."""
        deadline = time.monotonic() + timeout_s
        while not done() and time.monotonic() < deadline:
            self.executor.spin_once(timeout_sec=0.02)
        return done()

    def spin_for(self, seconds):
        deadline = time.monotonic() + seconds
        while time.monotonic() < deadline:
            self.executor.spin_once(timeout_sec=0.02)

    def wait(self, future, timeout_s, what):
        self.spin_until(future.done, timeout_s, what)
        return future.result()

    def close(self):
        import rclpy

        self.executor.shutdown(timeout_sec=1.0)
        self.node.destroy_node()
        rclpy.shutdown(context=self.context)


def wait_for_node(peer, name="touch_locator", timeout_s=30.0):
    """Waits until a node of that name is up. Service and action clients are made after it,
    as `ros2 param` and `ros2 action` do: a Fast DDS service client made at the same moment as
    its server can miss it for good (eProsima/Fast-DDS#2314).

    "Up" is its name in the ROS graph or, failing that, its own `~/touches` writer seen by
    DDS discovery: node names travel on `ros_discovery_info`, which a late-joining Fast DDS
    peer was once seen to miss for 30 s from a ros2-client node that was up and serving."""

    def seen():
        if name in peer.node.get_node_names():
            return True
        return any(t == f"/{name}/touches" for t, _ in peer.node.get_topic_names_and_types())

    peer.spin_until(seen, timeout_s, f"node {name} in the ROS graph")


def peer_once_up(domain_id, node_proc, timeout_s=30.0):
    """A Peer made once the node logged that its endpoints are made ("touch_locator ready").

    A participant that joins while the other is still making its endpoints was twice seen to
    miss the node's parameter services for good (four clients of 15 s each, in CI): made
    after, it discovers them with everything else in one pass."""
    deadline = time.monotonic() + timeout_s
    while b"touch_locator ready" not in Path(node_proc.log_path).read_bytes():
        if node_proc.poll() is not None:
            raise AssertionError(f"the node exited ({node_proc.returncode}) before it was ready")
        if time.monotonic() > deadline:
            raise AssertionError(f"the node was not ready after {timeout_s} s")
        time.sleep(0.05)
    return Peer(domain_id)


def start_sim_and_node(binary, start_process, domain_id, map_name, seed, sim_extra=(), node_params=()):
    """The sim (its default base height for `map_name`, seed `seed`) and the node on
    `domain_id`, started with `start_process`; returns a Peer made once the node is ready."""
    env = {"ROS_DOMAIN_ID": str(domain_id)}
    z0, _ = demo_goal_numbers(map_name)
    start_process(sim_args(binary, seed, z0, map_name, sim_extra), env=env)
    node = start_process(node_args(binary, params=node_params), env=env)
    return peer_once_up(domain_id, node)


def _made_ready(peer, make, what, attempts, each_s):
    """A client made by `make()` whose server is ready. A client made while discovery is still
    settling can miss its server for good (Fast DDS: eProsima/Fast-DDS#2314; seen here as the
    first DDS test of a fresh venv waiting 30 s, for an action server and for the parameter
    services alike): one not ready within `each_s` is destroyed and made anew, as a ros2-client
    wait is re-armed (touch_locator::tools::client::rearmed_wait)."""
    for attempt in range(attempts):
        client, ready, destroy = make()
        deadline = time.monotonic() + each_s
        while time.monotonic() < deadline:
            if ready():
                return client
            rclpy_spin_once(peer)
        if attempt + 1 < attempts:
            print(f"{what} not ready after {each_s} s: making the client anew")
            destroy()
    raise AssertionError(f"{what} not ready after {attempts} clients of {each_s} s each")


def action_client(peer, name="/touch_locator/locate_hole", attempts=4, each_s=15.0):
    """An rclpy action client whose server is ready (see `_made_ready`)."""
    from rclpy.action import ActionClient
    from touch_locator_msgs.action import LocateHole

    wait_for_node(peer, name.strip("/").split("/")[0])

    def make():
        client = ActionClient(peer.node, LocateHole, name)
        return client, client.server_is_ready, client.destroy

    return _made_ready(peer, make, f"the action server {name}", attempts, each_s)


def parameter_client(peer, node="/touch_locator", attempts=4, each_s=15.0):
    """An rclpy AsyncParameterClient whose services are ready (see `_made_ready`)."""
    from rclpy.parameter_client import AsyncParameterClient

    wait_for_node(peer, node.strip("/"))

    def make():
        client = AsyncParameterClient(peer.node, node)

        def destroy():
            # Its six service clients, whichever attribute names this rclpy gives them.
            from rclpy.client import Client

            for c in [v for v in vars(client).values() if isinstance(v, Client)]:
                peer.node.destroy_client(c)

        return client, client.services_are_ready, destroy

    return _made_ready(peer, make, f"the parameter services of {node}", attempts, each_s)


def rclpy_spin_once(peer):
    peer.spin_for(0.05)


def send_goal(peer, client, goal, feedback=None, timeout_s=30.0, before_send=None):
    """Waits for the server, sends one goal; the goal handle (accepted or not).
    `before_send()`, if given, is called right before the goal goes out (to mark what a
    subscriber had received until then)."""
    deadline = time.monotonic() + timeout_s
    peer.spin_until(client.server_is_ready, timeout_s, "the locate_hole action server")
    # Discovery of the response writers can trail the graph by a moment.
    peer.spin_for(0.5)
    if before_send is not None:
        before_send()
    fut = client.send_goal_async(goal, feedback_callback=feedback)
    return peer.wait(fut, max(1.0, deadline - time.monotonic()), "the goal response")


def subscribe(peer, msg_type, topic, depth=1000):
    """A reliable, volatile subscription (the node's QoS); returns the list it fills."""
    from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy

    got = []
    qos = QoSProfile(reliability=ReliabilityPolicy.RELIABLE, durability=DurabilityPolicy.VOLATILE,
                     history=HistoryPolicy.KEEP_LAST, depth=depth)
    peer.node.create_subscription(msg_type, topic, got.append, qos)
    return got


def latched(peer, msg_type, topic, depth=1):
    """A reliable, transient local subscription; returns the list it fills. Depth 1 (a
    late subscriber gets the writer's last sample only) unless told."""
    from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy

    got = []
    qos = QoSProfile(reliability=ReliabilityPolicy.RELIABLE, durability=DurabilityPolicy.TRANSIENT_LOCAL,
                     history=HistoryPolicy.KEEP_LAST, depth=depth)
    peer.node.create_subscription(msg_type, topic, got.append, qos)
    return got


def plane_distance(a, b):
    """Distance of two geometry_msgs Points in the map plane (identity R0: x, y)."""
    return math.hypot(a.x - b.x, a.y - b.y)


# --- /tf_static and ~/markers -------------------------------------------------------------

BASE_FRAME = "fr3_link0"  # the node's base frame
OBJECT_FRAME = "touch_locator/object"  # the node's default object_frame
HOLE_FRAME = "touch_locator/hole"  # the node's default hole_frame
# visualization_msgs/Marker constants
DELETEALL, CUBE_LIST, SPHERE = 3, 6, 2


def markers_of(array, ns):
    return [m for m in array.markers if m.ns == ns]


def goal_rotation(goal):
    """The goal's map_orientation as a unit (x, y, z, w); all zeros is identity."""
    q = goal.map_orientation
    v = (q.x, q.y, q.z, q.w)
    n = math.sqrt(sum(c * c for c in v))
    return (0.0, 0.0, 0.0, 1.0) if n == 0 else tuple(c / n for c in v)


def assert_rotation(q, expected, what):
    """q is a unit quaternion equal to `expected` (or its negation, the same rotation)."""
    v = (q.x, q.y, q.z, q.w)
    norm = math.sqrt(sum(c * c for c in v))
    assert abs(norm - 1.0) <= 1e-9, f"{what}: {v} is not a unit quaternion (norm {norm})"
    off = min(max(abs(a - b) for a, b in zip(v, expected)), max(abs(a + b) for a, b in zip(v, expected)))
    assert off <= 1e-9, f"{what}: {v} is not the goal's map orientation {expected}"


def assert_same_point(a, b, what, tol=1e-9):
    off = max(abs(a.x - b.x), abs(a.y - b.y), abs(a.z - b.z))
    assert off <= tol, f"{what}: ({a.x}, {a.y}, {a.z}) != ({b.x}, {b.y}, {b.z}) (off by {off})"


def final_transforms(tf_messages):
    """child_frame_id -> TransformStamped of the late subscriber's last /tf_static message."""
    assert tf_messages, "a /tf_static subscriber made after the result received nothing"
    transforms = tf_messages[-1].transforms
    children = [t.child_frame_id for t in transforms]
    assert len(set(children)) == len(children), f"a frame broadcast twice in one message: {children}"
    return {t.child_frame_id: t for t in transforms}
