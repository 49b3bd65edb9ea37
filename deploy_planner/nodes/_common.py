"""Shared plumbing of the nodes: QoS, parameters, run ids, error reports, ``main()``."""
from __future__ import annotations

import hashlib
import re
import sys
import time
from typing import Callable, Iterable, Optional

import rclpy
from rcl_interfaces.msg import ParameterDescriptor
from rclpy.executors import ExternalShutdownException, SingleThreadedExecutor
from std_msgs.msg import String

import msg_adapters
from msg_adapters import topics as T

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


def declare(node, name: str, default, description: str, read_only: bool = False):
    """Declare a parameter with a descriptor; return its value."""
    node.declare_parameter(name, default, ParameterDescriptor(description=description,
                                                              read_only=read_only))
    return node.get_parameter(name).value


def string(text: str) -> String:
    msg = String()
    msg.data = text
    return msg


def digest(text: str) -> str:
    """8 hex digits identifying a document text ("" for absent)."""
    return hashlib.sha256(text.encode("utf-8")).hexdigest()[:8]


_UNSAFE = re.compile(r"[^A-Za-z0-9_-]+")


def make_run_id(manifest_id: str, manifest_text: str, constraints_text: str, n: int, seed: int) -> str:
    """``<manifest id>.<manifest digest><constraints digest>.<n>-s<seed>`` (docs/operations.md)."""
    safe = _UNSAFE.sub("_", manifest_id)[:48] or "manifest"
    return f"{safe}.{digest(manifest_text)}{digest(constraints_text)}.{n}-s{seed}"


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


def publish_error(node, publisher, exc: msg_adapters.DecodeError, topic: str, raw) -> None:
    """One error@1 on /deploy/errors for a rejected input, and a log line."""
    rep = msg_adapters.report(exc, topic, raw, node=node.get_name())
    node.get_logger().warning(f"rejected message on {topic}: {rep.path}: {rep.reason}")
    try:
        publisher.publish(string(msg_adapters.encode(rep)))
    except Exception as err:  # noqa: BLE001 - a report that cannot go out must not stop the node
        node.get_logger().error(f"could not publish the error report for {topic}: {err!r}")


def warm_up() -> float:
    """Load (or compile) the leg and route kernels before the first real batch; seconds spent.

    A fresh process pays about 1 s (warm numba cache) the first time it evaluates a
    route of each leg family; a node calls this in its worker thread at start so that the
    first planning run does not (docs/operations.md, "Evaluation protocol"). Tiny plans:
    impulsive, low thrust with analytical and with shape-based legs, one thread each.
    The wire schemas' validators are built too (~0.1 s: each schema is checked against
    the JSON Schema meta-schema once, on its first document).
    """
    from msg_adapters.schemas import SCHEMAS, validator

    from ..model import Constraints, Manifest, Orbit, Satellite, Vehicle
    from ..planning import plan

    t0 = time.perf_counter()
    for name in SCHEMAS:
        validator(name)
    sats = (Satellite("1", 5.0, Orbit(a=1.06, e=0.01, i=67.0, raan=10.0, argp=5.0)),
            Satellite("2", 5.0, Orbit(a=1.07, e=0.02, i=66.0, raan=8.0)))
    for propulsion, fidelity in (("impulsive", None), ("low_thrust", "analytical"),
                                 ("low_thrust", "shape_based")):
        low = propulsion == "low_thrust"
        vehicle = Vehicle(dry_mass=50.0, propellant=20.0, isp=3500.0 if low else 320.0,
                          thrust=0.5 if low else 0.0, propulsion=propulsion)
        manifest = Manifest(id="warm_up", vehicle=vehicle, start_orbit=Orbit(a=1.05, e=0.02, i=66.0),
                            start_epoch="2025-01-01T00:00:00Z", satellites=sats)
        opt = {"algorithm": "mopso", "mopso": {"n_particles": 4, "n_generations": 1}, "workers": 1}
        if fidelity:
            opt["low_thrust"] = {"fidelity": fidelity}
        plan(manifest, Constraints(optimiser=opt), seed=0)
    return time.perf_counter() - t0


def warm_up_logged(node, why: str) -> float:
    """:func:`warm_up` from a node's worker thread, logged; seconds spent (0 if it failed:
    ``why`` says what matters more than warming)."""
    try:
        seconds = warm_up()
    except Exception as exc:  # noqa: BLE001 - see why
        node.get_logger().warning(f"warm-up failed ({why}): {exc!r}")
        return 0.0
    node.get_logger().info(f"kernels loaded in {seconds:.2f} s")
    return seconds


def spin_and_close(make_nodes: Callable[[], Iterable], make_executor: Callable[[], object]) -> int:
    """Create the nodes (``make_nodes()`` may yield them one by one), spin them on
    ``make_executor()`` until Ctrl-C or external shutdown; then close (if the node has
    ``close()``) and destroy every node created, last first, and ``rclpy.try_shutdown()``."""
    nodes = []
    try:
        for node in make_nodes():
            nodes.append(node)
        executor = make_executor()
        for node in nodes:
            executor.add_node(node)
        executor.spin()
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    finally:
        for node in reversed(nodes):
            close = getattr(node, "close", None)
            if close is not None:
                close()
            node.destroy_node()
        rclpy.try_shutdown()
    return 0


def restore_sigint() -> None:
    """Ctrl-C/SIGINT raises KeyboardInterrupt even if the parent shell ignored SIGINT
    (background jobs of a non-interactive shell inherit SIG_IGN)."""
    import signal

    signal.signal(signal.SIGINT, signal.default_int_handler)


def run(make_node: Callable[[], object], args=None, executor_factory=SingleThreadedExecutor) -> int:
    """The ros2/demos ``main()``: init, spin, and on Ctrl-C or external shutdown destroy the
    node (calling its ``close()`` first, if any) and ``rclpy.try_shutdown()``."""
    restore_sigint()
    use_dds_profile()
    rclpy.init(args=sys.argv if args is None else args)
    return spin_and_close(lambda: [make_node()], executor_factory)
