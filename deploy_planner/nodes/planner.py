"""Planner node: manifest + constraints -> Pareto front on /deploy/plan.

Inputs are validated by :mod:`msg_adapters` (a rejection is one error@1 on
/deploy/errors naming the field; the node keeps serving). Each accepted
manifest becomes a *job*; a worker thread runs :func:`deploy_planner.planning.plan`
on one job at a time, so the executor keeps serving callbacks. The optimiser's
batches go through :class:`~deploy_planner.nodes.remote.RemoteProblem` to the
evaluator nodes (/deploy/eval/request, /deploy/eval/result; results are read by
a thread of their own, outside the executor: :mod:`.direct`), or are evaluated
in-process when none answers. Progress goes to /deploy/status, the front to
/deploy/plan (latched), a summary to /diagnostics. While a run goes on, its improving
front goes to /deploy/plan/interim (plan@2, ``final`` false; at most once per
``interim_period_s``), so that an operator can look, select early or cancel; the final
front weakly dominates every interim one (planning.plan merges them).
An optimiser's budget (``optimiser.budget``: wall seconds, evaluations) ends a run
``finished`` with the front found so far; the ETA then counts down the wall budget.

Queue policy (parameter ``on_new_manifest``): ``queue`` plans every manifest in
arrival order; ``cancel_running`` aborts the running run and drops queued jobs
(each gets a status ``aborted``), so only the newest manifest is planned.
An accepted manifest is bound at once to the latest constraints received before it
and gets its run id, announced by a status ``queued``; constraints received later
apply only to the manifests that follow them (no implicit re-plan: publishing the
manifest again plans it with the new constraints).
A cancel@1 on /deploy/cancel (a run id, or ``*``) aborts the running run (its
optimiser stops at the next generation, a wait for evaluators at once) and removes
matching queued runs; a run id neither running nor queued is rejected on
/deploy/errors with the request's id.
Every accepted manifest ends in exactly one terminal status (``finished`` with a
plan, or ``aborted``) or in one error@2.
"""
from __future__ import annotations

import collections
import threading
import time
from dataclasses import dataclass, field
from typing import Optional

from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue
from rclpy.duration import Duration
from rclpy.node import Node

import msg_adapters
from msg_adapters import topics as T
from msg_adapters import typed

from ..model import Constraints, ModelError
from ..planning import optimiser_settings, plan, run_budget
from . import remote
from .direct import DirectReader
from ._common import (INPUT_DEPTH, decode, declare, make_run_id, publish, publish_diagnostics, publish_error, publisher,
                      qos, request_id_of, run, subscribe, text_of, warm_up_logged)

POLICIES = ("queue", "cancel_running")


@dataclass
class Job:
    """An accepted manifest waiting to be planned."""

    manifest_text: str
    manifest: object
    received: float
    constraints_text: Optional[str] = None  # bound when the run starts
    constraints: Optional[Constraints] = None
    run_id: str = ""
    seed: int = 0
    cancel: threading.Event = field(default_factory=threading.Event)


def _budget(constraints: Constraints) -> Optional[int]:
    """Number of progress reports the run will make, when known (for the ETA)."""
    try:
        algo, s = optimiser_settings(constraints.optimiser)
    except ModelError:
        return None
    if algo == "mopso":
        return s.n_generations + 1
    if algo == "paco":
        return s.n_generations * (s.inner.n_generations + 1)
    return None


