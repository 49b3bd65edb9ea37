"""Secular J2: rates vs numerical integration, drift of a target orbit, RAAN-gap waits, SSO."""
import math

import numpy as np
import pytest
from numba import njit
from scipy.integrate import solve_ivp
from scipy.optimize import brentq

from deploy_planner.astro import j2
from deploy_planner.astro.constants import DAY, J2_EARTH, MU_EARTH, R_EARTH
from deploy_planner.astro.elements import cart_to_kep_batch, kep_to_cart, kep_to_cart_batch

MU, RE, J2 = MU_EARTH, R_EARTH, J2_EARTH
DEG_PER_DAY = math.pi / 180.0 / DAY


@njit(cache=True)
def j2_rhs(_t, y):
    x, yy, z = y[0], y[1], y[2]
    r2 = x * x + yy * yy + z * z
    r = math.sqrt(r2)
    f = -MU_EARTH / (r2 * r)
    k = 1.5 * J2_EARTH * MU_EARTH * R_EARTH ** 2 / (r2 * r2 * r)
    zz = 5.0 * z * z / r2
    out = np.empty(6)
    out[:3] = y[3:]
    out[3] = f * x - k * x * (1.0 - zz)
    out[4] = f * yy - k * yy * (1.0 - zz)
    out[5] = f * z - k * z * (3.0 - zz)
    return out


def osculating_history(kep, days, samples):
    ts = np.linspace(0.0, days * DAY, samples)
    sol = solve_ivp(j2_rhs, (0.0, ts[-1]), kep_to_cart(MU, kep), method="DOP853",
                    rtol=1e-10, atol=1e-9, t_eval=ts)
    assert sol.success
    return ts, cart_to_kep_batch(MU, np.ascontiguousarray(sol.y.T))


@pytest.mark.parametrize("kep_deg", [
    [6778.0, 0.0005, 51.6, 30.0, 0.0, 0.0],   # ISS-like
    [8000.0, 0.1, 40.0, 30.0, 60.0, 0.0],     # moderately eccentric, also tests argp
    [7078.0, 0.001, 98.19, 30.0, 0.0, 0.0],   # sun-synchronous
])
def test_secular_rates_match_integrated_mean_drift(kep_deg):
    kep = np.array(kep_deg[:2] + [math.radians(x) for x in kep_deg[2:]])
    ts, osc = osculating_history(kep, 12.0, 1201)
    raan_fit = np.polyfit(ts, np.unwrap(osc[:, 3]), 1)[0]
    rates = j2.secular_rates(MU, RE, J2, kep[0], kep[1], kep[2])
    assert raan_fit == pytest.approx(rates[0], rel=0.01)
    if kep[1] > 0.05:
        argp_fit = np.polyfit(ts, np.unwrap(osc[:, 4]), 1)[0]
        assert argp_fit == pytest.approx(rates[1], rel=0.01)
    # drift_elements follows the integrated mean node over the whole span
    drifted = j2.drift_elements(MU, RE, J2, kep, ts[-1])
    gained = (drifted[3] - kep[3] + math.pi) % (2 * math.pi) - math.pi
    assert gained == pytest.approx(raan_fit * ts[-1], rel=0.01)


def test_secular_rate_values():
    raan_dot, argp_dot, m_dot = j2.secular_rates(MU, RE, J2, 6778.0, 0.0, math.radians(51.6))
    assert raan_dot / DEG_PER_DAY == pytest.approx(-5.0, abs=0.1)  # ISS nodal regression
    # hand evaluation of the three formulas
    a, e, i = 8000.0, 0.2, 1.0
    n = math.sqrt(MU / a ** 3)
    fac = n * J2 * (RE / (a * (1 - e * e))) ** 2
    got = j2.secular_rates(MU, RE, J2, a, e, i)
    assert got[0] == pytest.approx(-1.5 * fac * math.cos(i), rel=1e-14)
    assert got[1] == pytest.approx(0.75 * fac * (5 * math.cos(i) ** 2 - 1), rel=1e-14)
    assert got[2] == pytest.approx(n + 0.75 * fac * math.sqrt(1 - e * e) * (3 * math.cos(i) ** 2 - 1), rel=1e-14)
    # polar: no nodal drift; critical inclination: no apsidal drift
    assert j2.secular_rates(MU, RE, J2, 7000.0, 0.0, math.pi / 2)[0] == pytest.approx(0.0, abs=1e-22)
    assert j2.secular_rates(MU, RE, J2, 7000.0, 0.1, math.acos(math.sqrt(0.2)))[1] == pytest.approx(0.0, abs=1e-20)
    batch = j2.secular_rates_batch(MU, RE, J2, np.array([[a, e, i, 0.0, 0.0, 0.0]]))
    np.testing.assert_array_equal(batch[0], got)


