"""Run budgets in wall time and route evaluations, checked between an optimiser's batches.

Every optimiser reports a :class:`~deploy_planner.optimise.Progress` after each batch it
evaluates (a generation, a beam level, a polishing generation) and stops when its callback
returns False, keeping the best archive it has. :class:`BudgetGuard` wraps a progress
callback so that it also returns False once the budget is spent: a run thus overshoots its
budget by at most the one batch that was being evaluated when it ran out.
"""
from __future__ import annotations

import time
from dataclasses import dataclass
from typing import Callable, Optional

from ._common import Callback, Progress


@dataclass(frozen=True)
class Budget:
    """Most wall time [s] and most route evaluations of one run; None: no limit of that kind."""

    wall_s: Optional[float] = None
    evaluations: Optional[int] = None

    def __post_init__(self):
        if self.wall_s is not None and not self.wall_s > 0.0:
            raise ValueError("budget wall_s must be > 0")
        if self.evaluations is not None and self.evaluations < 1:
            raise ValueError("budget evaluations must be >= 1")

    @property
    def limited(self) -> bool:
        return self.wall_s is not None or self.evaluations is not None

    def as_dict(self) -> dict:
        return {k: v for k, v in (("wall_s", self.wall_s), ("evaluations", self.evaluations))
                if v is not None}


class BudgetGuard:
    """A progress callback that stops the run when ``budget`` is spent or ``inner`` says stop.

    ``stopped_by`` tells why the run stopped early: ``"wall_s"``, ``"evaluations"``,
    ``"cancelled"`` (the inner callback returned False) or None. The clock starts at
    construction (``clock``: seconds, monotonic; injectable for tests).
    """

    def __init__(self, budget: Budget, inner: Optional[Callback] = None,
                 clock: Callable[[], float] = time.monotonic):
        self.budget, self.inner, self.clock = budget, inner, clock
        self.t0 = clock()
        self.stopped_by: Optional[str] = None
        self.last: Optional[Progress] = None

    def elapsed_s(self) -> float:
        return self.clock() - self.t0

    def remaining_s(self) -> Optional[float]:
        """Wall seconds left (>= 0), or None without a wall budget."""
        if self.budget.wall_s is None:
            return None
        return max(0.0, self.budget.wall_s - self.elapsed_s())

    def spent(self, n_evaluations: int) -> Optional[str]:
        """Which limit is reached after ``n_evaluations`` evaluations, or None."""
        b = self.budget
        if b.evaluations is not None and n_evaluations >= b.evaluations:
            return "evaluations"
        if b.wall_s is not None and self.elapsed_s() >= b.wall_s:
            return "wall_s"
        return None

    def __call__(self, progress: Progress) -> bool:
        self.last = progress
        if self.inner is not None and self.inner(progress) is False:
            self.stopped_by = self.stopped_by or "cancelled"
            return False
        reason = self.spent(progress.n_evaluations)
        if reason is not None:
            self.stopped_by = self.stopped_by or reason
            return False
        return True