class PlannerNode(Node):
    """See the module docstring; parameters in docs/operations.md."""

    def __init__(self, name: str = "planner", **kwargs):
        super().__init__(name, **kwargs)
        self.seed = declare(self, "seed", 0, "optimiser seed unless constraints.optimiser.seed is set")
        self.policy = declare(self, "on_new_manifest", "queue",
                              "queue | cancel_running: what a new manifest does to the running run")
        if self.policy not in POLICIES:
            raise ValueError(f"on_new_manifest must be one of {POLICIES}, got {self.policy!r}")
        self.remote_evaluation = declare(self, "remote_evaluation", True,
                                         "send batches to evaluator nodes when any is running")
        self.eval_timeout_s = declare(self, "eval_timeout_s", 5.0,
                                      "re-dispatch a batch chunk unanswered after this many seconds")
        self.local_fallback = declare(self, "local_fallback", True,
                                      "evaluate in-process (with a warning) when no evaluator answers")
        self.evaluator_wait_s = declare(self, "evaluator_wait_s", 0.0,
                                        "at a run's start, wait up to this long for an evaluator")
        self.evaluator_refresh_s = declare(
            self, "evaluator_refresh_s", 0.25, "reuse the graph's list of evaluator nodes for this long "
            "between batches (a re-dispatch always asks the graph again)")
        self.min_chunk = declare(self, "min_chunk", 1, "fewest candidates per evaluator request")
        self.settle_s = declare(self, "settle_s", 0.2, "delay between a manifest and the start of its run "
                                "(its constraints are those received before it)")
        self.status_period_s = declare(self, "status_period_s", 0.1,
                                       "shortest interval between two running status messages")
        self.interim_period_s = declare(self, "interim_period_s", 2.0,
                                        "shortest interval between two interim fronts on "
                                        "/deploy/plan/interim [s]; 0: publish none")
        self.warm = declare(self, "warm_up", True, "load the route kernels at start, before the first run")
        self.warm_up_s = 0.0

        self.pub_plan = publisher(self, T.PLAN)
        self.pub_interim = publisher(self, T.PLAN_INTERIM)
        # deep writer history: the executor's queued statuses of a burst must not push out an
        # unacknowledged terminal status of the worker (keep-last drops the oldest)
        self.pub_status = publisher(self, T.STATUS)
        self.pub_errors = publisher(self, T.ERRORS)
        self.pub_request = publisher(self, T.EVAL_REQUEST)
        self.pub_problem = publisher(self, T.EVAL_PROBLEM)
        self.pub_diag = self.create_publisher(DiagnosticArray, "/diagnostics", 10)
        # constraints first: when both are ready the executor takes them in creation order
        subscribe(self, T.CONSTRAINTS, self._on_constraints)
        subscribe(self, T.MANIFEST, self._on_manifest)
        subscribe(self, T.CANCEL, self._on_cancel)
        self._results = DirectReader(self, T.EVAL_RESULT.msg_class, T.EVAL_RESULT.name, qos(T.EVAL_RESULT, INPUT_DEPTH),
                                     self._on_result, "planner-results")
        self.create_timer(1.0, self._diagnostics)

        self._lock = threading.Lock()
        self._wake = threading.Condition(self._lock)
        self._queue: collections.deque = collections.deque()
        self._running: Optional[Job] = None
        self._last_started: Optional[Job] = None
        self._constraints_text = ""
        self._constraints = Constraints()
        self._n_runs = 0
        self._cancel_requests = {}  # run id -> request id of the cancel@1 that ends it
        self._last_ended = ("", "")  # (run id, terminal state) of the run that ended last
        self._stop = threading.Event()
        self.dispatcher = remote.Dispatcher(
            self._send_request, self._evaluators, self._local_batch,
            timeout_s=self.eval_timeout_s, fallback=self.local_fallback, min_chunk=self.min_chunk,
            warn=lambda text: self.get_logger().warning(text), presence_ttl_s=self.evaluator_refresh_s)
        self._local_problem = None
        self._run_id = ""
        self.counters = collections.Counter()
        self._worker = threading.Thread(target=self._work, name="planner-worker", daemon=True)
        self._worker.start()
        self._results.start()  # last: its handler uses the state built above

    # -- inputs ---------------------------------------------------------------------------
    def _decode_input(self, msg, document: str, topic: str):
        """The decoded document, or None after one ErrorReport naming the field (counted)."""
        try:
            return decode(msg, document)
        except msg_adapters.DecodeError as exc:
            self.counters["rejected"] += 1
            publish_error(self, self.pub_errors, exc, topic, msg)
            return None

    def _on_constraints(self, msg) -> None:
        constraints = self._decode_input(msg, "constraints", T.CONSTRAINTS.name)
        if constraints is None:
            return
        with self._wake:  # for the manifests that follow; queued and running runs keep theirs
            self._constraints_text, self._constraints = text_of(msg), constraints
        self.counters["constraints"] += 1

    def _on_manifest(self, msg) -> None:
        manifest = self._decode_input(msg, "manifest", T.MANIFEST.name)
        if manifest is None:
            return
        self.counters["manifests"] += 1
        job = Job(text_of(msg), manifest, time.monotonic())
        self._bind(job)
        self._status(job.run_id, "queued", 0, 0, 0, None, None)  # before the worker can start it
        self._enqueue(job)

    def _on_cancel(self, msg) -> None:
        """Abort the running run and/or remove queued ones (cancel@1); each ends ``aborted``."""
        try:
            req = decode(msg, "cancel")
        except msg_adapters.DecodeError as exc:
            self.counters["rejected"] += 1
            publish_error(self, self.pub_errors, exc, T.CANCEL.name, msg, request_id=request_id_of(msg))
            return
        every = req.run_id == "*"
        with self._wake:
            removed = [j for j in self._queue if every or j.run_id == req.run_id]
            for job in removed:
                self._queue.remove(job)
            alive = self._running
            if alive is not None and alive.run_id == self._last_ended[0]:
                alive = None  # its terminal status is out; the worker is only tidying up
            running = alive
            if running is not None and (every or running.run_id == req.run_id):
                running.cancel.set()  # the worker reports it aborted
                self.dispatcher.cancel()
            else:
                running = None
            for job in removed + ([running] if running else []):
                self._cancel_requests.setdefault(job.run_id, req.request_id)
            if running is not None:  # under the lock: before the worker's "aborted" (_status)
                publish(self.pub_status, msg_adapters.Status(
                    run_id=running.run_id, state="cancelling", generation=0, evaluations=0, front_size=0,
                    node=self.get_name(), request_id=self._cancel_requests[running.run_id]))
            self._wake.notify_all()
            queued = len(self._queue)
            current = alive.run_id if alive is not None else None
        if running is None and not removed:
            what = "no run is running or queued" if every else f"no running or queued run {req.run_id!r}"
            publish_error(self, self.pub_errors, msg_adapters.DecodeError(
                "$.run_id", f"{what} (running: {current or 'none'}; queued: {queued})"),
                T.CANCEL.name, msg, request_id=req.request_id)
            return
        self.counters["cancelled"] += len(removed) + (running is not None)
        self.get_logger().info(f"cancel {req.request_id}: aborting "
                               f"{[j.run_id for j in ([running] if running else []) + removed]}")
        # the whole answer at once (the console knows then which runs to wait for): the running
        # run's "cancelling" (above; its "aborted" follows from the worker), each queued run's "aborted"
        for job in removed:
            self._status(job.run_id, "aborted", 0, 0, 0, None, None, ack=False)
        self.pub_status.wait_for_all_acked(Duration(seconds=2.0))

    def _enqueue(self, job: Job) -> None:
        dropped = []
        with self._wake:
            if self.policy == "cancel_running":
                dropped = list(self._queue)
                self._queue.clear()
                if self._running is not None:
                    self._running.cancel.set()
                    self.dispatcher.cancel()
            self._queue.append(job)
            self._wake.notify_all()
        for old in dropped:  # executor thread: no waiting for acknowledgements here (bound on arrival)
            self._status(old.run_id, "aborted", 0, 0, 0, None, None, ack=False)

    def _on_result(self, msg) -> None:
        try:
            res = decode(msg, "eval_result")
        except msg_adapters.DecodeError as exc:
            publish_error(self, self.pub_errors, exc, T.EVAL_RESULT.name, msg)
            return
        self.dispatcher.deliver(res.request_id, res.costs, res.evaluator)

    # -- evaluation -----------------------------------------------------------------------
    def _evaluators(self):
        """(name, endpoint GID) of the evaluator nodes: the publishers of /deploy/eval/result.
        The GID tells a restarted evaluator from the one that died under the same name."""
        if not self.remote_evaluation:
            return []
        return [(info.node_name, bytes(info.endpoint_gid))
                for info in self.get_publishers_info_by_topic(T.EVAL_RESULT.name)
                if not info.node_name.startswith("_")]  # _NODE_NAME_UNKNOWN_: its name not known yet

    def _send_request(self, request_id: str, rows) -> None:
        self.pub_request.publish(typed.rows_request_msg(
            request_id, msg_adapters.ProblemRef(run_id=self._run_id, manifest_id=self._manifest_id), rows))

    def _local_batch(self, rows):
        return remote.evaluate_rows(self._local_problem, rows)

    def _wrap(self, problem):
        self._local_problem = problem
        return remote.RemoteProblem(problem, lambda rows: self.dispatcher.evaluate(self._run_id, rows))

    # -- the worker -----------------------------------------------------------------------
    def _bind(self, job: Job) -> None:
        if job.constraints_text is None:
            with self._lock:
                job.constraints_text, job.constraints = self._constraints_text, self._constraints
                self._n_runs += 1
                n = self._n_runs
            job.seed = int(job.constraints.optimiser.get("seed", self.seed))
            job.run_id = make_run_id(job.manifest.id, job.manifest_text, job.constraints_text, n, job.seed)

    def _next_job(self) -> Optional[Job]:
        with self._wake:
            while not self._queue:
                if self._stop.is_set():
                    return None
                self._wake.wait(0.2)
            job = self._queue[0]
        delay = job.received + self.settle_s - time.monotonic()
        if delay > 0 and self._stop.wait(delay):
            return None
        with self._wake:
            if not self._queue or self._queue[0] is not job:
                return self._next_job() if not self._stop.is_set() else None
            self._queue.popleft()
            self._running = job
        with self._lock:
            self._last_started = job
        return job

    def _work(self) -> None:
        if self.warm:
            self.warm_up_s = warm_up_logged(self, "planning matters more than warming")
        while not self._stop.is_set():
            job = self._next_job()
            if job is None:
                return
            try:
                self._run(job)
            except Exception as exc:  # noqa: BLE001 - keep serving; report the run as aborted
                if self._stop.is_set():  # shutting down: not the input's fault
                    self.get_logger().info(f"run {job.run_id} stopped by shutdown ({exc!r})")
                    self._final_status(job, "aborted")
                    continue
                self.get_logger().error(f"run {job.run_id} failed: {exc!r}")
                self._reject(job, "$", f"planning failed: {exc}")
                self._status(job.run_id, "aborted", 0, 0, 0, None, None)
            finally:
                with self._lock:
                    self._running = None

    def _reject(self, job: Job, path: str, reason: str, document: Optional[str] = None) -> None:
        """One error@1 on the input ``document`` ("manifest" or "constraints"; None: by ``path``)."""
        if document is None:
            document = "constraints" if path.startswith(("$.optimiser", "$.max_", "$.propellant",
                                                         "$.penalty")) else "manifest"
        topic = T.CONSTRAINTS.name if document == "constraints" else T.MANIFEST.name
        raw = job.constraints_text if topic == T.CONSTRAINTS.name else job.manifest_text
        path = typed.message_path_of(path, raw, document) if raw else path  # the field of the message
        publish_error(self, self.pub_errors, msg_adapters.DecodeError(path, reason), topic, raw)

    def _run(self, job: Job) -> None:
        self._run_id, self._manifest_id = job.run_id, job.manifest.id
        self.dispatcher.reset()
        # latched: an evaluator (re)started during the run gets the run's documents from here
        publish(self.pub_problem, msg_adapters.EvalProblem(
            run_id=job.run_id, manifest=job.manifest_text, constraints=job.constraints_text or ""))
        if job.cancel.is_set():
            self._status(job.run_id, "aborted", 0, 0, 0, None, None)
            return
        if self.remote_evaluation and self.evaluator_wait_s > 0:
            deadline = time.monotonic() + self.evaluator_wait_s
            while not self._evaluators() and time.monotonic() < deadline and not self._stop.is_set():
                time.sleep(0.05)
        seed = job.seed
        budget = _budget(job.constraints)
        wall_s = run_budget(job.constraints.optimiser).wall_s
        t0 = time.monotonic()
        state = {"last": 0.0, "n": 0, "p": None}

        def progress(p):
            state["n"] += 1
            state["p"] = p
            now = time.monotonic()
            if now - state["last"] >= self.status_period_s:
                state["last"] = now
                eta = None
                if budget:
                    eta = max(0.0, (now - t0) / state["n"] * (budget - state["n"]))
                if wall_s is not None:
                    left = max(0.0, wall_s - (now - t0))
                    eta = left if eta is None else min(eta, left)
                self._status(job.run_id, "running", p.generation, p.n_evaluations, p.front_size,
                             p.hypervolume, eta)
            return not (job.cancel.is_set() or self._stop.is_set())

        def interim(plans, _progress):
            if not (job.cancel.is_set() or self._stop.is_set()):
                publish(self.pub_interim, msg_adapters.PlanSet(
                    run_id=job.run_id, manifest_id=job.manifest.id, plans=plans,
                    body=job.manifest.body, final=False))

        self._status(job.run_id, "running", 0, 0, 0, None, None)
        try:
            plans, info = plan(job.manifest, job.constraints, seed=seed, progress=progress,
                               wrap_problem=self._wrap if self.remote_evaluation else None,
                               on_front=interim if self.interim_period_s > 0 else None,
                               front_period_s=self.interim_period_s)
        except remote.DispatchCancelled:
            p = state["p"]
            self._status(job.run_id, "aborted", 0 if p is None else p.generation,
                         0 if p is None else p.n_evaluations, 0, None, None)
            return
        except ModelError as exc:  # e.g. a constraint wrong for this manifest (planning.check_inputs)
            self._reject(job, "$." + exc.field, exc.reason, exc.document)
            self._status(job.run_id, "aborted", 0, 0, 0, None, None)
            return
        p = state["p"]
        hv = None if p is None else p.hypervolume
        if info.cancelled or job.cancel.is_set():  # also a cancel taken after the last generation:
            # the run was announced "cancelling", so it ends "aborted" (the soak saw it finish)
            self._status(job.run_id, "aborted", 0 if p is None else p.generation, info.n_evaluations,
                         len(plans), hv, None)
            return
        publish(self.pub_plan, msg_adapters.PlanSet(run_id=job.run_id, manifest_id=job.manifest.id,
                                                    plans=plans, body=job.manifest.body))
        if not self.pub_plan.wait_for_all_acked(Duration(seconds=2.0)):
            self.get_logger().warning(f"run {job.run_id}: the plan was not acknowledged by all "
                                      f"{self.pub_plan.get_subscription_count()} readers within 2 s")
        self.counters["plans"] += 1
        self._status(job.run_id, "finished", 0 if p is None else p.generation, info.n_evaluations,
                     len(plans), hv, 0.0)
        self.get_logger().info(f"run {job.run_id}: {len(plans)} plans, {info.n_evaluations} "
                               f"evaluations in {info.wall_time_s:.2f} s")

    def _status(self, run_id, state, generation, evaluations, front_size, hv, eta, ack=True) -> None:
        if hv is not None and not (hv == hv and hv >= 0.0 and hv != float("inf")):
            hv = None
        with self._lock:  # the cancel@1 this status answers, if any (kept until the terminal one)
            terminal = state in ("finished", "aborted")
            if terminal and self._last_ended[0] == run_id:
                return  # one terminal status per run (shutdown may race the worker)
            rid = self._cancel_requests.pop(run_id, None) if terminal else None
            if terminal:
                self._last_ended = (run_id, state)
        st = msg_adapters.Status(run_id=run_id, state=state, generation=int(generation),
                                 evaluations=int(evaluations), front_size=int(front_size),
                                 hypervolume=hv, eta_s=eta, node=self.get_name(), request_id=rid)
        publish(self.pub_status, st)
        if ack and state in ("finished", "aborted"):
            self.pub_status.wait_for_all_acked(Duration(seconds=2.0))

    # -- diagnostics and shutdown -----------------------------------------------------------
    def _diagnostics(self) -> None:
        with self._lock:
            queued, running, (last_run, last_state) = len(self._queue), self._running, self._last_ended
        st = DiagnosticStatus(level=DiagnosticStatus.OK, name=f"deploy_planner/{self.get_name()}",
                              message="running" if running else "idle", hardware_id="")
        values = {"queued": queued, "run_id": running.run_id if running else "",
                  "last_run": last_run, "last_state": last_state,
                  "evaluators": len({n for n, _ in self._evaluators()}), "warm_up_s": f"{self.warm_up_s:.3f}",
                  **self.counters, **self.dispatcher.stats}
        st.values = [KeyValue(key=k, value=str(v)) for k, v in values.items()]
        publish_diagnostics(self, self.pub_diag, st)

    def _final_status(self, job: Job, state: str) -> None:
        """A terminal status at shutdown, never raising (the middleware may be going away)."""
        try:  # every job was bound (has its run id) when it arrived
            self._status(job.run_id, state, 0, 0, 0, None, None)
        except Exception as exc:  # noqa: BLE001 - shutting down
            self.get_logger().warning(f"run {job.run_id}: could not publish its {state} status: {exc!r}")

    def close(self) -> None:
        """Stop the worker (the running run is cancelled at its next generation and ends
        ``aborted``); queued runs end ``aborted`` too."""
        self._stop.set()
        with self._wake:
            if self._running is not None:
                self._running.cancel.set()
            self._wake.notify_all()
        self.dispatcher.cancel()
        self._worker.join(timeout=5.0)
        self._results.close()
        with self._wake:
            queued = list(self._queue)
            self._queue.clear()
            stuck = self._running if self._worker.is_alive() else None
            if stuck is not None and stuck.run_id == self._last_ended[0]:
                stuck = None  # its terminal status is out already
        if stuck is not None:  # a generation evaluated in-process outlasted the join
            self.get_logger().warning(f"run {stuck.run_id}: still computing at shutdown; ended aborted")
            self._final_status(stuck, "aborted")
        for job in queued:
            self._final_status(job, "aborted")


def main(args=None) -> int:
    return run(PlannerNode, args)


if __name__ == "__main__":
    raise SystemExit(main())