def test_drift_elements_properties():
    kep = np.array([7500.0, 0.05, 1.0, 6.2, 0.1, 3.0])
    np.testing.assert_allclose(j2.drift_elements(MU, RE, J2, kep, 0.0), kep, rtol=0, atol=1e-12)
    t1, t2 = 3.7 * DAY, 11.2 * DAY
    two_step = j2.drift_elements(MU, RE, J2, j2.drift_elements(MU, RE, J2, kep, t1), t2)
    one_step = j2.drift_elements(MU, RE, J2, kep, t1 + t2)
    np.testing.assert_allclose(two_step[:3], kep[:3], rtol=1e-15)
    for j in (3, 4, 5):
        assert abs((two_step[j] - one_step[j] + math.pi) % (2 * math.pi) - math.pi) < 1e-8
    back = j2.drift_elements(MU, RE, J2, one_step, -(t1 + t2))
    for j in (3, 4, 5):
        assert abs((back[j] - kep[j] + math.pi) % (2 * math.pi) - math.pi) < 1e-8
    rates = j2.secular_rates(MU, RE, J2, kep[0], kep[1], kep[2])
    assert one_step[3] == pytest.approx((kep[3] + rates[0] * (t1 + t2)) % (2 * math.pi), abs=1e-10)


def test_drift_keeps_conventions_and_state_continuity():
    # circular: argp stays 0 and the argument of latitude advances at argp_dot + M_dot
    kep = np.array([7000.0, 0.0, 0.9, 1.0, 0.0, 0.5])
    out = j2.drift_elements(MU, RE, J2, kep, 1000.0)
    rates = j2.secular_rates(MU, RE, J2, 7000.0, 0.0, 0.9)
    assert out[4] == 0.0
    assert out[5] == pytest.approx((0.5 + (rates[1] + rates[2]) * 1000.0) % (2 * math.pi), abs=1e-10)
    # equatorial retrograde: raan stays 0; a short drift moves the state only a little
    kep = np.array([7000.0, 0.1, math.pi, 0.0, 1.0, 0.5])
    out = j2.drift_elements(MU, RE, J2, kep, 1.0)
    assert out[3] == 0.0
    assert np.linalg.norm(kep_to_cart(MU, out) - kep_to_cart(MU, kep)) < 10.0  # ~7.5 km/s * 1 s


def test_drift_elements_batch_broadcasting():
    keps = np.array([[7000.0, 0.001, 0.9, 0.0, 0.0, 0.0], [7200.0, 0.01, 1.7, 1.0, 2.0, 3.0]])
    dts = np.array([100.0, 2.0 * DAY])
    pair = j2.drift_elements_batch(MU, RE, J2, keps, dts)
    one_orbit = j2.drift_elements_batch(MU, RE, J2, keps[:1], dts)
    one_time = j2.drift_elements_batch(MU, RE, J2, keps, dts[:1])
    np.testing.assert_array_equal(pair[1], j2.drift_elements(MU, RE, J2, keps[1], dts[1]))
    np.testing.assert_array_equal(one_orbit[1], j2.drift_elements(MU, RE, J2, keps[0], dts[1]))
    np.testing.assert_array_equal(one_time[1], j2.drift_elements(MU, RE, J2, keps[1], dts[0]))
    with pytest.raises(ValueError):
        j2.drift_elements_batch(MU, RE, J2, keps, np.zeros(3))


def test_relative_raan_drift_wait_sign_cases():
    rad = math.radians
    r = 1e-6
    # positive gap, vehicle drifts faster towards it: t = gap / rel
    assert j2.relative_raan_drift_wait(rad(10), rad(30), 3 * r, r) == pytest.approx(rad(20) / (2 * r))
    # vehicle drifts away from the target: it must go around, 2 pi - gap
    assert j2.relative_raan_drift_wait(rad(10), rad(30), r, 3 * r) == pytest.approx(rad(340) / (2 * r))
    # negative rates (prograde LEO), vehicle regresses faster: reaches a target "behind"
    assert j2.relative_raan_drift_wait(rad(30), rad(10), -3 * r, -r) == pytest.approx(rad(20) / (2 * r))
    # zero relative rate, open gap; zero gap
    assert j2.relative_raan_drift_wait(rad(10), rad(30), r, r) == math.inf
    assert j2.relative_raan_drift_wait(rad(10), rad(10), r, 3 * r) == 0.0
    assert j2.relative_raan_drift_wait(0.0, 2 * math.pi, r, 3 * r) == 0.0
    # wrap around 0/360: from 350 deg to 10 deg is a 20 deg gap forward
    assert j2.relative_raan_drift_wait(rad(350), rad(10), 2 * r, r) == pytest.approx(rad(20) / r)
    assert j2.relative_raan_drift_wait(rad(350), rad(10), r, 2 * r) == pytest.approx(rad(340) / r)
    # seed 000 eqs. 3.2a-c: t = (Omega_2 - Omega_d) / (Omegadot_d - Omegadot_2)
    od, o2, rd, r2 = rad(30.0), rad(0.0), -rad(2.0) / DAY, -rad(1.5) / DAY
    t = j2.relative_raan_drift_wait(od, o2, rd, r2)
    assert t == pytest.approx((o2 - od) / (rd - r2))
    assert (od + rd * t - (o2 + r2 * t) + math.pi) % (2 * math.pi) - math.pi == pytest.approx(0.0, abs=1e-12)
    batch = j2.relative_raan_drift_wait_batch(np.array([od, 0.1]), np.array([o2, 0.1]),
                                              np.array([rd, r]), np.array([r2, 2 * r]))
    assert batch[0] == t and batch[1] == 0.0


