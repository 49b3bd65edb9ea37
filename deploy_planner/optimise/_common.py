"""Types shared by the optimisers: variable descriptions, progress records, results."""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Callable, Optional, Sequence

import numpy as np

from deploy_planner.routing.pareto import hypervolume_2d, non_dominated

#: ``evaluate(X (n, d) float) -> F (n, 2) float``, both objectives minimised;
#: rows may be inf/nan for failed candidates.
Evaluate = Callable[[np.ndarray], np.ndarray]


@dataclass(frozen=True)
class Variables:
    """Box bounds of the decision variables and which of them are integers.

    ``lower``/``upper`` (d,) are inclusive; integer variables take the
    integer values in ``[ceil(lower), floor(upper)]``.
    """

    lower: np.ndarray
    upper: np.ndarray
    integer: np.ndarray

    def __init__(self, lower, upper, integer=None):
        lo = np.array(lower, dtype=float).reshape(-1)
        hi = np.array(upper, dtype=float).reshape(-1)
        if lo.shape != hi.shape:
            raise ValueError("lower and upper must have the same length")
        if not (np.isfinite(lo).all() and np.isfinite(hi).all()) or (hi < lo).any():
            raise ValueError("bounds must be finite with lower <= upper")
        it = np.zeros(lo.shape, dtype=bool) if integer is None else np.array(integer, dtype=bool).reshape(-1)
        if it.shape != lo.shape:
            raise ValueError("integer mask must have one entry per variable")
        lo = np.where(it, np.ceil(lo), lo)
        hi = np.where(it, np.floor(hi), hi)
        if (hi < lo).any():
            raise ValueError("an integer variable has no integer value within its bounds")
        for name, arr in (("lower", lo), ("upper", hi), ("integer", it)):
            arr.setflags(write=False)
            object.__setattr__(self, name, arr)

    @property
    def dim(self) -> int:
        return int(self.lower.size)

    def clip(self, X: np.ndarray) -> np.ndarray:
        """Clamp to the bounds and round the integer variables (in place-safe copy)."""
        X = np.clip(X, self.lower, self.upper)
        if self.integer.any():
            X[:, self.integer] = np.clip(np.rint(X[:, self.integer]),
                                         self.lower[self.integer], self.upper[self.integer])
        return X

    def sample(self, rng: np.random.Generator, n: int) -> np.ndarray:
        """``n`` points uniform in the box (integers uniform over their values)."""
        X = self.lower + rng.random((n, self.dim)) * (self.upper - self.lower)
        if self.integer.any():
            lo, hi = self.lower[self.integer], self.upper[self.integer]
            X[:, self.integer] = np.floor(lo + rng.random((n, lo.size)) * (hi - lo + 1.0))
            X[:, self.integer] = np.minimum(X[:, self.integer], hi)
        return X

    @staticmethod
    def concat(parts: Sequence["Variables"]) -> "Variables":
        return Variables(np.concatenate([p.lower for p in parts]),
                         np.concatenate([p.upper for p in parts]),
                         np.concatenate([p.integer for p in parts]))


@dataclass(frozen=True)
class Progress:
    """What an optimiser reports after each generation (and stores in its history).

    ``n_evaluations`` and ``n_failed`` are cumulative (failed: a non-finite
    objective). ``hypervolume`` is that of the current front w.r.t. the run's
    reference point, NaN while no reference exists or where the front is of
    partial routes (branch-and-bound levels before the last). ``stage`` names
    the phase (e.g. ``"mopso"``, ``"level 1/2"``, ``"paco"``).

    ``front`` (None while the optimiser holds no complete route, e.g. branch-and-bound levels
    before the last): a function of no argument returning a copy of the current front,
    ``(X, F)`` for :func:`mopso` over its variables, ``(orders, leg_vars, F)`` for the route
    optimisers; meant to be called during the callback (later it returns the front of then).
    """

    generation: int
    n_evaluations: int
    front_size: int
    hypervolume: float
    n_failed: int = 0
    stage: str = ""
    info: dict = field(default_factory=dict)
    front: Optional[Callable[[], tuple]] = field(default=None, compare=False, repr=False)


