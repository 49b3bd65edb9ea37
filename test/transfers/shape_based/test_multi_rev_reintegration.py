"""Re-integration of a whole multi-revolution transfer (J2 off, no eclipses).

Each saturated arc is flown open loop with scipy under the control law
recovered from its shape (`reintegrate`); the arcs join end to start, and the
transfer's propellant and time of flight are the sums over the arcs.
"""
import numpy as np
import pytest

from deploy_planner.astro.constants import MU_EARTH, R_EARTH
from deploy_planner.astro.elements import kep_to_mee, mee_to_cart
from deploy_planner.transfers.leg import OK
from deploy_planner.transfers.shape_based import multi_rev

from .cases import D
from .reintegrate import reintegrate

JD0 = 2459050.5
LEO = kep_to_mee(np.array([1.3136 * R_EARTH, 0.1, 30 * D, 0.0, 0.0, 0.0]))
GEO = kep_to_mee(np.array([5.6108 * R_EARTH, 0.0, 0.0, 0.0, 0.0, 0.0]))


def test_multi_revolution_transfer_reintegrates_within_1e_4():
    leg = multi_rev(MU_EARTH, LEO, GEO, 3500.0, 100.0, 10.0, JD0, eclipse=False, n_nodes=100)
    assert leg.status[0] == OK
    arcs = leg.extras["arcs"]
    assert arcs.shape[0] >= 5
    prop = 0.0
    tof = 0.0
    for k, rec in enumerate(arcs):
        if k:
            # consecutive arcs join: no coast without eclipses
            np.testing.assert_allclose(mee_to_cart(MU_EARTH, rec[0:6]),
                                       mee_to_cart(MU_EARTH, arcs[k - 1, 6:12]), rtol=0, atol=1e-6)
            assert arcs[k - 1, 14] == 0.0
        rv1 = mee_to_cart(MU_EARTH, rec[0:6])
        rv2 = mee_to_cart(MU_EARTH, rec[6:12])
        ref = reintegrate(MU_EARTH, rv1, rv2, 3500.0, rec[15])
        assert np.linalg.norm(ref["rv"][:3] - rv2[:3]) <= 1e-4 * np.linalg.norm(rv2[:3])
        assert np.linalg.norm(ref["rv"][3:] - rv2[3:]) <= 1e-4 * np.linalg.norm(rv2[3:])
        prop += rec[15] - ref["m"]
        tof += ref["t"]
    assert prop == pytest.approx(leg.propellant[0], rel=1e-4)
    assert tof == pytest.approx(leg.duration[0], rel=1e-4)
    # the peak thrust of every arc is the available one (saturated arcs), last one below
    assert np.all(arcs[:-1, 17] <= 10.0 * (1 + 1e-9))
