"""Bounding criteria of the branch-and-bound hybrid (seed 000 section 2.2.2, eq. 2.8).

A dominated solution D is *partially dominated*, and survives, when for a
non-dominated solution P

    (f1_D - f1_P) / f1_P < r_perc        (2.8a)
    (f2_D - f2_P) / f2_P < r_perc        (2.8b)

Reading chosen: the seed says "the closest non-dominated solution" and then
describes the kept region as the union of one rectangle (sides r_perc*f1_P,
r_perc*f2_P) per Pareto solution; we implement the rectangle union (D kept
if *some* P satisfies both), which contains the closest-P reading whenever
that one keeps D. Denominators are ``max(|f_P|, 1e-300)``, so objectives are
expected positive (propellant, duration). ``r_perc = 0`` keeps the front only
(``boundingpareto``). Non-finite rows never survive.
"""
from __future__ import annotations

import numpy as np

from deploy_planner.routing.pareto import non_dominated_mask


def bounding(F: np.ndarray, r_perc: float):
    """Survivors of eq. 2.8: returns ``(keep (n,) bool, on_front (n,) bool, slack (n,))``.

    ``slack`` is, for a dominated row, ``min_P max(ratio_1, ratio_2)`` (how far
    inside the nearest rectangle it lies; smaller is closer to the front), and
    ``-inf`` for front rows. Rows sorted by slack put the front first.
    """
    if r_perc < 0:
        raise ValueError("r_perc must be >= 0")
    F = np.asarray(F, dtype=float).reshape(-1, 2)
    n = F.shape[0]
    finite = np.isfinite(F).all(axis=1)
    on_front = non_dominated_mask(F)
    slack = np.full(n, np.inf)
    slack[on_front] = -np.inf
    cand = np.flatnonzero(finite & ~on_front)
    if cand.size and on_front.any():
        P = F[on_front]
        denom = np.maximum(np.abs(P), 1e-300)
        with np.errstate(over="ignore"):  # a front objective of 0: the ratio is +inf (no slack)
            ratios = (F[cand, None, :] - P[None, :, :]) / denom[None, :, :]
        worst = ratios.max(axis=2)          # (n_cand, n_front)
        slack[cand] = worst.min(axis=1)
    keep = on_front | (slack < r_perc)
    return keep, on_front, slack


def pareto_bounding(F: np.ndarray) -> np.ndarray:
    """``boundingpareto``: mask of the non-dominated rows."""
    return non_dominated_mask(F)
