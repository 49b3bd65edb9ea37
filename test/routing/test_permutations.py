"""Release-order ranking: exact bijections against itertools, big N, batch kernels."""
import itertools
import math

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

from deploy_planner.routing import permutations as pm


@pytest.mark.parametrize("n", range(1, 9))
def test_unrank_batch_is_the_lexicographic_bijection(n):
    expected = np.array(list(itertools.permutations(range(n))), dtype=np.int64)
    got = pm.unrank_batch(np.arange(math.factorial(n)), n)
    np.testing.assert_array_equal(got, expected)
    np.testing.assert_array_equal(pm.rank_batch(expected), np.arange(math.factorial(n)))


@pytest.mark.parametrize("n", range(1, 7))
def test_scalar_rank_unrank_match_itertools(n):
    for r, perm in enumerate(itertools.permutations(range(n))):
        assert pm.rank(perm) == r
        assert tuple(pm.unrank(r, n)) == perm


@pytest.mark.parametrize("m,r", [(m, r) for m in range(1, 7) for r in range(1, m + 1)])
def test_k_permutations_of_a_subset(m, r):
    items = np.array([7, 2, 9, 4, 11, 5])[:m]          # unsorted subset: order by position
    expected = np.array(list(itertools.permutations(items, r)), dtype=np.int64)
    count = pm.n_permutations(m, r)
    assert count == math.factorial(m) // math.factorial(m - r) == expected.shape[0]   # eq. 2.6
    got = pm.unrank_k_batch(np.arange(count), items, r)
    np.testing.assert_array_equal(got, expected)
    np.testing.assert_array_equal(pm.rank_k_batch(expected, items), np.arange(count))
    for q in (0, count // 2, count - 1):
        assert pm.rank_k(pm.unrank_k(q, items, r), items) == q


def test_seed_000_eq_2_7_set_of_columns():
    # N = 4, r = 2: the 12 columns of seed 000 eq. 2.7 (1-based), as a set
    seed_cols = {(2, 1), (1, 2), (3, 1), (1, 3), (4, 1), (1, 4), (3, 2), (2, 3), (4, 2), (2, 4),
                 (4, 3), (3, 4)}
    got = pm.unrank_k_batch(np.arange(12), 4, 2) + 1
    assert {tuple(row) for row in got} == seed_cols


def test_n_30_exact_python_int_ranks():
    n = 30
    total = math.factorial(n)
    assert total > np.iinfo(np.int64).max
    np.testing.assert_array_equal(pm.unrank(0, n), np.arange(n))
    np.testing.assert_array_equal(pm.unrank(total - 1, n), np.arange(n)[::-1])
    rng = np.random.default_rng(3)
    for _ in range(50):
        q = int(rng.integers(0, 2 ** 62)) * int(rng.integers(0, 2 ** 45)) % total
        perm = pm.unrank(q, n)
        assert sorted(perm.tolist()) == list(range(n))
        assert pm.rank(perm) == q
        assert pm.digits_to_rank(pm.rank_to_digits(q, n), n) == q


def test_n_30_digit_batches_round_trip():
    n, rows = 30, 200
    rng = np.random.default_rng(1)
    radix = pm.radices(n)
    digits = np.floor(rng.random((rows, n)) * radix).astype(np.int64)
    orders = pm.digits_to_orders(digits, n)
    assert (np.sort(orders, axis=1) == np.arange(n)).all()
    np.testing.assert_array_equal(pm.orders_to_digits(orders, n), digits)
    # the digits are those of the exact rank
    for i in range(5):
        assert pm.unrank(pm.digits_to_rank(digits[i], n), n).tolist() == orders[i].tolist()


def test_int64_limits_and_range_checks():
    pm.unrank_batch(np.array([math.factorial(20) - 1]), 20)
    with pytest.raises(OverflowError):
        pm.unrank_batch(np.array([0]), 21)
    with pytest.raises(ValueError):
        pm.unrank_batch(np.array([24]), 4)
    with pytest.raises(ValueError):
        pm.unrank(-1, 4)
    with pytest.raises(ValueError):
        pm.digits_to_orders(np.array([[0, 3, 0]]), 3)
    with pytest.raises(ValueError):
        pm.orders_to_digits(np.array([[0, 0, 1]]), 3)
    with pytest.raises(ValueError):
        pm.n_permutations(3, 4)


def test_unit_variable_maps_to_floor_of_u_times_count():
    m, r = 6, 3
    count = pm.n_permutations(m, r)
    u = (np.arange(count) + 0.5) / count
    digits = pm.unit_to_digits(u, m, r)
    ranks = [pm.digits_to_rank(d, m) for d in digits]
    assert ranks == list(range(count))
    edge = pm.unit_to_digits(np.array([-0.2, 1.0, 1.5, np.nan]), m, r)
    assert [pm.digits_to_rank(d, m) for d in edge] == [0, count - 1, count - 1, 0]


def test_unit_variable_for_n_30_gives_valid_orders():
    u = np.random.default_rng(0).random(100)
    orders = pm.digits_to_orders(pm.unit_to_digits(u, 30), 30)
    assert (np.sort(orders, axis=1) == np.arange(30)).all()
    assert len({tuple(o) for o in orders}) == 100


@settings(max_examples=60, deadline=None)
@given(st.integers(2, 12).flatmap(lambda m: st.tuples(st.just(m), st.integers(1, m),
                                                       st.randoms(use_true_random=False))))
def test_k_permutation_round_trip_property(args):
    m, r, rnd = args
    items = rnd.sample(range(100), m)
    q = rnd.randrange(pm.n_permutations(m, r))
    sel = pm.unrank_k(q, items, r)
    assert len(set(sel.tolist())) == r and set(sel.tolist()) <= set(items)
    assert pm.rank_k(sel, items) == q
    np.testing.assert_array_equal(pm.unrank_k_batch(np.array([q]), items, r)[0], sel)