#: Called after each generation; returning ``False`` cancels the run.
Callback = Callable[[Progress], Optional[bool]]


@dataclass
class Result:
    """Outcome of a run: final front ``X`` (m, d), ``F`` (m, 2), sorted by F[:, 0]."""

    X: np.ndarray
    F: np.ndarray
    history: list
    n_evaluations: int
    cancelled: bool
    ref_point: Optional[np.ndarray]
    extra: dict = field(default_factory=dict)

    @property
    def hypervolume(self) -> float:
        if self.ref_point is None or self.F.shape[0] == 0:
            return 0.0
        return hypervolume_2d(self.F, self.ref_point)


@dataclass
class RouteResult(Result):
    """Front of complete routes: ``orders`` (m, N) satellite indices in release order,
    ``leg_vars`` (m, N*k) per-leg variables in release order, ``states`` the problem's
    opaque end states (one per row), ``X`` = hstack(orders, leg_vars) as floats."""

    orders: np.ndarray = None
    leg_vars: np.ndarray = None
    states: list = None


def sanitise(F, n: int) -> np.ndarray:
    """Objectives as a float (n, 2) array with every non-finite row set to +inf."""
    F = np.array(F, dtype=float, copy=True)
    if F.shape != (n, 2):
        raise ValueError(f"evaluate returned shape {F.shape}, expected ({n}, 2)")
    bad = ~np.isfinite(F).all(axis=1)
    F[bad] = np.inf
    return F


def default_ref_point(F: np.ndarray, margin: float = 0.1) -> Optional[np.ndarray]:
    """Nadir of the finite rows of F pushed out by ``margin`` of the span (None if none)."""
    F = np.asarray(F, dtype=float)
    good = F[np.isfinite(F).all(axis=1)]
    if good.shape[0] == 0:
        return None
    lo, hi = good.min(axis=0), good.max(axis=0)
    span = hi - lo
    pad = np.where(span > 0, margin * span, np.maximum(margin * np.abs(hi), 1.0))
    return hi + pad


def front_hypervolume(F: np.ndarray, ref: Optional[np.ndarray]) -> float:
    if ref is None:
        return float("nan")
    return hypervolume_2d(F, ref) if F.shape[0] else 0.0


def sort_front(F: np.ndarray) -> np.ndarray:
    """Indices of the non-dominated rows of F, ascending in F[:, 0]."""
    return non_dominated(F)


def crowding_distance(F: np.ndarray) -> np.ndarray:
    """Crowding distance (NSGA-II) of the rows of one front F (m, 2); extremes inf."""
    m = F.shape[0]
    d = np.zeros(m)
    if m <= 2:
        return np.full(m, np.inf)
    for c in range(2):
        o = np.argsort(F[:, c], kind="stable")
        span = F[o[-1], c] - F[o[0], c]
        d[o[0]] = d[o[-1]] = np.inf
        if span > 0:
            d[o[1:-1]] += (F[o[2:], c] - F[o[:-2], c]) / span
    return d


def distinct_front(orders: np.ndarray, legs: np.ndarray, F: np.ndarray, n_release: int) -> list:
    """Indices of the non-dominated rows of F (m, 2) that are distinct routes: the first of
    the rows with the same first ``n_release`` satellites and leg variables (to 12 decimals)
    is kept. Ascending in F[:, 0]."""
    keep, seen = [], set()
    for i in (non_dominated(F) if F.shape[0] else []):
        key = (tuple(orders[i, :n_release]), tuple(np.round(legs[i], 12)))
        if key not in seen:
            seen.add(key)
            keep.append(int(i))
    return keep


def child_rng(rng: np.random.Generator) -> np.random.Generator:
    """A new independent generator drawn deterministically from ``rng``."""
    return np.random.default_rng(int(rng.integers(0, 2 ** 63 - 1)))


def as_rng(seed) -> np.random.Generator:
    if isinstance(seed, np.random.Generator):
        return seed
    return np.random.default_rng(seed)
