"""The routing problem as the route optimisers see it.

Branch-and-bound and P-ACO optimise a release order together with per-leg
variables; everything physical (transfer models, epochs, masses, orbits,
penalties) stays behind :class:`RouteProblem`. The vehicle state after a
partial route is *opaque*: the optimisers only store it and hand it back.

Conventions
-----------
* Satellites are ``0..N-1``. A route releases them in the order of its rows.
* Every leg (transfer to the next satellite) has ``k`` variables with bounds
  ``leg_lower``/``leg_upper`` (k,), integer where ``leg_integer`` (k,) is True.
  A block of ``r`` legs carries ``r*k`` variables, leg after leg:
  ``leg_vars[:, i*k:(i+1)*k]`` belong to the transfer to ``order_block[:, i]``.
* ``evaluate_partial(prefix_state, order_block, leg_vars)`` extends the partial
  route ending in ``prefix_state`` by the ``r`` legs of each row and returns
  ``(F, end_states)``: ``F`` (n, 2) the *cumulative* mission objectives from the
  initial state to the end of the block (so they include the prefix, whose
  totals the state must carry), both minimised, with constraint penalties
  already applied (``deploy_planner.routing.penalties``); non-finite rows mark
  failed candidates. ``end_states`` is a sequence of length n (anything
  indexable: list, object array, array of state rows) of opaque states.
  When the block completes the route (no satellite left) the problem adds
  any closing leg (e.g. the disposal orbit of seed 001) itself.
* ``heuristic()`` (optional, used by P-ACO, seed 001 eq. 10) returns ``eta``
  (N+1, N): row 0 from the initial state, row ``i+1`` from satellite ``i``;
  positive, larger is more attractive; the diagonal ``eta[i+1, i]`` is unused.
  Without it P-ACO uses ``eta = 1``.
* The whole batch of one generation arrives in one call: a problem that wants
  parallelism (threads, processes, the ROS evaluator nodes) splits it itself.
"""
from __future__ import annotations

from typing import Any, Protocol, Sequence, Tuple, runtime_checkable

import numpy as np


@runtime_checkable
class RouteProblem(Protocol):
    """Interface implemented by the routing layer (see module docstring)."""

    #: number of satellites N
    n_satellites: int
    #: per-leg variable bounds (k,) and integer mask (k,)
    leg_lower: np.ndarray
    leg_upper: np.ndarray
    leg_integer: np.ndarray

    def initial_state(self) -> Any:
        """Opaque state before the first leg (start orbit, epoch, wet mass, zero totals)."""
        ...

    def evaluate_partial(self, prefix_state: Any, order_block: np.ndarray,
                         leg_vars: np.ndarray) -> Tuple[np.ndarray, Sequence[Any]]:
        """Extend ``prefix_state`` by each row's legs: -> (F (n, 2), end_states (n,))."""
        ...


def leg_count(problem: RouteProblem) -> int:
    """Number k of variables per leg."""
    return int(np.asarray(problem.leg_lower).size)


def heuristic_matrix(problem: RouteProblem) -> np.ndarray:
    """``eta`` (N+1, N) of the problem, or ones when it offers none; validated."""
    n = int(problem.n_satellites)
    fn = getattr(problem, "heuristic", None)
    eta = np.ones((n + 1, n)) if fn is None else np.array(fn(), dtype=float)
    if eta.shape != (n + 1, n):
        raise ValueError(f"heuristic must be ({n + 1}, {n}), got {eta.shape}")
    if not np.isfinite(eta).all() or (eta < 0).any():
        raise ValueError("heuristic values must be finite and >= 0")
    return eta
