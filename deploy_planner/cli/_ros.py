"""rclpy helpers of the console verbs (up, publish, watch, select, replay): a session node,
latched publishing that outlives nothing, bounded spinning. Imports rclpy.

The verbs work on documents as JSON text (the console's file format); the session converts
at the wire: :meth:`Session.publish` sends a document as its topic's typed message and
:meth:`Session.subscribe` hands each received message on as its document's JSON text."""
from __future__ import annotations

import contextlib
import json
import sys
import time
from typing import Callable, Dict, Iterator, List, Optional

import rclpy
from rclpy.duration import Duration
from rclpy.executors import SingleThreadedExecutor
from msg_adapters import topics as T
from msg_adapters import typed

from ..nodes.dds import use_dds_profile

#: How long a volatile topic's matched readers must stay unchanged before the first publish [s].
VOLATILE_SETTLE_S = 1.0


class Session:
    """A console node with its executor; :meth:`spin_until` spins with a deadline."""

    def __init__(self, name: str):
        use_dds_profile()
        self.context = rclpy.Context()
        rclpy.init(context=self.context)
        self.node = rclpy.create_node(name, context=self.context)
        self.executor = SingleThreadedExecutor(context=self.context)
        self.executor.add_node(self.node)
        self._pubs: Dict[str, object] = {}
        self.unreadable: Dict[str, int] = {}
        self._settled = set()  # volatile topics whose readers publish() has let settle
        self._created: Dict[str, float] = {}  # topic name -> monotonic creation time of its writer
        self._gate = None  # _wait_recorder.RecorderGate, from the first writer on
        self._waited: Dict[str, Optional[bool]] = {}  # topic name -> outcome of its recorder wait
        self.recorder_wait_s = 0.0  # time spent in wait_recorder: the verbs' deadlines do not count it

    def publisher(self, topic: T.Topic):
        if topic.name not in self._pubs:
            if self._gate is None and topic.name in T.TOPICS:
                from ._wait_recorder import RecorderGate

                self._gate = RecorderGate(self.node, self.say)
            self._pubs[topic.name] = self.node.create_publisher(topic.msg_class, topic.name,
                                                                T.to_rclpy(topic.writer_qos))
            self._created[topic.name] = time.monotonic()
        return self._pubs[topic.name]

    def say(self, text: str) -> None:
        """One line on stderr, prefixed with the verb (``deploy_ops_select`` -> ``deploy-ops select``)."""
        name = self.node.get_name()
        verb = "deploy-ops " + name[len("deploy_ops_"):] if name.startswith("deploy_ops_") else name
        print(f"{verb}: {text}", file=sys.stderr, flush=True)

    def wait_recorder(self, topics: List[T.Topic], limit_s: Optional[float] = None) -> Optional[bool]:
        """Before the first publish on recorded ``topics``: wait until the recorder that the
        supervisor or the graph says is there has matched this session's writers of them
        (deploy_planner.cli._wait_recorder; bounded by ``limit_s``, default
        ``$DEPLOY_OPS_WAIT_RECORDER_S`` or 30 s, 0: no wait). None: no recorder expected."""
        topics = [t for t in topics if t.name in T.TOPICS]
        pubs = [(t, self.publisher(t)) for t in topics]
        if not pubs:
            return None
        since = max(self._created[t.name] for t in topics)
        start = time.monotonic()
        try:
            got = self._gate.wait(pubs, since, lambda s: self.executor.spin_once(timeout_sec=s), limit_s)
        finally:
            self.recorder_wait_s += time.monotonic() - start
        for t in topics:
            self._waited[t.name] = got
        return got

    def _recorder_due(self, topic: T.Topic) -> bool:
        """Whether :meth:`publish` must wait for the recorder first: never waited on ``topic``,
        or the recorder matched it and has changed since (restarted: a new process)."""
        if topic.name not in T.TOPICS:
            return False
        if topic.name not in self._waited:
            return True
        return bool(self._waited[topic.name]) and not self._gate.ready(topic, self._pubs[topic.name],
                                                                      self._created[topic.name])

    def subscribe(self, topic: T.Topic, callback: Callable[[str], None], depth: int = 1000):
        """``callback(text)`` for each document on ``topic`` that :func:`readable` accepts
        (others are counted in ``self.unreadable``: any participant can publish anything)."""
        profile = dict(topic.qos, depth=depth)

        def on_message(m) -> None:
            text = typed.document_text(m)
            if readable(topic, text):
                callback(text)
            else:
                self.unreadable[topic.name] = self.unreadable.get(topic.name, 0) + 1
        return self.node.create_subscription(topic.msg_class, topic.name, on_message, T.to_rclpy(profile))

    def spin_until(self, done: Callable[[], bool], timeout_s: float) -> bool:
        """Spin until ``done()`` or the timeout; returns ``done()``."""
        deadline = time.monotonic() + timeout_s
        while not done():
            left = deadline - time.monotonic()
            if left <= 0:
                return done()
            self.executor.spin_once(timeout_sec=min(0.05, left))
        return True

    def matched_all(self, topic: T.Topic) -> bool:
        """Every reader of ``topic`` in the graph is matched with this session's publisher.

        Graph information (node names, endpoint lists) arrives before the DDS endpoints
        match; a latched document published in between never reaches the unmatched readers
        once the console exits."""
        pub = self.publisher(topic)
        return (self.endpoints_known()
                and pub.get_subscription_count() >= len(self.node.get_subscriptions_info_by_topic(topic.name)))

    def endpoints_known(self) -> bool:
        """Every node the graph names (consoles aside) shows an endpoint besides /rosout.

        Node names reach a console before the endpoints of their participant do: a recorder
        the graph names but whose readers are not listed yet is not counted among a topic's
        readers, and a volatile request published then never reaches it (the probable cause,
        not observed directly, of a bag with 3 of the 4 cancels test_control sent, at load
        average 10)."""
        me = self.node.get_name()
        for name, ns in self.node.get_node_names_and_namespaces():
            if name == me or is_console(name):
                continue
            try:
                endpoints = (self.node.get_subscriber_names_and_types_by_node(name, ns)
                             + self.node.get_publisher_names_and_types_by_node(name, ns))
            except Exception:  # noqa: BLE001 - the node left the graph in between
                continue
            if not any(topic != "/rosout" for topic, _ in endpoints):
                return False
        return True

    def wait_for_readers(self, topic: T.Topic, timeout_s: float, count: int = 1) -> bool:
        """Wait until ``count`` readers are matched, and every reader the graph shows (the
        latter only while the timeout lasts: returns True once ``count`` are matched)."""
        pub = self.publisher(topic)
        self.spin_until(lambda: pub.get_subscription_count() >= count and self.matched_all(topic), timeout_s)
        return pub.get_subscription_count() >= count

    def wait_for_matched(self, topic: T.Topic, timeout_s: float, settle_s: float = 0.5) -> bool:
        """Wait until ``topic`` has a reader and this session's publisher is matched with every
        reader the graph shows, continuously for ``settle_s``. Call it for each further topic
        after :meth:`wait_for_node_set`: a reader that matches only after a console published
        and exited never gets the document (a fixed short wait lost the replayed constraints
        at the evaluator under load)."""
        pub = self.publisher(topic)
        return self.spin_until(_held_for(lambda: pub.get_subscription_count() >= 1 and self.matched_all(topic),
                                         settle_s), timeout_s)

    def wait_for_node_set(self, topic: T.Topic, timeout_s: float, min_readers: int = 1,
                          settle_s: float = 0.5) -> bool:
        """Wait until ``topic`` has ``min_readers`` readers besides console nodes (``deploy_ops*``)
        and every node of the graph that is not a console node reads ``topic``, continuously for
        ``settle_s`` (participants are discovered one by one: a graph that looks complete
        at first sight may still be missing nodes, which would never see a latched document
        published by a console that exits right after)."""
        self.publisher(topic)
        me = self.node.get_name()

        def console(name: str) -> bool:
            return name == me or is_console(name)

        def complete():
            readers = {i.node_name for i in self.node.get_subscriptions_info_by_topic(topic.name)}
            if len({n for n in readers if not console(n)}) < min_readers or not self.matched_all(topic):
                return False
            others = {n for n, _ in self.node.get_node_names_and_namespaces()}
            return all(n in readers for n in others if not console(n))
        return self.spin_until(_held_for(complete, settle_s), timeout_s)

    def publish(self, topic: T.Topic, text: str, ack_timeout_s: float = 10.0) -> bool:
        """Publish and wait until every matched reader acknowledged it (reliable QoS).

        The first publish on a volatile topic waits (within ``ack_timeout_s``) until this
        writer's matched readers have been unchanged, and all that the graph shows, for
        :data:`VOLATILE_SETTLE_S`: a volatile message never reaches a reader that matches after
        it was sent, and participants are discovered one by one (the recorder missed 2 of 12
        ``deploy-ops select`` runs under two CPU hogs; a second node's select reader matched
        up to 0.96 s after the first in 10 console starts).

        Before that, it waits for the recorder (:meth:`wait_recorder`) unless done already
        for ``topic``."""
        pub = self.publisher(topic)
        if self._recorder_due(topic):
            self.wait_recorder([topic])
        if not topic.latched and topic.name not in self._settled:
            self._settled.add(topic.name)
            count = {"n": pub.get_subscription_count()}

            def unchanged() -> bool:
                n, count["n"] = count["n"], pub.get_subscription_count()
                return n == count["n"] and self.matched_all(topic)
            self.spin_until(_held_for(unchanged, VOLATILE_SETTLE_S), min(ack_timeout_s, 2 * VOLATILE_SETTLE_S))
        pub.publish(message_of(topic, text))
        return pub.wait_for_all_acked(Duration(seconds=ack_timeout_s))

    def linger(self, topics: List[T.Topic], timeout_s: float, quiet_s: float = 1.0) -> None:
        """Stay until no further reader of ``topics`` has matched for ``quiet_s`` (at most
        ``timeout_s``), then wait for their acknowledgements. Participants are discovered one by
        one, and under load the graph can look complete before some nodes appear. A latched
        document reaches a reader that matches while this session's writer is still alive, and
        is lost to one that matches after the console has exited: a replayed run once reached
        the planner and the scheduler but not the evaluator."""
        def counts():
            return tuple(self.publisher(t).get_subscription_count() for t in topics)
        last = {"c": counts(), "t": time.monotonic()}

        def quiet() -> bool:
            c = counts()
            if c != last["c"]:
                last["c"], last["t"] = c, time.monotonic()
                return False
            return time.monotonic() - last["t"] >= quiet_s and all(self.matched_all(t) for t in topics)
        self.spin_until(quiet, timeout_s)
        for t in topics:
            self.publisher(t).wait_for_all_acked(Duration(seconds=2.0))

    def unacknowledged(self, topic: T.Topic) -> str:
        """What the graph shows of ``topic``'s readers, for a message about a missing ack."""
        readers = sorted(i.node_name for i in self.node.get_subscriptions_info_by_topic(topic.name))
        return f"{self.publisher(topic).get_subscription_count()} matched; readers {readers}"

    def close(self) -> None:
        self.executor.shutdown(timeout_sec=1.0)
        self.node.destroy_node()
        rclpy.try_shutdown(context=self.context)


