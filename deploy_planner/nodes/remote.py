"""Remote batch evaluation: the plumbing between an optimiser and evaluator nodes (no rclpy here).

The optimisers see a :class:`~deploy_planner.optimise.problem.RouteProblem`
(``evaluate`` for complete routes, ``evaluate_partial`` for blocks after a
prefix state). :class:`RemoteProblem` wraps the in-process
:class:`~deploy_planner.routing.problem.DeploymentProblem` (through the
``wrap_problem`` hook of :func:`deploy_planner.planning.plan`) and sends every
batch to a :class:`Dispatcher`, which splits it into requests for the known
evaluators and waits for their results. Both sides evaluate rows with
:func:`evaluate_rows`, i.e. with the same kernels as offline planning, so the
objectives are bit-identical to in-process evaluation.

Row layout (one candidate row of an eval_request)::

    [prefix state (S values) | order block (r satellite indices) | leg variables (r*k)]

``S`` and ``k`` follow from the manifest and constraints both sides hold, so
``r = (width - S) / (1 + k)``. State entries that JSON cannot carry are mapped
to sentinels (NaN -> -1e300, +inf -> 1e300, -inf -> -1e299; eval_request@2 carries float64
bytes but keeps the rule that every value is finite); no physical state
value comes near them. Costs of failed candidates (any non-finite objective)
travel as ``[-1, -1]`` (real costs are >= 0) and become ``inf`` again.

End states of remote rows are :class:`LazyState` proxies (the optimisers
treat states as opaque): one is only computed, in-process, when the optimiser
hands it back as a prefix (branch-and-bound extending a retained branch).
"""
from __future__ import annotations

import logging
import threading
import time
from dataclasses import dataclass, field
from typing import Callable, Dict, List, Optional, Sequence

import numpy as np

NAN_SENTINEL = -1.0e300
POS_INF_SENTINEL = 1.0e300
NEG_INF_SENTINEL = -1.0e299
FAILED_COST = -1.0

log = logging.getLogger(__name__)


# -- rows ----------------------------------------------------------------------------------

def pack_state(states: np.ndarray) -> np.ndarray:
    """States with NaN/inf replaced by their sentinels (for JSON)."""
    s = np.array(states, dtype=float)
    s[np.isnan(s)] = NAN_SENTINEL
    s[np.isposinf(s)] = POS_INF_SENTINEL
    s[np.isneginf(s)] = NEG_INF_SENTINEL
    return s


def unpack_state(packed: np.ndarray) -> np.ndarray:
    """Inverse of :func:`pack_state`."""
    s = np.array(packed, dtype=float)
    s[s == NAN_SENTINEL] = np.nan
    s[s == POS_INF_SENTINEL] = np.inf
    s[s == NEG_INF_SENTINEL] = -np.inf
    return s


def pack_rows(prefix: np.ndarray, order_block: np.ndarray, leg_vars: np.ndarray) -> np.ndarray:
    """Candidate rows (n, S + r + r*k) of prefix states (n, S) or (S,), blocks and leg variables."""
    order_block = np.atleast_2d(np.asarray(order_block, dtype=np.int64))
    n = order_block.shape[0]
    leg_vars = np.asarray(leg_vars, dtype=float).reshape(n, -1)
    prefix = np.broadcast_to(np.asarray(prefix, dtype=float), (n, np.asarray(prefix).shape[-1]))
    return np.hstack([pack_state(prefix), order_block.astype(float), leg_vars])


def unpack_rows(rows: np.ndarray, state_size: int, k: int):
    """(prefix states (n, S), order block (n, r), leg variables (n, r*k)) of candidate rows."""
    rows = np.atleast_2d(np.asarray(rows, dtype=float))
    width = rows.shape[1] - state_size
    if width <= 0 or width % (1 + k):
        raise ValueError(f"row width {rows.shape[1]} does not fit state size {state_size} "
                         f"and {k} leg variables")
    r = width // (1 + k)
    prefix = unpack_state(rows[:, :state_size])
    block = rows[:, state_size:state_size + r]
    if not np.array_equal(block, np.round(block)) or (block < 0).any():
        raise ValueError("order block entries must be non-negative integers")
    return prefix, block.astype(np.int64), rows[:, state_size + r:]


