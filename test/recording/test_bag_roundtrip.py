"""Write a bag, read it back with our reader and independently with ``rosbags``."""
import json
from datetime import datetime, timezone
from pathlib import Path

import pytest
import yaml

import msg_adapters as ma
from deploy_planner.recording import (BagError, BagReader, BagWriter, bag_path,
                                      export_rosbag2_dir, scan)
from deploy_planner.recording._cdr import (STRING_MSG, STRING_TYPE_HASH, deserialize_string,
                                           serialize_string)
from deploy_planner.recording._qos import dump_qos_profiles, parse_qos_profiles
from msg_adapters.topics import TOPICS

from ..msg_adapters.samples import NAMES, sample

T0 = 1_767_225_600_000_000_000  # 2026-01-01T00:00:00Z [ns]


def _session():
    """(topic, json text, stamp) of a small session: one document of every schema, some twice."""
    out = []
    for k, name in enumerate(NAMES * 3):
        topic = ma.topics.topic_for_schema(name).name
        text = ma.encode(ma.decode_tree(sample(name)))
        out.append((topic, text, T0 + 1_000_000 * k))
    return out


@pytest.fixture
def bag(tmp_path):
    path = bag_path("demo", datetime(2026, 1, 1, 12, 0, 0, tzinfo=timezone.utc), tmp_path / "bags")
    session = _session()
    with BagWriter(path, chunk_size=2048, custom_data={"manifest_id": "demo"}) as w:
        for name in TOPICS:
            w.add_topic(name)
        for topic, text, stamp in session:
            w.write(topic, text, stamp)
    return path, session


def test_bag_name(bag):
    path, _ = bag
    assert path.name == "20260101T120000Z_demo.mcap" and path.parent.name == "bags"
    assert bag_path("a/b c*", datetime(2026, 1, 1)).name == "20260101T000000Z_a_b_c.mcap"


def test_own_reader(bag):
    path, session = bag
    with BagReader(path) as r:
        got = list(r)
        assert set(r.topics) == set(TOPICS)
        assert r.topics["/deploy/manifest"] == TOPICS["/deploy/manifest"].qos
        meta = r.metadata()
        assert sum(r.message_counts.values()) == len(session)
        assert r.summary.statistics.chunk_count > 1  # small chunks really were used
    assert [(m.topic, m.text, m.stamp_ns) for m in got] == session
    assert all(m.qos == TOPICS[m.topic].qos for m in got)
    assert meta["version"] == 9 and meta["storage_identifier"] == "mcap"
    assert meta["message_count"] == len(session)
    assert meta["relative_file_paths"] == [path.name]
    assert meta["custom_data"] == {"manifest_id": "demo"}
    assert meta["starting_time"]["nanoseconds_since_epoch"] == T0
    # the documents survive the bag and still decode
    for m in got:
        ma.decode(m.text)


def test_mcap_layout_as_rosbag2_writes_it(bag):
    from mcap.reader import make_reader

    path, _ = bag
    with open(path, "rb") as f:
        reader = make_reader(f)
        assert reader.get_header().profile == "ros2"
        summary = reader.get_summary()
        (schema,) = summary.schemas.values()
        assert (schema.name, schema.encoding) == ("std_msgs/msg/String", "ros2msg")
        assert schema.data.decode() == STRING_MSG
        for ch in summary.channels.values():
            assert ch.message_encoding == "cdr"
            assert set(ch.metadata) == {"offered_qos_profiles", "topic_type_hash"}
            assert ch.metadata["topic_type_hash"] == STRING_TYPE_HASH
        assert {c.compression for c in summary.chunk_indexes} == {"zstd"}
        assert [m.name for m in summary.metadata_indexes] == ["rosbag2"]
        meta = next(reader.iter_metadata())
        assert set(meta.metadata) == {"serialized_metadata"}


