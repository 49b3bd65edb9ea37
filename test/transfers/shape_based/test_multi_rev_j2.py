"""Secular J2 in the multi-revolution form (seed 000 section 4.1.3)."""
import math

import numpy as np
import pytest

from deploy_planner.astro.constants import J2_EARTH, MU_EARTH, R_EARTH
from deploy_planner.astro.elements import kep_to_mee, mee_to_kep
from deploy_planner.astro.j2 import secular_rates
from deploy_planner.transfers.leg import OK
from deploy_planner.transfers.shape_based import multi_rev
from deploy_planner.transfers.shape_based._j2 import raan_gap, raan_rate_mee, rotate_raan_mee

from .cases import D

JD0 = 2459050.5
# seed 000 Table 3.2: the orbits of the J2-exploiting examples
KP1 = np.array([1.1 * R_EARTH, 0.1, 67 * D, 30 * D, 0.0, 0.0])
KP2 = np.array([1.3 * R_EARTH, 0.0, 67 * D, 0.0, 0.0, 0.0])
LEO = kep_to_mee(np.array([1.3136 * R_EARTH, 0.1, 30 * D, 0.0, 0.0, 0.0]))
GEO_PRINTED = kep_to_mee(np.array([5.6108 * R_EARTH, 0.0, 0.0, 0.0, 0.0, 0.0]))


def raan_rate(kep):
    return secular_rates(MU_EARTH, R_EARTH, J2_EARTH, kep[0], kep[1], kep[2])[0]


def test_rotate_raan_is_a_rotation_about_the_pole():
    kep = np.array([7000.0, 0.2, 50 * D, 10 * D, 40 * D, 70 * D])
    mee = kep_to_mee(kep)
    rotate_raan_mee(mee, 25 * D)
    out = mee_to_kep(mee)
    assert out[3] == pytest.approx(35 * D, abs=1e-12)
    assert np.allclose(out[[0, 1, 2, 4, 5]], kep[[0, 1, 2, 4, 5]], rtol=1e-12, atol=1e-12)
    assert raan_gap(kep_to_mee(kep), mee) == pytest.approx(25 * D, abs=1e-12)
    assert raan_rate_mee(MU_EARTH, R_EARTH, J2_EARTH, mee) == pytest.approx(raan_rate(kep), rel=1e-12)


# J2 off: the validated numbers (docs/shape_based.md), to the last digit
# (LEO -> 5.6108 DU, 100 kg, Isp 3500 s, 50 nodes, forward, no eclipses).
# Re-pinned when the eta solve's first guess became a cubic extrapolation (was
# 14.01134448101223 kg / 108748.49221130472 s): the accepted eta moved within the
# 1e-4 thrust band; the change (5e-10 / 1e-8 relative) is 4000 times smaller than
# the band's own effect (CONVERGED below: 1.8e-6 / 4.7e-5 relative).
VALIDATED = [(10.0, 14.011344474291562, 108748.49325666243, 5)]
# the same transfer with the eta solve converged (eta_rtol 1e-10): independent of
# the solve's iteration path (the geometric first guess gave 14.011319560030103 kg,
# 108753.58442677099 s)
CONVERGED = (10.0, 14.011319560030202, 108753.58442675737, 5)


def test_converged_eta_solve_is_independent_of_the_iteration_path():
    thrust, prop, tof, nrev = CONVERGED
    leg = multi_rev(MU_EARTH, LEO, GEO_PRINTED, 3500.0, 100.0, thrust, JD0, eclipse=False, eta_rtol=1e-10)
    assert leg.propellant[0] == pytest.approx(prop, rel=1e-12)
    assert leg.duration[0] == pytest.approx(tof, rel=1e-11)
    assert leg.extras["n_rev"][0] == nrev
    # the default 1e-4 band moves the figures by much less than 1e-4
    vprop, vtof = VALIDATED[0][1:3]
    assert vprop == pytest.approx(prop, rel=1e-5) and vtof == pytest.approx(tof, rel=1e-4)


@pytest.mark.parametrize("thrust,prop,tof,nrev", VALIDATED)
def test_j2_off_reproduces_validated_numbers_exactly(thrust, prop, tof, nrev):
    legs = [multi_rev(MU_EARTH, LEO, GEO_PRINTED, 3500.0, 100.0, thrust, JD0, eclipse=False),
            # J2 arguments are inert while the flag is off
            multi_rev(MU_EARTH, LEO, GEO_PRINTED, 3500.0, 100.0, thrust, JD0, eclipse=False,
                      j2_secular=False, raan_tol=1.0, free_raan=True, j2=5e-3)]
    for leg in legs:
        assert leg.propellant[0] == pytest.approx(prop, rel=1e-13)
        assert leg.duration[0] == pytest.approx(tof, rel=1e-13)
        assert leg.extras["n_rev"][0] == nrev
        assert leg.extras["raan_drift"][0] == 0.0 and leg.extras["raan_corrections"][0] == 0
    assert np.array_equal(legs[0].extras["arcs"], legs[1].extras["arcs"])


