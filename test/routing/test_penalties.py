"""Quadratic-loss penalties (seed 000 eqs. 2.9-2.10, seed 001 eq. 11)."""
import numpy as np
import pytest

from deploy_planner.routing.penalties import (feasible, penalise, penalise_objectives, penalised,
                                              quadratic_loss, violation)


def test_quadratic_loss_values():
    f = np.array([1.0, 2.0, 3.5, np.nan])
    np.testing.assert_allclose(quadratic_loss(f[:3], 2.0), [0.0, 0.0, 2.25])
    assert np.isnan(quadratic_loss(f, 2.0)[3])
    np.testing.assert_allclose(penalised(f[:3], 2.0, 10.0), [1.0, 2.0, 3.5 + 22.5])


def test_infinite_limit_is_unconstrained():
    f = np.array([1e30, np.inf, 3.0])
    np.testing.assert_array_equal(violation(f, np.inf), [0.0, 0.0, 0.0])


def test_penalise_objectives_per_column():
    F = np.array([[10.0, 100.0], [12.0, 90.0], [8.0, 130.0]])
    Fp, v = penalise_objectives(F, [11.0, None], [2.0, 1.0])
    np.testing.assert_allclose(v, [[0, 0], [1, 0], [0, 0]])
    np.testing.assert_allclose(Fp, [[10, 100], [14, 90], [8, 130]])


def test_penalise_constrained_quantity_into_chosen_objectives():
    F = np.array([[1.0, 50.0], [2.0, 40.0]])
    release = np.array([[80.0, 700.0], [95.0, 740.0]])   # release time of ID 5, mission duration
    Fp, v = penalise(F, release, [90.0, 730.0], [0.5, 0.1], [1, 1])
    np.testing.assert_allclose(v, [[0.0, 0.0], [5.0, 10.0]])
    np.testing.assert_allclose(Fp, [[1.0, 50.0], [2.0, 40.0 + 0.5 * 25 + 0.1 * 100]])
    np.testing.assert_array_equal(feasible(v), [True, False])
    assert feasible(v, tol=10.0).all()


def test_nan_quantity_propagates_and_is_infeasible():
    Fp, v = penalise(np.array([[1.0, 1.0]]), np.array([np.nan]), [1.0], [1.0], [0])
    assert np.isnan(Fp[0, 0]) and not feasible(v)[0]


def test_negative_factor_rejected():
    with pytest.raises(ValueError):
        penalised(1.0, 0.0, -1.0)
