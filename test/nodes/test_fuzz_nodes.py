"""One hostile corpus into every input topic of every node process; every node keeps serving.

The corpus (:func:`corpus`): nesting 10,000 deep, a 50 MB string, documents past the 16 MiB
limit, invalid UTF-8 and a lone surrogate, NaN, a 5,000-digit integer, a malformed CDR
String, empty and non-JSON text, and mutants of the valid samples made by the mutators of
test/msg_adapters/test_fuzz.py. It goes to every /deploy/* topic (the union of the inputs of
the planner, evaluator, scheduler and recorder) while all four run as processes. Then:
each node is alive; each rejection a node reports is on /deploy/errors (one per document:
planner - manifest, constraints, eval results; scheduler - plans, selections; evaluator -
requests; and a valid plan it cannot schedule); a valid manifest is planned through the evaluator, its timeline made and a
selection answered; the recorder's bag holds every message sent, byte for byte, and every
message the test's probe received, and reports no loss.

A malformed CDR String is dropped by the middleware of the decoding nodes before any callback
(rclpy takes nothing), so only the recorder sees it; it is recorded as it came.
"""
import json
import random
import struct
import time
from collections import Counter

import pytest

import msg_adapters
from deploy_planner.nodes import remote
from deploy_planner.nodes.evaluator import _REQUEST_ID
from deploy_planner.recording import BagReader
from msg_adapters import topics as T

from ..msg_adapters.samples import NAMES, sample
from ..msg_adapters.test_fuzz import mutate_text, mutate_tree
from .helpers import scenario, texts

DEEP = 10_000
BIG = 16 * 1024 * 1024 + 16  # past msg_adapters' MAX_DOCUMENT_CHARS
HUGE = 50_000_000
N_MUTANTS = 12
#: (node, topic) pairs whose rejections the node reports on /deploy/errors, one each.
REPORTED = {("planner", T.MANIFEST.name), ("planner", T.CONSTRAINTS.name),
            ("planner", T.EVAL_RESULT.name), ("scheduler", T.PLAN.name),
            ("scheduler", T.SELECT.name), ("evaluator", T.EVAL_REQUEST.name)}


def cdr(data: bytes) -> bytes:
    """A serialised std_msgs/String holding ``data`` (any bytes)."""
    return b"\x00\x01\x00\x00" + struct.pack("<I", len(data) + 1) + data + b"\x00"


def corpus(topic: T.Topic, rng: random.Random):
    """Hostile payloads for ``topic``: str (published as a String) or bytes (raw CDR)."""
    s = f"{topic.schema}@1"
    items = [
        "[" * DEEP + "]" * DEEP,
        '{"a":' * DEEP + "0" + "}" * DEEP,
        f'{{"schema":"{s}","id":"deep","request_id":"fuzz@*","x":' + "[" * DEEP + "]" * DEEP + "}",
        f'{{"schema":"{s}","id":"nan","x":NaN}}',
        f'{{"schema":"{s}","n":' + "9" * 5000 + "}",
        f'{{"schema":"{s}","id":"\\ud800"}}',
        cdr(f'{{"schema":"{s}","id":"'.encode() + b'\xff\xfe\xc3"}'),
        b"\x00\x01\x00\x00" + struct.pack("<I", 0xFFFFFFF0) + b"ab\x00",  # malformed CDR
        "", "null", "not json", f'{{"schema":"{s}","id":"a","id":"b"}}',
        f'{{"schema":"{s}","pad":"' + "x" * BIG + '"}',
    ]
    if topic is T.MANIFEST:
        items.append("x" * HUGE)
    names = [n for n in NAMES if n.split("@")[0] == topic.schema] or NAMES
    while len(items) < 13 + N_MUTANTS + (topic is T.MANIFEST):
        doc = sample(rng.choice(names))
        for _ in range(rng.choice([1, 2, 3])):
            doc = mutate_tree(rng, doc)
        text = json.dumps(doc, allow_nan=True)
        if rng.random() < 0.3:
            text = mutate_text(rng, text)
        if isinstance(text, bytes):
            text = cdr(text)
        if not _rejected(topic, text):
            continue
        items.append(text)
    for item in items:
        assert item is items[7] or _rejected(topic, item), item[:80]
    return items


def _rejected(topic, item) -> bool:
    data = item[8:-1] if isinstance(item, bytes) else item
    try:
        msg_adapters.decode(data, expected=topic.schema)
    except msg_adapters.DecodeError:
        return True
    return False


