"""A console waits for the recorder before it publishes on a recorded topic. Imports rclpy.

A console publishes once and exits. A message it publishes while the recorder is down (killed,
being restarted by ``deploy-ops up``) or before a freshly started recorder has matched the
console's writer on the recorder's side is in no bag: nothing is left to send it again, and
no writer is left for the restarted recorder to count a gap on (the 600 s soak lost 6 console
messages so, 4 during recorder outages, 2 just after a restarted recorder joined the graph).

:class:`RecorderGate` decides from /diagnostics and the graph:

- the supervisor (console node ``deploy_ops_up``, ``deploy_planner.cli.up``) reports each child
  as ``deploy_planner/supervisor/<label>`` with a ``state`` value; a ``recorder`` row
  ``running`` or ``restarting`` means a recorder is expected, ``failed`` or ``stopped`` that
  none will come (the console says so and publishes), no row that none is configured;
- without a supervisor report, a recorder is expected when the graph shows a reader of the
  topic named like a recorder (``recorder``, or a node whose /diagnostics carry
  ``matched_writers``); otherwise the console publishes as it always did.

When a recorder is expected, the console waits (bounded, :data:`WAIT_ENV`) until the graph
shows the recorder's reader of the topic, this console's writer is matched with every reader
the graph shows, and a recorder /diagnostics report received after ``since`` (the writer's
creation, and any change of the recorder's supervisor state or pid since: a killed recorder's
last report proves nothing) counts on that topic at least as many matched writers as the graph
shows (``matched_writers``, the recorder's side of the match; it counts writers, not this one
by name).
"""
from __future__ import annotations

import json
import os
import time
from typing import Callable, Dict, Iterable, Optional, Tuple

from msg_adapters import topics as T

SUPERVISOR_NODE = "deploy_ops_up"
SUPERVISOR_STATUS = "deploy_planner/supervisor/"
RECORDER_LABEL = "recorder"
#: Environment variable: the longest wait for the recorder [s]; 0 turns the wait off.
WAIT_ENV = "DEPLOY_OPS_WAIT_RECORDER_S"
DEFAULT_WAIT_S = 30.0
#: How long to wait for the first report of a supervisor the graph shows (it reports once a second) [s].
SUPERVISOR_REPORT_S = 2.5
#: How long the node set may be in the graph without a supervisor before a console decides
#: that none runs (the supervisor's node name can be discovered later than the others') [s].
NO_SUPERVISOR_S = 1.0
#: Before saying on stderr what it waits for, a console waits this long quietly (one recorder
#: report period and a half: the usual wait for a report newer than the console's writer) [s].
QUIET_S = 1.5
EXPECTING = ("running", "restarting")


def wait_limit(environ=os.environ) -> float:
    """The longest wait for the recorder [s] (:data:`WAIT_ENV`, default :data:`DEFAULT_WAIT_S`)."""
    text = environ.get(WAIT_ENV, "").strip()
    if not text:
        return DEFAULT_WAIT_S
    try:
        return max(0.0, float(text))
    except ValueError:
        raise ValueError(f"{WAIT_ENV}={text!r}: expected seconds (0 turns the wait off)") from None


def expectation(supervisor_row: Optional[dict], supervisor_seen: bool,
                recorder_reads: bool) -> Tuple[bool, str]:
    """(whether a recorder is expected, why) from the supervisor's ``recorder`` row (None: no
    row), whether a supervisor report was received, and whether the graph shows a recorder
    reading the topic."""
    if supervisor_row is not None:
        state = supervisor_row.get("state", "")
        if state in EXPECTING:
            return True, f"the supervisor reports the recorder {state}"
        if not recorder_reads:
            return False, f"the supervisor reports the recorder {state or 'without a state'}"
    if recorder_reads:
        return True, "a recorder reads the topic"
    if supervisor_seen:
        return False, "the supervisor runs no recorder"
    return False, ""


