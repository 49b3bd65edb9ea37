"""Request and answer plumbing of the control verbs (select, cancel, publish, watch). Imports rclpy.

A console that sends a request and reads the answer must not lose either: before
publishing, the request topic's readers (the answering node) are matched with this
session's writer, and this session's readers of the answer topics are matched with every
writer of those topics the graph shows (an error report published before a reader has
matched its writer is never delivered to it: /deploy/errors is not latched); after
publishing, the request must be acknowledged. Answers are told apart by the request id
the console puts into its request (``new_request_id``) and the node echoes.
"""
from __future__ import annotations

import time
import uuid
from typing import Callable, Iterable, List, Optional, Tuple

from msg_adapters import topics as T

from ._ros import Session, _held_for, is_console



def new_request_id(verb: str) -> str:
    """``<verb>-<12 hex digits>``: unique per request."""
    return f"{verb}-{uuid.uuid4().hex[:12]}"


def answerers(sess: Session, request: T.Topic, answers: Iterable[T.Topic]) -> List[str]:
    """Names of the nodes (not consoles) that read ``request`` and write an answer topic (the
    recorder reads every topic and answers none)."""
    readers = {i.node_name for i in sess.node.get_subscriptions_info_by_topic(request.name)}
    writers = {i.node_name for t in answers for i in sess.node.get_publishers_info_by_topic(t.name)}
    return sorted(n for n in readers & writers if not is_console(n))


def reader_matched(sess: Session, sub, topic: T.Topic, writers_of: Iterable[str] = ()) -> bool:
    """``sub`` (this session's reader of ``topic``) is matched with every writer of ``topic``
    the graph shows besides this session's own, at least one, and the graph shows a writer of
    each node named in ``writers_of``."""
    me = sess.node.get_name()
    writers = [i.node_name for i in sess.node.get_publishers_info_by_topic(topic.name) if i.node_name != me]
    return (bool(writers) and set(writers_of) <= set(writers)
            and sub.get_publisher_count() >= len(writers))


def ask(sess: Session, request: T.Topic, text: str, answers: List[Tuple[object, T.Topic]],
        deadline: float, settle_s: float = 0.3) -> Optional[str]:
    """Publish ``text`` on ``request`` once its answer path is complete and the recorder, if one
    is expected, matched this console's writer (module docstring); None when it was
    acknowledged, else what went wrong, for the console's message. The time spent waiting for
    the recorder is not counted against ``deadline`` (``sess.recorder_wait_s``: add it to any
    later deadline too)."""
    pub = sess.publisher(request)
    topics = [topic for _, topic in answers]

    def left() -> float:
        return max(0.0, deadline - time.monotonic())

    def complete() -> bool:
        nodes = answerers(sess, request, topics)
        return (bool(nodes) and pub.get_subscription_count() >= 1 and sess.matched_all(request)
                and all(reader_matched(sess, sub, topic, nodes) for sub, topic in answers))
    if not sess.spin_until(_held_for(complete, settle_s), left()):
        nodes = answerers(sess, request, topics)
        if not nodes:
            return f"no node both reads {request.name} and answers on {[t.name for t in topics]} " \
                   "(is the node set running?)"
        missing = [topic.name for sub, topic in answers if not reader_matched(sess, sub, topic, nodes)]
        return (f"{request.name}: {sess.unacknowledged(request)}; answer topics not matched with "
                f"{nodes}: {missing}")
    nodes = answerers(sess, request, topics)
    before = sess.recorder_wait_s
    sess.wait_recorder([request])  # not counted against the deadline (Session.recorder_wait_s)
    deadline += sess.recorder_wait_s - before
    if not sess.publish(request, text, ack_timeout_s=max(1.0, left())):
        return f"{request.name} was not acknowledged by {nodes} ({sess.unacknowledged(request)})"
    return None


def wait_for(sess: Session, found: Callable[[], object], deadline: float):
    """Spin until ``found()`` returns something other than None (returned), or the deadline."""
    box = {}

    def done() -> bool:
        box["v"] = found()
        return box["v"] is not None
    sess.spin_until(done, max(0.0, deadline - time.monotonic()))
    return box.get("v")
