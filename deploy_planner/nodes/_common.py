"""Shared plumbing of the nodes: QoS, parameters, run ids, error reports, ``main()``."""
from __future__ import annotations

import hashlib
import re
import sys
import threading
import time
from typing import Callable, Iterable, Optional

import rclpy
from rcl_interfaces.msg import ParameterDescriptor
from rclpy.executors import ExternalShutdownException, SingleThreadedExecutor
import msg_adapters
from msg_adapters import topics as T
from msg_adapters import typed

from .dds import use_dds_profile

#: Subscriber-side history depth of the nodes' inputs (the publisher's QoS stays that of
#: msg_adapters.topics; a deeper reader queue keeps a burst until the callbacks take it).
INPUT_DEPTH = 1000


def qos(topic: T.Topic, depth: Optional[int] = None):
    """rclpy QoSProfile of ``topic`` (msg_adapters.topics), optionally with another depth."""
    profile = dict(topic.qos)
    if depth is not None:
        profile["depth"] = int(depth)
    return T.to_rclpy(profile)


def writer_qos(topic: T.Topic):
    """rclpy QoSProfile the node set's writers of ``topic`` offer (msg_adapters.topics
    ``Topic.writer_qos``: a history kept for a recorder that joins late)."""
    return T.to_rclpy(topic.writer_qos)


def declare(node, name: str, default, description: str, read_only: bool = False,
            dynamic_typing: bool = False):
    """Declare a parameter with a descriptor; return its value. ``dynamic_typing``: any type
    is accepted (the caller checks it), e.g. ``1`` for a parameter whose default is ``0.0``."""
    node.declare_parameter(name, default, ParameterDescriptor(description=description,
                                                              read_only=read_only,
                                                              dynamic_typing=dynamic_typing))
    return node.get_parameter(name).value


def publisher(node, topic: T.Topic):
    """The node's publisher of ``topic``: its message type, the writers' QoS."""
    return node.create_publisher(topic.msg_class, topic.name, writer_qos(topic))


def subscribe(node, topic: T.Topic, callback, depth: Optional[int] = INPUT_DEPTH, **kwargs):
    """The node's subscription to ``topic`` (its message type and QoS, the reader queue
    ``depth``)."""
    return node.create_subscription(topic.msg_class, topic.name, callback, qos(topic, depth), **kwargs)


def publish(pub, obj) -> None:
    """Publish a domain or wire object as its topic's message (msg_adapters.typed)."""
    pub.publish(typed.to_msg(obj))


def decode(msg, expected: str):
    """The object of a received message (msg_adapters.typed.from_msg: DecodeError naming the
    message's field)."""
    return typed.from_msg(msg, expected)


def request_id_of(msg) -> Optional[str]:
    """The ``request_id`` of a received message (possibly an invalid one), if usable."""
    from msg_adapters.status import usable_request_id

    return usable_request_id(str(getattr(msg, "request_id", "")))


def text_of(msg) -> str:
    """A received message as its document's canonical JSON (run ids digest it; error
    reports quote it)."""
    return typed.document_text(msg)


def digest(text: str) -> str:
    """8 hex digits identifying a document text ("" for absent)."""
    return hashlib.sha256(text.encode("utf-8")).hexdigest()[:8]


_UNSAFE = re.compile(r"[^A-Za-z0-9_-]+")


def make_run_id(manifest_id: str, manifest_text: str, constraints_text: str, n: int, seed: int) -> str:
    """``<manifest id>.<manifest digest><constraints digest>.<n>-s<seed>`` (docs/operations.md)."""
    return f"{run_id_prefix(manifest_id, manifest_text, constraints_text)}.{n}-s{seed}"


def run_id_prefix(manifest_id: str, manifest_text: str, constraints_text: Optional[str] = None) -> str:
    """What every run id of this manifest text (and constraints text, if given) starts with."""
    safe = _UNSAFE.sub("_", manifest_id)[:48] or "manifest"
    return f"{safe}.{digest(manifest_text)}" + ("" if constraints_text is None else digest(constraints_text))


def parse_run_id(run_id: str):
    """(manifest digest, constraints digest) of a run id made by :func:`make_run_id`, or None."""
    parts = run_id.rsplit(".", 2)
    if len(parts) != 3 or len(parts[1]) != 16:
        return None
    return parts[1][:8], parts[1][8:]


def run_seed(run_id: str) -> Optional[int]:
    """The optimiser seed recorded in a run id made by :func:`make_run_id`, or None."""
    tail = run_id.rsplit("-s", 1)
    try:
        return int(tail[1]) if len(tail) == 2 else None
    except ValueError:
        return None


def publish_error(node, publisher, exc: msg_adapters.DecodeError, topic: str, raw,
                  request_id: Optional[str] = None) -> None:
    """One ErrorReport on /deploy/errors for a rejected input (``raw``: its text, or the
    message itself), with the request id of a rejected select or cancel, and a log line."""
    if not isinstance(raw, (str, bytes, bytearray, memoryview)):
        raw = typed.document_text(raw)
    rep = msg_adapters.report(exc, topic, raw, node=node.get_name(), request_id=request_id)
    node.get_logger().warning(f"rejected message on {topic}: {rep.path}: {rep.reason}")
    try:
        publish(publisher, rep)
    except Exception as err:  # noqa: BLE001 - a report that cannot go out must not stop the node
        node.get_logger().error(f"could not publish the error report for {topic}: {err!r}")


def publish_diagnostics(node, publisher, status) -> None:
    """``status`` (a DiagnosticStatus) on /diagnostics, stamped now; never raises (the node
    may be shutting down)."""
    from diagnostic_msgs.msg import DiagnosticArray

    arr = DiagnosticArray()
    arr.header.stamp = node.get_clock().now().to_msg()
    arr.status = [status]
    try:
        publisher.publish(arr)
    except Exception:  # noqa: BLE001 - see the docstring
        pass