def test_rosbags_anyreader_reads_everything(bag, tmp_path):
    from rosbags.highlevel import AnyReader
    from rosbags.interfaces import QosDurability, QosHistory, QosReliability

    path, session = bag
    bagdir = export_rosbag2_dir(path, tmp_path / "rosbag2_dir")
    with AnyReader([bagdir]) as reader:
        assert {c.topic for c in reader.connections} == set(TOPICS)
        assert {c.msgtype for c in reader.connections} == {"std_msgs/msg/String"}
        assert reader.message_count == len(session)
        for c in reader.connections:
            (q,) = c.ext.offered_qos_profiles
            want = TOPICS[c.topic].qos
            assert q.reliability == QosReliability.RELIABLE
            assert q.durability == (QosDurability.TRANSIENT_LOCAL if want["durability"] == "transient_local"
                                    else QosDurability.VOLATILE)
            assert q.history == QosHistory.KEEP_LAST and q.depth == want["depth"]
            assert (q.deadline.sec, q.deadline.nsec) == (9223372036, 854775807)
            assert q.avoid_ros_namespace_conventions is False
        got = [(c.topic, reader.deserialize(raw, c.msgtype).data, t)
               for c, t, raw in reader.messages()]
    assert got == session


def test_rosbags_storage_parses_channel_qos(bag):
    """rosbags' MCAP storage reads offered_qos_profiles from the channel records themselves."""
    from rosbags.interfaces import QosDurability
    from rosbags.rosbag2.storage_mcap import McapReader

    path, session = bag
    storage = McapReader(path)
    storage.open()
    try:
        latched = {c.topic for c in storage.connections
                   if c.ext.offered_qos_profiles[0].durability == QosDurability.TRANSIENT_LOCAL}
        assert latched == {t.name for t in TOPICS.values() if t.latched}
        assert storage.metadata.message_count == len(session)
        assert sum(1 for _ in storage.messages(storage.connections)) == len(session)
    finally:
        storage.close()


_RCLPY_CHECK = r"""
import json, sys
from rclpy.serialization import serialize_message, deserialize_message
from std_msgs.msg import String
texts = json.loads(sys.stdin.read())
print(json.dumps([[serialize_message(String(data=t)).hex(),
                   deserialize_message(bytes.fromhex(h), String).data] for t, h in texts]))
"""


def test_cdr_matches_rclpy(domain_id):
    """Our CDR equals rclpy's both ways (run in a child: rclpy with loopback-only settings)."""
    import os
    import subprocess
    import sys

    pytest.importorskip("rclpy")
    texts = ["", "a", "abcd", '{"schema":"status@1"}', "\u00e9\u20ac\U0001f680" * 7]
    env = dict(os.environ, ROS_AUTOMATIC_DISCOVERY_RANGE="LOCALHOST", ROS_DOMAIN_ID=str(domain_id))
    out = subprocess.run([sys.executable, "-c", _RCLPY_CHECK], env=env, capture_output=True,
                         text=True, timeout=120, check=True,
                         input=json.dumps([[t, serialize_string(t).hex()] for t in texts]))
    for text, (theirs, back) in zip(texts, json.loads(out.stdout)):
        assert serialize_string(text) == bytes.fromhex(theirs)
        assert back == text
        assert deserialize_string(bytes.fromhex(theirs)) == text
    with pytest.raises(ValueError):
        serialize_string("a\x00b")
    with pytest.raises(ValueError):
        deserialize_string(b"\x00\x01\x00\x00\x09\x00\x00\x00ab\x00")


def test_string_definition_is_the_installed_msg():
    import std_msgs

    share = Path(std_msgs.__file__).resolve().parents[4] / "share" / "std_msgs" / "msg" / "String.msg"
    if not share.exists():
        pytest.skip("std_msgs share directory not installed")
    assert share.read_text() == STRING_MSG


def test_qos_text_in_yaml_cpp_form():
    text = dump_qos_profiles([TOPICS["/deploy/plan"].qos])
    assert text.splitlines()[:4] == ["- history: keep_last", "  depth: 1", "  reliability: reliable",
                                     "  durability: transient_local"]
    assert "  deadline:\n    sec: 9223372036\n    nsec: 854775807" in text
    assert text.endswith("avoid_ros_namespace_conventions: false")
    assert parse_qos_profiles(text) == [TOPICS["/deploy/plan"].qos]
    assert yaml.safe_load(text)[0]["durability"] == "transient_local"
    # version <= 8 integer enums read too
    v8 = text.replace("keep_last", "1").replace("reliable", "1").replace("transient_local", "1") \
             .replace("automatic", "1")
    assert parse_qos_profiles(v8) == [TOPICS["/deploy/plan"].qos]