#: Node-name prefixes of consoles and test probes (and of the graph's placeholder
#: ``_NODE_NAME_UNKNOWN_`` for a participant whose node name is not known yet): never a node
#: of the node set.
CONSOLE_PREFIXES = ("deploy_ops", "_")


def is_console(name: str) -> bool:
    return name.startswith(CONSOLE_PREFIXES)


def readable(topic: T.Topic, text: str) -> bool:
    """Whether a console can use ``text`` from ``topic``: it decodes as the topic's document
    (for /deploy/plan, whose documents can be large and are decoded where they are used, a JSON
    object carrying the plan schema, a run id and a list of plans)."""
    import msg_adapters

    if topic.name == T.PLAN.name:
        try:
            doc = json.loads(text)
        except (ValueError, RecursionError):
            return False
        return (isinstance(doc, dict) and str(doc.get("schema", "")).startswith("plan@")
                and isinstance(doc.get("run_id"), str) and isinstance(doc.get("plans"), list))
    try:
        msg_adapters.decode(text, expected=topic.schema)
    except msg_adapters.DecodeError:
        return False
    return True


def message_of(topic: T.Topic, text: str):
    """The typed message of the document ``text`` for ``topic`` (DecodeError if it is not a
    valid document of the topic's schema: a console sends only what it has checked)."""
    import msg_adapters

    return typed.to_msg(msg_adapters.decode(text, expected=topic.schema))


