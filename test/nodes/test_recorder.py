"""The recorder: one bag per session, every message recorded (under load too), loss counted."""
import json
import os
import signal
import subprocess
import sys
import time

import pytest
from rclpy.duration import Duration
from rosbags.highlevel import AnyReader

import msg_adapters
from deploy_planner.nodes.recorder import LossCounter, cdr_text, typed_manifest_id
from deploy_planner.recording import BagReader, read_truncated
from msg_adapters import topics as T
from msg_adapters import typed

from deploy_planner.cli._ros import message_of

from .helpers import scenario, texts


def _read(path):
    """(topic, document text) of every message, read by rosbags from the bag alone (no type
    registered: the definitions the bag holds)."""
    with AnyReader([path]) as reader:
        return [(c.topic, typed.document_text(reader.deserialize(raw, c.msgtype), typed.DOCUMENT_OF[c.msgtype]))
                for c, _, raw in reader.messages()]


def _status(k, pad=""):
    """A Status message (its ``node`` padded: the recorder stores any message)."""
    return T.STATUS.msg_class(run_id="r", state="running", generation=k, node=pad)


def _payload(topic, k, pad):
    """A message of ``topic`` about ``pad`` bytes long whose document text is unique."""
    if topic is T.STATUS:
        return _status(k, "x" * pad)
    if topic is T.EVAL_REQUEST:
        n = max(1, pad // 8)
        return typed.rows_request_msg(f"r{k}", msg_adapters.ProblemRef("r", "load"), [[0.5] * n])
    return T.ERRORS.msg_class(topic="/t", path="$", reason="x" * pad, raw=str(k))


def _text(msg):
    return typed.document_text(msg)


# -- the pure parts ----------------------------------------------------------------------------

def test_manifest_id_is_the_first_field_of_the_cdr():
    from rclpy.serialization import serialize_message

    m, _ = scenario(4, 1, manifest_id="run a")
    assert typed_manifest_id(serialize_message(typed.to_msg(m))) == "run a"
    for bad_id in ("", "a\x01b", "x" * 129):
        assert typed_manifest_id(serialize_message(T.MANIFEST.msg_class(id=bad_id))) is None
    data = serialize_message(T.MANIFEST.msg_class(id="abc")).replace(b"abc", b"a\xffc")
    assert typed_manifest_id(data) is None  # invalid UTF-8
    for bad in (b"", b"\x00\x01", b"\x00\x01\x00\x00\xf0\xff\xff\xffab\x00"):
        assert typed_manifest_id(bad) is None


def test_cdr_text_never_raises():
    assert cdr_text(b"\x00\x01\x00\x00\x03\x00\x00\x00hi\x00") == "hi"
    assert cdr_text(b"\x00\x01\x00\x00\x04\x00\x00\x00a\xffb\x00") == "a\ufffdb"
    for bad in (b"", b"\x00\x01", b"\x00\x01\x00\x00\xf0\xff\xff\xffab\x00", b"\x00\x01\x00\x00"):
        assert isinstance(cdr_text(bad), str)


def test_loss_counter_per_writer():
    c = LossCounter()
    for seq in (1, 2, 3, 7, 8):
        c.seen("/s", b"a", seq)
    for seq in (40, 41, 43):  # a writer first seen at 40: 39 before the match, not lost
        c.seen("/s", b"b", seq)
    c.seen("/p", b"a", 5)
    c.seen("/s", None, 9)  # no sequence information: not counted
    assert c.lost == {"/s": 3 + 1} and c.total == 4
    assert c.before_match == {"/s": 39, "/p": 4}
    assert c.writers == 3


# -- live ------------------------------------------------------------------------------------

class RecorderDiagnostics:
    """The recorder's /diagnostics values, as the probe receives them."""

    def __init__(self, probe):
        from diagnostic_msgs.msg import DiagnosticArray

        self.probe, self.values = probe, []
        probe.node.create_subscription(
            DiagnosticArray, "/diagnostics",
            lambda arr: self.values.extend({kv.key: kv.value for kv in st.values} for st in arr.status
                                           if st.name.endswith("/recorder")), 50)

    def wait_matched(self, topics, timeout_s=60, with_probe=True):
        """Until the recorder's readers are matched, on the recorder's side, with every writer
        the graph shows on each topic (the probe's included): a writer matches a known reader
        at once, but a volatile message it sends before the reader has matched it back is not
        delivered (the first 178 of 300 status messages of this test were lost once).
        ``with_probe``: create the probe's writers first (a probe writing /deploy/eval/result
        would look like an evaluator to a planner)."""
        def ok():
            if not self.values:
                return False
            matched = json.loads(self.values[-1]["matched_writers"])
            return all(matched.get(t.name, 0) >= len(self.probe.node.get_publishers_info_by_topic(t.name))
                       for t in topics)
        for t in topics if with_probe else ():
            self.probe.publisher(t)
        self.probe.spin_until(ok, timeout_s, "the recorder matched every writer")


def _start(nodes, probe, **params):
    nodes.start("recorder", params=dict({"flush_period_s": 0.2}, **params))
    for topic in T.TOPICS.values():
        probe.wait_readers(topic, ["recorder"], 60)
    diag = RecorderDiagnostics(probe)
    diag.wait_matched(list(T.TOPICS.values()))
    return diag


@pytest.mark.timeout(90)
def test_one_bag_per_session_rejected_manifests_included(nodes, probe, tmp_path):
    """A rejected manifest once opened a new bag (260 bag files in one session)."""
    _start(nodes, probe, bag_dir=str(tmp_path))
    m_a, c_a = texts(*scenario(4, 1, manifest_id="run_a"))
    m_b, _ = texts(*scenario(4, 1, manifest_id="run_b"))
    rejected = []
    for k in range(5):
        r = message_of(T.MANIFEST, m_b)
        r.id, r.vehicle.isp_s = f"bad_{k}", -1.0
        rejected.append(r)
    sent = [(T.CONSTRAINTS, c_a), (T.MANIFEST, m_a), (T.STATUS, _status(1))]
    sent += [(T.MANIFEST, r) for r in rejected] + [(T.MANIFEST, m_b)]
    sent = [(topic, _text(probe.publish(topic, item))) for topic, item in sent]
    probe.spin_for(0.5)
    assert nodes.stop("recorder") == 0
    bags = list(tmp_path.glob("*.mcap"))
    assert [p.stem.split("_", 1)[1] for p in bags] == ["run_a"], bags
    assert sorted(_read(bags[0])) == sorted((t.name, text) for t, text in sent)
    with BagReader(bags[0]) as bag:
        custom = bag.metadata()["custom_data"]
    assert custom["messages_lost"] == "0" and custom["messages_lost_by_topic"] == "{}"
    assert custom["messages_written"] == str(len(sent))


@pytest.mark.timeout(90)
def test_recorder_sigkill_leaves_readable_chunks(nodes, probe, tmp_path):
    bag = tmp_path / "killed.mcap"
    _start(nodes, probe, bag_path=str(bag))
    m, _ = scenario()
    probe.publish(T.MANIFEST, msg_adapters.encode(m))
    sent = []
    for k in range(300):
        sent.append(_text(probe.publish(T.STATUS, _status(k), ack=False)))  # keep_last 10 writer:
        probe.spin_until(lambda: len(probe.got[T.STATUS.name]) == len(sent), 10, "own copy")  # paced
    probe.spin_for(1.0)  # > flush period: everything sent is in complete chunks
    nodes.kill("recorder")
    msgs = read_truncated(bag)
    assert [x.text for x in msgs if x.topic == T.STATUS.name] == sent
    assert [x.topic for x in msgs][0] == T.MANIFEST.name


@pytest.mark.timeout(150)
def test_lossless_under_load_and_loss_reported(nodes, probe, tmp_path):
    """Bursts while two CPU-bound processes keep both cores busy: every message is in the bag.
    Then the recorder is stopped (SIGSTOP) under a burst that its writers' KEEP_LAST history
    cannot hold: what DDS loses is counted on /diagnostics and in the bag, exactly."""
    bag = tmp_path / "load.mcap"
    hogs = [subprocess.Popen([sys.executable, "-c", "while True: pass"]) for _ in range(2)]
    try:
        diag = _start(nodes, probe, bag_path=str(bag))
        probe.publish(T.MANIFEST, texts(*scenario(4, 1, manifest_id="load"))[0])
        sent = {T.STATUS.name: [], T.EVAL_REQUEST.name: [], T.ERRORS.name: []}
        for k in range(2000):  # unpaced: as fast as the probe publishes
            for topic, pad in ((T.STATUS, 200), (T.EVAL_REQUEST, 4000), (T.ERRORS, 50)):
                if topic is T.STATUS or k % 4 == 0:
                    sent[topic.name].append(_text(probe.publish(topic, _payload(topic, k, pad), ack=False)))
        for name in sent:
            assert probe.publisher(T.TOPICS[name]).wait_for_all_acked(Duration(seconds=60))
    finally:
        for h in hogs:
            h.kill()
            h.wait()
    # stopped for well under the 20 s participant lease (else the writer unmatches the recorder
    # and sends it nothing: not a loss DDS can see)
    proc = nodes.procs["recorder"]
    try:
        os.kill(proc.pid, signal.SIGSTOP)
        # three times what the writer keeps for the recorder (Topic.writer_history)
        lost_burst = [_status(k, "y" * 1000) for k in range(3 * T.RECORDER_CATCH_UP)]
        t0 = time.monotonic()
        try:
            for msg in lost_burst:
                probe.publish(T.STATUS, msg, ack=False)
        finally:
            os.kill(proc.pid, signal.SIGCONT)
        stopped_s = time.monotonic() - t0
        assert probe.publisher(T.STATUS).wait_for_all_acked(Duration(seconds=60))
        probe.publish(T.STATUS, _status(999_999))  # a gap in the sequence shows at the next message

        def both_counted():  # the two counts see the same samples; the event may lag
            last = diag.values[-1] if diag.values else {}
            gaps, dds = (json.loads(last.get(k, "{}")) for k in ("sequence_gaps_by_topic",
                                                                  "dds_messages_lost_by_topic"))
            return bool(gaps) and gaps == dds
        try:
            probe.spin_until(both_counted, 60, "the loss on the recorder's /diagnostics")
        except AssertionError as exc:
            raise AssertionError(f"{exc} (stopped {stopped_s:.1f} s); last: "
                                 f"{diag.values[-1] if diag.values else None}") from None
        reported = diag.values[-1]
    finally:
        os.kill(proc.pid, signal.SIGCONT)
    assert nodes.stop("recorder", timeout=60) == 0
    with BagReader(bag) as reader:
        got = {}
        for msg in reader:
            got.setdefault(msg.topic, []).append(msg.text)
        custom = reader.metadata()["custom_data"]
    # The bag is read in log-time order, and log time is the DDS reception time: a sample
    # repaired by retransmission is received after later ones of its writer (DDS hands them
    # over in order; seen in 3 of 15 runs of the burst below, one sample 250 places on).
    # So: every message once, compared in the writer's order.
    def in_writer_order(recorded, texts_sent):
        position = {t: k for k, t in enumerate(texts_sent)}
        assert len(set(recorded)) == len(recorded), "a message recorded twice"
        assert all(t in position for t in recorded), "a message nobody sent"
        return sorted(recorded, key=position.__getitem__)

    for name, texts_sent in sent.items():
        assert in_writer_order(got[name][:len(texts_sent)], texts_sent) == texts_sent, name
    assert got[T.STATUS.name][-1] == _text(_status(999_999))
    lost_burst = [_text(m) for m in lost_burst]
    recorded_of_burst = got[T.STATUS.name][len(sent[T.STATUS.name]):-1]
    kept = set(recorded_of_burst)
    assert in_writer_order(recorded_of_burst, lost_burst) == [t for t in lost_burst if t in kept]
    lost = len(lost_burst) - len(recorded_of_burst)
    assert lost > 0, "the stopped recorder lost nothing: the test did not test loss reporting"
    for key in ("messages_lost_by_topic", "sequence_gaps_by_topic", "dds_messages_lost_by_topic"):
        assert json.loads(custom[key]) == {T.STATUS.name: lost}, (key, custom)
    assert custom["messages_lost"] == str(lost)
    assert json.loads(reported["messages_lost_by_topic"]) == {T.STATUS.name: lost}, reported


@pytest.mark.timeout(90)
def test_console_messages_survive_a_kill_inside_the_flush_period(nodes, probe, tmp_path):
    """The soak lost a select and a cancel published just before a recorder SIGKILL (written,
    not yet flushed): console topics are flushed as soon as they are written."""
    bag = tmp_path / "console.mcap"
    _start(nodes, probe, bag_path=str(bag), flush_period_s=30.0)
    m, _ = scenario()
    probe.publish(T.MANIFEST, msg_adapters.encode(m))
    sel = _text(probe.publish(T.SELECT, msg_adapters.encode(
        msg_adapters.Selection(run_id="r", policy="knee", request_id="s-1"))))
    cancel = _text(probe.publish(T.CANCEL, msg_adapters.encode(msg_adapters.Cancel(run_id="r", request_id="c-1"))))
    probe.publish(T.STATUS, _status(1))
    probe.spin_for(1.0)  # received and written; the 30 s flush period has not passed
    nodes.kill("recorder")
    got = [(x.topic, x.text) for x in read_truncated(bag)]
    assert (T.SELECT.name, sel) in got and (T.CANCEL.name, cancel) in got
    assert got[0][0] == T.MANIFEST.name


@pytest.mark.timeout(120)
@pytest.mark.parametrize("compression,used", [("lz4", "lz4"), ("bzip9", "zstd")])
def test_chunk_compression_is_a_parameter_and_a_bad_one_still_records(nodes, probe, tmp_path, compression, used):
    """``compression`` selects the chunks' compression; an unknown value is named in
    /diagnostics ``parameter_errors`` and the recorder records with zstd (nothing lost)."""
    from mcap.reader import make_reader

    bag = tmp_path / f"{compression}.mcap"
    diag = _start(nodes, probe, bag_path=str(bag), compression=compression)
    m, c = texts(*scenario(4, 1, manifest_id="comp"))
    c = _text(probe.publish(T.CONSTRAINTS, c))
    m = _text(probe.publish(T.MANIFEST, m))
    probe.spin_until(lambda: diag.values and diag.values[-1].get("bag"), 20, "the bag open")
    errors = json.loads(diag.values[-1]["parameter_errors"])
    assert diag.values[-1]["compression"] == used
    assert (errors == []) == (compression != "bzip9")
    if errors:
        assert errors[0].startswith("compression: must be one of zstd, lz4, none, got 'bzip9'")
    assert nodes.stop("recorder") == 0
    with open(bag, "rb") as f:
        kinds = {ci.compression for ci in make_reader(f).get_summary().chunk_indexes}
    assert kinds == {used}
    assert sorted(_read(bag)) == sorted([(T.CONSTRAINTS.name, c), (T.MANIFEST.name, m)])


@pytest.mark.timeout(120)
@pytest.mark.parametrize("limits", [{"max_bag_duration_s": 0.6}, {"max_bag_size_mb": 0.25}],
                         ids=["duration", "size"])
def test_split_by_duration_or_size_each_file_stands_alone(nodes, probe, tmp_path, limits):
    """max_bag_duration_s / max_bag_size_mb split the session into <stem>_<k>.mcap files, each
    finalised, each starting with the latched topics' last messages; every message is in
    exactly one file (latched re-writes aside), in order."""
    diag = _start(nodes, probe, bag_path=str(tmp_path / "s.mcap"), **limits)
    m, c = texts(*scenario(4, 1, manifest_id="split"))
    c = _text(probe.publish(T.CONSTRAINTS, c))
    m = _text(probe.publish(T.MANIFEST, m))
    import base64

    sent = []
    for k in range(60):  # 40 of 30 kB each, incompressible: 1.2 MB in the chunks
        pad = base64.b64encode(os.urandom(22_500)).decode() if k >= 20 else ""
        sent.append(_text(probe.publish(T.STATUS, _status(k, pad), ack=False)))
        probe.spin_until(lambda: len(probe.got[T.STATUS.name]) == len(sent), 10, "own copy")
        probe.spin_for(0.05)
    probe.spin_for(1.5)
    assert int(diag.values[-1]["split_index"]) >= 2, nodes.log("recorder")[-3000:]
    assert nodes.stop("recorder") == 0
    files = sorted(tmp_path.glob("s_*.mcap"), key=lambda p: int(p.stem.split("_")[1]))
    assert [p.name for p in files] == [f"s_{k}.mcap" for k in range(len(files))] and len(files) >= 3
    assert not (tmp_path / "s.mcap").exists()
    statuses = []
    for k, f in enumerate(files):
        with BagReader(f) as bag:
            msgs = list(bag)
            meta = bag.metadata()
        assert meta["custom_data"]["split_index"] == str(k)
        got = _read(f)  # rosbags reads each file on its own
        assert (T.MANIFEST.name, m) in got and (T.CONSTRAINTS.name, c) in got
        statuses += [x.text for x in msgs if x.topic == T.STATUS.name]
        if "max_bag_size_mb" in limits and k < len(files) - 1:  # the limit, one chunk and the latched
            assert 0.25 * 2 ** 20 <= os.path.getsize(f) < 0.5 * 2 ** 20
    assert statuses == sent
