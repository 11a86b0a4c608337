"""The touch_locator_msgs types as rclpy generates them, their CDR bytes, and Fast DDS.

The .action/.msg files in msg/ are the reference: the generated Python types must carry
their fields in the same order with the same types, and serialise to the CDR layout a
Rust peer (ros2-client / RustDDS) has to produce: a 4-byte encapsulation header
00 01 00 00 (CDR, little endian), then each field little endian, aligned to its own size
counted from the end of the header, strings as uint32 length (with the NUL) + bytes + NUL.
"""

import json
import os
import re
import struct
import subprocess
import sys
import time
from pathlib import Path

import pytest
from rclpy.serialization import deserialize_message, serialize_message

from touch_locator_msgs.action import LocateHole
from touch_locator_msgs.msg import ImpedanceSetpoint, Touch

MSG_DIR = Path(__file__).resolve().parents[2] / "msg"

# .msg primitive type -> the name rclpy's get_fields_and_field_types() reports.
IDL_NAMES = {"bool": "boolean", "float64": "double", "float32": "float", "byte": "octet"}


def parse_fields(text):
    """(name, type) of each field of one .msg section, in order; constants are skipped."""
    fields = []
    for line in text.splitlines():
        line = line.split("#", 1)[0].strip()
        if not line:
            continue
        ftype, rest = line.split(None, 1)
        if "=" in rest:  # a constant: `uint8 SUCCEEDED=0`
            continue
        base, array = re.fullmatch(r"([\w/]+)(\[\d*\])?", ftype).groups()
        fields.append((rest.split()[0], IDL_NAMES.get(base, base) + (array or "")))
    return fields


def parse_constants(text):
    return {
        m.group(1): int(m.group(2))
        for m in re.finditer(r"^\s*\w+\s+([A-Z_][A-Z0-9_]*)\s*=\s*(-?\d+)", text, re.M)
    }


ACTION_SECTIONS = (MSG_DIR / "action/LocateHole.action").read_text().split("\n---\n")


@pytest.mark.parametrize(
    "generated, source",
    [
        (LocateHole.Goal, ACTION_SECTIONS[0]),
        (LocateHole.Result, ACTION_SECTIONS[1]),
        (LocateHole.Feedback, ACTION_SECTIONS[2]),
        (ImpedanceSetpoint, (MSG_DIR / "msg/ImpedanceSetpoint.msg").read_text()),
        (Touch, (MSG_DIR / "msg/Touch.msg").read_text()),
    ],
    ids=["LocateHole.Goal", "LocateHole.Result", "LocateHole.Feedback", "ImpedanceSetpoint", "Touch"],
)
def test_generated_fields_match_the_interface_files(generated, source):
    expected = parse_fields(source)
    assert expected, "parsed no fields"
    assert list(generated.get_fields_and_field_types().items()) == expected


def test_result_outcome_constants():
    expected = parse_constants(ACTION_SECTIONS[1])
    assert expected == {
        "SUCCEEDED": 0, "NOT_FOUND": 1, "INCONSISTENT": 2, "FORCE_LIMIT": 3,
        "SENSOR_FAULT": 4, "CANCELED": 5, "INVALID_GOAL": 6,
    }
    for name, value in expected.items():
        assert getattr(LocateHole.Result, name) == value


class Cdr:
    """Hand-written little-endian CDR, recording which bytes are alignment padding."""

    def __init__(self):
        self.data = bytearray(b"\x00\x01\x00\x00")
        self.padding = [False] * 4

    def _put(self, raw, align):
        while (len(self.data) - 4) % align:
            self.data.append(0)
            self.padding.append(True)
        self.data += raw
        self.padding += [False] * len(raw)
        return self

    def prim(self, fmt, *values):
        for v in values:
            self._put(struct.pack("<" + fmt, v), struct.calcsize(fmt))
        return self

    def string(self, s):
        raw = s.encode() + b"\x00"
        self.prim("I", len(raw))
        return self._put(raw, 1)


def assert_cdr(actual, expected):
    """Equal except in padding bytes, which Fast CDR leaves uninitialised."""
    assert len(actual) == len(expected.data), (actual.hex(), expected.data.hex())
    for i, (a, e, pad) in enumerate(zip(actual, expected.data, expected.padding)):
        assert pad or a == e, f"byte {i}: {a:#04x} != {e:#04x}\n{actual.hex()}\n{expected.data.hex()}"


def test_impedance_setpoint_cdr_is_exact():
    # frame_id "fr3" makes every field fall on its alignment: no padding, exact bytes.
    msg = ImpedanceSetpoint()
    msg.header.stamp.sec, msg.header.stamp.nanosec = 7, 500
    msg.header.frame_id = "fr3"
    msg.pose.position.x, msg.pose.position.y, msg.pose.position.z = 0.4, -0.1, 0.25
    msg.pose.orientation.x, msg.pose.orientation.w = 1.0, 0.0
    msg.stiffness = [3000.0, 3000.0, 800.0, 300.0, 300.0, 300.0]
    msg.damping_ratio = [1.0] * 6
    expected = (
        Cdr().prim("i", 7).prim("I", 500).string("fr3")
        .prim("d", 0.4, -0.1, 0.25, 1.0, 0.0, 0.0, 0.0)
        .prim("d", *msg.stiffness).prim("d", *msg.damping_ratio)
    )
    assert not any(expected.padding)
    assert serialize_message(msg) == bytes(expected.data)
    assert deserialize_message(bytes(expected.data), ImpedanceSetpoint) == msg


