"""bag info and reindex: a finalised bag's summary, a killed recorder's bag reported as not
finalised, and rebuilt (in place with the original kept, or elsewhere) with every message of
its complete chunks, byte for byte, readable by rosbags."""
import shutil
from pathlib import Path

import pytest

from deploy_planner.recording import BagError, BagReader, scan
from deploy_planner.recording.info import bag_info, reindex
from msg_adapters import topics as T

BAGS = Path(__file__).resolve().parents[2] / "bags"
DEMO = BAGS / "seed000_4_4_1_leo6_demo.mcap"


def test_info_of_a_finalised_bag_matches_its_messages():
    info = bag_info(DEMO)
    with BagReader(DEMO) as bag:
        msgs = list(bag)
    assert info.finalised and info.profile == "ros2" and info.chunks > 0 and info.compression == "zstd"
    assert info.message_count == len(msgs) == sum(t.count for t in info.topics)
    assert (info.start_ns, info.end_ns) == (min(m.stamp_ns for m in msgs), max(m.stamp_ns for m in msgs))
    by_topic = {t.name: t for t in info.topics}
    for m in msgs:
        assert by_topic[m.topic].qos == m.qos and by_topic[m.topic].type == m.msg_type == T.TOPICS[m.topic].msg_type
    assert by_topic["/deploy/manifest"].qos["durability"] == "transient_local"


def test_info_of_a_killed_recorders_bag_and_its_reindex_in_place(killed_bag, tmp_path):
    bag = tmp_path / "k.mcap"
    shutil.copy(killed_bag, bag)
    before = bag.read_bytes()
    info = bag_info(bag)
    found = scan(killed_bag)
    assert not info.finalised and info.stopped and info.message_count == len(found.messages) > 0
    res = reindex(bag)
    assert res.output == bag and res.original == tmp_path / "k.mcap.orig" and res.messages == len(found.messages)
    assert res.original.read_bytes() == before  # nothing lost
    after = bag_info(bag)
    assert after.finalised and after.message_count == info.message_count
    assert {t.name: (t.count, t.qos) for t in after.topics} == {t.name: (t.count, t.qos) for t in info.topics}
    with BagReader(bag) as r:
        assert [m.text for m in r] == [m.text for m in sorted(found.messages, key=lambda m: m.stamp_ns)]
    from rosbags.highlevel import AnyReader

    from deploy_planner.recording.rosbag2_dir import export_rosbag2_dir
    d = export_rosbag2_dir(bag, tmp_path / "dir")
    with AnyReader([d]) as r:
        assert sum(1 for _ in r.messages()) == info.message_count
    with pytest.raises(BagError, match="already finalised"):
        reindex(bag)


def test_reindex_elsewhere_leaves_the_original_and_refuses_to_overwrite(killed_bag, tmp_path):
    before = Path(killed_bag).read_bytes()
    out = tmp_path / "fixed.mcap"
    res = reindex(killed_bag, out)
    assert res.original is None and bag_info(out).finalised and Path(killed_bag).read_bytes() == before
    with pytest.raises(FileExistsError):
        reindex(killed_bag, out)


def test_a_file_that_is_no_bag_is_an_error(tmp_path):
    p = tmp_path / "x.mcap"
    p.write_text("not a bag at all\n")
    with pytest.raises(BagError, match="not an MCAP file"):
        bag_info(p)
    with pytest.raises(FileNotFoundError):
        bag_info(tmp_path / "missing.mcap")