def test_wait_meets_the_plane():
    rng = np.random.default_rng(2)
    for _ in range(500):
        o1, o2 = rng.uniform(0, 2 * math.pi, 2)
        w1, w2 = rng.uniform(-2e-6, 2e-6, 2)
        t = j2.relative_raan_drift_wait(o1, o2, w1, w2)
        assert t >= 0.0
        miss = (o1 + w1 * t - o2 - w2 * t + math.pi) % (2 * math.pi) - math.pi
        assert abs(miss) < 1e-9
        # no earlier meeting: the relative angle moves less than 2 pi in t
        assert abs(w1 - w2) * t < 2 * math.pi


def test_sso_inclination():
    assert math.degrees(j2.sso_inclination(MU, RE, J2, 7078.0, 0.0)) == pytest.approx(98.19, abs=0.01)
    # Sentinel-3 (814.5 km, published 98.65 deg), Sentinel-1 (693 km, published 98.18 deg)
    assert math.degrees(j2.sso_inclination(MU, RE, J2, RE + 814.5)) == pytest.approx(98.65, abs=0.03)
    assert math.degrees(j2.sso_inclination(MU, RE, J2, RE + 693.0)) == pytest.approx(98.18, abs=0.03)
    i = j2.sso_inclination(MU, RE, J2, 7000.0, 0.01)
    assert j2.secular_rates(MU, RE, J2, 7000.0, 0.01, i)[0] == pytest.approx(j2.SSO_RAAN_RATE, rel=1e-12)
    assert j2.SSO_RAAN_RATE / DEG_PER_DAY == pytest.approx(0.9856, abs=1e-4)
    with pytest.raises(ValueError):
        j2.sso_inclination(MU, RE, J2, 14000.0)


def test_a_for_raan_rate_matches_root_finding_and_seed_table():
    i = math.radians(98.5)
    rate = math.radians(1.0) / DAY
    a = j2.a_for_raan_rate(MU, RE, J2, 0.0, i, rate)
    ref = brentq(lambda x: j2.secular_rates(MU, RE, J2, x, 0.0, i)[0] - rate, 6500.0, 9000.0, xtol=1e-10)
    assert a == pytest.approx(ref, rel=1e-12)
    # seed 000 Table 5.9: a [DU] set so that raan_dot = 1 deg/day at the listed inclination
    for a_du, i_deg in [(1.1171, 98.50), (1.1152, 98.45), (1.1226, 98.65), (1.1189, 98.55),
                        (1.1201, 98.58), (1.1167, 98.49)]:
        got = j2.a_for_raan_rate(MU, RE, J2, 0.0, math.radians(i_deg), rate) / RE
        assert got == pytest.approx(a_du, abs=3e-4)
    e = 0.1
    a = j2.a_for_raan_rate(MU, RE, J2, e, math.radians(60.0), -rate)
    assert j2.secular_rates(MU, RE, J2, a, e, math.radians(60.0))[0] == pytest.approx(-rate, rel=1e-12)
    for bad_i, bad_rate in [(math.radians(60.0), rate), (math.pi / 2, rate), (i, 0.0)]:
        with pytest.raises(ValueError):
            j2.a_for_raan_rate(MU, RE, J2, 0.0, bad_i, bad_rate)


def test_batch_cart_helpers_consistent():
    # the integrated history above relies on the batch converters being the scalar ones
    kep = np.array([[7000.0, 0.01, 1.0, 2.0, 3.0, 4.0]])
    assert np.array_equal(kep_to_cart_batch(MU, kep)[0], kep_to_cart(MU, kep[0]))


@pytest.mark.validate
def test_secular_raan_rate_over_30_days():
    kep = np.array([7078.0, 0.001, math.radians(98.19), 0.5, 0.0, 0.0])
    ts, osc = osculating_history(kep, 30.0, 3001)
    raan_fit = np.polyfit(ts, np.unwrap(osc[:, 3]), 1)[0]
    # with the orbit-averaged (mean) a and e, first-order theory agrees to ~1e-3
    mean_rate = j2.secular_rates(MU, RE, J2, osc[:, 0].mean(), osc[:, 1].mean(), kep[2])[0]
    assert raan_fit == pytest.approx(mean_rate, rel=2e-3)
    assert raan_fit == pytest.approx(j2.SSO_RAAN_RATE, rel=0.01)
