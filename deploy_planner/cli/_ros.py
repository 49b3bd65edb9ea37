"""rclpy helpers of the console verbs (up, publish, watch, select, replay): a session node,
latched publishing that outlives nothing, bounded spinning. Imports rclpy."""
from __future__ import annotations

import contextlib
import time
from typing import Callable, Dict, Iterator, List, Optional

import rclpy
from rclpy.duration import Duration
from rclpy.executors import SingleThreadedExecutor
from std_msgs.msg import String

from msg_adapters import topics as T


class Session:
    """A console node with its executor; :meth:`spin_until` spins with a deadline."""

    def __init__(self, name: str):
        self.context = rclpy.Context()
        rclpy.init(context=self.context)
        self.node = rclpy.create_node(name, context=self.context)
        self.executor = SingleThreadedExecutor(context=self.context)
        self.executor.add_node(self.node)
        self._pubs: Dict[str, object] = {}

    def publisher(self, topic: T.Topic):
        if topic.name not in self._pubs:
            self._pubs[topic.name] = self.node.create_publisher(String, topic.name, T.to_rclpy(topic.qos))
        return self._pubs[topic.name]

    def subscribe(self, topic: T.Topic, callback: Callable[[str], None], depth: int = 1000):
        profile = dict(topic.qos, depth=depth)
        return self.node.create_subscription(String, topic.name, lambda m: callback(m.data),
                                             T.to_rclpy(profile))

    def spin_until(self, done: Callable[[], bool], timeout_s: float) -> bool:
        """Spin until ``done()`` or the timeout; returns ``done()``."""
        deadline = time.monotonic() + timeout_s
        while not done():
            left = deadline - time.monotonic()
            if left <= 0:
                return done()
            self.executor.spin_once(timeout_sec=min(0.05, left))
        return True

    def wait_for_readers(self, topic: T.Topic, timeout_s: float, count: int = 1) -> bool:
        pub = self.publisher(topic)
        return self.spin_until(lambda: pub.get_subscription_count() >= count, timeout_s)

    def wait_for_node_set(self, topic: T.Topic, timeout_s: float, min_readers: int = 1) -> bool:
        """Wait until ``topic`` has ``min_readers`` readers and every node of the graph that
        subscribes to /deploy/* topics at all also reads ``topic`` (its subscriptions are up)."""
        pub = self.publisher(topic)
        me = self.node.get_name()

        def ready():
            if pub.get_subscription_count() < min_readers:
                return False
            readers = {i.node_name for i in self.node.get_subscriptions_info_by_topic(topic.name)}
            others = {n for n, _ in self.node.get_node_names_and_namespaces()} - {me}
            return all(n in readers for n in others if not n.startswith("deploy_ops")
                       and not n.startswith("_"))
        return self.spin_until(ready, timeout_s)

    def publish(self, topic: T.Topic, text: str, ack_timeout_s: float = 5.0) -> bool:
        """Publish and wait until every matched reader acknowledged it (reliable QoS)."""
        pub = self.publisher(topic)
        msg = String()
        msg.data = text
        pub.publish(msg)
        return pub.wait_for_all_acked(Duration(seconds=ack_timeout_s))

    def close(self) -> None:
        self.executor.shutdown(timeout_sec=1.0)
        self.node.destroy_node()
        rclpy.try_shutdown(context=self.context)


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
