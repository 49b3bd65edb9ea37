"""Transfer evaluator node: stateless batch evaluation for the planner.

It holds the recent manifests and constraints (from their latched topics, by
digest) and answers the eval_request batches addressed to it (request id
``...@<its node name>`` or ``...@*``) with eval_result@1 costs, computed by
:func:`deploy_planner.nodes.remote.evaluate_rows` (the kernels of offline
planning). The problem of a request is found from its run id
(``<manifest id>.<manifest digest><constraints digest>.<n>``). Requests are read
by a thread of their own, outside the executor (:mod:`.direct`). A request whose
run's problem is already built is answered in that thread (no hand-off between
threads on the round trip); one that must wait for its documents or for the
problem to be built, and every request before the kernels are warm, goes to a
worker thread, so that the reader goes on while the executor takes the documents
the worker waits for. Several evaluators share a run (the planner splits each batch,
docs/operations.md). Give each instance a distinct node name
(``--ros-args -r __node:=evaluator_2``).

Latency (docs/operations.md, "Evaluation protocol"): the worker first loads the
kernels (``warm_up``), and builds a run's problem as soon as its manifest arrives,
so that the first batch of a run costs what every other batch costs. Readiness
and counters go to /diagnostics (message ``ready`` once warm).
"""
from __future__ import annotations

import collections
import dataclasses
import queue
import threading
import time
from typing import Optional

from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue
from rclpy.node import Node
from rclpy.subscription_content_filter_options import ContentFilterOptions

import msg_adapters
from msg_adapters import topics as T
from msg_adapters._tree import MAX_DOCUMENT_CHARS

from ..routing.problem import DeploymentProblem
from . import remote
from ..model import Constraints
from .direct import DirectReader
from ._common import (INPUT_DEPTH, decode, declare, digest, parse_run_id, publish, publish_diagnostics, publish_error,
                      publisher, qos, run, subscribe, text_of, warm_up_logged)

#: Fast DDS matches a filter's string field on its first 255 bytes only (its filter values are
#: 255-character strings): the request id must end there.
FILTER_WINDOW = 255
#: Longest node name for which it does (test/nodes/test_evaluator.py checks the longest run id).
FILTER_MAX_NAME = 64


def request_filter(name: str) -> Optional[ContentFilterOptions]:
    """DDS content filter of the requests addressed to evaluator ``name`` or to any (``@*``),
    on EvalRequest's ``request_id``; None (no filter) for a name longer than
    :data:`FILTER_MAX_NAME`.

    The planner's request ids end in ``@<evaluator>`` or ``@*`` within :data:`FILTER_WINDOW`
    bytes. Fast DDS's ``LIKE`` takes ``%`` and ``*`` for any run of characters and ``_`` and
    ``?`` for one (no escape), so ``@*`` is matched as ``@_`` (which also lets through the
    requests of an evaluator with a one-character name), and ``evaluator_1`` also matches
    ``evaluatorX1``. The filter may thus let through a few requests for others, which
    :meth:`EvaluatorNode._on_request` still skips (counter ``skipped``); it never drops one of
    this node's that the planner sends. Fast DDS filters on the writer's side, so a request
    addressed elsewhere is not sent to this node at all (docs/operations.md, "Evaluation
    protocol").
    """
    if len(name) > FILTER_MAX_NAME:
        return None
    return ContentFilterOptions(filter_expression="request_id LIKE %0 OR request_id LIKE %1",
                                expression_parameters=[f"'%@{name}'", "'%@_'"])


