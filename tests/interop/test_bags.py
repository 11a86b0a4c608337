"""The committed bags (bags/*.mcap) open in third-party readers and every message decodes.

rosbags reads each bag with an empty typestore, so every type comes from the bag's own
`ros2msg` schemas; mcap + mcap_ros2 decodes every message from the same schemas. Neither
needs DDS (these tests run wherever pytest does; run.sh runs them with the others).
"""

from pathlib import Path

import pytest
from mcap.reader import make_reader
from mcap_ros2.decoder import DecoderFactory
from rosbags.highlevel import AnyReader
from rosbags.typesys import Stores, get_typestore

BAGS = sorted((Path(__file__).resolve().parents[2] / "bags").glob("*.mcap"))

EXPECTED_TOPICS = {
    "/touch_locator/touches": "touch_locator_msgs/msg/Touch",
    "/touch_locator/search_region": "nav_msgs/msg/OccupancyGrid",
    "/touch_locator/locate_hole/_action/result": "touch_locator_msgs/action/LocateHole_Result",
    "/joint_states": "sensor_msgs/msg/JointState",
}


def test_bags_are_committed():
    assert len(BAGS) >= 5, f"expected the committed bags in bags/, found {BAGS}"


@pytest.mark.parametrize("bag", BAGS, ids=[b.stem for b in BAGS])
def test_rosbags_decodes_every_message_from_the_bags_own_schemas(bag):
    with AnyReader([bag], default_typestore=get_typestore(Stores.EMPTY)) as reader:
        types = {c.topic: c.msgtype for c in reader.connections}
        for topic, msgtype in EXPECTED_TOPICS.items():
            assert types.get(topic) == msgtype
        count = 0
        results = []
        for conn, _, raw in reader.messages():
            msg = reader.deserialize(raw, conn.msgtype)
            count += 1
            if conn.topic.endswith("/_action/result"):
                results.append(msg)
        assert count == sum(c.msgcount for c in reader.connections) > 1000
        assert len(results) == 1
        assert 0 <= results[0].outcome <= 6


@pytest.mark.parametrize("bag", BAGS, ids=[b.stem for b in BAGS])
def test_mcap_ros2_decodes_every_message(bag):
    with bag.open("rb") as f:
        reader = make_reader(f, decoder_factories=[DecoderFactory()])
        header = reader.get_header()
        assert header.profile == "ros2"
        summary = reader.get_summary()
        for schema in summary.schemas.values():
            assert schema.encoding == "ros2msg"
        for channel in summary.channels.values():
            assert channel.message_encoding == "cdr"
            assert "offered_qos_profiles" in channel.metadata
        names = {m.name for m in reader.iter_metadata()}
        assert {"rosbag2", "touch_locator", "touch_locator_result"} <= names
        count = 0
        touches = 0
        for _, channel, message, decoded in reader.iter_decoded_messages():
            count += 1
            if channel.topic == "/touch_locator/touches":
                # A slide's record (a registration update or the drop into the hole) carries
                # the number of the touch it slid on from; every other record is a new touch.
                if decoded.phase == "spiral" and decoded.index == touches:
                    continue
                assert decoded.index == touches + 1
                touches += 1
            assert message.log_time >= 0
        assert count == sum(summary.statistics.channel_message_counts.values())