def test_writer_refuses_misuse(tmp_path):
    path = tmp_path / "x.mcap"
    with BagWriter(path) as w:
        w.add_topic("/deploy/status")
        with pytest.raises(ValueError):
            w.add_topic("/deploy/status")
        with pytest.raises(KeyError):
            w.add_topic("/not/in/table")
        with pytest.raises(KeyError):
            w.write("/deploy/plan", "{}", T0)
        with pytest.raises(ValueError):
            w.write("/deploy/status", "{}", -1)
        w.add_topic("/custom", TOPICS["/deploy/status"].qos)
    with pytest.raises(FileExistsError):
        BagWriter(path)
    with BagReader(path) as r:
        assert list(r) == [] and set(r.topics) == {"/deploy/status", "/custom"}
        assert r.metadata()["message_count"] == 0


def test_reader_refuses_non_bags(tmp_path):
    p = tmp_path / "junk.mcap"
    p.write_bytes(b"not an mcap file at all")
    with pytest.raises(BagError):
        BagReader(p)
    assert scan(p).messages == [] and scan(p).stopped


def test_metadata_yaml_is_rosbag2_form(bag, tmp_path):
    path, session = bag
    d = export_rosbag2_dir(path, tmp_path / "d")
    info = yaml.safe_load((d / "metadata.yaml").read_text())["rosbag2_bagfile_information"]
    assert info["version"] == 9 and info["files"][0]["message_count"] == len(session)
    topic = next(t for t in info["topics_with_message_count"]
                 if t["topic_metadata"]["name"] == "/deploy/manifest")
    assert topic["topic_metadata"]["offered_qos_profiles"][0]["durability"] == "transient_local"
    assert json.loads(json.dumps(info))  # plain data only


def test_serialized_messages_are_stored_as_received(tmp_path):
    """What a recorder takes from DDS is stored byte for byte, read back leniently, and copied
    unchanged by recover(); the custom data added before close is in the metadata."""
    from deploy_planner.recording import recover, scan

    import struct

    def cdr(data: bytes) -> bytes:
        return b"\x00\x01\x00\x00" + struct.pack("<I", len(data) + 1) + data + b"\x00"
    raw = [cdr(b'{"a":1}'), cdr(b"a\xffb"), cdr(b"nul\x00inside"), b"\x00\x01",
           b"\x00\x01\x00\x00" + struct.pack("<I", 0xFFFFFFF0) + b"ab\x00"]
    src = tmp_path / "raw.mcap"
    with BagWriter(src) as w:
        w.add_topic("/deploy/status")
        for k, data in enumerate(raw):
            w.write_serialized("/deploy/status", data, 1_000 + k, publish_ns=10 + k)
        w.update_custom_data({"messages_lost": 0})
    with BagReader(src) as r:
        assert [m.text for m in r] == ['{"a":1}', "a\ufffdb", "nul\x00inside", "", "ab"]
        assert r.metadata()["custom_data"]["messages_lost"] == "0"
    from mcap.reader import make_reader
    with open(src, "rb") as f:
        assert [(m.data, m.publish_time) for _, _, m in make_reader(f).iter_messages()] == \
            [(d, 10 + k) for k, d in enumerate(raw)]
    dst = tmp_path / "copy.mcap"
    found = recover(src, dst)
    assert found.raw == raw
    assert scan(dst).raw == raw


@pytest.mark.parametrize("compression,stored", [("zstd", "zstd"), ("lz4", "lz4"), ("none", "")])
def test_chunk_compression_is_selectable_and_every_reader_reads_it(tmp_path, compression, stored):
    from mcap.reader import make_reader
    from rosbags.highlevel import AnyReader

    from deploy_planner.recording.rosbag2_dir import export_rosbag2_dir

    path = tmp_path / f"{compression}.mcap"
    texts = [json.dumps({"schema": "status@1", "k": k, "pad": "y" * 500}) for k in range(200)]
    with BagWriter(path, compression=compression, chunk_size=4096) as w:
        w.add_topic("/deploy/status")
        for k, t in enumerate(texts):
            w.write("/deploy/status", t, 10 + k)
    with open(path, "rb") as f:
        assert {ci.compression for ci in make_reader(f).get_summary().chunk_indexes} == {stored}
    with BagReader(path) as bag:
        assert [m.text for m in bag] == texts
    with AnyReader([export_rosbag2_dir(path, tmp_path / "d")]) as r:
        assert [r.deserialize(raw, c.msgtype).data for c, _, raw in r.messages()] == texts
    with pytest.raises(ValueError, match="compression must be one of zstd, lz4, none; got 'gz'"):
        BagWriter(tmp_path / "x.mcap", compression="gz")
