"""Fidelity switch and routing estimate (deploy_planner.transfers.low_thrust)."""
import math

import numpy as np
import pytest

from deploy_planner.astro.bodies import EARTH
from deploy_planner.astro.j2 import secular_rates
from deploy_planner.transfers.analytical.edelbaum import edelbaum_ai_transfer
from deploy_planner.transfers.analytical.estimate import estimate_dv
from deploy_planner.transfers.leg import OK
from deploy_planner.transfers.low_thrust import (FIDELITIES, estimate_low_thrust,
                                                 evaluate_low_thrust)
from deploy_planner.transfers.low_thrust_crosscheck import cross_fidelity

D = math.pi / 180.0
JD0 = 2459050.5
K1 = np.array([7000.0, 0.0, 28.5 * D, 0.0, 0.0, 0.0])
K2 = np.array([[7700.0, 0.0, 28.5 * D, 0.0, 0.0, 0.0],
               [8400.0, 0.0, 30.5 * D, 0.0, 0.0, 0.0],
               [7350.0, 0.05, 29.5 * D, 0.0, 0.0, 0.0]])


def test_both_fidelities_give_the_same_leg_record():
    legs = {f: evaluate_low_thrust(EARTH, K1, K2, 100.0, 3000.0, 1.0, JD0, fidelity=f)
            for f in FIDELITIES}
    for f, leg in legs.items():
        assert leg.n == 3 and leg.part_names == ("transfer",) and np.all(leg.status == OK)
        assert np.all(leg.extras["fidelity"] == f)
        assert np.allclose(leg.mass_after, 100.0 - leg.propellant)
        assert np.allclose(leg.propellant, 100.0 * (1 - np.exp(-leg.dv[:, 0] / (3000 * 9.80665e-3))))
        assert np.allclose(leg.arrival_kep[:, :3], K2[:, :3], rtol=1e-9, atol=1e-9)
    an, sb = legs["analytical"], legs["shape_based"]
    # coplanar circular: both are |v1 - v2|
    assert sb.dv[0, 0] == pytest.approx(an.dv[0, 0], rel=1e-4)
    assert np.allclose(sb.dv[:, 0], an.dv[:, 0], rtol=0.1)
    # the shape saturates the thrust only at its peaks: slower than thrusting all the time
    assert np.all(sb.duration > an.duration)
    assert np.all(sb.extras["n_rev"] > 1) and np.all(an.extras["n_rev"] == 0)
    with pytest.raises(ValueError, match="fidelity"):
        evaluate_low_thrust(EARTH, K1, K2, 100.0, 3000.0, 1.0, JD0, fidelity="averaged")


def test_estimate_is_the_analytical_branch_and_cheap_kernel():
    dv, prop, tof = estimate_low_thrust(EARTH.mu, EARTH.radius, EARTH.j2, K1[None, :], K2,
                                        np.array([100.0]), 3000.0, 1.0)
    assert np.allclose(dv, estimate_dv(EARTH.mu, EARTH.radius, EARTH.j2, K1[None, :], K2,
                                       np.array([0.0])), rtol=1e-14)
    assert np.allclose(tof, prop * 3000.0 * 9.80665 / 1.0, rtol=1e-13)
    same = estimate_low_thrust(EARTH.mu, EARTH.radius, EARTH.j2, K1[None, :], K1[None, :],
                               np.array([100.0]), 3000.0, 1.0)
    assert same[0][0] == 0.0 and same[2][0] == 0.0


def test_shape_based_branch_passes_j2_through():
    k2 = np.array([7400.0, 0.0, 50 * D, 10 * D, 0.0, 0.0])
    k1 = np.array([7000.0, 0.0, 50 * D, 10 * D, 0.0, 0.0])
    leg = evaluate_low_thrust(EARTH, k1, k2, 100.0, 3000.0, 1.0, JD0, j2_secular=True)
    rate = secular_rates(EARTH.mu, EARTH.radius, EARTH.j2, k2[0], 0.0, k2[2])[0]
    gap = math.remainder(leg.arrival_kep[0, 3] - (k2[3] + rate * leg.duration[0]), 2 * math.pi)
    assert leg.status[0] == OK and abs(gap) < 1e-4
    assert abs(rate * leg.duration[0]) > 0.5 * D


def test_cross_fidelity_spread_on_circular_transfers():
    """docs/low_thrust_strategies.md: coplanar circular agree exactly; up to 5 deg of plane
    change the shape-based delta-v is within -8 % .. +5 % of Edelbaum's."""
    rows = cross_fidelity(da=(0.1, 0.5), di_deg=(0.0, 2.0, 5.0), thrust=2.0)
    for da, di, dv_sb, dv_ed, rel, tof_sb, tof_an, n_rev in rows:
        assert dv_ed == pytest.approx(edelbaum_ai_transfer(EARTH.mu, 7000.0, 7000.0 * (1 + da),
                                                           28.5 * D, (28.5 + di) * D, 1e-7)[0])
        if di == 0.0:
            assert abs(rel) < 1e-4
        else:
            assert -0.08 < rel < 0.05
        assert tof_sb > tof_an
