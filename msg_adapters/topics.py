"""The topic table of DESIGN.md in one place: names, schema per topic, QoS profiles.

Nodes, the recorder and the tests import it; nothing else states a topic name
or a QoS. Every topic carries one deploy_planner_msgs message type (:attr:`Topic.msg_type`);
recordings made before the typed interface carry the same documents as JSON in
``std_msgs/msg/String`` (:data:`LEGACY_MSG_TYPE`), which the bag readers still read.

QoS profiles are plain dicts in the form rosbag2 (Jazzy/Kilted, metadata
version 9) writes into ``offered_qos_profiles``: policy names as strings,
durations as ``{"sec", "nsec"}``. ``INFINITE`` is RMW_DURATION_INFINITE,
which is what DDS discovery reports for an unset deadline/lifespan/lease and
so what rosbag2 records. :func:`to_rclpy` builds the rclpy QoSProfile.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Dict

#: The message type of every topic before the typed interface (JSON documents).
LEGACY_MSG_TYPE = "std_msgs/msg/String"

#: RMW_DURATION_INFINITE as {sec, nsec} (2**63 - 1 ns).
INFINITE = {"sec": 9223372036, "nsec": 854775807}


def qos_profile(reliability: str = "reliable", durability: str = "volatile",
                depth: int = 10, history: str = "keep_last") -> Dict[str, Any]:
    """A QoS profile dict (rosbag2 v9 field names and order)."""
    if reliability not in ("reliable", "best_effort"):
        raise ValueError(f"reliability {reliability!r}")
    if durability not in ("volatile", "transient_local"):
        raise ValueError(f"durability {durability!r}")
    if history not in ("keep_last", "keep_all"):
        raise ValueError(f"history {history!r}")
    return {
        "history": history,
        "depth": int(depth),
        "reliability": reliability,
        "durability": durability,
        "deadline": dict(INFINITE),
        "lifespan": dict(INFINITE),
        "liveliness": "automatic",
        "liveliness_lease_duration": dict(INFINITE),
        "avoid_ros_namespace_conventions": False,
    }


#: Latched: a late subscriber (console, replay) gets the last message.
LATCHED = qos_profile("reliable", "transient_local", depth=1)
#: Reliable stream, queue deep enough for the batches of one generation.
RELIABLE = qos_profile("reliable", "volatile", depth=10)
RELIABLE_DEEP = qos_profile("reliable", "volatile", depth=100)


@dataclass(frozen=True)
class Topic:
    """A topic: ``name``, the ``schema`` name of its payload (``<schema>@<version>``), its QoS."""

    name: str
    schema: str
    qos: Dict[str, Any]
    description: str = ""
    #: > 0: the nodes' writers keep this many samples for transient-local readers that join late
    #: (the recorder, after a restart); every other reader stays volatile and gets none of them.
    writer_history: int = 0

    @property
    def msg_type(self) -> str:
        """The topic's message type, ``deploy_planner_msgs/msg/<Name>``."""
        from .typed import TYPES

        return TYPES[self.schema].ros_type

    @property
    def msg_class(self):
        """The topic's message class (imports deploy_planner_msgs)."""
        from .typed import TYPES

        return TYPES[self.schema].cls

    @property
    def latched(self) -> bool:
        return self.qos["durability"] == "transient_local"

    @property
    def writer_qos(self) -> Dict[str, Any]:
        """The QoS the node set's writers offer: the topic's, with durability transient local
        and a history of :attr:`writer_history` samples when that is set."""
        if not self.writer_history:
            return self.qos
        return dict(self.qos, durability="transient_local", depth=max(self.qos["depth"], self.writer_history))


MANIFEST = Topic("/deploy/manifest", "manifest", LATCHED, "console -> planner")
CONSTRAINTS = Topic("/deploy/constraints", "constraints", LATCHED, "console -> planner")
#: Samples the nodes' writers keep for a recorder that (re)joins late (Topic.writer_history).
RECORDER_CATCH_UP = 1000

EVAL_REQUEST = Topic("/deploy/eval/request", "eval_request", RELIABLE_DEEP, "planner -> evaluators",
                     RECORDER_CATCH_UP)
EVAL_RESULT = Topic("/deploy/eval/result", "eval_result", RELIABLE_DEEP, "evaluators -> planner",
                    RECORDER_CATCH_UP)
PLAN = Topic("/deploy/plan", "plan", LATCHED, "planner -> scheduler, consoles")
#: The improving front of the running run (plan@2, final false), at a bounded rate.
#: Its writer keeps the last 64 for a recorder that rejoins (an outage of two minutes at 2 s).
PLAN_INTERIM = Topic("/deploy/plan/interim", "plan", LATCHED, "planner -> scheduler, consoles", 64)
SELECT = Topic("/deploy/select", "select", RELIABLE, "console -> scheduler")
TIMELINE = Topic("/deploy/timeline", "timeline", LATCHED, "scheduler -> consoles")
STATUS = Topic("/deploy/status", "status", RELIABLE, "all nodes", RECORDER_CATCH_UP)
ERRORS = Topic("/deploy/errors", "error", RELIABLE_DEEP, "all nodes", RECORDER_CATCH_UP)
#: Not latched: a cancel must not reach a planner started after it (a new run would die).
CANCEL = Topic("/deploy/cancel", "cancel", RELIABLE, "console -> planner")

#: Latched by the planner: the running run's documents, for an evaluator (re)started mid-run.
EVAL_PROBLEM = Topic("/deploy/eval/problem", "eval_problem", LATCHED, "planner -> evaluators")

#: topic name -> Topic, in DESIGN.md order (then the topics added since).
TOPICS: Dict[str, Topic] = {t.name: t for t in (
    MANIFEST, CONSTRAINTS, EVAL_REQUEST, EVAL_RESULT, PLAN, SELECT, TIMELINE, STATUS, ERRORS, CANCEL,
    EVAL_PROBLEM, PLAN_INTERIM)}


def topic_for_schema(schema_name: str) -> Topic:
    """The topic that carries documents of ``schema_name`` (``name`` or ``name@version``;
    KeyError if none)."""
    name = schema_name.split("@", 1)[0]
    for t in TOPICS.values():
        if t.schema == name:
            return t
    raise KeyError(schema_name)


def to_rclpy(qos: Dict[str, Any]):
    """rclpy ``QoSProfile`` of a profile dict (imports rclpy; nodes only)."""
    from rclpy.duration import Duration
    from rclpy.qos import (DurabilityPolicy, HistoryPolicy, LivelinessPolicy, QoSProfile,
                           ReliabilityPolicy)

    def dur(d):
        if d == INFINITE:
            return Duration(nanoseconds=0)  # unset: the RMW default, reported as infinite
        return Duration(seconds=d["sec"], nanoseconds=d["nsec"])

    return QoSProfile(
        history=HistoryPolicy[qos["history"].upper()],
        depth=qos["depth"],
        reliability=ReliabilityPolicy[qos["reliability"].upper()],
        durability=DurabilityPolicy[qos["durability"].upper()],
        deadline=dur(qos["deadline"]),
        lifespan=dur(qos["lifespan"]),
        liveliness=LivelinessPolicy[qos["liveliness"].upper()],
        liveliness_lease_duration=dur(qos["liveliness_lease_duration"]),
        avoid_ros_namespace_conventions=qos["avoid_ros_namespace_conventions"],
    )
