"""Release orders as integer ranks in the factorial number system (Lehmer code).

Seed 000 (section 2.1.2) stores every permutation in a matrix ``P`` of size
N x N! and lets the optimiser pick a column; section 2.2.2 replaces it by the
k-permutations of a subset (eqs. 2.5-2.6, ``N!/(N-r)!`` orders of ``r``
elements chosen from the remaining ones). Here no matrix is ever built: a
rank is turned into its order on the fly, in O(N) memory per order.

Conventions
-----------
* Items are 0-based indices; a *full* order of ``n`` items is a permutation of
  ``range(n)``; a *k-permutation* of ``r`` items drawn from a subset ``items``
  (length ``m``) is a sequence of ``r`` distinct members of ``items``.
* Ranks are 0-based and lexicographic in the *positions* of the chosen items
  within ``items`` (for ``items`` sorted ascending: lexicographic in the item
  values). Rank 0 is the identity / the first ``r`` items in their given
  order. (MATLAB's ``perms`` used by the seed lists the reverse-lexicographic
  order; only the bijection matters to the optimiser.)
* Mixed-radix digits: a k-permutation of ``r`` from ``m`` has digits
  ``d_i in [0, m - 1 - i]``, ``i = 0..r-1`` (radix ``m - i``), most
  significant first; ``rank = sum_i d_i * (m-1-i)!/(m-r)!``. Digit ``d_i`` is
  the position of the ``i``-th chosen item among the items not chosen yet.
  For a full order (``r = m``) these are the Lehmer code; the last digit is
  always 0.

Big N
-----
``30!`` (about 2.7e32) exceeds int64 (``20!`` is the largest factorial that
fits) and float64 holds integers exactly only up to 2**53 (``18!`` fits).
Three representations are therefore offered:

1. exact Python-int ranks (:func:`rank`, :func:`unrank`, :func:`rank_k`,
   :func:`unrank_k`), any size, one order at a time;
2. int64 batch kernels (:func:`unrank_batch`, :func:`unrank_k_batch`,
   :func:`rank_batch`) when the number of orders is below 2**63;
3. digit vectors (:func:`digits_to_orders`, :func:`orders_to_digits`),
   exact for any N: an optimiser may carry the ``r`` digits as ``r`` integer
   variables with bounds ``[0, m - 1 - i]`` - the encoding the optimisers of
   this project use when a single rank would not be exactly representable
   as a float (see ``deploy_planner/optimise/encoding.py``);
4. a unit variable ``u in [0, 1)`` mapped to digits by mixed-radix expansion
   (:func:`unit_to_digits`): ``floor(u * N!/(N-r)!)`` in exact arithmetic;
   in float64 only the leading ~53 bits of the rank are resolved, so for
   large counts the trailing digits are 0 (documented resolution limit).
"""
from __future__ import annotations

import math
from typing import Sequence

import numpy as np
from numba import njit

#: Largest count of orders handled by the int64 batch kernels.
INT64_MAX = np.iinfo(np.int64).max
#: Largest integer that float64 represents exactly (and every smaller one).
FLOAT_EXACT_MAX = 2 ** 53


def n_permutations(m: int, r: int | None = None) -> int:
    """Number of k-permutations ``m!/(m-r)!`` (seed 000 eq. 2.6); ``r=None`` means ``r=m``."""
    r = m if r is None else r
    if not 0 <= r <= m:
        raise ValueError(f"need 0 <= r <= m, got r={r}, m={m}")
    return math.perm(m, r)


def radices(m: int, r: int | None = None) -> np.ndarray:
    """Digit radices ``(m, m-1, ..., m-r+1)`` of the k-permutations of ``r`` from ``m``."""
    r = m if r is None else r
    n_permutations(m, r)  # validates
    return np.arange(m, m - r, -1, dtype=np.int64)


# ----------------------------------------------------------------------------
# exact, one at a time (Python ints)


def rank_to_digits(rank: int, m: int, r: int | None = None) -> np.ndarray:
    """Mixed-radix digits (r,) of ``rank`` among the k-permutations of ``r`` from ``m``."""
    r = m if r is None else r
    total = n_permutations(m, r)
    rank = int(rank)
    if not 0 <= rank < total:
        raise ValueError(f"rank {rank} outside [0, {total})")
    digits = np.zeros(r, dtype=np.int64)
    for i in range(r - 1, -1, -1):
        rank, digits[i] = divmod(rank, m - i)
    return digits


