"""Low-thrust J2-exploiting two-leg transfer (seed 000 section 4.2, Table 4.5, eqs. 4.1a-b)."""
import math

import numpy as np
import pytest

from deploy_planner.astro.bodies import EARTH
from deploy_planner.astro.constants import R_EARTH
from deploy_planner.astro.elements import kep_to_mee
from deploy_planner.astro.j2 import drift_elements, secular_rates
from deploy_planner.routing.pareto import non_dominated
from deploy_planner.transfers.leg import NO_RAAN_DRIFT, OK
from deploy_planner.transfers.low_thrust_j2_drift import PART_NAMES, low_thrust_j2_drift
from deploy_planner.transfers.shape_based import multi_rev

D = math.pi / 180.0
JD0 = 2459050.5
M0, ISP, THRUST = 100.0, 3500.0, 0.1  # seed 000 section 4.2 numerical example


def orbits(raan1_deg, raan2_deg):
    """Seed 000 Table 3.2 with the nodes of the example."""
    return (np.array([1.1 * R_EARTH, 0.1, 67 * D, raan1_deg * D, 0.0, 0.0]),
            np.array([1.3 * R_EARTH, 0.0, 67 * D, raan2_deg * D, 0.0, 0.0]))


def rate(kep):
    return secular_rates(EARTH.mu, EARTH.radius, EARTH.j2, kep[0], kep[1], kep[2])[0]


def test_two_legs_meet_the_target_plane_at_arrival():
    k1, k2 = orbits(30, 0)
    a_d = np.array([1.13, 1.15, 1.2]) * R_EARTH
    leg = low_thrust_j2_drift(EARTH, k1, k2, 0.0, a_d, 67 * D, M0, ISP, THRUST, JD0)
    assert leg.part_names == PART_NAMES == ("transfer_1", "drift_wait", "transfer_2")
    assert np.all(leg.status == OK)
    assert np.all(leg.durations > 0.0)
    assert np.allclose(leg.propellant, leg.extras["propellant_per_leg"].sum(axis=1))
    assert np.allclose(leg.mass_after, M0 - leg.propellant)
    for j in range(3):
        target = drift_elements(EARTH.mu, EARTH.radius, EARTH.j2, k2, leg.duration[j])
        arr = leg.arrival_kep[j]
        assert math.remainder(arr[3] - target[3], 2 * math.pi) == pytest.approx(0.0, abs=1e-9)
        assert arr[0] == pytest.approx(k2[0], rel=1e-9) and arr[2] == pytest.approx(k2[2], abs=1e-9)
        assert arr[1] < 1e-9
    assert np.all(np.abs(leg.extras["node_closure"]) < 1e-9)


def test_wait_is_corrected_by_the_drift_during_leg_2():
    """Eqs. 4.1a-b: the relative node shift during leg 2 is large (degrees), so a wait by
    eq. 3.2c alone would miss the target plane; the corrected wait closes the gap."""
    k1, k2 = orbits(30, 0)
    a_d = 1.15 * R_EARTH
    leg = low_thrust_j2_drift(EARTH, k1, k2, 0.0, a_d, 67 * D, M0, ISP, THRUST, JD0)
    x = leg.extras
    shift = x["raan_shift_vehicle_leg2"][0] - x["raan_shift_target_leg2"][0]  # eq. 4.1a
    assert abs(shift) > 1 * D
    tof1, t_wait, tof2 = leg.durations[0]
    kd = np.array([a_d, 0.0, 67 * D])
    # node gap at the end of leg 1 and the relative rate (eqs. 3.2a-b)
    gap1 = (k2[3] + rate(k2) * tof1) - (k1[3] + x["raan_drift_leg1"][0])
    rel = rate(kd) - rate(k2)
    assert math.remainder(rel * t_wait - gap1 + shift, 2 * math.pi) == pytest.approx(0.0, abs=1e-9)
    assert abs(math.remainder(rel * t_wait - gap1, 2 * math.pi)) > 1 * D  # uncorrected misses
    # leg 2's node shift is the J2 drift of a free-node multi-rev leg from the drift orbit
    alone = multi_rev(EARTH.mu, kep_to_mee(np.r_[kd, 0.0, 0.0, 0.0]), kep_to_mee(k2), ISP,
                      M0 - x["propellant_per_leg"][0, 0], THRUST, JD0, eclipse=False,
                      j2_secular=True, free_raan=True)
    assert alone.duration[0] == pytest.approx(tof2, rel=1e-6)  # start point differs
    assert alone.extras["raan_drift"][0] == pytest.approx(x["raan_shift_vehicle_leg2"][0], rel=1e-6)


def test_equal_rates_never_close_the_gap_and_bad_input():
    k1, k2 = orbits(30, 0)
    leg = low_thrust_j2_drift(EARTH, k1, k2, 0.0, np.array([1.3 * R_EARTH, 0.5 * R_EARTH]),
                              67 * D, M0, ISP, THRUST, JD0)
    assert leg.status[0] == NO_RAAN_DRIFT and leg.status[1] != OK


def test_workers_give_the_same_population():
    k1, k2 = orbits(0, 30)
    a_d = np.array([1.35, 1.4, 1.45, 1.5]) * R_EARTH
    one = low_thrust_j2_drift(EARTH, k1, k2, 0.0, a_d, 67 * D, M0, ISP, THRUST, JD0)
    two = low_thrust_j2_drift(EARTH, k1, k2, 0.0, a_d, 67 * D, M0, ISP, THRUST, JD0, workers=2)
    assert np.array_equal(one.durations, two.durations) and np.array_equal(one.propellant, two.propellant)


def front(raan1, raan2, n=600, seed=0):
    k1, k2 = orbits(raan1, raan2)
    a_d = np.random.default_rng(seed).uniform(1.05, 1.5, n) * R_EARTH  # Table 4.6 bounds
    leg = low_thrust_j2_drift(EARTH, k1, k2, 0.0, a_d, 67 * D, M0, ISP, THRUST, JD0, workers=2)
    f = np.c_[leg.propellant, leg.duration / 86400.0]
    f[~leg.feasible] = np.inf
    return leg, a_d, non_dominated(f)


@pytest.mark.validate
def test_seed000_table_4_7_fastest_solution():
    """Table 4.7: fastest solution of the front, 3.79 kg and 31.86 d (a_d 1.1432 DU)."""
    leg, a_d, idx = front(30, 0)
    j = idx[-1]  # non_dominated sorts by propellant: the last is the fastest
    assert leg.propellant[j] == pytest.approx(3.79, rel=0.15)
    assert leg.duration[j] / 86400.0 == pytest.approx(31.86, rel=0.15)
    assert a_d[j] / R_EARTH == pytest.approx(1.1432, rel=0.05)
    assert leg.durations[j, 1] < leg.durations[j, 0]  # the transfers take most of the time


@pytest.mark.validate
def test_seed000_second_example_goes_above_the_target():
    """Omega_1 = 0, Omega_2 = 30 deg: the fast end of the front has a_d > a_2, the fastest
    at the upper bound 1.5 DU (seed 000 Fig. 4.12)."""
    leg, a_d, idx = front(0, 30)
    fast = idx[leg.duration[idx] / 86400.0 < 400.0]
    assert fast.size > 10 and np.all(a_d[fast] > 1.3 * R_EARTH)
    assert a_d[idx[-1]] / R_EARTH == pytest.approx(1.5, abs=0.005)
    # much slower than the first example
    first, _, idx1 = front(30, 0, n=200)
    assert leg.duration[idx[-1]] > 2.0 * first.duration[idx1[-1]]
