"""The soak of issue 13: ``deploy-ops up --evaluators 2`` with a recorder, fed for a while with
valid manifests interleaved with hostile documents, selects and cancels, while evaluators, the
scheduler and the recorder are SIGKILLed at random times (the supervisor restarts them).

:func:`run_soak` drives it from the test's probe node and returns its figures: documents sent,
valid runs and their terminal statuses, selects and cancels and their answers, restarts, and per
topic the messages the probe saw against the messages in the bags. A message missing from every
bag is *in a recorder outage* when the probe saw it between a SIGKILL of the recorder (less one
flush period: the killed writer's buffer) and the restarted recorder's return to the graph (plus
a margin for its subscriptions to match); any other missing message is a loss.

Before it publishes on a console topic (:data:`CONSOLE_TOPICS`) the probe waits for the recorder
as the ``deploy-ops`` verbs do (``Probe.wait_recorder``, deploy_planner.cli._wait_recorder), each
action of the soak being one console session; ``Figures.recorder_waits`` counts the outcomes and
the time spent.
"""
from __future__ import annotations

import collections
import json
import os
import random
import signal
import time
from dataclasses import dataclass, field
from typing import Dict, List

from msg_adapters import topics as T

from .helpers import scenario, texts

KILLABLE = ("evaluator_1", "evaluator_2", "scheduler", "recorder")
#: After the recorder is back in the graph its subscriptions still have to match the writers [s].
MATCH_MARGIN_S = 1.5
FLUSH_PERIOD_S = 0.2
#: The topics consoles publish on (deploy-ops publish, select, cancel): the probe waits for the
#: recorder before it publishes on them, as those verbs do.
CONSOLE_TOPICS = (T.MANIFEST.name, T.CONSTRAINTS.name, T.SELECT.name, T.CANCEL.name)


