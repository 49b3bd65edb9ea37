"""Pareto local search around a front of complete routes (the portfolio's last phase).

The global optimisers (beam, MOPSO, P-ACO, hybrid) find the right release orders early but
leave the leg variables of each front point where their last sample fell: on a front as steep
as seed 000 §5.2.1's (about 10 kg of propellant per day near its fast end) a point 0.3 d off
the best in its neighbourhood is a plan an analyst would call badly converged. This search
refines every front point in place.

Each round takes at most ``max_routes`` routes of the archive (all of them, or the two ends
and the rest by crowding distance), and makes ``neighbours`` children of each:

* a Gaussian step on all leg variables (half the children), or on the variables of one leg
  chosen at random (the others), with standard deviation ``step`` x (upper - lower) per
  variable; the one leg's integer variables move by at least one unit, on all legs they are
  rounded stochastically (up with the probability of the fraction);
* with probability ``order_moves``, the child also swaps two neighbouring satellites of its
  order (a released one with the next, released or not: with n of N released this may bring
  an unreleased satellite in).

All children of a round are evaluated in one batch. The archive keeps the non-dominated
routes, at most ``capacity`` (the most crowded go first, never the two ends). Every route carries its own step: a route whose children put at least one point into
the archive keeps its step (and grows it by 1/``shrink`` up to ``step``), others shrink it
by ``shrink``; children start with their parent's step. The search ends when every route's
step is below ``min_step`` (converged: the portfolio hands its slice back), when the
callback returns False (budget or cancel) or after ``max_rounds``.

This is Pareto local search (Paquete, Chiarandini & Stützle 2004) with the step adaptation
of a (1+lambda) evolution strategy's success rule, not a method of the seeds.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Optional

import numpy as np

from ._common import (Callback, Progress, RouteResult, as_rng, crowding_distance, default_ref_point,
                      distinct_front, front_hypervolume)
from .problem import RouteProblem, leg_count


@dataclass(frozen=True)
class LocalSearchSettings:
    """Settings of :func:`local_search` (module docstring).

    Attributes:
        neighbours: children per route per round (>= 1).
        max_routes: most routes refined per round (>= 2).
        capacity: most routes the archive keeps (>= 2; beyond it the most crowded go, never
            the two ends).
        step: first (and largest) step, a fraction of each leg variable's range (0, 1].
        min_step: the step below which a route counts as converged (> 0).
        shrink: factor applied to a route's step after a round without success (0, 1).
        order_moves: probability that a child also swaps two neighbouring satellites [0, 1].
        max_rounds: most rounds (>= 1).
    """

    neighbours: int = 12
    max_routes: int = 40
    capacity: int = 100
    step: float = 0.05
    min_step: float = 1e-4
    shrink: float = 0.5
    order_moves: float = 0.1
    max_rounds: int = 1_000_000

    def __post_init__(self):
        if self.neighbours < 1 or self.max_routes < 2 or self.max_rounds < 1 or self.capacity < 2:
            raise ValueError("neighbours and max_rounds must be >= 1, max_routes and capacity >= 2")
        if not (0.0 < self.step <= 1.0 and 0.0 < self.min_step and 0.0 < self.shrink < 1.0
                and 0.0 <= self.order_moves <= 1.0):
            raise ValueError("need 0 < step <= 1, min_step > 0, 0 < shrink < 1, 0 <= order_moves <= 1")


class _LocalArchive:
    """Non-dominated routes, each with a step, an id and (for this round's children) the
    index of its parent; duplicates (same released order and legs) dropped, first kept."""

    def __init__(self, orders, legs, F, step: float, n_release: int, capacity: int):
        self.n_release, self.next_id, self.capacity = n_release, 0, capacity
        self.orders = np.zeros((0, orders.shape[1]), np.int64)
        self.legs = np.zeros((0, legs.shape[1]))
        self.F = np.zeros((0, 2))
        self.step = np.zeros(0)
        self.ids = np.zeros(0, np.int64)
        self.origin = np.zeros(0, np.int64)
        self.add(orders, legs, F, np.full(len(F), step), np.full(len(F), -1))

    def key(self, order, legs) -> tuple:
        return tuple(order[:self.n_release]), tuple(np.round(legs, 12))

    def add(self, orders, legs, F, step, origin) -> None:
        """Merge rows (their ``origin``: parent index, -1 for none) and keep the non-dominated."""
        ok = np.isfinite(F).all(axis=1)
        new_ids = self.next_id + np.arange(int(ok.sum()))
        self.next_id += int(ok.sum())
        O = np.vstack([self.orders, orders[ok]])
        L = np.vstack([self.legs, legs[ok]])
        G = np.vstack([self.F, F[ok]])
        S = np.concatenate([self.step, step[ok]])
        ids = np.concatenate([self.ids, new_ids])
        P = np.concatenate([np.full(len(self.step), -1), origin[ok]])
        keep = np.array(distinct_front(O, L, G, self.n_release), dtype=np.int64)
        while keep.size > self.capacity:  # one at a time: a removal changes its neighbours' distance
            keep = np.delete(keep, int(np.argmin(crowding_distance(G[keep]))))
        self.orders, self.legs, self.F, self.step = O[keep], L[keep], G[keep], S[keep]
        self.ids, self.origin = ids[keep], P[keep]


def _children(rng, orders, legs, step, lo, hi, integer, k, n_release, s: LocalSearchSettings):
    """``s.neighbours`` children of every route (module docstring); returns (orders, legs,
    parent index per child)."""
    m, n = orders.shape
    c = s.neighbours
    parent = np.repeat(np.arange(m), c)
    O = orders[parent].copy()
    L = legs[parent].copy()
    if k:
        span = np.tile(hi - lo, n)
        z = rng.standard_normal(L.shape) * (step[parent][:, None] * span)
        one_leg = rng.random(len(parent)) < 0.5
        leg_of_var = np.repeat(np.arange(n), k)
        chosen = rng.integers(0, max(n_release, 1), len(parent))
        z[one_leg] *= (leg_of_var[None, :] == chosen[one_leg, None])
        whole = np.tile(integer, n)
        if whole.any():
            zi = z[:, whole]
            # one leg: its integer variables move by at least one unit; all legs: stochastic
            # rounding (a small step rarely moves an integer variable, never all of them)
            at_least_one = np.sign(zi) * np.maximum(np.abs(np.rint(zi)), 1.0)
            rounded = np.floor(zi + rng.random(zi.shape))
            z[:, whole] = np.where(one_leg[:, None], np.where(zi == 0.0, 0.0, at_least_one), rounded)
        L = np.clip(L + z, np.tile(lo, n), np.tile(hi, n))
    if s.order_moves > 0 and n >= 2:
        swap = np.flatnonzero(rng.random(len(parent)) < s.order_moves)
        at = rng.integers(0, min(n_release, n - 1), swap.size)
        a, b = O[swap, at].copy(), O[swap, at + 1].copy()
        O[swap, at], O[swap, at + 1] = b, a
    return O, L, parent


def local_search(problem: RouteProblem, orders: np.ndarray, legs: np.ndarray, F: np.ndarray,
                 settings: LocalSearchSettings = LocalSearchSettings(), seed=0,
                 callback: Optional[Callback] = None, n_release: Optional[int] = None) -> RouteResult:
    """Refine the routes (``orders`` (m, N), ``legs`` (m, N*k), their objectives ``F`` (m, 2),
    both minimised, e.g. [kg, d]) by Pareto local search (module docstring).

    ``n_release``: satellites a route releases (default N). Returns the final archive sorted
    by F[:, 0], every row a route of the input or found here; ``extra["source"]`` is
    ``"input"`` or ``"local"`` per row, ``extra["rounds"]`` the rounds run, ``extra["ended_by"]``
    ``"converged"``, ``"callback"`` or ``"max_rounds"``.
    """
    rng = as_rng(seed)
    orders = np.asarray(orders, np.int64)
    m, n = orders.shape
    k = leg_count(problem)
    n_release = n if n_release is None else int(n_release)
    legs = np.asarray(legs, float).reshape(m, n * k)
    F = np.asarray(F, float).reshape(m, 2)
    lo, hi = np.asarray(problem.leg_lower, float), np.asarray(problem.leg_upper, float)
    integer = np.asarray(getattr(problem, "leg_integer", np.zeros(k, bool)), bool)
    s = settings
    arch = _LocalArchive(orders, legs, F, s.step, n_release, s.capacity)
    inputs = {arch.key(o, lv) for o, lv in zip(orders, legs)}
    ref = default_ref_point(arch.F) if len(arch.F) else None
    n_eval, rounds, ended = 0, 0, "max_rounds"
    while rounds < s.max_rounds:
        live = np.flatnonzero(arch.step >= s.min_step)
        if not live.size:
            ended = "converged"
            break
        if live.size > s.max_routes:
            d = crowding_distance(arch.F)[live]
            live = live[np.argsort(-d, kind="stable")[:s.max_routes]]
        O, L, parent = _children(rng, arch.orders[live], arch.legs[live], arch.step[live], lo, hi,
                                 integer, k, n_release, s)
        G = np.asarray(problem.evaluate_partial(problem.initial_state(), O, L)[0], float)
        G = np.where(np.isfinite(G).all(axis=1)[:, None], G, np.inf)
        n_eval += len(G)
        rounds += 1
        parent_ids, parent_step = arch.ids[live], arch.step[live]
        arch.add(O, L, G, parent_step[parent], parent)
        won = np.zeros(live.size, bool)
        won[np.unique(arch.origin[arch.origin >= 0])] = True
        arch.origin[:] = -1
        # a parent still in the archive: its step grows (up to s.step) if a child of it entered
        # the archive this round, and shrinks otherwise
        at = {int(i): j for j, i in enumerate(parent_ids)}
        for row, rid in enumerate(arch.ids):
            j = at.get(int(rid))
            if j is not None:
                arch.step[row] = min(parent_step[j] / s.shrink, s.step) if won[j] else parent_step[j] * s.shrink
        if callback is not None:
            hv = front_hypervolume(arch.F, ref)
            snap = (arch.orders.copy(), arch.legs.copy(), arch.F.copy())
            if callback(Progress(rounds, n_eval, len(arch.F), hv, 0, "local",
                                 {"live": int(live.size)}, front=lambda snap=snap: snap)) is False:
                ended = "callback"
                break
    source = ["input" if arch.key(o, lv) in inputs else "local"
              for o, lv in zip(arch.orders, arch.legs)]
    X = np.hstack([arch.orders.astype(float), arch.legs])
    return RouteResult(X, arch.F.copy(), [], n_eval, ended == "callback", ref,
                       {"source": source, "rounds": rounds, "ended_by": ended},
                       orders=arch.orders.copy(), leg_vars=arch.legs.copy(), states=[None] * len(arch.F))