class EvaluatorNode(Node):
    """See the module docstring."""

    def __init__(self, name: str = "evaluator", **kwargs):
        super().__init__(name, **kwargs)
        self.keep = declare(self, "documents_kept", 64, "manifests and constraints held, each")
        self.cache_size = declare(self, "problems_cached", 8, "route problems kept built")
        self.wait_s = declare(self, "document_wait_s", 3.0,
                              "how long a request waits for its manifest/constraints to arrive")
        self.warm = declare(self, "warm_up", True, "load the leg kernels at start, before serving")
        self.workers = declare(self, "workers", 0, "threads per batch for shape-based legs "
                               "(0: the constraints' optimiser.workers, else the machine's cores)")
        self.filter_requests = declare(self, "filter_requests", True,
                                       "ask DDS for only the requests addressed to this node "
                                       "(a content-filtered subscription)")
        self.pub_diag = self.create_publisher(DiagnosticArray, "/diagnostics", 10)
        self.pub_result = publisher(self, T.EVAL_RESULT)
        self.pub_errors = publisher(self, T.ERRORS)
        subscribe(self, T.MANIFEST, self._on_manifest)
        subscribe(self, T.CONSTRAINTS, self._on_constraints)
        subscribe(self, T.EVAL_PROBLEM, self._on_problem, depth=None)
        self._requests = DirectReader(
            self, T.EVAL_REQUEST.msg_class, T.EVAL_REQUEST.name, qos(T.EVAL_REQUEST, INPUT_DEPTH), self._on_request,
            "evaluator-requests",
            content_filter_options=request_filter(self.get_name()) if self.filter_requests else None)
        self.content_filter = self._requests.subscription.is_cft_enabled  # fixed when it is made
        if self.filter_requests and not self.content_filter:
            self.get_logger().warning("requests are not filtered by the middleware (unsupported, or "
                                      f"a node name over {FILTER_MAX_NAME} characters): every request "
                                      "reaches this node, which skips those addressed to others")
        self._docs = threading.Condition()
        self._manifests: "collections.OrderedDict[str, str]" = collections.OrderedDict()
        self._constraints: "collections.OrderedDict[str, str]" = collections.OrderedDict({digest(""): ""})
        self._problems: "collections.OrderedDict[tuple, DeploymentProblem]" = collections.OrderedDict()
        self._jobs: "queue.Queue[Optional[object]]" = queue.Queue()
        self.n_answered = 0
        self.ready = threading.Event()
        self.counters = collections.Counter()
        self.busy_s = 0.0
        self._stats_lock = threading.Lock()  # busy_s, n_answered, rows: reader and worker
        self.warm_up_s = 0.0
        self.create_timer(1.0, self._diagnostics)
        self._worker = threading.Thread(target=self._work, name="evaluator-worker", daemon=True)
        self._worker.start()
        self._requests.start()  # last: its handler uses the state built above

    # -- documents --------------------------------------------------------------------------
    def _store(self, table, text: str) -> Optional[str]:
        """Hold ``text`` under its digest (returned; None for a text too large to decode)."""
        if len(text) > MAX_DOCUMENT_CHARS:  # never decodable: not held (64 of them)
            self.counters["oversized"] += 1
            return None
        key = digest(text)
        with self._docs:
            table[key] = text
            table.move_to_end(key)
            while len(table) > self.keep:
                table.popitem(last=False)
            self._docs.notify_all()
        return key

    def _on_manifest(self, msg) -> None:
        key = self._store(self._manifests, text_of(msg))  # validated when a request needs it
        if key is None:
            return
        with self._docs:
            latest_constraints = next(reversed(self._constraints))
        self._jobs.put(("prepare", (key, latest_constraints)))

    def _on_constraints(self, msg) -> None:
        self._store(self._constraints, text_of(msg))

    def _on_problem(self, msg) -> None:
        """The planner's running run (latched): its documents, as if received on their topics
        (an evaluator started after the console that published them has gone)."""
        try:
            doc = decode(msg, "eval_problem")
        except msg_adapters.DecodeError as exc:
            publish_error(self, self.pub_errors, exc, T.EVAL_PROBLEM.name, msg)
            return
        keys = (self._store(self._manifests, doc.manifest), self._store(self._constraints, doc.constraints))
        if None not in keys:
            self._jobs.put(("prepare", keys))

    @staticmethod
    def _key(run_id: str):
        key = parse_run_id(run_id)
        if key is None:
            raise msg_adapters.DecodeError("$.problem.run_id", f"not a planner run id: {run_id!r}")
        return key

    def _built(self, run_id: str) -> Optional[DeploymentProblem]:
        """The run's problem if it is built already (never waits)."""
        key = self._key(run_id)
        with self._docs:
            problem = self._problems.get(key)
            if problem is not None:
                self._problems.move_to_end(key)
            return problem

    def _problem(self, run_id: str) -> Optional[DeploymentProblem]:
        """The run's problem, built if need be; None if its documents do not arrive in time."""
        key = self._key(run_id)
        deadline = time.monotonic() + self.wait_s
        with self._docs:
            while key[0] not in self._manifests or key[1] not in self._constraints:
                left = deadline - time.monotonic()
                if left <= 0:
                    return None
                self._docs.wait(left)
            if key in self._problems:
                self._problems.move_to_end(key)
                return self._problems[key]
            mtext, ctext = self._manifests[key[0]], self._constraints[key[1]]
        return self._build(key, mtext, ctext)

    def _missing(self, run_id: str) -> str:
        """Which input documents of ``run_id`` this node has not seen (for the log)."""
        key = parse_run_id(run_id)
        with self._docs:
            gone = [f"{what} {d}" for what, d, table in (("manifest", key[0], self._manifests),
                                                         ("constraints", key[1], self._constraints))
                    if d not in table]
            seen = f"; holds manifests {list(self._manifests)}, constraints {list(self._constraints)}"
        return " and ".join(gone) + seen

    def _build(self, key, mtext: str, ctext: str) -> DeploymentProblem:
        manifest = msg_adapters.decode_manifest(mtext)
        constraints = msg_adapters.decode_constraints(ctext) if ctext else Constraints()
        if self.workers > 0:  # this host's threads, whatever the planner's constraints say
            constraints = dataclasses.replace(
                constraints, optimiser={**constraints.optimiser, "workers": int(self.workers)})
        problem = DeploymentProblem.from_manifest(manifest, constraints)
        with self._docs:
            self._problems[key] = problem
            while len(self._problems) > self.cache_size:
                self._problems.popitem(last=False)
        return problem

    # -- requests ---------------------------------------------------------------------------
    def _mine(self, request_id: str) -> bool:
        """Whether this node answers ``request_id`` (addressed to it or to any evaluator)."""
        return remote.request_assignee(request_id) in ("*", self.get_name())

    def _on_request(self, msg) -> None:
        if not self._mine(str(msg.request_id)):
            self.counters["skipped"] += 1
            return  # addressed to another evaluator: skipped without decoding the batch
        if self.ready.is_set():
            self._handle(msg, wait=False)
        else:
            self._jobs.put(msg)

    def _prepare(self, key) -> None:
        """Build the problem of a (manifest, constraints) pair before its first request."""
        with self._docs:
            if key in self._problems or key[0] not in self._manifests or key[1] not in self._constraints:
                return
            mtext, ctext = self._manifests[key[0]], self._constraints[key[1]]
        try:
            self._build(key, mtext, ctext).heuristic()  # also loads the kernels it needs
            self.counters["prepared"] += 1
        except Exception:  # noqa: BLE001 - a bad document is reported when a request names it
            pass

    def _work(self) -> None:
        if self.warm:
            self.warm_up_s = warm_up_logged(self, "serving matters more than warming")
        self.ready.set()
        self._diagnostics()
        while True:
            item = self._jobs.get()
            if item is None:
                return
            if isinstance(item, tuple):  # ("prepare", key); else an EvalRequest message
                self._prepare(item[1])
            else:
                self._handle(item, wait=True)

    def _handle(self, msg, wait: bool) -> None:
        """Serve one request, timed; a bad request becomes one ErrorReport, a failure a log line."""
        t0 = time.perf_counter()
        try:
            self._serve(msg, wait)
        except msg_adapters.DecodeError as exc:
            publish_error(self, self.pub_errors, exc, T.EVAL_REQUEST.name, msg)
        except Exception as exc:  # noqa: BLE001 - one bad batch must not stop the node
            self.get_logger().error(f"evaluation failed: {exc!r}")
        finally:
            with self._stats_lock:
                self.busy_s += time.perf_counter() - t0

    def _serve(self, msg, wait: bool) -> None:
        """Answer a request. Without ``wait`` (the request reader), a request whose
        problem is not built yet is handed to the worker, which waits for its documents
        (and decodes it again: that path is rare)."""
        req = decode(msg, "eval_request")
        if not self._mine(req.request_id):
            return
        problem = self._problem(req.problem.run_id) if wait else self._built(req.problem.run_id)
        if problem is None and not wait:
            self._jobs.put(msg)
            return
        if problem is None:
            self.get_logger().warning(f"request {req.request_id}: {self._missing(req.problem.run_id)} "
                                      f"of run {req.problem.run_id} not received; not answered")
            return
        try:
            F = remote.evaluate_rows(problem, req.as_array())
        except ValueError as exc:
            raise msg_adapters.DecodeError("$.candidates", str(exc)) from None
        res = msg_adapters.EvalResult(request_id=req.request_id, problem=req.problem,
                                      costs=tuple(tuple(c) for c in remote.encode_costs(F)),
                                      evaluator=self.get_name())
        publish(self.pub_result, res)
        with self._stats_lock:
            self.n_answered += 1
            self.counters["rows"] += len(req.candidates)

    def _diagnostics(self) -> None:
        ready = self.ready.is_set()
        st = DiagnosticStatus(level=DiagnosticStatus.OK, name=f"deploy_planner/{self.get_name()}",
                              message="ready" if ready else "warming up", hardware_id="")
        values = {"answered": self.n_answered, "busy_s": f"{self.busy_s:.3f}",
                  "warm_up_s": f"{self.warm_up_s:.3f}", "queued": self._jobs.qsize(),
                  "content_filter": self.content_filter, **self.counters}
        st.values = [KeyValue(key=k, value=str(v)) for k, v in values.items()]
        publish_diagnostics(self, self.pub_diag, st)

    def close(self) -> None:
        self._requests.close()
        self._jobs.put(None)
        self._worker.join(timeout=5.0)


def main(args=None) -> int:
    return run(EvaluatorNode, args)


if __name__ == "__main__":
    raise SystemExit(main())