def digits_to_rank(digits: Sequence[int], m: int) -> int:
    """Exact (Python int) rank of the mixed-radix ``digits`` of a k-permutation from ``m``."""
    rank = 0
    for i, d in enumerate(digits):
        radix = m - i
        d = int(d)
        if not 0 <= d < radix:
            raise ValueError(f"digit {i} = {d} outside [0, {radix})")
        rank = rank * radix + d
    return rank


def _digits_to_selection(digits: Sequence[int], items: Sequence[int]) -> np.ndarray:
    pool = list(items)
    return np.array([pool.pop(int(d)) for d in digits], dtype=np.int64)


def _selection_to_digits(selection: Sequence[int], items: Sequence[int]) -> np.ndarray:
    pool = list(items)
    digits = np.empty(len(selection), dtype=np.int64)
    for i, s in enumerate(selection):
        try:
            j = pool.index(int(s))
        except ValueError:
            raise ValueError(f"{s} is not an unused member of {list(items)}") from None
        digits[i] = j
        pool.pop(j)
    return digits


def unrank(rank: int, n: int) -> np.ndarray:
    """Full order (n,) of ``range(n)`` with lexicographic rank ``rank`` (any size)."""
    return _digits_to_selection(rank_to_digits(rank, n), range(n))


def rank(order: Sequence[int]) -> int:
    """Exact lexicographic rank (Python int) of a permutation of ``range(len(order))``."""
    n = len(order)
    return digits_to_rank(_selection_to_digits(order, range(n)), n)


def unrank_k(rank: int, items: Sequence[int] | int, r: int) -> np.ndarray:
    """k-permutation (r,) of ``items`` (a sequence, or ``m`` for ``range(m)``) with rank ``rank``."""
    items = range(items) if isinstance(items, (int, np.integer)) else list(items)
    return _digits_to_selection(rank_to_digits(rank, len(items), r), items)


def rank_k(selection: Sequence[int], items: Sequence[int] | int) -> int:
    """Exact rank of the k-permutation ``selection`` of distinct members of ``items``."""
    items = range(items) if isinstance(items, (int, np.integer)) else list(items)
    return digits_to_rank(_selection_to_digits(selection, items), len(items))


# ----------------------------------------------------------------------------
# batch kernels


@njit(cache=True, nogil=True)
def _digits_to_orders_kernel(digits, items, out):
    n, r = digits.shape
    m = items.shape[0]
    pool = np.empty(m, dtype=np.int64)
    for k in range(n):
        for j in range(m):
            pool[j] = items[j]
        size = m
        for i in range(r):
            d = digits[k, i]
            out[k, i] = pool[d]
            for j in range(d, size - 1):
                pool[j] = pool[j + 1]
            size -= 1


@njit(cache=True, nogil=True)
def _orders_to_digits_kernel(orders, items, out):
    n, r = orders.shape
    m = items.shape[0]
    pool = np.empty(m, dtype=np.int64)
    for k in range(n):
        for j in range(m):
            pool[j] = items[j]
        size = m
        for i in range(r):
            d = -1
            for j in range(size):
                if pool[j] == orders[k, i]:
                    d = j
                    break
            out[k, i] = d
            if d < 0:
                break
            for j in range(d, size - 1):
                pool[j] = pool[j + 1]
            size -= 1


@njit(cache=True, nogil=True)
def _ranks_to_digits_kernel(ranks, m, r, out):
    for k in range(ranks.shape[0]):
        q = ranks[k]
        for i in range(r - 1, -1, -1):
            radix = m - i
            out[k, i] = q % radix
            q //= radix


@njit(cache=True, nogil=True)
def _digits_to_ranks_kernel(digits, m, out):
    n, r = digits.shape
    for k in range(n):
        q = np.int64(0)
        for i in range(r):
            q = q * (m - i) + digits[k, i]
        out[k] = q


@njit(cache=True, nogil=True)
def _unit_to_digits_kernel(u, m, r, out):
    for k in range(u.shape[0]):
        v = u[k]
        for i in range(r):
            radix = m - i
            x = v * radix
            d = np.int64(math.floor(x))
            if d >= radix:
                d = radix - 1
            if d < 0:
                d = 0
            out[k, i] = d
            v = x - d


def _as_items(items) -> np.ndarray:
    if isinstance(items, (int, np.integer)):
        return np.arange(int(items), dtype=np.int64)
    arr = np.ascontiguousarray(items, dtype=np.int64).reshape(-1)
    if np.unique(arr).size != arr.size:
        raise ValueError("items must be distinct")
    return arr