def hostile_documents(rng: random.Random, n: int) -> List[tuple]:
    """(topic, message) of ``n`` messages no node may accept: the fuzzed manifest/constraints
    messages of test_inputs, plus extremes (a message at its defaults, a 200 kB string, a
    setting name 5,000 levels deep, a selection of neither an index nor a policy, a cancel of no
    run) on every console topic."""
    from rcl_interfaces.msg import Parameter

    from .test_inputs import fuzzed

    extremes = [(T.MANIFEST, T.MANIFEST.msg_class()), (T.MANIFEST, T.MANIFEST.msg_class(id="x" * 200_000)),
                (T.CONSTRAINTS, T.CONSTRAINTS.msg_class(optimiser=[Parameter(name="a." * 5000 + "b")])),
                (T.SELECT, T.SELECT.msg_class(run_id="*", plan_index=-1)),
                (T.CANCEL, T.CANCEL.msg_class(run_id="", request_id="soak-bad-cancel"))]
    cases = [(topic.name, msg) for topic, msg, _ in fuzzed(max(1, n // 2), seed=rng.randrange(1 << 30))]
    while len(cases) < n:
        topic, msg = rng.choice(extremes)
        cases.append((topic.name, msg))
    rng.shuffle(cases)
    return cases[:n]


@dataclass
class Figures:
    duration_s: float = 0.0
    sent: collections.Counter = field(default_factory=collections.Counter)
    valid_manifests: List[str] = field(default_factory=list)
    terminal: Dict[str, List[str]] = field(default_factory=dict)
    selects: collections.Counter = field(default_factory=collections.Counter)
    cancels: collections.Counter = field(default_factory=collections.Counter)
    kills: collections.Counter = field(default_factory=collections.Counter)
    restarts: Dict[str, int] = field(default_factory=dict)
    timelines: int = 0
    per_topic: Dict[str, dict] = field(default_factory=dict)
    bags: Dict[str, int] = field(default_factory=dict)
    lost: List[dict] = field(default_factory=list)
    outages: List[tuple] = field(default_factory=list)
    recorder_waits: collections.Counter = field(default_factory=collections.Counter)
    lost_in_outages: List[dict] = field(default_factory=list)

    def as_dict(self) -> dict:
        return {"duration_s": round(self.duration_s, 1), "sent": dict(self.sent),
                "valid_manifests": len(self.valid_manifests),
                "terminal": collections.Counter(",".join(v) or "none" for v in self.terminal.values()),
                "selects": dict(self.selects), "cancels": dict(self.cancels), "kills": dict(self.kills),
                "restarts": self.restarts, "timelines": self.timelines, "bags": self.bags,
                "recorder_outages_s": self.outages, "recorder_waits": dict(self.recorder_waits),
                "lost": self.lost, "lost_in_outages": self.lost_in_outages,
                "per_topic": self.per_topic}


class Soak:
    def __init__(self, u, probe, bag_dir, seed: int):
        self.u, self.probe, self.bag_dir = u, probe, bag_dir
        self.rng = random.Random(seed)
        self.fig = Figures()
        self.seen_at: Dict[str, List[tuple]] = {name: [] for name in T.TOPICS}
        self.seen_wall: Dict[str, List[float]] = {name: [] for name in T.TOPICS}  # time.time() of each
        self.outages: List[list] = []  # [start, end] monotonic
        self._recorder_up = True
        self.t0 = time.monotonic()
        self._deck: List[str] = []
        self._dead_recorder: set = set()
        self._n = 0
        self._pending_selects: Dict[str, float] = {}
        self._pending_cancels: Dict[str, str] = {}
        self._hostile = hostile_documents(self.rng, 400)
        self._action_at = time.monotonic()  # start of the current action (one console session)

    # -- observation --------------------------------------------------------------------
    def spin(self, seconds: float) -> None:
        end = time.monotonic() + seconds
        while True:
            self.probe.executor.spin_once(timeout_sec=0.02)
            now, wall = time.monotonic(), time.time()
            for name, got in self.probe.got.items():
                seen = self.seen_at[name]
                for text in got[len(seen):]:
                    seen.append((now, text))
                    self.seen_wall[name].append(wall)
            self._watch_recorder(now)
            if now >= end:
                return

    def _recorder_readers(self) -> set:
        """Endpoint GIDs of the recorder's readers of /deploy/status (a new process, new GIDs)."""
        return {bytes(i.endpoint_gid) for i in self.probe.node.get_subscriptions_info_by_topic(T.STATUS.name)
                if i.node_name == "recorder"}

    def _watch_recorder(self, now: float) -> None:
        """Close the open outage when a recorder reader the graph did not show at the kill appears:
        a SIGKILLed participant stays in the graph until its lease ends."""
        if self._recorder_up or not self.outages or self.outages[-1][1] is not None:
            return
        if self._recorder_readers() - self._dead_recorder:
            self.outages[-1][1] = now + MATCH_MARGIN_S
            self._recorder_up = True

    def docs(self, topic) -> List[dict]:
        return self.probe.docs(topic.name)

    # -- actions ------------------------------------------------------------------------
    def publish(self, topic, text: str, ack_s: float = 10.0) -> bool:
        """Publish through the probe, counted; whether every reader acknowledged it (a dead
        reader may hold the acknowledgement until its lease ends: not an error here).

        On a console topic the probe first waits for the recorder as a console does
        (``Probe.wait_recorder``), each action being one console session: a recorder report
        received after the action began must show the probe's writer matched."""
        from rclpy.duration import Duration

        if topic.name in CONSOLE_TOPICS:
            start = time.monotonic()
            got = self.probe.wait_recorder(topic, self._action_at, spin_once=lambda s: self.spin(0.0))
            waited = time.monotonic() - start
            w = self.fig.recorder_waits
            w[{None: "no recorder expected", True: "matched", False: "timed out"}[got]] += 1
            w["wait_s_total"] = round(w["wait_s_total"] + waited, 2)
            w["wait_s_max"] = max(w["wait_s_max"], round(waited, 2))
            if waited > 3.0:
                w["waits over 3 s"] += 1
        self.probe.publish(topic, text, ack=False)
        self.fig.sent[topic.name] += 1
        return self.probe.publisher(topic).wait_for_all_acked(Duration(seconds=ack_s))

    def valid_manifest(self) -> None:
        self._n += 1
        mid = f"soak_{self._n}"
        manifest, constraints = scenario(8, self.rng.choice((4, 6, 8, 60)), manifest_id=mid,
                                         seed=self.rng.randrange(1000))
        m, c = texts(manifest, constraints)
        self.publish(T.CONSTRAINTS, c)
        self.publish(T.MANIFEST, m)
        self.fig.valid_manifests.append(mid)

    def hostile(self, n: int) -> None:
        for _ in range(n):
            topic_name, msg = self.rng.choice(self._hostile)
            self.publish(T.TOPICS[topic_name], msg, ack_s=5.0)

    def select(self) -> None:
        plans = self.docs(T.PLAN)
        scheduler = {i.node_name for i in self.probe.node.get_subscriptions_info_by_topic(T.SELECT.name)}
        if not plans or "scheduler" not in scheduler:
            self.fig.selects["skipped (no plan or no scheduler)"] += 1
            return
        rid = f"soak-sel-{self.fig.selects['sent'] + 1}"
        index = self.rng.randrange(len(plans[-1]["plans"]) + 2)  # some past the front
        self.publish(T.SELECT, json.dumps({"schema": "select@2", "run_id": plans[-1]["run_id"],
                                           "plan_index": index, "request_id": rid}))
        self.fig.selects["sent"] += 1
        self._pending_selects[rid] = time.monotonic()

    def cancel(self) -> None:
        statuses = self.docs(T.STATUS)
        ended = {d["run_id"] for d in statuses if d["state"] in ("finished", "aborted")}
        live = [d["run_id"] for d in statuses if d["state"] in ("running", "queued")
                and d["run_id"] not in ended]
        if not live:
            self.fig.cancels["skipped (no live run)"] += 1
            return
        run_id = self.rng.choice(live)
        rid = f"soak-cancel-{self.fig.cancels['sent'] + 1}"
        self.publish(T.CANCEL, json.dumps({"schema": "cancel@1", "run_id": run_id, "request_id": rid}))
        self.fig.cancels["sent"] += 1
        self._pending_cancels[rid] = run_id

    def kill(self) -> None:
        """SIGKILL the next node of a shuffled deck of :data:`KILLABLE` (each is hit in turn)."""
        if not self._deck:
            self._deck = list(KILLABLE)
            self.rng.shuffle(self._deck)
        label = self._deck.pop()
        try:
            pid = self.u.pid(label)
            os.kill(pid, signal.SIGKILL)
        except (AssertionError, ProcessLookupError):
            return
        self.fig.kills[label] += 1
        if label == "recorder":
            self.outages.append([time.monotonic() - FLUSH_PERIOD_S - 0.5, None])
            self._dead_recorder = self._recorder_readers()
            self._recorder_up = False

    # -- the run ------------------------------------------------------------------------
    def run(self, duration_s: float, kill_every_s: float) -> Figures:
        self.t0 = t0 = time.monotonic()
        next_kill = t0 + self.rng.uniform(0.5, 1.5) * kill_every_s
        actions = (self.valid_manifest, self.valid_manifest, self.hostile_burst, self.select, self.cancel)
        while time.monotonic() - t0 < duration_s:
            self._action_at = time.monotonic()
            self.rng.choice(actions)()
            if time.monotonic() >= next_kill:
                self.kill()
                next_kill = time.monotonic() + self.rng.uniform(0.5, 1.5) * kill_every_s
            self.spin(self.rng.uniform(0.3, 1.5))
        self.settle()
        self.fig.duration_s = time.monotonic() - t0
        return self.fig

    def hostile_burst(self) -> None:
        self.hostile(self.rng.randrange(1, 20))

    def _terminal(self) -> Dict[str, List[str]]:
        out = {mid: [] for mid in self.fig.valid_manifests}
        for d in self.docs(T.STATUS):
            mid = d["run_id"].split(".", 1)[0]
            if mid in out and d["state"] in ("finished", "aborted"):
                out[mid].append(d["state"])
        return out

    def settle(self, timeout_s: float = 180.0) -> None:
        """Wait until every valid manifest has a terminal status and the recorder is back."""
        deadline = time.monotonic() + timeout_s
        while time.monotonic() < deadline:
            self.spin(0.5)
            if all(self._terminal().values()) and self._recorder_up:
                break
        self.spin(3.0)  # late answers, the recorder's last flush

    # -- figures ------------------------------------------------------------------------
    def finish(self) -> Figures:
        """After ``up`` stopped: answers, restarts, bags against the probe."""
        from deploy_planner.recording import read_truncated

        fig = self.fig
        fig.terminal = self._terminal()
        fig.outages = [(round(a - self.t0, 2), None if b is None else round(b - self.t0, 2)) for a, b in self.outages]
        timelines = self.docs(T.TIMELINE)
        fig.timelines = len(timelines)
        errors = self.docs(T.ERRORS)
        answered = {d.get("request_id") for d in timelines} | {d.get("request_id") for d in errors}
        for rid in self._pending_selects:
            fig.selects["answered" if rid in answered else "unanswered"] += 1
        statuses = self.docs(T.STATUS)
        rejected = {d.get("request_id") for d in errors}
        for rid, run_id in self._pending_cancels.items():
            if rid in rejected:
                fig.cancels["rejected"] += 1
            elif any(d["run_id"] == run_id and d["state"] == "aborted" for d in statuses):
                fig.cancels["aborted"] += 1
            elif any(d["run_id"] == run_id and d["state"] == "finished" for d in statuses):
                fig.cancels["finished before the cancel took effect"] += 1
            else:
                fig.cancels["unanswered"] += 1
        log = self.u.log()
        import re
        fig.restarts = dict(collections.Counter(re.findall(r"restarted (\S+) \(restart", log)))
        in_bags: Dict[str, collections.Counter] = collections.defaultdict(collections.Counter)
        stamps: Dict[tuple, List[float]] = collections.defaultdict(list)  # (topic, text) -> log times [s]
        paths = sorted(self.bag_dir.glob("**/*.mcap"))
        reported: Dict[str, int] = collections.Counter()
        for path in paths:
            messages = read_truncated(path)
            fig.bags[path.name] = len(messages)
            for m in messages:
                in_bags[m.topic][m.text] += 1
                stamps[(m.topic, m.text)].append(m.stamp_ns * 1e-9)
            for topic, n in _reported_losses(path).items():
                reported[topic] += n
        for name, seen in self.seen_at.items():
            copies = collections.defaultdict(list)  # text -> [(wall, monotonic)] as the probe saw them
            for (at, text), wall in zip(seen, self.seen_wall[name]):
                copies[text].append((wall, at))
            outage = other = 0
            for text, seen_copies in copies.items():
                for at in _unrecorded(seen_copies, stamps.get((name, text), [])):
                    entry = {"topic": name, "seen_s": round(at - self.t0, 2), "text": text[:120]}
                    if any(a <= at <= (b if b is not None else float("inf")) for a, b in self.outages):
                        outage += 1
                        fig.lost_in_outages.append(entry)
                    else:
                        other += 1
                        fig.lost.append(entry)
            fig.per_topic[name] = {"seen": len(seen), "in_bags": sum(in_bags[name].values()),
                                   "missing_in_recorder_outage": outage, "missing_otherwise": other,
                                   "reported_by_recorder": reported[name]}
        return fig


#: How a bag copy of a message pairs with a copy the probe received [s]: the probe sees a
#: message only when it spins, up to PROBE_LAG_S after the recorder got it (it blocks in
#: wait_for_all_acked while a killed reader holds acknowledgements); the recorder gets it at
#: most SAME_COPY_S after the probe; a restarted recorder may get it again, up to REDELIVERY_S
#: later, from the writer's kept history.
PROBE_LAG_S = 15.0
SAME_COPY_S = 1.0
REDELIVERY_S = 30.0


def _unrecorded(seen: List[tuple], stamps: List[float]) -> List[float]:
    """Monotonic times of the copies of one text (``seen``: (wall, monotonic) as the probe
    received them) that no bag copy (``stamps``: log times, wall clock [s]) accounts for. The
    same text is often sent several times (hostile documents are drawn with replacement), so
    counting copies alone cannot tell which one is missing: each probe copy, in time order, takes
    the nearest free bag copy from PROBE_LAG_S before to SAME_COPY_S after it, then those left the
    earliest up to REDELIVERY_S after, then any bag copy left the nearest (the count of missing
    copies is always the count difference)."""
    free = sorted(stamps)
    passes = ((PROBE_LAG_S, SAME_COPY_S, "nearest"), (PROBE_LAG_S, REDELIVERY_S, "earliest"),
              (float("inf"), float("inf"), "nearest"))
    left = sorted(seen)
    for before, after, how in passes:
        still = []
        for wall, at in left:
            fit = [r for r in free if wall - before <= r <= wall + after]
            if fit:
                free.remove(min(fit, key=lambda r: abs(r - wall)) if how == "nearest" else min(fit))
            else:
                still.append((wall, at))
        left = still
    return [at for _, at in left]


def _reported_losses(path) -> Dict[str, int]:
    """Per topic, what a closed bag's recorder reported it could not record: messages lost
    (sequence gaps, DDS message-lost events) and messages a writer published before its first
    one reached the recorder (bag metadata custom_data; a killed recorder's bag has none)."""
    from deploy_planner.recording import BagReader

    try:
        with BagReader(path) as reader:
            meta = reader.metadata() or {}
    except Exception:  # noqa: BLE001 - a killed bag has no summary to read (BagError and others)
        return {}
    custom = meta.get("custom_data") or {}
    out: Dict[str, int] = collections.Counter()
    for key in ("messages_lost_by_topic", "messages_before_match_by_topic"):
        for topic, n in json.loads(custom.get(key) or "{}").items():
            out[topic] += int(n)
    return out


def run_soak(up, probe, tmp_path, duration_s: float, kill_every_s: float, seed: int = 20261221) -> Figures:
    bag_dir = tmp_path / "soak_bags"
    u = up("--evaluators", "2", "--bag-dir", str(bag_dir), "--respawn-delay", "0.5", "--max-restarts", "100",
           "-p", "planner:eval_timeout_s:=1.0", "-p", "planner:evaluator_wait_s:=10.0",
           "-p", f"recorder:flush_period_s:={FLUSH_PERIOD_S}")
    probe.wait_readers(T.MANIFEST, ["planner", "scheduler", "evaluator_1", "evaluator_2", "recorder"], 90)
    probe.wait_writers(T.EVAL_RESULT, ["evaluator_1", "evaluator_2"], 30)
    soak = Soak(u, probe, bag_dir, seed)
    soak.spin(1.0)
    soak.run(duration_s, kill_every_s)
    assert u.proc.poll() is None, "deploy-ops up stopped during the soak:\n" + u.log()[-5000:]
    assert u.stop() == 0
    return soak.finish()
