"""Branch-and-bound based heuristic (seed 000 section 2.2.2, Algorithm 1).

The route of N satellites is built in ``N_iter = ceil(N / r)`` iterations
(eq. 2.4); the last one takes the remainder. At iteration ``j`` every
surviving branch (a partial route: order so far ``h``, leg variables so far,
cumulative objectives, opaque vehicle state) is *branched*: one MOPSO
(:class:`~deploy_planner.optimise.mopso.Swarm`) optimises the next block over

* the k-permutations of ``r_j`` satellites among the remaining ones
  (``exclude(x0, h)``; eqs. 2.5-2.6, encoded by
  :class:`~deploy_planner.optimise.encoding.BlockEncoding`), and
* the ``r_j * k`` leg variables of those legs,

evaluated through :meth:`RouteProblem.evaluate_partial` from the branch's
state. All swarms of an iteration advance in lockstep, one generation at a
time, so that progress and cancellation have generation granularity.

Bounding (eq. 2.8, :mod:`.bounding`): every distinct candidate a branch's
swarm evaluated is a potential child; the branch keeps its front and its
partially dominated solutions ("the heuristic algorithm only gives as output
the solutions which respect the bounding criteria"), then the union of all
branches of the iteration is bounded again. After the last iteration only
the non-dominated complete routes are kept (``boundingpareto``).

Additions (not in the seed), documented in ``docs/optimisers.md``:
``max_branches`` caps the survivors of an iteration (front first, then the
partially dominated by increasing slack; a front larger than the cap is thinned
evenly along the first objective) so that the cost stays bounded for large
N; ``None`` disables it.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field, replace
from typing import Any, Optional, Sequence

import numpy as np

from deploy_planner.routing.pareto import non_dominated

from ._common import (Callback, Progress, RouteResult, as_rng, child_rng, default_ref_point,
                      front_hypervolume, sanitise)
from .bounding import bounding, pareto_bounding
from .encoding import BlockEncoding
from .mopso import MopsoSettings, Swarm
from .problem import RouteProblem, leg_count


@dataclass(frozen=True)
class BranchAndBoundSettings:
    """Parameters; the per-iteration lists reuse their last entry for later iterations.

    Defaults follow seed 000 Table 4.17 (N_p = 10, 5; M_gen = 20, 10) with r = 3.
    ``mopso`` gives the remaining swarm parameters (its n_particles and
    n_generations are replaced by the per-iteration values).
    """

    r: int = 3
    n_particles: Sequence[int] = (10, 5)
    n_generations: Sequence[int] = (20, 10)
    r_perc: float = 0.05
    max_branches: Optional[int] = 64
    mopso: MopsoSettings = field(default_factory=MopsoSettings)
    #: leg-variable draws per partial branch when a run stopped before its last level
    #: completes its branches (>= 1)
    completion_samples: int = 8

    def __post_init__(self):
        if self.r < 1:
            raise ValueError("r must be >= 1")
        if self.completion_samples < 1:
            raise ValueError("completion_samples must be >= 1")
        if self.max_branches is not None and self.max_branches < 1:
            raise ValueError("max_branches must be >= 1 or None")

    def for_iteration(self, j: int) -> MopsoSettings:
        npart = list(self.n_particles)
        ngen = list(self.n_generations)
        return replace(self.mopso, n_particles=int(npart[min(j, len(npart) - 1)]),
                       n_generations=int(ngen[min(j, len(ngen) - 1)]))


@dataclass
class Branch:
    """A partial route: release order so far, its leg variables, cumulative F, end state."""

    order: tuple
    leg_vars: np.ndarray
    F: np.ndarray
    state: Any


def n_iterations(n: int, r: int) -> int:
    """Seed 000 eq. 2.4."""
    return math.ceil(n / r)


def _unique_rows(X: np.ndarray) -> np.ndarray:
    if X.shape[0] == 0:
        return np.zeros(0, dtype=np.int64)
    _, idx = np.unique(X, axis=0, return_index=True)
    return np.sort(idx)


def _cap(slack: np.ndarray, F: np.ndarray, cap: Optional[int]) -> np.ndarray:
    """Indices to keep (into rows of the survivors), at most ``cap``."""
    n = slack.size
    if cap is None or n <= cap:
        return np.arange(n)
    front = np.flatnonzero(np.isneginf(slack))
    if front.size >= cap:
        front = front[np.argsort(F[front, 0], kind="stable")]
        pick = np.unique(np.round(np.linspace(0, front.size - 1, cap)).astype(int))
        return np.sort(front[pick])
    rest = np.flatnonzero(~np.isneginf(slack))
    rest = rest[np.argsort(slack[rest], kind="stable")][: cap - front.size]
    return np.sort(np.concatenate([front, rest]))


class _Job:
    """One branch being expanded by one swarm."""

    def __init__(self, parent: Branch, enc: BlockEncoding, swarm: Swarm):
        self.parent, self.enc, self.swarm = parent, enc, swarm


def branch_and_bound(problem: RouteProblem, settings: BranchAndBoundSettings = BranchAndBoundSettings(),
                     seed=0, ref_point=None, callback: Optional[Callback] = None) -> RouteResult:
    """Run seed 000 Algorithm 1 on ``problem``; returns the non-dominated complete routes.

    ``ref_point`` (2,): hypervolume reference for complete routes; if None it
    is fixed from the first generation of the last iteration. The history has
    one :class:`Progress` per lockstep generation; its hypervolume is NaN
    during the iterations on partial routes. Cancelling (callback returns
    False) during the last iteration returns the non-dominated complete routes
    evaluated so far; before it, the surviving partial routes (``extra['partial']``)
    completed by the unreleased satellites in index order with leg variables drawn
    uniformly (``completion_samples`` per branch, one batch, not optimised): a run
    stopped early by its budget still returns complete routes.
    """
    rng = as_rng(seed)
    n = int(problem.n_satellites)
    k = leg_count(problem)
    lo, hi = np.asarray(problem.leg_lower, float), np.asarray(problem.leg_upper, float)
    integer = np.asarray(getattr(problem, "leg_integer", np.zeros(k, bool)), bool)
    n_iter = n_iterations(n, settings.r)
    ref = None if ref_point is None else np.asarray(ref_point, dtype=float)
    branches = [Branch((), np.zeros(0), np.zeros(2), problem.initial_state())]
    history: list[Progress] = []
    levels: list[dict] = []
    n_eval = n_failed = 0
    generation = 0
    cancelled = False
    for j in range(n_iter):
        last = j == n_iter - 1
        sw_settings = settings.for_iteration(j)
        jobs = []
        for b in branches:
            remaining = np.array(sorted(set(range(n)) - set(b.order)), dtype=np.int64)
            enc = BlockEncoding(remaining, min(settings.r, remaining.size), lo, hi, integer)
            jobs.append(_Job(b, enc, Swarm(enc.variables, sw_settings, child_rng(rng), keep_all=True)))
        level_eval = 0
        while not all(job.swarm.done for job in jobs):
            gen_F = []
            for job in jobs:
                if job.swarm.done:
                    continue
                X = job.swarm.ask()
                orders, legs = job.enc.decode(X)
                F, states = problem.evaluate_partial(job.parent.state, orders, legs)
                F = sanitise(F, X.shape[0])
                if len(states) != X.shape[0]:
                    raise ValueError("evaluate_partial must return one end state per row")
                job.swarm.tell(F, payload=[states[i] for i in range(X.shape[0])])
                gen_F.append(F)
                n_eval += X.shape[0]
                level_eval += X.shape[0]
                n_failed += int((~np.isfinite(F).all(axis=1)).sum())
            repF = np.vstack([job.swarm.repository.F for job in jobs])
            front = repF[non_dominated(repF)] if repF.shape[0] else repF
            if last and ref is None:
                ref = default_ref_point(np.vstack(gen_F))
            hv = front_hypervolume(front, ref) if last else float("nan")
            prog = Progress(generation, n_eval, int(front.shape[0]), hv, n_failed,
                            f"level {j + 1}/{n_iter}", {"level": j + 1, "branches": len(jobs)},
                            front=(lambda jobs=jobs: _last_level_front(jobs, n, k)) if last else None)
            history.append(prog)
            generation += 1
            if callback is not None and callback(prog) is False:
                cancelled = True
                break
        children = _bound_level(jobs, settings, last, k)
        levels.append({"level": j + 1, "branches": len(jobs), "survivors": len(children),
                       "evaluations": level_eval})
        if cancelled and not last:
            done, n_done = _complete(problem, children or branches, n, k, lo, hi, integer, rng,
                                     settings.completion_samples)
            return _result(problem, done, history, n_eval + n_done, n_failed, True, ref, levels, k,
                           partial=children)
        branches = children
    return _result(problem, branches, history, n_eval, n_failed, cancelled, ref, levels, k)


def _complete(problem, branches, n: int, k: int, lo, hi, integer, rng, samples: int):
    """(complete branches, evaluations): each partial branch extended by its unreleased
    satellites in index order, ``samples`` uniform draws of their leg variables, in one call
    per branch; the non-dominated ones are kept by :func:`_result`."""
    from ._common import Variables

    out, n_eval = [], 0
    for b in branches:
        rest = np.array(sorted(set(range(n)) - set(b.order)), dtype=np.int64)
        if rest.size == 0:
            out.append(b)
            continue
        m = samples if k else 1
        legs = Variables(np.tile(lo, rest.size), np.tile(hi, rest.size), np.tile(integer, rest.size)
                         ).sample(rng, m) if k else np.zeros((m, 0))
        F, states = problem.evaluate_partial(b.state, np.repeat(rest[None, :], m, axis=0), legs)
        F = sanitise(F, m)
        n_eval += m
        for i in np.flatnonzero(np.isfinite(F).all(axis=1)):
            out.append(Branch(b.order + tuple(int(x) for x in rest), np.concatenate([b.leg_vars, legs[i]]),
                              F[i].copy(), states[i]))
    return out, n_eval


def _last_level_front(jobs, n: int, k: int):
    """(orders (m, n), leg_vars (m, n k), F (m, 2)): the non-dominated complete routes of the
    last level's repositories so far (each job's block completes its parent's route)."""
    orders, legs, F = [np.zeros((0, n), np.int64)], [np.zeros((0, n * k))], [np.zeros((0, 2))]
    for job in jobs:
        rep = job.swarm.repository
        if len(rep) == 0:
            continue
        o, lv = job.enc.decode(rep.X)
        parent = job.parent
        orders.append(np.hstack([np.broadcast_to(np.array(parent.order, np.int64), (o.shape[0], len(parent.order))), o]))
        legs.append(np.hstack([np.broadcast_to(parent.leg_vars, (o.shape[0], parent.leg_vars.size)), lv]))
        F.append(rep.F)
    orders, legs, F = np.vstack(orders), np.vstack(legs), np.vstack(F)
    keep = non_dominated(F) if F.shape[0] else np.zeros(0, np.int64)
    return orders[keep], legs[keep], F[keep]