def _held_for(condition: Callable[[], bool], settle_s: float) -> Callable[[], bool]:
    """A predicate true once ``condition()`` has held continuously for ``settle_s`` seconds."""
    since = {"t": None}

    def held() -> bool:
        if not condition():
            since["t"] = None
            return False
        if since["t"] is None:
            since["t"] = time.monotonic()
        return time.monotonic() - since["t"] >= settle_s
    return held


@contextlib.contextmanager
def session(name: str) -> Iterator[Session]:
    s = Session(name)
    try:
        yield s
    finally:
        s.close()


def collect(sess: Session, topics: List[T.Topic]) -> Dict[str, List[str]]:
    """Subscribe to ``topics``; the returned dict fills with received texts per topic name."""
    got: Dict[str, List[str]] = {t.name: [] for t in topics}
    for t in topics:
        sess.subscribe(t, got[t.name].append)
    return got


def wait_hint(ok: bool, what: str) -> Optional[str]:
    return None if ok else f"warning: {what}"


def wait_for_evaluators(sess: Session, names: List[str], timeout_s: float) -> bool:
    """Wait until each named evaluator reports ``ready`` on /diagnostics (its kernels are
    loaded: deploy_planner.nodes.evaluator)."""
    from diagnostic_msgs.msg import DiagnosticArray

    ready = set()

    def on_diag(arr):
        for st in arr.status:
            if st.message == "ready":
                ready.add(st.name.rsplit("/", 1)[-1])
    sub = sess.node.create_subscription(DiagnosticArray, "/diagnostics", on_diag, 50)
    try:
        return sess.spin_until(lambda: set(names) <= ready, timeout_s)
    finally:
        sess.node.destroy_subscription(sub)