def warm_up(log: Optional[Callable[[str], None]] = None) -> float:
    """Load (or compile) the leg and route kernels before the first real batch; seconds spent.

    :func:`deploy_planner.warm.compile_kernels` (one process compiles on an empty cache,
    the others wait for it; about 1 s with a warm cache) so that the first planning run
    does not pay it (docs/operations.md, "Evaluation protocol"). The wire schemas'
    validators are built too (~0.1 s: each schema is checked against the JSON Schema
    meta-schema once, on its first document).
    """
    from msg_adapters.schemas import SCHEMAS, validator

    from ..warm import compile_kernels

    t0 = time.perf_counter()
    for name in SCHEMAS:
        validator(name)
    compile_kernels(log)
    return time.perf_counter() - t0


def warm_up_logged(node, why: str) -> float:
    """:func:`warm_up` from a node's worker thread, logged; seconds spent (0 if it failed:
    ``why`` says what matters more than warming)."""
    try:
        seconds = warm_up(node.get_logger().info)
    except Exception as exc:  # noqa: BLE001 - see why
        node.get_logger().warning(f"warm-up failed ({why}): {exc!r}")
        return 0.0
    node.get_logger().info(f"kernels loaded in {seconds:.2f} s")
    return seconds


def spin_and_close(make_nodes: Callable[[], Iterable], make_executor: Callable[[], object],
                   stop: Optional[threading.Event] = None) -> int:
    """Create the nodes (``make_nodes()`` may yield them one by one), spin them on
    ``make_executor()`` until ``stop`` is set (SIGINT/SIGTERM: :func:`stop_on_signals`),
    Ctrl-C or external shutdown; then close (if the node has ``close()``) and destroy every
    node created, last first, and ``rclpy.try_shutdown()``.

    The context stays valid until every node is closed, so a node's ``close()`` can still
    publish (the planner's ``aborted`` status of a run cut short) and log."""
    stop = stop if stop is not None else threading.Event()
    nodes = []
    executor = None
    try:
        for node in make_nodes():
            nodes.append(node)
            if stop.is_set():
                break
        executor = make_executor()
        for node in nodes:
            executor.add_node(node)
        while not stop.is_set() and rclpy.ok():
            executor.spin_once(timeout_sec=SPIN_PERIOD_S)
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    finally:
        ignore_signals()
        if executor is not None:  # no callback may run while (or after) its node closes
            executor.shutdown(timeout_sec=5.0)
        for node in reversed(nodes):
            close = getattr(node, "close", None)
            try:
                if close is not None:
                    close()
            except Exception as exc:  # noqa: BLE001 - the others must still be closed
                node.get_logger().error(f"close failed: {exc!r}")
            node.destroy_node()
        rclpy.try_shutdown()
    return 0


#: Longest time between a stop signal and the executor noticing it [s].
SPIN_PERIOD_S = 0.1


def stop_on_signals() -> threading.Event:
    """An event set by the first SIGINT or SIGTERM (also when the parent shell ignored
    SIGINT, as background jobs of a non-interactive shell inherit SIG_IGN). rclpy's own
    handlers are not installed (``rclpy.init(signal_handler_options=NO)``): they shut the
    context down at once, so a node stopped mid-run failed to publish its last status and
    to log ("Failed to publish log message to rosout")."""
    import signal

    event = threading.Event()

    def handler(signum, frame):
        event.set()
    for sig in (signal.SIGINT, signal.SIGTERM):
        signal.signal(sig, handler)
    return event


def ignore_signals() -> None:
    """Further SIGINT/SIGTERM are ignored while the nodes close (the supervisor SIGKILLs a
    process that does not stop within its grace period)."""
    import signal

    if threading.current_thread() is threading.main_thread():
        for sig in (signal.SIGINT, signal.SIGTERM):
            signal.signal(sig, signal.SIG_IGN)


def die_with_parent() -> None:
    """When started by a supervisor (``DEPLOY_PLANNER_SUPERVISED=1``, Linux): get SIGTERM
    if the supervisor dies, so that no node outlives a SIGKILLed ``deploy-ops up``."""
    import os
    import signal

    if os.environ.get("DEPLOY_PLANNER_SUPERVISED") != "1":
        return
    try:
        import ctypes

        ctypes.CDLL("libc.so.6", use_errno=True).prctl(1, signal.SIGTERM)  # PR_SET_PDEATHSIG
    except (OSError, AttributeError):
        return
    parent = os.environ.get("DEPLOY_PLANNER_SUPERVISOR_PID")
    if parent and str(os.getppid()) != parent:  # the supervisor died before prctl
        os.kill(os.getpid(), signal.SIGTERM)


def init_ros(args=None) -> threading.Event:
    """rclpy.init without rclpy's signal handlers; the stop event of :func:`stop_on_signals`."""
    from rclpy.signals import SignalHandlerOptions

    stop = stop_on_signals()
    die_with_parent()
    use_dds_profile()
    rclpy.init(args=sys.argv if args is None else args, signal_handler_options=SignalHandlerOptions.NO)
    return stop


def run(make_node: Callable[[], object], args=None, executor_factory=SingleThreadedExecutor) -> int:
    """The ros2/demos ``main()``: init, spin, and on SIGINT/SIGTERM or external shutdown close
    the node (its ``close()`` first, if any), destroy it and ``rclpy.try_shutdown()``."""
    stop = init_ros(args)
    return spin_and_close(lambda: [make_node()], executor_factory, stop)