def _check_digits(digits: np.ndarray, m: int) -> None:
    bound = radices(m, digits.shape[1])
    if digits.size and ((digits < 0).any() or (digits >= bound).any()):
        raise ValueError("digit outside its radix")


def digits_to_orders(digits, items) -> np.ndarray:
    """Batch: digits (n, r) -> k-permutations (n, r) of ``items`` (sequence or ``m``). Any m."""
    items = _as_items(items)
    digits = np.ascontiguousarray(digits, dtype=np.int64)
    if digits.ndim != 2:
        raise ValueError("digits must be (n, r)")
    _check_digits(digits, items.size)
    out = np.empty(digits.shape, dtype=np.int64)
    _digits_to_orders_kernel(digits, items, out)
    return out


def orders_to_digits(orders, items) -> np.ndarray:
    """Batch inverse of :func:`digits_to_orders`; raises if a row is not a k-permutation of items."""
    items = _as_items(items)
    orders = np.ascontiguousarray(orders, dtype=np.int64)
    if orders.ndim != 2 or orders.shape[1] > items.size:
        raise ValueError("orders must be (n, r) with r <= len(items)")
    out = np.empty(orders.shape, dtype=np.int64)
    _orders_to_digits_kernel(orders, items, out)
    if (out < 0).any():
        raise ValueError("a row repeats an item or uses one outside items")
    return out


def _check_int64_count(m: int, r: int) -> int:
    total = n_permutations(m, r)
    if total > INT64_MAX:
        raise OverflowError(
            f"{m}!/({m}-{r})! = {total} orders exceed int64; use digits_to_orders or unrank()")
    return total


def unrank_k_batch(ranks, items, r: int) -> np.ndarray:
    """Batch: int64 ranks (n,) -> k-permutations (n, r) of ``items``; needs m!/(m-r)! < 2**63."""
    items = _as_items(items)
    total = _check_int64_count(items.size, r)
    ranks = np.ascontiguousarray(ranks, dtype=np.int64).reshape(-1)
    if ranks.size and (ranks.min() < 0 or ranks.max() >= total):
        raise ValueError(f"rank outside [0, {total})")
    digits = np.empty((ranks.size, r), dtype=np.int64)
    _ranks_to_digits_kernel(ranks, items.size, r, digits)
    out = np.empty_like(digits)
    _digits_to_orders_kernel(digits, items, out)
    return out


def unrank_batch(ranks, n_items: int) -> np.ndarray:
    """Batch: int64 ranks (n,) -> full orders (n, n_items) of ``range(n_items)``; n_items <= 20.

    For larger ``n_items`` pass object arrays of Python ints to :func:`unrank`,
    or carry Lehmer digits and use :func:`digits_to_orders`.
    """
    return unrank_k_batch(ranks, n_items, n_items)


def rank_k_batch(orders, items) -> np.ndarray:
    """Batch: k-permutations (n, r) of ``items`` -> int64 ranks (n,); needs m!/(m-r)! < 2**63."""
    items = _as_items(items)
    digits = orders_to_digits(orders, items)
    _check_int64_count(items.size, digits.shape[1])
    out = np.empty(digits.shape[0], dtype=np.int64)
    _digits_to_ranks_kernel(digits, items.size, out)
    return out


def rank_batch(orders) -> np.ndarray:
    """Batch: full orders (n, N) -> int64 lexicographic ranks (n,); N <= 20."""
    orders = np.asarray(orders)
    return rank_k_batch(orders, orders.shape[1])


def unit_to_digits(u, m: int, r: int | None = None) -> np.ndarray:
    """Batch: unit variables u (n,) in [0, 1) -> digits (n, r) by mixed-radix expansion.

    Exact-arithmetic meaning: the digits of ``floor(u * m!/(m-r)!)``; values
    outside [0, 1) are clamped to the first / last order. In float64 only about
    53 bits of the rank are resolved (see module docstring).
    """
    r = m if r is None else r
    n_permutations(m, r)
    u = np.ascontiguousarray(u, dtype=np.float64).reshape(-1)
    u = np.where(np.isfinite(u), np.clip(u, 0.0, np.nextafter(1.0, 0.0)), 0.0)
    out = np.empty((u.size, r), dtype=np.int64)
    _unit_to_digits_kernel(u, m, r, out)
    return out