def _received_as_text(item) -> str:
    """The text rclpy hands a callback for ``item`` (invalid UTF-8 replaced)."""
    return item[8:-1].decode("utf-8", "replace") if isinstance(item, bytes) else item


def _evaluator_reports(text: str) -> bool:
    """Whether the evaluator decodes (and so reports) a request: it skips those addressed to
    another evaluator without decoding them."""
    m = _REQUEST_ID.search(text[:4096])
    return m is None or remote.request_assignee(m.group(1)) in ("*", "evaluator")


class Docs:
    """The JSON objects the probe received per topic, parsed once each; what is not a JSON
    object (the corpus comes back to the probe too) is skipped."""

    def __init__(self, probe):
        self.probe, self.parsed, self.done = probe, {}, {}

    def __call__(self, topic: str):
        got, out = self.probe.got[topic], self.parsed.setdefault(topic, [])
        for text in got[self.done.get(topic, 0):]:
            try:
                doc = json.loads(text) if len(text) < 1_000_000 else None
            except (ValueError, RecursionError):
                doc = None
            if isinstance(doc, dict):
                out.append(doc)
        self.done[topic] = len(got)
        return out

    def errors(self):
        """The valid error reports received (the corpus sent on /deploy/errors is all invalid)."""
        got, out = self.probe.got[T.ERRORS.name], self.parsed.setdefault("valid errors", [])
        for text in got[self.done.get("valid errors", 0):]:
            try:
                out.append(msg_adapters.decode_error(text))
            except msg_adapters.DecodeError:
                pass
        self.done["valid errors"] = len(got)
        return out


def _recorder_matched(probe, diag, topics):
    """The recorder's readers (its side of the match, from its /diagnostics) are matched with
    every writer the graph shows on each topic."""
    if not diag:
        return False
    matched = json.loads(diag[-1]["matched_writers"])
    return all(matched.get(t.name, 0) >= len(probe.node.get_publishers_info_by_topic(t.name))
               for t in topics)