def evaluate_rows(problem, rows: np.ndarray) -> np.ndarray:
    """Penalised objectives (n, 2) of candidate rows, with the problem's own kernels.

    ``problem`` is a :class:`~deploy_planner.routing.problem.DeploymentProblem`.
    Each distinct prefix state is evaluated as one batch (they are all equal for
    complete routes), in row order, so the result equals in-process evaluation.
    """
    m = problem.model
    prefix, block, legs = unpack_rows(rows, m.layout.size, m.k)
    n = prefix.shape[0]
    F = np.empty((n, 2))
    if n and np.array_equal(prefix, np.broadcast_to(prefix[0], prefix.shape), equal_nan=True):
        F[:] = problem.evaluate_partial(prefix[0], block, legs)[0]
        return F
    for i in range(n):
        F[i] = problem.evaluate_partial(prefix[i], block[i:i + 1], legs[i:i + 1])[0][0]
    return F


def encode_costs(F: np.ndarray) -> List[List[float]]:
    """Cost rows for eval_result@1: failed rows (any non-finite value) as [-1, -1]."""
    F = np.asarray(F, dtype=float).reshape(-1, 2)
    ok = np.isfinite(F).all(axis=1)
    return [[float(a), float(b)] if good else [FAILED_COST, FAILED_COST]
            for (a, b), good in zip(F, ok)]


def decode_costs(costs) -> np.ndarray:
    """Inverse of :func:`encode_costs` (negative rows -> inf)."""
    F = np.asarray(costs, dtype=float).reshape(-1, 2)
    F[(F < 0).any(axis=1)] = np.inf
    return F


# -- the optimiser side ---------------------------------------------------------------------

class LazyState:
    """End state of a remotely evaluated row, computed in-process only when needed."""

    __slots__ = ("_problem", "_prefix", "_block", "_legs", "_value")

    def __init__(self, problem, prefix, block, legs):
        self._problem, self._prefix, self._block, self._legs = problem, prefix, block, legs
        self._value = None

    def value(self) -> np.ndarray:
        if self._value is None:
            prefix = materialise(self._prefix)
            self._value = self._problem.evaluate_partial(prefix, self._block[None, :],
                                                         self._legs[None, :])[1][0]
            self._problem = self._prefix = None
        return self._value


def materialise(state):
    """The array of a state that may be a :class:`LazyState`."""
    return state.value() if isinstance(state, LazyState) else state


class RemoteProblem:
    """A DeploymentProblem whose batches are evaluated by ``batch(rows) -> F`` (module docstring)."""

    def __init__(self, problem, batch: Callable[[np.ndarray], np.ndarray]):
        self.problem = problem
        self.model = problem.model
        self.batch = batch
        self.n_satellites = problem.n_satellites
        self.leg_lower = problem.leg_lower
        self.leg_upper = problem.leg_upper
        self.leg_integer = problem.leg_integer
        self.leg_names = problem.leg_names

    def initial_state(self):
        return self.problem.initial_state()

    def heuristic(self):
        return self.problem.heuristic()

    def evaluate_partial(self, prefix_state, order_block, leg_vars):
        prefix = materialise(prefix_state)
        order_block = np.atleast_2d(np.asarray(order_block, dtype=np.int64))
        n = order_block.shape[0]
        leg_vars = np.asarray(leg_vars, dtype=float).reshape(n, -1) if self.model.k else np.zeros((n, 0))
        F = np.asarray(self.batch(pack_rows(prefix, order_block, leg_vars)), dtype=float).reshape(n, 2)
        states = [LazyState(self.problem, prefix, order_block[i], leg_vars[i]) for i in range(n)]
        return F, states

    def evaluate(self, orders, leg_vars) -> np.ndarray:
        return self.evaluate_partial(self.initial_state(), orders, leg_vars)[0]


# -- dispatching requests to evaluators ----------------------------------------------------

@dataclass(eq=False)
class _Chunk:
    rows: np.ndarray
    ids: List[str] = field(default_factory=list)
    assignee: str = ""
    deadline: float = 0.0
    result: Optional[np.ndarray] = None


class DispatchCancelled(RuntimeError):
    """The batch was abandoned (run cancelled or node shutting down)."""


