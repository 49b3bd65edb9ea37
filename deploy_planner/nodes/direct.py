"""Subscriptions read by a thread of their own, outside the node's executor.

rclpy's Python executors rebuild their wait set from every entity of the node at each
wake-up (parameter services, timers, subscriptions, guard conditions) and hand the
message to a callback; on the 2-core VM of docs/operations.md that cost 0.3-0.4 ms per
message received (half the difference of bench_nodes.py's two transport floors, three runs). The evaluation topics are on the
critical path of every batch, so their readers wait on a one-subscription rcl wait set in
a dedicated thread instead (the same calls ``rclpy.wait_for_message`` makes) and call
the handler there.

The subscription still belongs to the node (the graph shows the node as its reader, so
discovery by node name works as before); it is in a callback group that rclpy's Python
executors (single- and multi-threaded) never schedule, so none takes its messages. Its QoS
event handlers are in that group too: an incompatible QoS or type on these topics is not
logged by the node (the package sets both ends' QoS from msg_adapters.topics; handing the
handlers to the executor would have it wait on the same reader's status conditions as the
reading thread, which was not tried).
"""
from __future__ import annotations

import threading
from typing import Callable

from rclpy.callback_groups import CallbackGroup
from rclpy.impl.implementation_singleton import rclpy_implementation as _rclpy

#: Longest single wait [s]: the thread re-checks that it should run at least this often,
#: in case the context is shut down without :meth:`DirectReader.close`.
MAX_WAIT_S = 1.0
#: Longest pause [s] between retries after a failed wait or take (doubling from 0.1 s).
MAX_RETRY_S = 5.0


class NeverScheduled(CallbackGroup):
    """A callback group whose entities no executor waits on or runs."""

    def can_execute(self, entity) -> bool:
        return False

    def beginning_execution(self, entity) -> bool:
        return False

    def ending_execution(self, entity) -> None:
        pass


class DirectReader:
    """Messages of ``topic`` passed to ``handler(msg)`` by a thread named ``name``, in order
    of arrival, without the node's executor.

    The subscription exists (and queues messages) from construction; :meth:`start` starts
    the thread: call it once the handler's state is built. ``handler`` runs in that thread;
    an exception it raises is logged on the node and the thread keeps reading. :meth:`close`
    stops the thread; call it before the node is destroyed (the nodes' ``close()``, which
    ``spin_and_close`` calls first). ``subscription`` is the rclpy Subscription
    (``is_cft_enabled`` etc.).
    """

    def __init__(self, node, msg_type, topic: str, qos_profile, handler: Callable[[object], None],
                 name: str, content_filter_options=None):
        self._node, self._handler = node, handler
        group = NeverScheduled()
        self.subscription = node.create_subscription(
            msg_type, topic, self._taken_by_an_executor, qos_profile, callback_group=group,
            content_filter_options=content_filter_options)
        self._stop_guard = node.create_guard_condition(lambda: None, callback_group=group)
        self._stopping = threading.Event()
        self._wait_set = _rclpy.WaitSet(1, 1, 0, 0, 0, 0, node.context.handle)
        self.taken = 0
        self._thread = threading.Thread(target=self._read, name=name, daemon=True)

    def start(self) -> "DirectReader":
        self._thread.start()
        return self

    def _taken_by_an_executor(self, msg) -> None:
        self._node.get_logger().error(f"{self._thread.name}: a message was taken by an executor")
        self._call(msg)

    def _read(self) -> None:
        sub, ws = self.subscription, self._wait_set
        timeout_ns = int(MAX_WAIT_S * 1e9)
        retry_s = 0.1
        while not self._stopping.is_set() and self._node.context.ok():
            try:
                # held in use while waited on (as rclpy's executors do): a destroy meanwhile is
                # deferred until the wait returns, not done under it
                with self._node.context.handle, sub.handle, self._stop_guard.handle:
                    ws.clear_entities()
                    ws.add_subscription(sub.handle)
                    ws.add_guard_condition(self._stop_guard.handle)
                    ws.wait(timeout_ns)
                if self._stopping.is_set():
                    return
                while not self._stopping.is_set():  # close() leaves the backlog queued
                    with sub.handle:
                        got = sub.handle.take_message(sub.msg_type, sub.raw)
                    if got is None:
                        break
                    self.taken += 1
                    self._call(got[0])
                retry_s = 0.1
            except Exception as exc:  # noqa: BLE001 - the context or the node went away under the wait
                if (self._stopping.is_set() or not self._node.context.ok()
                        or sub not in self._node.subscriptions):  # destroyed without close()
                    return
                self._node.get_logger().error(f"{self._thread.name}: reading failed: {exc!r}; "
                                              f"retrying in {retry_s:g} s")
                self._stopping.wait(retry_s)
                retry_s = min(MAX_RETRY_S, 2.0 * retry_s)

    def _call(self, msg) -> None:
        try:
            self._handler(msg)
        except Exception as exc:  # noqa: BLE001 - one bad message must not stop the reader
            self._node.get_logger().error(f"{self._thread.name}: handling a message failed: {exc!r}")

    def close(self, timeout_s: float = 5.0) -> None:
        """Stop the thread (waits for a handler call in progress, up to ``timeout_s``; messages
        still queued are not handled)."""
        self._stopping.set()
        try:
            self._stop_guard.trigger()
        except Exception:  # noqa: BLE001 - already destroyed with the node
            pass
        if self._thread.is_alive() and self._thread is not threading.current_thread():
            self._thread.join(timeout_s)


__all__ = ["DirectReader", "NeverScheduled", "MAX_RETRY_S", "MAX_WAIT_S"]