def _bound_level(jobs, settings: BranchAndBoundSettings, last: bool, k: int) -> list:
    """Branch-wise then level-wise bounding; returns the child branches."""
    cand_parent, cand_X, cand_F, cand_P, cand_job = [], [], [], [], []
    for ji, job in enumerate(jobs):
        X, F, P = job.swarm.evaluated()
        if X.shape[0] == 0:
            continue
        uniq = _unique_rows(X)
        X, F = X[uniq], F[uniq]
        P = [P[i] for i in uniq]
        keep = pareto_bounding(F) if last else bounding(F, settings.r_perc)[0]
        idx = np.flatnonzero(keep)
        cand_X.extend(X[i] for i in idx)
        cand_F.append(F[idx])
        cand_P.extend(P[i] for i in idx)
        cand_job.extend([ji] * idx.size)
    if not cand_F:
        return []
    F = np.vstack(cand_F)
    if last:
        keep = pareto_bounding(F)
        slack = np.where(keep, -np.inf, np.inf)
    else:
        keep, _, slack = bounding(F, settings.r_perc)
    idx = np.flatnonzero(keep)
    idx = idx[_cap(slack[idx], F[idx], None if last else settings.max_branches)]
    children = []
    for i in idx:
        job = jobs[cand_job[i]]
        orders, legs = job.enc.decode(cand_X[i][None, :])
        parent = job.parent
        children.append(Branch(parent.order + tuple(int(s) for s in orders[0]),
                               np.concatenate([parent.leg_vars, legs[0]]), F[i].copy(), cand_P[i]))
    return children


def _result(problem, branches, history, n_eval, n_failed, cancelled, ref, levels, k,
            partial=None) -> RouteResult:
    n = int(problem.n_satellites)
    complete = [b for b in branches if len(b.order) == n]
    if complete:
        F = np.vstack([b.F for b in complete])
        idx = non_dominated(F)
        complete = [complete[i] for i in idx]
    m = len(complete)
    orders = np.array([b.order for b in complete], dtype=np.int64).reshape(m, n)
    legs = np.array([b.leg_vars for b in complete], dtype=float).reshape(m, n * k)
    F = np.array([b.F for b in complete], dtype=float).reshape(m, 2)
    extra = {"n_failed": n_failed, "levels": levels}
    if partial is not None:
        extra["partial"] = partial
    return RouteResult(np.hstack([orders.astype(float), legs]), F, history, n_eval, cancelled, ref,
                       extra, orders=orders, leg_vars=legs, states=[b.state for b in complete])
