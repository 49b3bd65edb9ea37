"""Pareto utilities for two minimised objectives (propellant, duration)."""
import numpy as np


def non_dominated_mask(f: np.ndarray) -> np.ndarray:
    """Mask of the non-dominated rows of f (n, 2), both objectives minimised.

    A row is dominated when another is no worse in both objectives and better
    in at least one; exact duplicates keep their first occurrence only; rows
    with a non-finite objective are never kept. O(n log n): sort by (f0, f1)
    and keep the rows whose f1 beats every f1 before them.
    """
    f = np.asarray(f, dtype=float).reshape(-1, 2)
    mask = np.zeros(f.shape[0], dtype=bool)
    finite = np.flatnonzero(np.isfinite(f).all(axis=1))
    if finite.size == 0:
        return mask
    g = f[finite]
    order = np.lexsort((g[:, 1], g[:, 0]))
    f1 = g[order, 1]
    best_before = np.concatenate(([np.inf], np.minimum.accumulate(f1)[:-1]))
    mask[finite[order[f1 < best_before]]] = True
    return mask


def non_dominated(f: np.ndarray) -> np.ndarray:
    """Indices of the non-dominated rows of f (n, 2), sorted by the first objective."""
    f = np.asarray(f, dtype=float).reshape(-1, 2)
    idx = np.flatnonzero(non_dominated_mask(f))
    return idx[np.argsort(f[idx, 0], kind="stable")]


def hypervolume_2d(f: np.ndarray, ref) -> float:
    """Exact hypervolume dominated by the points f (n, 2) up to the reference point ref.

    Points not strictly better than ref in both objectives contribute nothing.
    """
    f = np.asarray(f, dtype=float).reshape(-1, 2)
    r0, r1 = float(ref[0]), float(ref[1])
    f = f[(f[:, 0] < r0) & (f[:, 1] < r1)]
    if f.shape[0] == 0:
        return 0.0
    front = f[non_dominated(f)]
    hv = 0.0
    prev1 = r1
    for x0, x1 in front:  # ascending f0, descending f1
        hv += (r0 - x0) * (prev1 - x1)
        prev1 = x1
    return float(hv)


def knee_point(f: np.ndarray) -> int:
    """Index (into f) of the knee of the front of f: the non-dominated point
    farthest from the line joining the two extreme points, in objectives
    normalised to [0, 1] over the front."""
    f = np.asarray(f, dtype=float).reshape(-1, 2)
    idx = non_dominated(f)
    if idx.size <= 2:
        return int(idx[0])
    p = f[idx]
    lo, hi = p.min(axis=0), p.max(axis=0)
    span = np.where(hi > lo, hi - lo, 1.0)
    q = (p - lo) / span
    a, b = q[0], q[-1]
    d = b - a
    dist = np.abs(d[0] * (q[:, 1] - a[1]) - d[1] * (q[:, 0] - a[0])) / np.hypot(*d)
    return int(idx[int(np.argmax(dist))])