@pytest.mark.timeout(180)
def test_every_node_survives_the_hostile_corpus(nodes, probe, tmp_path):
    from diagnostic_msgs.msg import DiagnosticArray

    bag = tmp_path / "fuzz.mcap"
    nodes.start("recorder", params={"bag_path": str(bag), "flush_period_s": 0.2})
    nodes.start("planner", params={"evaluator_wait_s": 30.0, "settle_s": 0.0})
    nodes.start("evaluator", params={"filter_requests": False})
    nodes.start("scheduler")
    docs = Docs(probe)
    diag = []
    probe.node.create_subscription(
        DiagnosticArray, "/diagnostics",
        lambda arr: diag.extend({kv.key: kv.value for kv in st.values} for st in arr.status
                                if st.name.endswith("/recorder")), 50)
    topics = list(T.TOPICS.values())
    readers = {T.MANIFEST.name: ["planner", "evaluator", "scheduler", "recorder"],
               T.CONSTRAINTS.name: ["planner", "evaluator", "recorder"],
               T.EVAL_RESULT.name: ["planner", "recorder"], T.EVAL_REQUEST.name: ["evaluator", "recorder"],
               T.PLAN.name: ["scheduler", "recorder"], T.SELECT.name: ["scheduler", "recorder"]}
    for topic in topics:
        probe.wait_readers(topic, readers.get(topic.name, ["recorder"]), 60)
        pub = probe.publisher(topic)
        probe.spin_until(lambda: pub.get_subscription_count()
                         >= len(probe.node.get_subscriptions_info_by_topic(topic.name)), 30,
                         f"every reader of {topic.name} matched")
    probe.spin_until(lambda: _recorder_matched(probe, diag, topics), 30, "the recorder matched every writer")
    # the decoding nodes have matched the probe's writers once each reports a first rejection
    for node, name in sorted(REPORTED):
        topic = T.TOPICS[name]
        marker = f"marker for {node}"

        def reported():
            return any(e.node == node and e.topic == name and e.raw.startswith(marker)
                       for e in docs.errors())
        deadline = time.monotonic() + 60
        while not reported():
            assert time.monotonic() < deadline, f"{node} never reported a rejection on {name}"
            probe.publish(topic, f"{marker} {time.monotonic()}")
            probe.spin_for(0.3)
    errors_before = len(docs.errors())

    rng = random.Random(20261221)
    sent = {t.name: [] for t in topics}
    t0 = time.monotonic()
    for topic in topics:
        pub = probe.publisher(topic)
        for item in corpus(topic, rng):
            if isinstance(item, bytes):
                pub.publish(item)
                from rclpy.duration import Duration
                assert pub.wait_for_all_acked(Duration(seconds=20)), topic.name
            else:
                probe.publish(topic, item, ack_s=20)
            sent[topic.name].append(item)
    # a valid plan that cannot be scheduled (a 30-million-day drift: the date overflows) once
    # stopped the scheduler (OverflowError in the executor); now an error on /deploy/plan
    doc = sample("plan")
    doc["plans"][0]["releases"][0]["leg"]["durations"]["drift_wait"] = 3e7
    unschedulable = json.dumps(doc)
    msg_adapters.decode_plan(unschedulable)
    probe.publish(T.PLAN, unschedulable)
    sent[T.PLAN.name].append(unschedulable)
    print(f"corpus of {sum(map(len, sent.values()))} messages sent in {time.monotonic() - t0:.1f} s")
    # a writer of /deploy/eval/result looks like an evaluator to the planner
    probe.node.destroy_publisher(probe.pubs.pop(T.EVAL_RESULT.name))

    expected = Counter()
    for node, name in REPORTED:
        for item in sent[name]:
            text = _received_as_text(item)
            if item is not sent[name][7] and (node != "evaluator" or _evaluator_reports(text)):
                expected[node, name] += 1  # the unschedulable plan is reported too

    def got_errors():
        return Counter((e.node, e.topic) for e in docs.errors()[errors_before:]
                       if (e.node, e.topic) in REPORTED)
    probe.spin_until(lambda: got_errors() == expected, 60, f"one error per rejected document {expected}")
    for name, proc in nodes.procs.items():
        assert proc.poll() is None, f"{name} exited: {nodes.log(name)[-2000:]}"

    # every node still serves: a valid run planned through the evaluator, scheduled, selected
    mt, ct = texts(*scenario(4, 2, manifest_id="after_fuzz"))
    probe.publish(T.CONSTRAINTS, ct)
    probe.publish(T.MANIFEST, mt)
    probe.spin_until(lambda: any(d.get("manifest_id") == "after_fuzz" for d in docs(T.PLAN.name)),
                     60, "a plan of after_fuzz")
    run_id = [d for d in docs(T.PLAN.name) if d.get("manifest_id") == "after_fuzz"][-1]["run_id"]
    assert any(d.get("evaluator") == "evaluator" and d["problem"]["run_id"] == run_id
               for d in docs(T.EVAL_RESULT.name) if isinstance(d, dict)), "the evaluator answered"
    probe.spin_until(lambda: any(d.get("run_id") == run_id for d in docs(T.TIMELINE.name)), 30,
                     "its timeline")
    sel = msg_adapters.encode(msg_adapters.Selection(run_id=run_id, plan_index=0, request_id="fuzz-select"))
    probe.publish(T.SELECT, sel)
    sent[T.SELECT.name].append(sel)
    probe.spin_until(lambda: any(d.get("request_id") == "fuzz-select" for d in docs(T.TIMELINE.name)),
                     30, "the selection's timeline")
    probe.spin_for(0.5)
    for name, proc in nodes.procs.items():
        assert proc.poll() is None, f"{name} exited: {nodes.log(name)[-2000:]}"

    assert nodes.stop("recorder", timeout=60) == 0
    with BagReader(bag) as reader:
        recorded = {t.name: Counter() for t in topics}
        for m in reader:
            recorded[m.topic][m.text] += 1
        custom = reader.metadata()["custom_data"]
    for topic in topics:
        want = Counter(_received_as_text(i) if not (isinstance(i, bytes) and i is sent[topic.name][7])
                       else i[8:].split(b"\x00", 1)[0].decode("utf-8", "replace") for i in sent[topic.name])
        missing = want - recorded[topic.name]
        assert not missing, (topic.name, [k[:80] for k in missing])
        # rclpy hands a callback the text up to its first NUL (a C string); the bag holds all of it
        as_taken = Counter()
        for text, n in recorded[topic.name].items():
            as_taken[text.split("\x00", 1)[0]] += n
        seen = Counter(probe.got[topic.name]) - as_taken
        assert not seen, (topic.name, [k[:80] for k in seen])
    assert custom["messages_lost"] == "0", custom