@pytest.mark.parametrize("thrust,eclipse,tol", [(1.0, False, 1e-4), (1.0, True, 1e-4),
                                                (10.0, False, 1e-6), (20.0, True, 1e-6)])
def test_j2_final_raan_is_the_target_raan_at_arrival(thrust, eclipse, tol):
    leg = multi_rev(MU_EARTH, kep_to_mee(KP1), kep_to_mee(KP2), 3500.0, 100.0, thrust, JD0,
                    eclipse=eclipse, j2_secular=True, raan_tol=tol)
    assert leg.status[0] == OK
    # the target drifted at its own secular rate for the whole transfer
    target_raan = KP2[3] + raan_rate(KP2) * leg.duration[0]
    gap = math.remainder(leg.arrival_kep[0, 3] - target_raan, 2 * math.pi)
    assert abs(gap) <= tol
    assert leg.arrival_kep[0, 0] == pytest.approx(KP2[0], rel=1e-9)
    assert leg.arrival_kep[0, 2] == pytest.approx(KP2[2], abs=1e-9)
    # and the node moved by degrees: the check is not trivially met
    assert abs(leg.extras["target_raan_drift"][0]) > 1 * D
    assert leg.extras["target_raan_drift"][0] == pytest.approx(raan_rate(KP2) * leg.duration[0], rel=1e-9)


def test_tight_tolerance_adds_correction_arcs():
    loose = multi_rev(MU_EARTH, kep_to_mee(KP1), kep_to_mee(KP2), 3500.0, 100.0, 10.0, JD0,
                      eclipse=False, j2_secular=True, raan_tol=1e-2)
    tight = multi_rev(MU_EARTH, kep_to_mee(KP1), kep_to_mee(KP2), 3500.0, 100.0, 10.0, JD0,
                      eclipse=False, j2_secular=True, raan_tol=1e-6)
    assert loose.extras["raan_corrections"][0] == 0 and 1e-6 < abs(loose.extras["raan_gap"][0]) < 1e-2
    assert tight.extras["raan_corrections"][0] >= 1 and abs(tight.extras["raan_gap"][0]) <= 1e-6
    assert tight.extras["n_rev"][0] == loose.extras["n_rev"][0] + tight.extras["raan_corrections"][0]


def test_free_raan_moves_the_node_by_j2_alone():
    """RAAN free (seed 000 section 4.2): no thrust on the node; its change is the integrated
    secular drift, between the rates of the two orbits times the duration."""
    leg = multi_rev(MU_EARTH, kep_to_mee(KP1), kep_to_mee(KP2), 3500.0, 100.0, 1.0, JD0,
                    eclipse=False, j2_secular=True, free_raan=True)
    assert leg.status[0] == OK
    drift = leg.extras["raan_drift"][0]
    assert math.remainder(leg.arrival_kep[0, 3] - (KP1[3] + drift), 2 * math.pi) == pytest.approx(0.0, abs=1e-12)
    r1, r2 = raan_rate(KP1), raan_rate(KP2)
    mean_rate = drift / leg.duration[0]
    assert min(r1, r2) < mean_rate < max(r1, r2)
    # no propellant goes into the plane: cheaper than chasing the drifting node
    chase = multi_rev(MU_EARTH, kep_to_mee(KP1), kep_to_mee(KP2), 3500.0, 100.0, 1.0, JD0,
                      eclipse=False, j2_secular=True)
    assert leg.propellant[0] < 0.5 * chase.propellant[0]


def test_backward_free_raan_departure_node():
    leg = multi_rev(MU_EARTH, kep_to_mee(KP1), kep_to_mee(KP2), 3500.0, 90.0, 1.0, JD0,
                    backward=True, eclipse=False, j2_secular=True, free_raan=True)
    assert leg.status[0] == OK
    dep = mee_to_kep(leg.extras["departure_mee"][0])
    # going back in time the node moves against the (negative) rates
    assert leg.extras["raan_drift"][0] > 0.0
    assert math.remainder(dep[3] - (KP2[3] + leg.extras["raan_drift"][0]), 2 * math.pi) == pytest.approx(0.0, abs=1e-12)
    assert dep[0] == pytest.approx(KP1[0], rel=1e-9)