def test_locate_hole_goal_cdr():
    goal = LocateHole.Goal(map="audio_socket", strategy="combined", max_touches=40, initial_guess_sigma=0.002,
                           yaw_uncertainty=0.17)
    goal.initial_guess.x, goal.initial_guess.y, goal.initial_guess.z = 0.5, 0.05, 0.2
    goal.map_orientation.w = 1.0
    goal.base_height_known, goal.base_height = True, 0.012
    expected = (
        Cdr().string("audio_socket")
        .prim("d", 0.5, 0.05, 0.2, 0.0, 0.0, 0.0, 1.0)
        .prim("?", True).prim("d", 0.012)
        .string("combined").prim("I", 40).prim("d", 0.002, 0.17)
    )
    data = serialize_message(goal)
    assert data[:4] == b"\x00\x01\x00\x00"
    assert_cdr(data, expected)
    assert deserialize_message(bytes(expected.data), LocateHole.Goal) == goal


def test_touch_cdr():
    touch = Touch(index=3, contact_found=True, region=2, region_name="hole",
                  force_n=5.5, candidate_area=1.5e-5, phase="registration")
    touch.header.stamp.sec, touch.header.stamp.nanosec = 12, 34
    touch.header.frame_id = "fr3_link0"
    touch.target.x, touch.target.y, touch.target.z = 0.5, 0.0, 0.1
    touch.contact.x, touch.contact.y, touch.contact.z = 0.5, 0.0, 0.095
    expected = (
        Cdr().prim("i", 12).prim("I", 34).string("fr3_link0")
        .prim("I", 3).prim("d", 0.5, 0.0, 0.1, 0.5, 0.0, 0.095)
        .prim("?", True).prim("i", 2).string("hole")
        .prim("d", 5.5, 1.5e-5).string("registration")
    )
    assert_cdr(serialize_message(touch), expected)
    assert deserialize_message(bytes(expected.data), Touch) == touch


SUBSCRIBER = r"""
import json, sys, rclpy
from rclpy.qos import QoSProfile, ReliabilityPolicy, HistoryPolicy
from geometry_msgs.msg import WrenchStamped
rclpy.init()
node = rclpy.create_node("interop_wrench_listener")
got = []
qos = QoSProfile(reliability=ReliabilityPolicy.BEST_EFFORT, history=HistoryPolicy.KEEP_LAST, depth=1)
node.create_subscription(WrenchStamped, sys.argv[1], got.append, qos)
while not got:
    rclpy.spin_once(node, timeout_sec=0.1)
m = got[0]
print(json.dumps({"frame_id": m.header.frame_id, "fz": m.wrench.force.z, "tx": m.wrench.torque.x}))
"""


def test_wrench_best_effort_between_two_processes():
    """Fast DDS discovery and UDP delivery work in the namespace, between two processes.

    UDPv4 only (no shared memory), as a RustDDS peer would talk to Fast DDS.
    """
    import rclpy
    from geometry_msgs.msg import WrenchStamped
    from rclpy.qos import HistoryPolicy, QoSProfile, ReliabilityPolicy

    topic = f"/interop_test/wrench_{os.getpid()}"
    env = {**os.environ, "FASTDDS_BUILTIN_TRANSPORTS": "UDPv4"}
    os.environ["FASTDDS_BUILTIN_TRANSPORTS"] = "UDPv4"
    listener = subprocess.Popen([sys.executable, "-c", SUBSCRIBER, topic], env=env,
                                stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    context = rclpy.Context()
    rclpy.init(context=context)
    try:
        node = rclpy.create_node("interop_wrench_talker", context=context)
        qos = QoSProfile(reliability=ReliabilityPolicy.BEST_EFFORT,
                         history=HistoryPolicy.KEEP_LAST, depth=1)
        pub = node.create_publisher(WrenchStamped, topic, qos)
        msg = WrenchStamped()
        msg.header.frame_id = "fr3_link0"
        msg.wrench.force.z, msg.wrench.torque.x = 4.25, -0.5
        deadline = time.monotonic() + 30
        while listener.poll() is None and time.monotonic() < deadline:
            if pub.get_subscription_count() > 0:
                pub.publish(msg)
            time.sleep(0.05)
        subscribers_seen = pub.get_subscription_count()
        node.destroy_node()
    finally:
        rclpy.shutdown(context=context)
        del os.environ["FASTDDS_BUILTIN_TRANSPORTS"]
        if listener.poll() is None:
            listener.kill()
        out, err = listener.communicate()
    assert listener.returncode == 0, f"no wrench received (subscribers seen {subscribers_seen})\n{err}"
    assert json.loads(out.strip().splitlines()[-1]) == {"frame_id": "fr3_link0", "fz": 4.25, "tx": -0.5}
