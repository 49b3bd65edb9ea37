"""Population-based ant colony (P-ACO) over the release order with a MOPSO inner loop.

Seed 001 sections 3.2-3.3 (Algorithms 1-2), after Guntsch & Middendorf's
P-ACO as implemented by Simoes et al. (GTOC5):

Graph. Node 0 is the vehicle's initial state, node ``i+1`` satellite ``i``.
``tau`` and ``eta`` are (N+1, N): from node ``c`` to satellite ``j``.

Pheromone (rebuilt every generation from the elite, never evaporated)::

    tau(c, j) = tau_min + delta * #{entries j in queue(c)},   delta = (tau_max - tau_min) / k

where ``queue(c)`` is a FIFO of length ``k`` per node: "emptied at the end of
each generation, then re-filled with the new set of non-dominated
solutions". The elite is pushed oldest first, so each node keeps the
successors used by its ``k`` most recent elite tours. ``tau_min`` defaults to
``1/N`` (Simoes' convention of initial rows summing to about 1), ``tau_max`` to 1.

Tour construction (eq. 10): from node ``c`` the next satellite ``j`` among the
unvisited ``S`` is drawn by roulette wheel with
``p(c, j) = tau(c, j)**alpha * eta(c, j)**beta / sum_{z in S} (...)``.
The first satellite is either ``start_node`` or drawn from row 0 (uniform
while the pheromone is flat and ``eta`` is 1, i.e. Algorithm 1's random
start, but learnt afterwards: a choice, see docs).

Inner loop (section 3.3): each ant's tour gets one MOPSO over all ``N*k``
leg variables at once; the swarms of all ants of a generation advance in
lockstep and their particles go to ``evaluate_partial`` in one batch per
inner generation (all start from the initial state). A tour seen before is
warm-started from its previous repository.

One point per tour (eqs. 12-15, :func:`select_tour_point`): from the tour's
MOPSO front the point maximising ``A`` is attributed to the ant.

Elite ("sort(elite, generation)"): the non-dominated set of all attributed
points found so far; the returned front is the final elite. The
non-dominated set of every inner repository point is also returned, in
``extra['archive']`` (it can only dominate or equal the elite).
"""
from __future__ import annotations

from collections import deque
from dataclasses import dataclass, field
from typing import Optional, Sequence

import numpy as np

from deploy_planner.routing.pareto import non_dominated

from ._common import (Callback, Progress, RouteResult, Variables, as_rng, child_rng,
                      default_ref_point, front_hypervolume, sanitise)
from .mopso import MopsoSettings, Swarm
from .problem import RouteProblem, heuristic_matrix, leg_count


def select_tour_point(F: np.ndarray, limits: Sequence[Optional[float]] = (None, None)) -> int:
    """Index of the front point attributed to a tour (seed 001 eqs. 12-15).

    With limits ``(m_max, t_max)`` and objectives ``(m_f, t)``::

        m = (m_max - m_f) / m_max ;  t = (t_max - t) / t_max        (12)
        mt_sum = m + t                                             (13)
        wM = 1 - m / mt_sum ;  wT = 1 - t / mt_sum                 (14)
        A = wM * m + wT * t                                        (15)

    and the point maximising ``A`` is chosen. Eq. 15 prints ``wT x T``; we read
    ``T`` as the time fraction ``t`` of eq. 12. Algebraically
    ``A = 2 m t / (m + t)``, the harmonic mean of the two margins.
    Ambiguities resolved: (i) ``A`` is used as written only where both
    margins are >= 0 (constraints met; ``A = 0`` if both are 0); a point with
    a negative margin ranks below every point meeting both limits, ordered by
    its total normalised violation ``max(0,-m) + max(0,-t)`` (as written, ``A``
    would reward some violating pairs, e.g. m=-0.5, t=0.4 gives A=+4);
    (ii) a missing limit (None) defaults to the largest finite value of that
    objective on the front. Non-finite rows are never chosen unless all are.
    """
    F = np.asarray(F, dtype=float).reshape(-1, 2)
    if F.shape[0] == 0:
        raise ValueError("empty front")
    finite = np.isfinite(F).all(axis=1)
    if not finite.any():
        return 0
    lim = np.empty(2)
    for c in range(2):
        v = limits[c] if limits is not None else None
        lim[c] = F[finite, c].max() if v is None else float(v)
    lim = np.where(np.abs(lim) > 0, lim, 1.0)
    marg = (lim - F) / lim
    m, t = marg[:, 0], marg[:, 1]
    s = m + t
    ok = finite & (m >= 0) & (t >= 0)
    with np.errstate(divide="ignore", invalid="ignore"):
        wM = 1.0 - m / s
        wT = 1.0 - t / s
        A = np.where(s > 0, wM * m + wT * t, 0.0)
    viol = np.maximum(0.0, -m) + np.maximum(0.0, -t)
    # rank: feasible by A (descending), then infeasible by violation (ascending)
    key = np.where(ok, A, -1.0 - viol)
    key = np.where(finite, key, -np.inf)
    return int(np.argmax(key))


