import itertools

import numpy as np
import pytest

from deploy_planner.routing.pareto import hypervolume_2d, knee_point, non_dominated, non_dominated_mask


def brute_force_front(f):
    keep = []
    for i, a in enumerate(f):
        dominated = any(
            (b[0] <= a[0] and b[1] <= a[1] and (b[0] < a[0] or b[1] < a[1]))
            for j, b in enumerate(f) if j != i
        )
        duplicate_before = any(np.array_equal(f[j], a) for j in range(i))
        if not dominated and not duplicate_before:
            keep.append(i)
    return sorted(keep)


@pytest.mark.parametrize("seed", range(20))
def test_non_dominated_matches_brute_force(seed):
    rng = np.random.default_rng(seed)
    f = rng.integers(0, 8, size=(40, 2)).astype(float)  # many ties and duplicates
    assert sorted(non_dominated(f).tolist()) == brute_force_front(f)


def test_non_finite_rows_are_never_on_the_front():
    f = np.array([[1.0, 1.0], [np.nan, 0.0], [0.0, np.inf]])
    assert non_dominated_mask(f).tolist() == [True, False, False]


def test_hypervolume_of_staircase():
    f = np.array([[1.0, 3.0], [2.0, 2.0], [3.0, 1.0], [2.5, 2.5]])
    # rectangles to ref (4, 4): (4-1)*(4-3) + (4-2)*(3-2) + (4-3)*(2-1) = 3 + 2 + 1
    assert hypervolume_2d(f, (4.0, 4.0)) == pytest.approx(6.0)


def test_hypervolume_matches_monte_carlo():
    rng = np.random.default_rng(3)
    f = rng.random((15, 2))
    ref = (1.1, 1.2)
    samples = rng.random((200000, 2)) * np.array(ref)
    dominated = np.zeros(len(samples), bool)
    for p in f:
        dominated |= (samples[:, 0] >= p[0]) & (samples[:, 1] >= p[1])
    estimate = dominated.mean() * ref[0] * ref[1]
    assert hypervolume_2d(f, ref) == pytest.approx(estimate, rel=0.01)


def test_knee_is_the_corner_of_an_l_shaped_front():
    f = np.array([[0.0, 10.0], [1.0, 1.0], [10.0, 0.0], [5.0, 0.5]])
    assert knee_point(f) == 1
