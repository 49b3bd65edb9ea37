"""One hostile corpus into every input topic of every node process; every node keeps serving.

The corpus (:func:`corpus`), per topic, of typed messages: the topic's message at its defaults,
a 20 MB string (100 kB off /deploy/manifest), an array of 5,000 elements (a request of 100,001
candidates), a setting name 10,000 levels deep (constraints),
and mutants of the sample message (test/msg_adapters/typed_mutants.py: NaN and infinities,
negative and huge numbers, out-of-range enums and integers, control characters, repeated ids,
emptied and grown arrays); and of raw CDR: a message cut short, garbage after a valid
encapsulation header, and invalid UTF-8 in a string field. It goes to every /deploy/* topic
(the union of the inputs of the planner, evaluator, scheduler and recorder) while all four run
as processes. Then: each node is alive; each rejection a node reports is on /deploy/errors
(one per message: planner - manifest, constraints, eval results; scheduler - plans,
selections; evaluator - requests; and a valid plan it cannot schedule); a valid manifest is
planned through the evaluator, its timeline made and a selection answered; the recorder's bag
holds every message sent (raw CDR byte for byte) and every message the test's probe received,
and reports no loss.

CDR that does not decode is dropped by the middleware of the decoding nodes before any
callback (rclpy takes nothing), so only the recorder sees it; it is recorded as it came.
Invalid UTF-8 reaches the callbacks with U+FFFD in its place.
"""
import json
import random
import time
from collections import Counter

import pytest
from rclpy.serialization import deserialize_message, serialize_message

import msg_adapters
from deploy_planner.nodes import remote
from deploy_planner.recording.reader import scan
from msg_adapters import topics as T
from msg_adapters import typed

from ..msg_adapters.typed_mutants import copy, rejected_mutants, rejection, valid_message
from .helpers import scenario, texts

DEEP = 10_000
HUGE = 20_000_000  # on /deploy/manifest (past the 16 MiB a node keeps of a document); BIG on the others
BIG = 100_000
MANY = 100_000  # candidates of a request (past its 100,000 rows); FEW elements of the other arrays
FEW = 5_000
N_MUTANTS = 12
#: (node, topic) pairs whose rejections the node reports on /deploy/errors, one each.
REPORTED = {("planner", T.MANIFEST.name), ("planner", T.CONSTRAINTS.name),
            ("planner", T.EVAL_RESULT.name), ("scheduler", T.PLAN.name),
            ("scheduler", T.SELECT.name), ("evaluator", T.EVAL_REQUEST.name)}


def _first_string(msg):
    """(owner, name) of the first string field of ``msg`` at any depth (depth first)."""
    for name, kind in msg.get_fields_and_field_types().items():
        if kind == "string":
            return msg, name
        value = getattr(msg, name)
        if kind.startswith("sequence<") and "/" in kind and len(value):
            value = value[0]
        if hasattr(value, "get_fields_and_field_types"):
            found = _first_string(value)
            if found:
                return found
    return None


def _huge_string(msg):
    m = copy(msg)
    if isinstance(m, T.MANIFEST.msg_class):
        m.satellites[0].id = "x" * HUGE
    else:
        owner, name = _first_string(m)
        setattr(owner, name, "x" * BIG)
    return m


