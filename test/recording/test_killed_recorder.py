"""A recorder killed with SIGKILL mid-recording leaves a file whose complete chunks still read.

Findings (also in docs/wire_formats.md): the killed file has no summary and no
footer. ``BagReader`` (mcap's seeking reader) and ``rosbags`` refuse it;
``scan``/``read_truncated`` (mcap's stream reader, record by record, stopping
at the first incomplete record) return the messages of every complete chunk,
and ``recover`` turns them into a finalised bag that every reader opens.
"""
import pytest

from deploy_planner.recording import BagError, BagReader, read_truncated, recover, scan

from .conftest import FLUSHED, T0


def _expected_text(i):
    return ('{"schema":"status@1","run_id":"r","state":"running","generation":%d,'
            '"evaluations":0,"front_size":0}' % i)


def test_complete_chunks_are_read(killed_bag):
    found = scan(killed_bag)
    assert not found.complete
    msgs = found.messages
    assert len(msgs) >= FLUSHED  # everything before the explicit flush, and the size-closed chunks
    # a gap-free prefix of what was written, in order, with topics and QoS
    for i, m in enumerate(msgs):
        assert m.text == _expected_text(i)
        assert m.stamp_ns == T0 + i * 1000
        assert m.topic == ("/deploy/plan" if i % 50 == 0 else "/deploy/status")
        assert m.qos["durability"] == ("transient_local" if i % 50 == 0 else "volatile")
    assert read_truncated(killed_bag) == msgs
    assert 0 < found.valid_bytes <= killed_bag.stat().st_size


def test_finalised_readers_refuse_the_killed_file(killed_bag):
    with pytest.raises(BagError):
        BagReader(killed_bag)
    from rosbags.rosbag2.storage_mcap import McapReader
    from rosbags.rosbag2.errors import ReaderError

    storage = McapReader(killed_bag)
    with pytest.raises(ReaderError):
        storage.open()


def test_recover_makes_a_bag_every_reader_opens(killed_bag, tmp_path):
    from rosbags.highlevel import AnyReader

    from deploy_planner.recording import export_rosbag2_dir

    fixed = tmp_path / "recovered.mcap"
    found = recover(killed_bag, fixed)
    with BagReader(fixed) as r:
        assert [(m.topic, m.text, m.stamp_ns) for m in r] == \
               [(m.topic, m.text, m.stamp_ns) for m in found.messages]
        assert r.topics["/deploy/plan"]["durability"] == "transient_local"
    with AnyReader([export_rosbag2_dir(fixed, tmp_path / "dir")]) as reader:
        assert reader.message_count == len(found.messages)
        first = next(reader.messages())
        assert reader.deserialize(first[2], "std_msgs/msg/String").data == _expected_text(0)


def test_truncation_at_every_offset_never_crashes(tmp_path):
    """Cut a finalised bag at many offsets: scan returns a prefix of the messages, never raises."""
    from deploy_planner.recording import BagWriter

    src = tmp_path / "full.mcap"
    with BagWriter(src, chunk_size=1024, flush_interval_s=None) as w:
        w.add_topic("/deploy/status")
        for i in range(200):
            w.write("/deploy/status", _expected_text(i), T0 + i)
    data = src.read_bytes()
    full = [m.text for m in scan(src).messages]
    assert len(full) == 200
    cut = tmp_path / "cut.mcap"
    last = -1
    for n in range(0, len(data), max(1, len(data) // 200)):
        cut.write_bytes(data[:n])
        got = [m.text for m in scan(cut).messages]
        assert got == full[:len(got)]
        assert len(got) >= last  # more bytes never give fewer messages
        last = len(got)
