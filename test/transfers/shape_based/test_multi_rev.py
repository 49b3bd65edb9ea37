"""Multi-revolution form (seed 002 section 4.1.1): structure, eclipses, seed tables."""
import math

import numpy as np
import pytest

from deploy_planner.astro.constants import MU_EARTH, R_EARTH
from deploy_planner.astro.eclipse import in_shadow_cylindrical
from deploy_planner.astro.elements import kep_to_mee, mee_to_cart
from deploy_planner.astro.sun import sun_direction
from deploy_planner.transfers.leg import OK
from deploy_planner.transfers.shape_based import multi_rev

from .cases import D

JD0 = 2459050.5  # 2020-07-20, the epoch of seed 002 section 4.1.1's example
LEO = kep_to_mee(np.array([1.3136 * R_EARTH, 0.1, 30 * D, 0.0, 0.0, 0.0]))


def geo(a_du):
    return kep_to_mee(np.array([a_du * R_EARTH, 0.0, 0.0, 0.0, 0.0, 0.0]))


def check_structure(leg, thrust, backward):
    arcs = leg.extras["arcs"]
    assert leg.status[0] == OK and arcs.shape[0] == leg.extras["n_rev"][0]
    # every arc but the last one solved (eta = 1) saturates the thrust (eq. 4.5)
    assert np.all(arcs[:-1, 17] <= thrust) and np.all(arcs[:-1, 17] >= thrust * (1 - 1e-4))
    assert arcs[-1, 17] <= thrust * (1 + 1e-9) and arcs[-1, 12] == 1.0
    # consecutive arcs share the orbit; mass and time are continuous (eq. 4.8)
    order = arcs[::-1] if backward else arcs
    for a, b in zip(order[:-1], order[1:]):
        assert np.allclose(a[6:11], b[0:5], rtol=1e-12, atol=1e-12)
        assert b[15] == pytest.approx(a[16], rel=1e-12)
        coast = b[14] if backward else a[14]  # coast before (backward) / after (forward) an arc
        assert b[18] == pytest.approx(a[18] + a[13] + coast, rel=1e-9, abs=1e-6)
    assert leg.propellant[0] == pytest.approx(order[0, 15] - order[-1, 16], rel=1e-12)


@pytest.mark.parametrize("backward", [False, True])
def test_no_eclipse_structure(backward):
    leg = multi_rev(MU_EARTH, LEO, geo(2.0), 3000.0, 100.0, 2.0, JD0, backward=backward, eclipse=False)
    check_structure(leg, 2.0, backward)
    arcs = leg.extras["arcs"]
    assert np.all(arcs[:, 14] == 0.0)  # zero-length eclipses
    assert leg.durations[0, 1] == 0.0


def shadow_side(mee, sun, dt):
    """True if the point dt [s] (along the velocity) from the orbit point mee is in shadow."""
    rv_ = mee_to_cart(MU_EARTH, mee)
    return in_shadow_cylindrical(rv_[:3] + dt * rv_[3:], sun, R_EARTH)


@pytest.mark.parametrize("backward", [False, True])
def test_eclipse_arcs_start_at_shadow_exit(backward):
    leg = multi_rev(MU_EARTH, LEO, geo(2.0), 3000.0, 100.0, 2.0, JD0, backward=backward, eclipse=True)
    check_structure(leg, 2.0, backward)
    assert leg.durations[0, 1] > 0.0
    chrono = leg.extras["arcs"][::-1] if backward else leg.extras["arcs"]
    for j, rec in enumerate(chrono):
        sun = sun_direction(JD0 + rec[18] / 86400.0)
        if j > 0:  # departure at the eclipse exit
            assert shadow_side(rec[0:6], sun, -20.0) and not shadow_side(rec[0:6], sun, 20.0)
        if j < len(chrono) - 1:  # arrival at the eclipse entry, then a coast
            assert not shadow_side(rec[6:12], sun, -20.0) and shadow_side(rec[6:12], sun, 20.0)
            coast = chrono[j + 1][14] if backward else rec[14]
            assert coast > 0.0


def test_sunlit_only_costs_time_not_much_propellant():
    dark = multi_rev(MU_EARTH, LEO, geo(2.0), 3000.0, 100.0, 1.0, JD0, eclipse=True)
    lit = multi_rev(MU_EARTH, LEO, geo(2.0), 3000.0, 100.0, 1.0, JD0, eclipse=False)
    assert dark.duration[0] > 1.05 * lit.duration[0]
    assert dark.propellant[0] == pytest.approx(lit.propellant[0], rel=0.15)


def test_forward_backward_consistent():
    bwd = multi_rev(MU_EARTH, LEO, geo(3.0), 3000.0, 90.0, 1.0, JD0, backward=True, eclipse=False)
    fwd = multi_rev(MU_EARTH, LEO, geo(3.0), 3000.0, bwd.extras["mass_before"][0], 1.0, JD0, eclipse=False)
    assert fwd.mass_after[0] == pytest.approx(90.0, rel=2e-3)
    assert fwd.duration[0] == pytest.approx(bwd.duration[0], rel=0.02)
    assert abs(fwd.extras["n_rev"][0] - bwd.extras["n_rev"][0]) <= 1