@dataclass(frozen=True)
class PacoSettings:
    """P-ACO parameters. ``inner`` is the per-tour MOPSO (population and generations).

    ``limits`` (m_f,max, t_max) feed eqs. 12-15; None entries default as in
    :func:`select_tour_point`.
    """

    n_ants: int = 10
    n_generations: int = 10
    k: int = 5
    alpha: float = 1.0
    beta: float = 1.0
    tau_min: Optional[float] = None
    tau_max: float = 1.0
    inner: MopsoSettings = field(default_factory=lambda: MopsoSettings(n_particles=10, n_generations=10))
    limits: tuple = (None, None)
    start_node: Optional[int] = None
    warm_start: bool = True

    def __post_init__(self):
        if self.n_ants < 1 or self.n_generations < 1 or self.k < 1:
            raise ValueError("n_ants, n_generations and k must be >= 1")
        if self.alpha < 0 or self.beta < 0:
            raise ValueError("alpha and beta must be >= 0")


class Pheromone:
    """Per-node FIFO queues of successors and the pheromone matrix they define."""

    def __init__(self, n: int, k: int, tau_min: Optional[float], tau_max: float):
        self.n, self.k = n, k
        self.tau_min = 1.0 / n if tau_min is None else float(tau_min)
        if not 0 < self.tau_min <= tau_max:
            raise ValueError("need 0 < tau_min <= tau_max")
        self.delta = (tau_max - self.tau_min) / k
        self.queues = [deque(maxlen=k) for _ in range(n + 1)]

    def rebuild(self, tours: Sequence[Sequence[int]]) -> None:
        """Empty every queue and refill it from ``tours`` (oldest first)."""
        for q in self.queues:
            q.clear()
        for tour in tours:
            prev = 0
            for s in tour:
                self.queues[prev].append(int(s))
                prev = int(s) + 1

    def matrix(self) -> np.ndarray:
        tau = np.full((self.n + 1, self.n), self.tau_min)
        for c, q in enumerate(self.queues):
            for j in q:
                tau[c, j] += self.delta
        return tau


def construct_tour(rng: np.random.Generator, tau: np.ndarray, eta: np.ndarray, alpha: float,
                   beta: float, start_node: Optional[int] = None) -> np.ndarray:
    """One ant's tour (N,) by roulette wheel on eq. 10."""
    n = tau.shape[1]
    weight = tau ** alpha * eta ** beta
    visited = np.zeros(n, dtype=bool)
    tour = np.empty(n, dtype=np.int64)
    node = 0
    for pos in range(n):
        if pos == 0 and start_node is not None:
            j = int(start_node)
        else:
            w = np.where(visited, 0.0, weight[node])
            total = w.sum()
            if not total > 0:
                w = (~visited).astype(float)
                total = w.sum()
            j = int(rng.choice(n, p=w / total))
        tour[pos] = j
        visited[j] = True
        node = j + 1
    return tour


@dataclass
class _Member:
    tour: tuple
    legs: np.ndarray
    F: np.ndarray
    state: object
    age: int