def _many(msg):
    """``msg`` with its largest array grown to FEW elements (five times the most satellites of a
    manifest; a request: MANY + 1 candidates), None if it has none."""
    m = copy(msg)
    if isinstance(m, T.EVAL_REQUEST.msg_class):
        m.n_candidates, m.width = MANY + 1, 1
        m.candidates = [0.5] * (MANY + 1)
        return m
    n = FEW
    arrays = [(name, list(getattr(m, name))) for name, kind in m.get_fields_and_field_types().items()
              if kind.startswith("sequence<") and "," not in kind and len(getattr(m, name))]
    if not arrays:
        return None
    name, items = max(arrays, key=lambda a: len(a[1]))
    setattr(m, name, (items * (n // len(items) + 1))[:n])
    return m


def _deep_setting(msg):
    from rcl_interfaces.msg import Parameter, ParameterValue

    m = copy(msg)
    m.optimiser = [Parameter(name="a." * DEEP + "b", value=ParameterValue(type=2, integer_value=1))]
    return m


def _bad_utf8(msg):
    """CDR of ``msg`` with invalid UTF-8 in its first string."""
    m = copy(msg)
    owner, name = _first_string(m)
    setattr(owner, name, "UTF8MARK")
    return serialize_message(m).replace(b"UTF8MARK", b"\xff\xfe\xc3bad!!")


def _reaches_callbacks(item) -> bool:
    """Whether a subscriber takes ``item`` (a message, or raw CDR that decodes)."""
    return not isinstance(item, bytes) or _taken(item) is not None


def _taken(item):
    """What a subscriber's callback gets for the raw CDR ``item`` (None: dropped)."""
    return _TAKEN.get(item)


_TAKEN = {}


def corpus(topic: T.Topic, rng: random.Random):
    """Hostile items for ``topic``: messages, or bytes (raw CDR). Every item a decoding node
    takes is one the adapters reject."""
    base = valid_message(topic.schema)
    items = [topic.msg_class(), _huge_string(base)]
    many = _many(base)
    if many is not None:
        items.append(many)
    if topic is T.CONSTRAINTS:
        items.append(_deep_setting(base))
    good = serialize_message(base)
    raw = [good[:len(good) // 2], b"\x00\x01\x00\x00" + bytes(rng.randrange(256) for _ in range(64)),
           _bad_utf8(base)]
    for data in raw:
        try:
            _TAKEN[data] = deserialize_message(data, topic.msg_class)
        except Exception:  # noqa: BLE001 - dropped by the readers' middleware
            _TAKEN[data] = None
    items += raw
    items += [m for m, _ in rejected_mutants(rng, base, topic.schema, N_MUTANTS)]
    kept = []
    for item in items:
        taken = _taken(item) if isinstance(item, bytes) else item
        if taken is None or rejection(taken, topic.schema) is not None:
            kept.append(item)
    return kept


def _key(data: bytes, topic: T.Topic):
    """What identifies recorded CDR: the message it decodes to (its repr), else the bytes,
    padded with zeros to a multiple of 4 as Fast DDS sends them between processes. (Not the
    bytes of a message: the serialiser leaves its alignment padding uninitialised, so one
    message can go out as different bytes.)"""
    try:
        return repr(deserialize_message(data, topic.msg_class))
    except Exception:  # noqa: BLE001 - CDR that does not decode: recorded as it came
        return bytes(data) + b"\x00" * (-len(data) % 4)


def _evaluator_reports(msg) -> bool:
    """Whether the evaluator decodes (and so reports) a request: it skips those addressed to
    another evaluator without decoding them."""
    return remote.request_assignee(str(msg.request_id)) in ("*", "evaluator")


def _marker_message(topic: T.Topic, marker: str):
    """A rejected message of ``topic`` whose error report's raw text holds ``marker``."""
    m = copy(valid_message(topic.schema))
    if topic is T.MANIFEST:
        m.id, m.satellites = marker, []
    elif topic is T.CONSTRAINTS:
        m.penalty_factor = 0.0
        m.max_release_days[0].satellite_id = marker
    elif topic is T.EVAL_REQUEST:
        m.request_id, m.n_candidates = marker + "@*", 0
    elif topic is T.EVAL_RESULT:
        m.request_id, m.propellant_kg = marker, []
    elif topic is T.PLAN:
        m.run_id, m.body = marker, "moon"
    elif topic is T.SELECT:
        m.run_id = marker
    assert rejection(m, topic.schema) is not None or topic is T.SELECT
    return m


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


@pytest.mark.timeout(240)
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
    raw_seen = {name: [] for name in T.TOPICS}  # what the probe took, as CDR
    for topic in topics:
        probe.node.create_subscription(topic.msg_class, topic.name,
                                       lambda data, n=topic.name: raw_seen[n].append(bytes(data)),
                                       T.to_rclpy(dict(topic.qos, depth=10000)), raw=True)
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
            return any(e.node == node and e.topic == name and marker in e.raw for e in docs.errors())
        deadline = time.monotonic() + 60
        while not reported():
            assert time.monotonic() < deadline, f"{node} never reported a rejection on {name}"
            probe.publish(topic, _marker_message(topic, f"{marker} {time.monotonic():.3f}"))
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
    unschedulable = copy(valid_message("plan"))
    unschedulable.plans[0].releases[0].leg.durations[1].duration_d = 3e7
    assert unschedulable.plans[0].releases[0].leg.durations[1].name == "drift_wait"
    assert rejection(unschedulable, "plan") is None
    probe.publish(T.PLAN, unschedulable)
    sent[T.PLAN.name].append(unschedulable)
    print(f"corpus of {sum(map(len, sent.values()))} messages sent in {time.monotonic() - t0:.1f} s")
    # a writer of /deploy/eval/result looks like an evaluator to the planner
    probe.node.destroy_publisher(probe.pubs.pop(T.EVAL_RESULT.name))

    expected = Counter()
    for node, name in REPORTED:
        for item in sent[name]:
            taken = _taken(item) if isinstance(item, bytes) else item
            if taken is not None and (node != "evaluator" or _evaluator_reports(taken)):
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
    sel = typed.to_msg(msg_adapters.Selection(run_id=run_id, plan_index=0, request_id="fuzz-select"))
    probe.publish(T.SELECT, sel)
    sent[T.SELECT.name].append(sel)
    probe.spin_until(lambda: any(d.get("request_id") == "fuzz-select" for d in docs(T.TIMELINE.name)),
                     30, "the selection's timeline")
    probe.spin_for(0.5)
    for name, proc in nodes.procs.items():
        assert proc.poll() is None, f"{name} exited: {nodes.log(name)[-2000:]}"

    assert nodes.stop("recorder", timeout=60) == 0
    found = scan(bag, texts=False)
    assert found.complete
    recorded = {name: Counter() for name in T.TOPICS}
    for m, data in zip(found.messages, found.raw):
        recorded[m.topic][_key(data, T.TOPICS[m.topic])] += 1
    for topic in topics:
        want = Counter(_key(i, topic) if isinstance(i, bytes) else repr(i) for i in sent[topic.name])
        missing = want - recorded[topic.name]
        assert not missing, (topic.name, [k[:80] for k in missing])
        seen = Counter(_key(d, topic) for d in raw_seen[topic.name]) - recorded[topic.name]
        assert not seen, (topic.name, [k[:80] for k in seen])
    custom = found.metadata["custom_data"]
    assert custom["messages_lost"] == "0", custom
