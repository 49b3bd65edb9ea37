"""Constraints as quadratic-loss penalties (seed 000 eqs. 2.9-2.10, seed 001 eq. 11).

For a quantity ``f`` with upper limit ``L`` and penalty factor ``F > 0``::

    lambda(f, L) = max(0, f - L)**2                      (2.9)
    f_penalised  = f + F * lambda(f, L)                   (2.10)

Seed 001 eq. 11 is the same expression applied to the fuel mass and the total
mission time against their maxima (eq. 5). Seed 000 notes that a constraint
may be placed on a variable or on an objective; :func:`penalise` therefore
adds the penalty of any constrained quantity (e.g. the release epoch of one
satellite, seed 000 Table 4.15) to a chosen objective column.

All functions are vectorised over a population (rows). A limit of ``inf``
(or ``None`` in :func:`penalise_objectives`) means "unconstrained". NaN
quantities stay NaN (the optimisers treat non-finite objectives as failed
candidates). The violation amounts are returned alongside so that callers can
mark infeasible plans rather than infer feasibility from penalised values.
"""
from __future__ import annotations

from typing import Sequence

import numpy as np


def violation(f, limit) -> np.ndarray:
    """Amount by which ``f`` exceeds ``limit``: ``max(0, f - L)`` (broadcast); NaN stays NaN."""
    f = np.asarray(f, dtype=float)
    limit = np.asarray(limit, dtype=float)
    with np.errstate(invalid="ignore"):
        excess = f - limit
    # inf - inf (unconstrained infinite quantity) is nan: no violation
    excess = np.where(np.isposinf(limit), np.where(np.isnan(f), np.nan, 0.0), excess)
    return np.where(np.isnan(excess), excess, np.maximum(excess, 0.0))


def quadratic_loss(f, limit) -> np.ndarray:
    """Quadratic loss ``lambda(f, L) = max(0, f - L)**2`` (seed 000 eq. 2.9)."""
    return violation(f, limit) ** 2


def penalised(f, limit, factor) -> np.ndarray:
    """``f + F * lambda(f, L)`` (seed 000 eq. 2.10, seed 001 eq. 11)."""
    factor = np.asarray(factor, dtype=float)
    if np.any(factor < 0):
        raise ValueError("penalty factor must be >= 0")
    return np.asarray(f, dtype=float) + factor * quadratic_loss(f, limit)


def penalise_objectives(F, limits: Sequence[float | None], factors: Sequence[float]):
    """Penalise each objective column by its own limit (seed 001 eq. 5 with eq. 11).

    F: (n, m) objectives; limits: (m,) upper limits (None/inf = none);
    factors: (m,) penalty factors. Returns ``(F_penalised (n, m), violations (n, m))``.
    """
    F = np.asarray(F, dtype=float)
    lim = np.array([np.inf if v is None else float(v) for v in limits], dtype=float)
    fac = np.asarray(factors, dtype=float)
    if F.ndim != 2 or lim.shape != (F.shape[1],) or fac.shape != (F.shape[1],):
        raise ValueError("F must be (n, m) with m limits and m factors")
    return penalised(F, lim, fac), violation(F, lim)


def penalise(F, values, limits, factors, objective) -> tuple[np.ndarray, np.ndarray]:
    """Add the penalties of constrained quantities to chosen objectives.

    F: (n, m) objectives. values: (n, c) constrained quantities (e.g. release
    epochs, mission duration). limits, factors: (c,). objective: (c,) column of
    F that receives the penalty of each quantity. Returns
    ``(F_penalised (n, m), violations (n, c))``; a NaN quantity makes its
    objective NaN.
    """
    F = np.array(F, dtype=float, copy=True)
    values = np.asarray(values, dtype=float)
    if values.ndim == 1:
        values = values[:, None]
    c = values.shape[1]
    limits = np.broadcast_to(np.asarray(limits, dtype=float), (c,))
    factors = np.broadcast_to(np.asarray(factors, dtype=float), (c,))
    objective = np.broadcast_to(np.asarray(objective, dtype=int), (c,))
    if values.shape[0] != F.shape[0]:
        raise ValueError("values and F must have the same number of rows")
    if np.any(factors < 0):
        raise ValueError("penalty factor must be >= 0")
    viol = violation(values, limits)
    loss = viol ** 2
    for j in range(c):
        F[:, objective[j]] += factors[j] * loss[:, j]
    return F, viol


def feasible(violations, tol: float = 0.0) -> np.ndarray:
    """Rows whose every violation is finite and ``<= tol``."""
    v = np.asarray(violations, dtype=float)
    if v.ndim == 1:
        v = v[:, None]
    return np.all(np.isfinite(v) & (v <= tol), axis=1)