class Dispatcher:
    """Send batches to evaluators and collect their answers by request id.

    Protocol (docs/operations.md, "Evaluation"): a batch is split into one chunk
    per live evaluator; chunk ``c`` of batch ``b`` goes out as request
    ``<run_id>/<b>.<c>@<evaluator name>`` and only the named evaluator answers it
    (``@*``: any evaluator). The first result per chunk wins, later ones are
    ignored. A chunk unanswered after ``timeout_s`` is re-sent to another live
    evaluator and its assignee is suspected (left out of new assignments until
    it answers again, leaves the graph, comes back as a new process under the same
    name, or ``suspect_ttl_s`` has passed); when no evaluator is left, or none is
    known, the chunk is evaluated by ``local(rows)`` if ``fallback`` is on, else
    the dispatcher waits for evaluators.

    ``send(request_id, rows)`` publishes; ``evaluators()`` lists the evaluators
    present now, as names or as ``(name, incarnation)`` pairs (graph discovery; the
    incarnation is anything that changes when the process behind a name is replaced,
    e.g. its endpoint GID; the answer is reused for ``presence_ttl_s`` seconds between
    batches, a re-dispatch always asks again); ``deliver(...)`` is called with every
    result received (any thread).
    """

    def __init__(self, send: Callable[[str, np.ndarray], None], evaluators: Callable[[], Sequence[str]],
                 local: Callable[[np.ndarray], np.ndarray], timeout_s: float = 5.0,
                 fallback: bool = True, min_chunk: int = 1,
                 warn: Callable[[str], None] = log.warning, poll_s: float = 0.05,
                 presence_ttl_s: float = 0.0, suspect_ttl_s: float = 30.0):
        self.send, self.evaluators, self.local = send, evaluators, local
        self.timeout_s, self.fallback, self.min_chunk = float(timeout_s), bool(fallback), int(min_chunk)
        self.warn, self.poll_s = warn, float(poll_s)
        self.presence_ttl_s, self.suspect_ttl_s = float(presence_ttl_s), float(suspect_ttl_s)
        self._present = (float("-inf"), {})  # (monotonic time of the query, {name: incarnation})
        self._cv = threading.Condition()
        self._pending: Dict[str, _Chunk] = {}
        self._suspects: Dict[str, tuple] = {}  # name -> (monotonic time, incarnation)
        self._seq = 0
        self._cancel = threading.Event()
        self._warned_local = False
        self.stats = {"requests": 0, "results": 0, "duplicates": 0, "redispatched": 0,
                      "local_rows": 0, "remote_rows": 0, "batches": 0, "round_trip_s": 0.0,
                      "last_round_trip_ms": 0.0}

    # evaluator bookkeeping ------------------------------------------------------------
    def _present_now(self, fresh: bool) -> Dict[str, object]:
        asked, present = self._present
        now = time.monotonic()
        if fresh or now - asked >= self.presence_ttl_s:
            present = {}
            for item in self.evaluators():
                name, token = item if isinstance(item, tuple) else (item, None)
                present.setdefault(name, token)
            self._present = (now, present)
        return present

    def live(self, fresh: bool = False) -> List[str]:
        """Evaluators present and not suspected (``fresh``: ask the graph now)."""
        present = self._present_now(fresh)
        now = time.monotonic()
        with self._cv:
            for name, (since, token) in list(self._suspects.items()):
                if (name not in present or present[name] != token
                        or now - since >= self.suspect_ttl_s):
                    del self._suspects[name]
            return [n for n in sorted(present) if n not in self._suspects]

    def _suspect(self, name: str, now: float) -> None:
        """Leave ``name`` out of new assignments (its current incarnation); call under the lock."""
        self._suspects[name] = (now, self._present[1].get(name))

    def cancel(self) -> None:
        """Abandon waits (the running batch raises :class:`DispatchCancelled`)."""
        self._cancel.set()
        with self._cv:
            self._cv.notify_all()

    def reset(self) -> None:
        """Re-arm after :meth:`cancel` (new run)."""
        self._cancel.clear()
        self._warned_local = False
        self._present = (float("-inf"), {})

    def deliver(self, request_id: str, costs, evaluator: str = "") -> bool:
        """A result arrived; True if it was the first answer for its chunk."""
        with self._cv:
            if evaluator:
                self._suspects.pop(evaluator, None)
            chunk = self._pending.get(request_id)
            if chunk is None or chunk.result is not None:
                self.stats["duplicates"] += 1
                return False
            F = decode_costs(costs)
            if F.shape[0] != chunk.rows.shape[0]:
                self.warn(f"result {request_id} from {evaluator or '?'} has {F.shape[0]} rows, "
                          f"expected {chunk.rows.shape[0]}; ignored")
                return False
            chunk.result = F
            for rid in chunk.ids:
                self._pending.pop(rid, None)
            self.stats["results"] += 1
            self._cv.notify_all()
            return True

    # evaluation -------------------------------------------------------------------------
    def _local(self, chunk: _Chunk, why: str) -> None:
        if not self._warned_local:
            self.warn(f"evaluating in-process: {why}")
            self._warned_local = True
        chunk.result = np.asarray(self.local(chunk.rows), dtype=float).reshape(-1, 2)
        self.stats["local_rows"] += chunk.rows.shape[0]

    def _dispatch(self, run_id: str, seq: int, c: int, chunk: _Chunk, who: str) -> None:
        rid = f"{run_id}/{seq}.{c}.{len(chunk.ids)}@{who}"
        with self._cv:
            chunk.ids.append(rid)
            chunk.assignee = who
            chunk.deadline = time.monotonic() + self.timeout_s
            self._pending[rid] = chunk
        self.stats["requests"] += 1
        self.send(rid, chunk.rows)

    def _wait_for_evaluators(self) -> List[str]:
        names = self.live() or self.live(fresh=True)  # none known: ask the graph at once
        while not names and not self.fallback:
            if self._cancel.wait(0.2):
                raise DispatchCancelled("cancelled while waiting for evaluators")
            names = self.live(fresh=True)
        return names

    def evaluate(self, run_id: str, rows: np.ndarray) -> np.ndarray:
        """Objectives (n, 2) of ``rows``, evaluated remotely where possible."""
        if self._cancel.is_set():
            raise DispatchCancelled("cancelled")
        rows = np.atleast_2d(np.asarray(rows, dtype=float))
        n = rows.shape[0]
        names = self._wait_for_evaluators()
        self._seq += 1
        if not names:
            chunk = _Chunk(rows)
            self._local(chunk, "no evaluator node is running")
            return chunk.result
        n_chunks = max(1, min(len(names), n // max(1, self.min_chunk)))
        chunks = [_Chunk(part) for part in np.array_split(rows, n_chunks) if part.shape[0]]
        t0 = time.perf_counter()
        for c, chunk in enumerate(chunks):
            self._dispatch(run_id, self._seq, c, chunk, names[c % len(names)])
        try:
            self._collect(run_id, chunks)
        finally:
            with self._cv:
                for chunk in chunks:
                    for rid in chunk.ids:
                        self._pending.pop(rid, None)
        dt = time.perf_counter() - t0  # send + evaluate remotely + receive, the whole batch
        self.stats["remote_rows"] += n
        self.stats["batches"] += 1
        self.stats["round_trip_s"] += dt
        self.stats["last_round_trip_ms"] = round(dt * 1e3, 3)
        return np.vstack([chunk.result for chunk in chunks])

    def _collect(self, run_id: str, chunks: List[_Chunk]) -> None:
        while True:
            with self._cv:
                if self._cancel.is_set():
                    raise DispatchCancelled("cancelled")
                open_ = [ch for ch in chunks if ch.result is None]
                if not open_:
                    return
                now = time.monotonic()
                late = [ch for ch in open_ if ch.deadline <= now]
                if not late:
                    self._cv.wait(min(ch.deadline for ch in open_) - now + 1e-3)
                    continue
                for ch in late:
                    self._suspect(ch.assignee, now)
            for ch in late:  # outside the lock: discovery and publishing
                self._redispatch(run_id, chunks, ch)

    def _redispatch(self, run_id: str, chunks: List[_Chunk], ch: _Chunk) -> None:
        self.stats["redispatched"] += 1
        names = [n for n in self.live(fresh=True) if n != ch.assignee] or self.live()
        c = chunks.index(ch)
        if names:
            who = names[(c + len(ch.ids)) % len(names)]
            self.warn(f"no answer to {ch.ids[-1]} within {self.timeout_s:g} s; re-sent to {who}")
            self._dispatch(run_id, self._seq, c, ch, who)
        elif self.fallback:
            self._local(ch, f"no evaluator answered {ch.ids[-1]} within {self.timeout_s:g} s")
        else:
            self.warn(f"no answer to {ch.ids[-1]} and no evaluator left; re-sent to any")
            self._dispatch(run_id, self._seq, c, ch, "*")


def request_assignee(request_id: str) -> str:
    """The evaluator a request is addressed to (``*``: any)."""
    head, sep, who = request_id.rpartition("@")
    return who if sep else "*"


__all__ = ["Dispatcher", "DispatchCancelled", "LazyState", "RemoteProblem", "decode_costs",
           "encode_costs", "evaluate_rows", "materialise", "pack_rows", "request_assignee",
           "unpack_rows"]
