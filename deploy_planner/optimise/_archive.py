"""External repository of non-dominated solutions with an adaptive hypercube grid.

After Coello, Pulido & Lechuga (2004), section III: the objective space
covered by the repository is divided into ``n_div`` x ``n_div`` hypercubes;
leaders are chosen by roulette wheel over the occupied hypercubes with fitness
``x / count`` (``x = 10`` in the paper), then uniformly within the chosen one;
when the repository is full, members of the most crowded hypercubes are
removed first. The grid is *adaptive*: it is rebuilt from the repository's
current extent at every update (the paper recomputes it whenever a member
falls outside; rebuilding every time is the same grid or a tighter one).

Roulette by cube then uniform member means a member of a cube holding ``c``
members is drawn with probability proportional to ``(x / c) / c``; the
constant ``x`` cancels, so :meth:`Repository.select_leaders` samples members
directly with weights ``1 / c**2``.
"""
from __future__ import annotations

import numpy as np

from deploy_planner.routing.pareto import non_dominated_mask


def grid_cells(F: np.ndarray, n_div: int) -> np.ndarray:
    """Hypercube index of every row of F (m, 2) in the grid spanning F's extent."""
    if F.shape[0] == 0:
        return np.zeros(0, dtype=np.int64)
    lo, hi = F.min(axis=0), F.max(axis=0)
    span = np.where(hi > lo, hi - lo, 1.0)
    b = np.floor((F - lo) / span * n_div).astype(np.int64)
    b = np.clip(b, 0, n_div - 1)
    return b[:, 0] * n_div + b[:, 1]


class Repository:
    """Bounded archive of non-dominated (X, F) pairs (plus optional payloads)."""

    def __init__(self, dim: int, capacity: int, n_div: int = 30):
        if capacity < 1 or n_div < 1:
            raise ValueError("capacity and n_div must be >= 1")
        self.capacity = int(capacity)
        self.n_div = int(n_div)
        self.X = np.zeros((0, dim))
        self.F = np.zeros((0, 2))
        self.payload: list = []
        self.cells = np.zeros(0, dtype=np.int64)

    def __len__(self) -> int:
        return self.F.shape[0]

    def update(self, X: np.ndarray, F: np.ndarray, rng: np.random.Generator, payload=None) -> None:
        """Insert the non-dominated rows of (X, F); drop members they dominate; truncate.

        Non-finite rows are never inserted. Among objective-duplicates the
        member already in the repository is kept.
        """
        if payload is None:
            payload = [None] * F.shape[0]
        allF = np.vstack([self.F, F])
        allX = np.vstack([self.X, X])
        allP = self.payload + list(payload)
        keep = np.flatnonzero(non_dominated_mask(allF))
        self.X, self.F = allX[keep], allF[keep]
        self.payload = [allP[i] for i in keep]
        self.cells = grid_cells(self.F, self.n_div)
        if len(self) > self.capacity:
            self._truncate(rng)

    def _truncate(self, rng: np.random.Generator) -> None:
        cells = self.cells.copy()
        alive = np.ones(len(self), dtype=bool)
        n_remove = len(self) - self.capacity
        for _ in range(n_remove):
            uniq, counts = np.unique(cells[alive], return_counts=True)
            crowded = uniq[counts == counts.max()]
            cube = crowded[rng.integers(crowded.size)]
            members = np.flatnonzero(alive & (cells == cube))
            alive[members[rng.integers(members.size)]] = False
        idx = np.flatnonzero(alive)
        self.X, self.F = self.X[idx], self.F[idx]
        self.payload = [self.payload[i] for i in idx]
        self.cells = grid_cells(self.F, self.n_div)

    def select_leaders(self, rng: np.random.Generator, n: int) -> np.ndarray:
        """Indices (n,) of leaders: roulette on hypercube crowding, uniform within a cube."""
        if len(self) == 0:
            raise ValueError("empty repository")
        _, inverse, counts = np.unique(self.cells, return_inverse=True, return_counts=True)
        w = 1.0 / counts[inverse].astype(float) ** 2
        return rng.choice(len(self), size=n, p=w / w.sum())