def paco(problem: RouteProblem, settings: PacoSettings = PacoSettings(), seed=0, ref_point=None,
         callback: Optional[Callback] = None) -> RouteResult:
    """Run the P-ACO / MOPSO bi-level optimiser; returns the final elite as a route front.

    History: one :class:`Progress` per outer generation (stage ``"paco"``).
    The callback is also called after every inner (lockstep) generation with
    stage ``"paco-inner"`` (not stored in the history), so a run can be
    cancelled within an outer generation; cancelling returns the elite as it
    stands after attributing the ants whose swarms have run so far.
    """
    rng = as_rng(seed)
    n = int(problem.n_satellites)
    k = leg_count(problem)
    if settings.start_node is not None and not 0 <= settings.start_node < n:
        raise ValueError("start_node outside the satellites")
    lo, hi = np.asarray(problem.leg_lower, float), np.asarray(problem.leg_upper, float)
    integer = np.asarray(getattr(problem, "leg_integer", np.zeros(k, bool)), bool)
    legs_var = Variables(np.tile(lo, n), np.tile(hi, n), np.tile(integer, n))
    eta = heuristic_matrix(problem)
    pher = Pheromone(n, settings.k, settings.tau_min, settings.tau_max)
    inner = settings.inner
    state0 = problem.initial_state()
    ref = None if ref_point is None else np.asarray(ref_point, dtype=float)
    elite: list[_Member] = []
    archive_F, archive_O, archive_L = np.zeros((0, 2)), np.zeros((0, n), np.int64), np.zeros((0, n * k))
    warm: dict = {}
    history: list[Progress] = []
    n_eval = n_failed = 0
    cancelled = False
    for g in range(settings.n_generations):
        tau = pher.matrix()
        tours = [construct_tour(rng, tau, eta, settings.alpha, settings.beta, settings.start_node)
                 for _ in range(settings.n_ants)]
        swarms = [Swarm(legs_var, inner, child_rng(rng),
                        x0=warm.get(tuple(t)) if settings.warm_start else None) for t in tours]
        inner_step = 0
        while not swarms[0].done and not cancelled:
            X = [s.ask() for s in swarms]
            orders = np.repeat(np.array(tours), [x.shape[0] for x in X], axis=0)
            F, states = problem.evaluate_partial(state0, orders, np.vstack(X))
            F = sanitise(F, orders.shape[0])
            if len(states) != orders.shape[0]:
                raise ValueError("evaluate_partial must return one end state per row")
            start = 0
            for s, x in zip(swarms, X):
                stop = start + x.shape[0]
                s.tell(F[start:stop], payload=[states[i] for i in range(start, stop)])
                start = stop
            n_eval += orders.shape[0]
            n_failed += int((~np.isfinite(F).all(axis=1)).sum())
            if ref is None:
                ref = default_ref_point(F)
            inner_step += 1
            if callback is not None:
                ef = np.array([m.F for m in elite]).reshape(-1, 2)
                prog = Progress(g, n_eval, len(elite), front_hypervolume(ef, ref), n_failed,
                                "paco-inner", {"inner_generation": inner_step})
                if callback(prog) is False:
                    cancelled = True
        generation = []
        for t, s in zip(tours, swarms):
            rep = s.repository
            if len(rep) == 0:
                continue
            i = select_tour_point(rep.F, settings.limits)
            generation.append(_Member(tuple(int(v) for v in t), rep.X[i].copy(), rep.F[i].copy(),
                                      rep.payload[i], g))
            if settings.warm_start:
                warm[tuple(t)] = rep.X.copy()
            archive_F = np.vstack([archive_F, rep.F])
            archive_O = np.vstack([archive_O, np.repeat(np.array(t)[None, :], len(rep), axis=0)])
            archive_L = np.vstack([archive_L, rep.X])
            keep = non_dominated(archive_F)
            archive_F, archive_O, archive_L = archive_F[keep], archive_O[keep], archive_L[keep]
        elite = _update_elite(elite, generation)
        pher.rebuild([m.tour for m in sorted(elite, key=lambda m: m.age)])
        ef = np.array([m.F for m in elite]).reshape(-1, 2)
        prog = Progress(g, n_eval, len(elite), front_hypervolume(ef, ref), n_failed, "paco",
                        {"distinct_tours": len({tuple(t) for t in tours})},
                        front=lambda a=(archive_O, archive_L, archive_F): (a[0].astype(np.int64), a[1].copy(), a[2].copy()))
        history.append(prog)
        if cancelled or (callback is not None and callback(prog) is False):
            cancelled = True
            break
    return _result(elite, n, k, history, n_eval, n_failed, cancelled, ref,
                   {"orders": archive_O, "leg_vars": archive_L, "F": archive_F}, pher.matrix())


def _update_elite(elite: list, generation: list) -> list:
    """Non-dominated set of elite + generation (older members win ties)."""
    pool = elite + generation
    if not pool:
        return []
    F = np.array([m.F for m in pool])
    return [pool[i] for i in non_dominated(F)]


def _result(elite, n, k, history, n_eval, n_failed, cancelled, ref, archive, tau) -> RouteResult:
    m = len(elite)
    orders = np.array([e.tour for e in elite], dtype=np.int64).reshape(m, n)
    legs = np.array([e.legs for e in elite], dtype=float).reshape(m, n * k)
    F = np.array([e.F for e in elite], dtype=float).reshape(m, 2)
    return RouteResult(np.hstack([orders.astype(float), legs]), F, history, n_eval, cancelled, ref,
                       {"n_failed": n_failed, "archive": archive, "pheromone": tau},
                       orders=orders, leg_vars=legs, states=[e.state for e in elite])
