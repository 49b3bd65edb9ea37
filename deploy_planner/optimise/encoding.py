"""Decision vector of a block of legs: which satellites, in which order, and the leg variables.

A block releases ``r`` satellites chosen (ordered) from the ``m`` remaining
ones: ``m!/(m-r)!`` possibilities (seed 000 eq. 2.6). The order part is

* ``"rank"``: one integer variable in ``[0, m!/(m-r)! - 1]`` (seed 000's
  single discrete column index of P, 0-based) when that count is exactly
  representable in float64 (<= 2**53), or
* ``"digits"``: ``r`` integer variables, digit ``i`` in ``[0, m-1-i]`` (the
  Lehmer / mixed-radix digits of the same rank) otherwise, which is exact for
  any N (e.g. a whole 30-satellite route in one block).

The leg part is ``r`` copies of the per-leg bounds. Rounding/clamping of the
integer variables is done by the optimiser (:class:`Variables.clip`).
"""
from __future__ import annotations

import numpy as np

from deploy_planner.routing.permutations import (FLOAT_EXACT_MAX, digits_to_orders, n_permutations,
                                                 orders_to_digits, rank_k_batch, unrank_k_batch)

from ._common import Variables


class BlockEncoding:
    """Maps a block's decision vectors to (order_block, leg_vars) and back."""

    def __init__(self, remaining, r: int, leg_lower, leg_upper, leg_integer=None, mode: str = "auto"):
        self.remaining = np.array(remaining, dtype=np.int64).reshape(-1)
        m = self.remaining.size
        if not 1 <= r <= m:
            raise ValueError(f"block size r={r} must be in [1, {m}]")
        self.r = int(r)
        self.count = n_permutations(m, r)
        if mode == "auto":
            mode = "rank" if self.count <= FLOAT_EXACT_MAX else "digits"
        if mode not in ("rank", "digits"):
            raise ValueError("mode must be 'auto', 'rank' or 'digits'")
        if mode == "rank" and self.count > FLOAT_EXACT_MAX:
            raise ValueError("rank mode needs m!/(m-r)! <= 2**53")
        self.mode = mode
        lo = np.asarray(leg_lower, dtype=float).reshape(-1)
        hi = np.asarray(leg_upper, dtype=float).reshape(-1)
        it = np.zeros(lo.size, bool) if leg_integer is None else np.asarray(leg_integer, bool).reshape(-1)
        self.k = lo.size
        if mode == "rank":
            order_var = Variables([0.0], [float(self.count - 1)], [True])
        else:
            order_var = Variables(np.zeros(r), (m - 1 - np.arange(r)).astype(float), np.ones(r, bool))
        self.n_order_vars = order_var.dim
        legs = Variables(np.tile(lo, r), np.tile(hi, r), np.tile(it, r))
        self.variables = Variables.concat([order_var, legs])

    def decode(self, X: np.ndarray):
        """X (n, d) -> (order_block (n, r) satellite indices, leg_vars (n, r*k))."""
        X = np.asarray(X, dtype=float)
        q = self.n_order_vars
        codes = np.rint(X[:, :q]).astype(np.int64)
        if self.mode == "rank":
            orders = unrank_k_batch(np.clip(codes[:, 0], 0, self.count - 1), self.remaining, self.r)
        else:
            hi = self.remaining.size - 1 - np.arange(self.r)
            orders = digits_to_orders(np.clip(codes, 0, hi), self.remaining)
        return orders, X[:, q:].copy()

    def encode(self, orders: np.ndarray, leg_vars: np.ndarray) -> np.ndarray:
        """Inverse of :meth:`decode`."""
        orders = np.atleast_2d(np.asarray(orders, dtype=np.int64))
        if self.mode == "rank":
            codes = rank_k_batch(orders, self.remaining)[:, None].astype(float)
        else:
            codes = orders_to_digits(orders, self.remaining).astype(float)
        return np.hstack([codes, np.atleast_2d(np.asarray(leg_vars, dtype=float))])
