import math

import numpy as np
import pytest

from deploy_planner.astro.bodies import EARTH
from deploy_planner.astro.constants import MU_EARTH, R_EARTH
from deploy_planner.astro.elements import cart_to_kep, kep_to_cart
from deploy_planner.astro.kepler import propagate
from deploy_planner.transfers import lambert
from deploy_planner.transfers import leg as L

JD0 = 2461000.5
d = math.radians


def hohmann_dv(r1, r2):
    at = 0.5 * (r1 + r2)
    return (abs(math.sqrt(MU_EARTH * (2 / r1 - 1 / at)) - math.sqrt(MU_EARTH / r1))
            + abs(math.sqrt(MU_EARTH / r2) - math.sqrt(MU_EARTH * (2 / r2 - 1 / at))))


@pytest.mark.parametrize("inc", [0.0, 28.5, 90.0, 150.0, 180.0])
def test_coplanar_half_revolution_is_a_hohmann_transfer(inc):
    r1, r2 = 7000.0, 9000.0
    kep1 = np.array([r1, 0.0, d(inc), d(40.0), 0.0, 0.3])
    kep2 = np.array([r2, 0.0, d(inc), d(40.0), 0.0, 0.0])
    t_h = math.pi * math.sqrt((0.5 * (r1 + r2)) ** 3 / MU_EARTH)
    body = type(EARTH)("earth-no-j2", MU_EARTH, R_EARTH, 0.0, R_EARTH)
    res = lambert(body, kep1, kep2, 0.0, 0.3, 0.3 + math.pi, [t_h], 500.0, 300.0, JD0)
    assert res.status[0] == L.OK
    # the retrograde (150, 180 deg) cases fail by ~2 v if the sense of motion is lost
    assert res.dv[0].sum() == pytest.approx(hohmann_dv(r1, r2), rel=1e-6)


def test_departure_impulse_puts_the_vehicle_on_the_target_orbit():
    """Independent check: add dv1, propagate tof, compare with the arrival point."""
    kep1 = np.array([7200.0, 0.05, d(51.6), d(10.0), d(30.0), d(20.0)])
    kep2 = np.array([8200.0, 0.01, d(53.0), d(12.0), d(80.0), 0.0])
    tof = 3300.0
    body = EARTH
    res = lambert(body, kep1, kep2, 0.0, d(20.0), d(150.0), [tof], 300.0, 320.0, JD0)
    assert res.status[0] == L.OK
    from deploy_planner.transfers.lambert_leg import directed_lambert, states_for_leg
    from deploy_planner.astro.j2 import drift_elements
    k2 = drift_elements(MU_EARTH, R_EARTH, EARTH.j2, kep2, tof)
    rv1, rv2 = states_for_leg(MU_EARTH, kep1, k2, d(20.0), d(150.0))
    v1, v2, st = directed_lambert(MU_EARTH, rv1[:3], rv2[:3], tof, np.cross(rv1[:3], rv1[3:]))
    assert np.linalg.norm(v1 - rv1[3:]) == pytest.approx(res.dv[0, 0], rel=1e-12)
    r_end, v_end = propagate(MU_EARTH, rv1[:3], v1, tof)
    assert np.linalg.norm(r_end - rv2[:3]) < 1e-6 * np.linalg.norm(rv2[:3])
    assert np.linalg.norm(rv2[3:] - v_end) == pytest.approx(res.dv[0, 1], rel=1e-7)
    # the arrival elements are the target orbit's at the arrival epoch
    assert res.arrival_kep[0, :5] == pytest.approx(k2[:5], rel=1e-12)
    assert res.arrival_jd[0] == pytest.approx(JD0 + tof / 86400.0)
    assert res.mass_after[0] == pytest.approx(300.0 - res.propellant[0])


def test_too_short_flight_is_hyperbolic_and_flagged():
    kep1 = np.array([7000.0, 0.0, 0.5, 0.0, 0.0, 0.0])
    kep2 = np.array([42164.0, 0.0, 0.0, 0.0, 0.0, 0.0])
    res = lambert(EARTH, kep1, kep2, 0.0, 0.0, math.pi * 0.9, [600.0], 500.0, 300.0, JD0)
    assert res.status[0] == L.HYPERBOLIC_TRANSFER and not res.feasible[0]


def test_arc_through_a_low_periapsis_is_flagged():
    # from 7000 km to the opposite side of a 7000 km orbit in a short time: the
    # arc must dip towards the Earth
    kep1 = np.array([7000.0, 0.0, 0.5, 0.0, 0.0, 0.0])
    kep2 = np.array([7000.0, 0.0, 0.5, 0.0, 0.0, 0.0])
    tofs = np.array([2950.0, 1800.0])
    res = lambert(EARTH, kep1, kep2, 0.0, 0.0, math.pi * 0.999, tofs, 500.0, 300.0, JD0)
    assert res.status[0] == L.OK  # close to half the orbit's period
    assert res.status[1] in (L.PERIGEE_TOO_LOW, L.HYPERBOLIC_TRANSFER)


def test_rendezvous_arrives_at_the_target_itself():
    kep1 = np.array([7000.0, 0.0, 0.3, 0.0, 0.0, 0.0])
    kep2 = np.array([7600.0, 0.02, 0.31, 0.05, 0.4, 1.0])
    body = type(EARTH)("earth-no-j2", MU_EARTH, R_EARTH, 0.0, R_EARTH)
    res = lambert(body, kep1, kep2, -1000.0, 0.0, 123.0, [3000.0], 500.0, 300.0, JD0,
                  rendezvous=True)
    rv = kep_to_cart(MU_EARTH, kep2)
    r_target, _ = propagate(MU_EARTH, rv[:3], rv[3:], -1000.0 + 3000.0)
    arr = kep_to_cart(MU_EARTH, res.arrival_kep[0])
    assert np.linalg.norm(arr[:3] - r_target) < 1e-6


def test_non_positive_time_of_flight_is_bad_input():
    kep = np.array([7000.0, 0.0, 0.3, 0.0, 0.0, 0.0])
    res = lambert(EARTH, kep, kep, 0.0, 0.0, 1.0, [0.0, -5.0], 500.0, 300.0, JD0)
    assert list(res.status) == [L.BAD_INPUT, L.BAD_INPUT]