class RecorderGate:
    """What /diagnostics and the graph say about the recorder (module docstring), for
    ``node``; ``say(text)`` tells the operator what it waits for."""

    def __init__(self, node, say: Callable[[str], None]):
        from diagnostic_msgs.msg import DiagnosticArray

        self.node, self.say = node, say
        self.supervisor_row: Optional[dict] = None
        self.supervisor_at: Optional[float] = None  # monotonic receive time of the last report
        self.changed_at = 0.0  # receive time of the report in which the recorder's state/pid changed
        self._key = None
        self._probed = False  # whether wait() has looked for a supervisor's report once
        self.recorders: Dict[str, Tuple[float, Dict[str, int]]] = {}  # node -> (received, matched)
        self.sub = node.create_subscription(DiagnosticArray, "/diagnostics", self._on_diagnostics, 50)

    def _on_diagnostics(self, arr) -> None:
        now = time.monotonic()
        rows, supervisor = {}, False
        for st in arr.status:
            values = {kv.key: kv.value for kv in st.values}
            if st.name.startswith(SUPERVISOR_STATUS):
                supervisor = True
                rows[st.name[len(SUPERVISOR_STATUS):]] = values
            elif "matched_writers" in values:
                try:
                    matched = json.loads(values["matched_writers"])
                except (ValueError, RecursionError):
                    continue
                if isinstance(matched, dict):
                    self.recorders[st.name.rsplit("/", 1)[-1]] = (now, matched)
        if supervisor:
            row = rows.get(RECORDER_LABEL)
            key = None if row is None else (row.get("state"), row.get("pid"))
            if self.supervisor_at is not None and key != self._key:
                self.changed_at = now
            self._key, self.supervisor_row, self.supervisor_at = key, row, now

    # -- the graph ------------------------------------------------------------------------
    def _is_recorder(self, name: str) -> bool:
        return name == RECORDER_LABEL or name in self.recorders

    def recorder_reads(self, topic: T.Topic) -> bool:
        return any(self._is_recorder(i.node_name) for i in self.node.get_subscriptions_info_by_topic(topic.name))

    def supervisor_in_graph(self) -> bool:
        return any(name == SUPERVISOR_NODE for name, _ in self.node.get_node_names_and_namespaces())

    def node_set_in_graph(self) -> bool:
        """Whether the graph shows a node of the node set (planner, scheduler, an evaluator)."""
        return any(name in ("planner", "scheduler") or name.startswith("evaluator")
                   for name, _ in self.node.get_node_names_and_namespaces())

    def _probe_done(self, start: float) -> bool:
        """Whether to stop looking for a supervisor's report: one arrived; or the graph shows
        node-set nodes but, after NO_SUPERVISOR_S, no supervisor. While the graph shows a
        supervisor, or nothing yet, the probe goes on (to SUPERVISOR_REPORT_S): under load the
        supervisor's node name once came later than 0.3 s, the console decided that none ran,
        published at once while the recorder was being restarted, and its select was in no bag."""
        if self.supervisor_at is not None:
            return True
        if self.supervisor_in_graph():
            return False
        return self.node_set_in_graph() and time.monotonic() - start > NO_SUPERVISOR_S

    def expected(self, topic: T.Topic) -> Tuple[bool, str]:
        return expectation(self.supervisor_row, self.supervisor_at is not None, self.recorder_reads(topic))

    def ready(self, topic: T.Topic, pub, since: float) -> bool:
        """A recorder matched ``pub`` (this console's writer of ``topic``) on both sides, by a
        report received after ``since`` and after the recorder last changed (module docstring)."""
        t0 = max(since, self.changed_at)
        readers = self.node.get_subscriptions_info_by_topic(topic.name)
        if pub.get_subscription_count() < len(readers):
            return False
        writers = len(self.node.get_publishers_info_by_topic(topic.name))
        names = {i.node_name for i in readers}
        return any(at > t0 and name in names and int(matched.get(topic.name, 0)) >= writers
                   for name, (at, matched) in self.recorders.items())

    # -- waiting ----------------------------------------------------------------------------
    def wait(self, pubs: Iterable[Tuple[T.Topic, object]], since: float,
             spin_once: Callable[[float], None], limit_s: Optional[float] = None) -> Optional[bool]:
        """Wait until a recorder matched each (topic, writer) of ``pubs``, if one is expected:
        None when none is (nothing waited for), True once matched, False after ``limit_s``
        (default :func:`wait_limit`; the console then publishes anyway and says so)."""
        pubs = list(pubs)
        limit_s = wait_limit() if limit_s is None else limit_s
        if limit_s <= 0 or not pubs:
            return None
        start = time.monotonic()

        def spin_until(done, timeout_s) -> bool:
            end = time.monotonic() + timeout_s
            while not done():
                left = end - time.monotonic()
                if left <= 0:
                    return done()
                spin_once(min(0.05, left))
            return True
        if self.supervisor_at is None and not self._probed:
            # a supervisor the graph shows reports within a second; discovery may still be running
            self._probed = True
            spin_until(lambda: self._probe_done(start), min(SUPERVISOR_REPORT_S, limit_s))
        reasons = {t.name: self.expected(t) for t, _ in pubs}
        if not any(e for e, _ in reasons.values()):
            for text in sorted({r for e, r in reasons.values() if r and "reports the recorder" in r}):
                self.say(f"warning: {text}: not waiting for it, this message may be in no bag")
            return None

        def done() -> bool:
            return all(self.ready(t, pub, since) or not self.expected(t)[0] for t, pub in pubs)
        names = ", ".join(t.name for t, _ in pubs)
        why = "; ".join(sorted({r for e, r in reasons.values() if e}))
        down = any(not self.recorder_reads(t) for t, _ in pubs) or "restarting" in why
        if down or not spin_until(done, min(QUIET_S, limit_s)):
            self.say(f"waiting up to {limit_s:g} s for the recorder ({why}) to match this "
                     f"console's writer on {names}")
            if not spin_until(done, max(0.0, limit_s - (time.monotonic() - start))):
                self.say(f"warning: no recorder matched {names} within {limit_s:g} s; publishing "
                         "anyway: this message may be in no bag")
                return False
            self.say(f"the recorder matched {names} after {time.monotonic() - start:.1f} s")
        missed = [t.name for t, pub in pubs if not self.ready(t, pub, since)]
        if missed:
            gone = "; ".join(sorted({self.expected(T.TOPICS[n])[1] or "the recorder left the graph"
                                     for n in missed}))
            self.say(f"warning: {gone}: not waiting for it, this message may be in no bag")
        return not missed

    def close(self) -> None:
        self.node.destroy_subscription(self.sub)