def test_single_arc_when_thrust_suffices():
    near = kep_to_mee(np.array([1.32 * R_EARTH, 0.1, 30 * D, 0.0, 0.0, 0.0]))
    leg = multi_rev(MU_EARTH, LEO, near, 3000.0, 100.0, 50.0, JD0, eclipse=False)
    assert leg.extras["n_rev"][0] == 1 and leg.extras["arcs"][0, 12] == 1.0


# seed 000 Table 4.2 (M0 = 100 kg, Isp 3500 s): T [N], propellant [kg], TOF [d], revolutions
TABLE_4_2 = [(10.0, 13.88, 1.2589, 5), (1.0, 13.89, 11.3462, 46), (0.1, 13.89, 107.5011, 452)]


@pytest.mark.validate
@pytest.mark.parametrize("thrust,prop,tof,nrev", TABLE_4_2)
def test_seed000_table_4_2(thrust, prop, tof, nrev):
    """Reproduced with the target a = 5.6108 DU as printed in Table 4.1 (decision D11)."""
    leg = multi_rev(MU_EARTH, LEO, geo(5.6108), 3500.0, 100.0, thrust, JD0, eclipse=False, n_nodes=50)
    assert leg.status[0] == OK
    assert leg.propellant[0] == pytest.approx(prop, rel=0.03)
    assert leg.duration[0] / 86400.0 == pytest.approx(tof, rel=0.10)
    assert leg.extras["n_rev"][0] == pytest.approx(nrev, rel=0.10)


@pytest.mark.validate
def test_seed000_table_4_2_is_not_the_6_6108_orbit():
    """The GEO reading a = 6.6108 DU misses the printed revolution counts by ~10 %."""
    for thrust, prop, tof, nrev in TABLE_4_2[1:]:
        leg = multi_rev(MU_EARTH, LEO, geo(6.6108), 3500.0, 100.0, thrust, JD0, eclipse=False)
        assert abs(leg.extras["n_rev"][0] / nrev - 1.0) > 0.05
        printed = multi_rev(MU_EARTH, LEO, geo(5.6108), 3500.0, 100.0, thrust, JD0, eclipse=False)
        assert abs(printed.extras["n_rev"][0] / nrev - 1.0) < 0.01


@pytest.mark.validate
def test_seed002_table_5_2_no_eclipse():
    """Parking r_p 1.8816, r_a 1.9207 DU, i 5.4 deg -> GEO; dry 800 kg, Isp 3800 s, 0.5 N."""
    rp, ra = 1.8816 * R_EARTH, 1.9207 * R_EARTH
    park = kep_to_mee(np.array([0.5 * (rp + ra), (ra - rp) / (ra + rp), 5.4 * D, 0.0, 0.0, 0.0]))
    leg = multi_rev(MU_EARTH, park, geo(6.6108), 3800.0, 800.0, 0.5, JD0, backward=True,
                    eclipse=False, n_nodes=50)
    assert leg.status[0] == OK
    assert leg.mass_after[0] == 800.0
    assert leg.propellant[0] == pytest.approx(61.59, rel=0.05)
    assert leg.duration[0] / 86400.0 == pytest.approx(66.5, rel=0.10)
    assert leg.extras["n_rev"][0] == pytest.approx(214, rel=0.10)


@pytest.mark.parametrize("garbage", [math.nan, math.inf, 1e17, 3.0])
def test_candidate_does_not_read_the_work_arrays_true_longitude(garbage):
    """_candidate fills mee_k (a work array, np.empty in the kernel) and searches its eclipse;
    the search must not see what mee_k held before (astro.eclipse reads L: with NaN there the
    first arc of the Table 5.2 equinox columns failed, NOT_CONVERGED, when the heap held a NaN)."""
    from deploy_planner.transfers.shape_based._arc import padded_nodes
    from deploy_planner.transfers.shape_based._multirev import _candidate

    cur = geo(6.6108)
    far = kep_to_mee(np.array([1.9012 * R_EARTH, 0.00095, 5.4 * D, 0.0, 0.0, 0.0]))
    sun = sun_direction(2458928.6597222222)  # 2020-03-20 03:50 UTC: GEO is eclipsed
    w = np.empty((7, padded_nodes(50)))
    got = []
    for fill in (0.0, garbage):
        mee_k = np.full(6, fill)
        got.append(_candidate(MU_EARTH, cur, mee_to_cart(MU_EARTH, cur), far, 1.0, sun, R_EARTH, True,
                              math.nan, True, 3800.0, 800.0, w, 50, mee_k, False, 0.0, 0.0))
    assert got[1][0] == OK and got[1][8]
    assert got[1] == got[0]
