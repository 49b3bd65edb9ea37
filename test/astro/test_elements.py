"""Element sets and anomalies: round trips, singular cases, an independent textbook reference."""
import math

import numpy as np
import pytest
from hypothesis import example, given, settings
from hypothesis import strategies as st

from deploy_planner.astro import elements as el
from deploy_planner.astro.constants import MU_EARTH, R_EARTH

MU = MU_EARTH
TWO_PI = 2.0 * math.pi


def textbook_coe(mu, rv):
    """Curtis, Orbital Mechanics for Engineering Students, Algorithm 4.2 (acos form)."""
    r = np.asarray(rv[:3])
    v = np.asarray(rv[3:])
    rn = np.linalg.norm(r)
    vr = r @ v / rn
    h = np.cross(r, v)
    i = math.acos(h[2] / np.linalg.norm(h))
    n = np.cross([0.0, 0.0, 1.0], h)
    nn = np.linalg.norm(n)
    raan = math.acos(n[0] / nn)
    if n[1] < 0:
        raan = TWO_PI - raan
    evec = ((v @ v - mu / rn) * r - rn * vr * v) / mu
    e = np.linalg.norm(evec)
    w = math.acos(n @ evec / (nn * e))
    if evec[2] < 0:
        w = TWO_PI - w
    nu = math.acos(np.clip(evec @ r / (e * rn), -1, 1))
    if vr < 0:
        nu = TWO_PI - nu
    a = 1.0 / (2.0 / rn - v @ v / mu)
    return np.array([a, e, i, raan, w, nu])


def state_scale(rv):
    return np.r_[np.full(3, np.linalg.norm(rv[:3])), np.full(3, np.linalg.norm(rv[3:]))]


def assert_same_state(rv1, rv2, rtol=1e-12):
    assert np.all(np.isfinite(rv1)) and np.all(np.isfinite(rv2))
    err = np.max(np.abs(rv1 - rv2) / state_scale(rv1))
    assert err < rtol, err


def angle_diff(a, b):
    return abs((a - b + math.pi) % TWO_PI - math.pi)


SPECIAL = {
    "generic": [8000.0, 0.1, 0.7, 1.0, 2.0, 3.0],
    "circular": [7000.0, 0.0, 0.9, 1.0, 0.0, 2.5],
    "equatorial": [9000.0, 0.3, 0.0, 0.0, 1.2, 4.0],
    "circular_equatorial": [7000.0, 0.0, 0.0, 0.0, 0.0, 5.9],
    "polar": [7200.0, 0.01, math.pi / 2, 3.0, 0.4, 0.2],
    "retrograde_sso": [7078.0, 0.001, math.radians(98.19), 4.0, 1.0, 6.0],
    "near_retrograde_equatorial": [7000.0, 0.2, math.pi - 1e-8, 2.0, 1.0, 0.5],
    "retrograde_equatorial": [7000.0, 0.2, math.pi, 0.0, 1.0, 0.5],
    "retrograde_circular_equatorial": [7000.0, 0.0, math.pi, 0.0, 0.0, 0.5],
    "near_parabolic": [60000.0, 0.99, 0.5, 1.0, 2.0, 0.3],
    "hyperbolic": [-20000.0, 1.4, 0.5, 1.0, 2.0, 0.8],
    "nu_zero": [7000.0, 0.05, 0.5, 0.0, 0.0, 0.0],
}


@pytest.mark.parametrize("name", sorted(SPECIAL))
def test_kep_cart_round_trip_special(name):
    kep = np.array(SPECIAL[name])
    rv = el.kep_to_cart(MU, kep)
    back = el.cart_to_kep(MU, rv)
    assert np.all(np.isfinite(back))
    assert_same_state(rv, el.kep_to_cart(MU, back))
    assert back[0] == pytest.approx(kep[0], rel=1e-11)
    assert back[1] == pytest.approx(kep[1], abs=1e-12)
    assert back[2] == pytest.approx(kep[2], abs=1e-10)
    assert np.all((back[3:] >= 0.0) & (back[3:] < TWO_PI))


@pytest.mark.parametrize("name", sorted(k for k in SPECIAL if SPECIAL[k][1] < 1.0))
def test_mee_round_trips_special(name):
    kep = np.array(SPECIAL[name])
    rv = el.kep_to_cart(MU, kep)
    mee = el.cart_to_mee(MU, rv)
    assert np.all(np.isfinite(mee))
    assert_same_state(rv, el.mee_to_cart(MU, mee), 1e-11)
    assert_same_state(rv, el.kep_to_cart(MU, el.mee_to_kep(el.kep_to_mee(kep))), 1e-11)
    assert_same_state(rv, el.mee_to_cart(MU, el.kep_to_mee(kep)), 1e-11)
    # both routes to MEE agree element by element (L modulo 2 pi)
    direct = el.kep_to_mee(kep)
    np.testing.assert_allclose(mee[:5], direct[:5], rtol=1e-9, atol=1e-9 * max(1.0, abs(direct[3])))
    assert angle_diff(mee[5], direct[5]) < 1e-9


def test_cart_to_kep_matches_textbook_on_generic_orbits():
    rng = np.random.default_rng(7)
    for _ in range(300):
        kep = np.array([rng.uniform(6600, 60000), rng.uniform(0.01, 0.95), rng.uniform(0.05, 3.0),
                        rng.uniform(0, TWO_PI), rng.uniform(0, TWO_PI), rng.uniform(0, TWO_PI)])
        rv = el.kep_to_cart(MU, kep)
        ref = textbook_coe(MU, rv)
        got = el.cart_to_kep(MU, rv)
        np.testing.assert_allclose(got[:3], ref[:3], rtol=1e-9, atol=1e-9)
        for j in (3, 4, 5):
            assert angle_diff(got[j], ref[j]) < 1e-7
            assert angle_diff(got[j], kep[j]) < 1e-7


def test_invariants_energy_and_angular_momentum():
    rng = np.random.default_rng(3)
    for _ in range(200):
        e = rng.uniform(0, 0.99)
        a = rng.uniform(6600, 40000) / (1 - e)
        kep = np.array([a, e, rng.uniform(0, math.pi), rng.uniform(0, TWO_PI),
                        rng.uniform(0, TWO_PI), rng.uniform(0, TWO_PI)])
        rv = el.kep_to_cart(MU, kep)
        r, v = rv[:3], rv[3:]
        energy = v @ v / 2 - MU / np.linalg.norm(r)
        h = np.cross(r, v)
        assert energy == pytest.approx(-MU / (2 * a), rel=1e-12)
        assert np.linalg.norm(h) == pytest.approx(math.sqrt(MU * a * (1 - e * e)), rel=1e-12)
        assert math.acos(h[2] / np.linalg.norm(h)) == pytest.approx(kep[2], abs=1e-7)
        assert np.linalg.norm(r) == pytest.approx(a * (1 - e * e) / (1 + e * math.cos(kep[5])), rel=1e-12)


def test_singular_conventions():
    # circular inclined: argp = 0, nu = argument of latitude
    kep = el.cart_to_kep(MU, el.kep_to_cart(MU, np.array([7000.0, 0.0, 0.9, 1.0, 0.7, 0.5])))
    assert kep[4] == 0.0 and kep[5] == pytest.approx(1.2, abs=1e-12)
    # equatorial prograde: raan = 0, argp = longitude of periapsis
    kep = el.cart_to_kep(MU, el.kep_to_cart(MU, np.array([9000.0, 0.3, 0.0, 1.0, 1.2, 4.0])))
    assert kep[3] == 0.0 and kep[4] == pytest.approx(2.2, abs=1e-12)
    # circular equatorial: nu = true longitude = atan2(y, x)
    rv = el.kep_to_cart(MU, np.array([7000.0, 0.0, 0.0, 1.0, 2.0, 3.0]))
    kep = el.cart_to_kep(MU, rv)
    assert kep[3] == 0.0 and kep[4] == 0.0
    assert kep[5] == pytest.approx(math.atan2(rv[1], rv[0]) % TWO_PI, abs=1e-12)
    assert kep[5] == pytest.approx(6.0, abs=1e-12)
    # retrograde equatorial: angles measured in the direction of motion from x
    rv = el.kep_to_cart(MU, np.array([7000.0, 0.0, math.pi, 0.0, 0.0, 0.5]))
    assert math.atan2(rv[1], rv[0]) == pytest.approx(-0.5, abs=1e-12)
    kep = el.cart_to_kep(MU, rv)
    assert kep[2] == pytest.approx(math.pi, abs=1e-15) and kep[5] == pytest.approx(0.5, abs=1e-12)
    # normalize_kep is state preserving
    for raw in ([9000.0, 0.3, 1e-13, 1.0, 1.2, 4.0], [9000.0, 0.3, math.pi, 1.0, 1.2, 4.0],
                [7000.0, 0.0, 0.4, 1.0, 1.2, 4.0]):
        raw = np.array(raw)
        assert_same_state(el.kep_to_cart(MU, raw), el.kep_to_cart(MU, el.normalize_kep(raw)), 1e-12)


def test_mee_definition_and_cart_agreement():
    kep = np.array([8000.0, 0.2, 0.6, 1.1, 2.3, 0.4])
    mee = el.kep_to_mee(kep)
    np.testing.assert_allclose(mee, [8000.0 * (1 - 0.04), 0.2 * math.cos(3.4), 0.2 * math.sin(3.4),
                                     math.tan(0.3) * math.cos(1.1), math.tan(0.3) * math.sin(1.1),
                                     3.8], rtol=1e-14)
    assert_same_state(el.kep_to_cart(MU, kep), el.mee_to_cart(MU, mee), 1e-13)


def test_mee_retrograde_limit_keeps_precision():
    # i = 180 deg - 1e-6 deg: h, k ~ 1e8, state still reproduced to round-off
    kep = np.array([7000.0, 0.01, math.radians(180.0 - 1e-6), 1.0, 2.0, 3.0])
    rv = el.kep_to_cart(MU, kep)
    mee = el.cart_to_mee(MU, rv)
    t = math.tan(kep[2] / 2)
    assert math.hypot(mee[3], mee[4]) == pytest.approx(t, rel=1e-7)
    assert_same_state(rv, el.mee_to_cart(MU, mee), 1e-10)
    back = el.mee_to_kep(mee)
    assert back[2] == pytest.approx(kep[2], abs=1e-13)
    # exactly retrograde equatorial stays finite
    rv = el.kep_to_cart(MU, np.array([7000.0, 0.1, math.pi, 0.0, 0.3, 1.0]))
    mee = el.cart_to_mee(MU, rv)
    assert np.all(np.isfinite(mee)) and np.all(np.isfinite(el.mee_to_cart(MU, mee)))
    assert_same_state(rv, el.mee_to_cart(MU, mee), 1e-10)


angles = st.floats(0.0, TWO_PI, exclude_max=True)


@st.composite
def orbits(draw):
    e = draw(st.one_of(st.just(0.0), st.floats(0.0, 0.99), st.just(0.99)))
    a = draw(st.floats(6600.0, 100000.0))
    i = draw(st.one_of(st.just(0.0), st.just(math.pi / 2), st.just(math.pi - 1e-8),
                       st.floats(0.0, math.pi - 1e-8)))
    return np.array([a, e, i, draw(angles), draw(angles), draw(angles)])


@settings(max_examples=300, deadline=None)
@given(orbits())
@example(np.array([6.6e+03, 0.0, 1.0e-11, 2.0, 0.0, 1.0]))
def test_property_round_trips(kep):
    rv = el.kep_to_cart(MU, kep)
    k2 = el.cart_to_kep(MU, rv)
    m = el.cart_to_mee(MU, rv)
    m2 = el.kep_to_mee(kep)
    k3 = el.mee_to_kep(m)
    for x in (rv, k2, m, m2, k3):
        assert np.all(np.isfinite(x))
    # states tolerate the folding of e, sin i below E_TOL, I_TOL (1e-11) into the conventions:
    # folding an inclination just under I_TOL moves position and velocity by up to about twice
    # that, relative (hypothesis found i = 1e-11 with 1.53e-11)
    tol = 2.5 * max(el.E_TOL, el.I_TOL)
    assert_same_state(rv, el.kep_to_cart(MU, k2), tol)
    assert_same_state(rv, el.mee_to_cart(MU, m), tol)
    assert_same_state(rv, el.mee_to_cart(MU, m2), tol)
    assert_same_state(rv, el.kep_to_cart(MU, k3), tol)
    assert_same_state(rv, el.kep_to_cart(MU, el.mee_to_kep(m2)), tol)


@settings(max_examples=300, deadline=None)
@given(st.floats(0.0, 1.0 - 1e-9), st.floats(-50.0, 50.0))
def test_property_kepler_equation(e, M):
    E = el.mean_to_eccentric(M, e)
    assert abs(E - e * math.sin(E) - M) <= 1e-14 * max(1.0, abs(M))
    # same revolution as M
    assert abs(E - M) <= e + 1e-12
    nu = el.mean_to_true(M, e)
    assert el.true_to_eccentric(nu, e) == pytest.approx(E, abs=1e-12 * max(1.0, abs(E)) / max(1e-3, 1 - e))


@pytest.mark.parametrize("e", [0.0, 1e-9, 0.3, 0.8, 0.99, 0.999999, 1 - 1e-12])
def test_kepler_equation_grid(e):
    for M in np.linspace(-4 * math.pi, 4 * math.pi, 4001):
        E = el.mean_to_eccentric(M, e)
        assert abs(E - e * math.sin(E) - M) <= 1e-14 * max(1.0, abs(M)), (M, E)


def test_anomaly_conversions_against_half_angle_formula():
    for e in (0.0, 0.1, 0.7, 0.99):
        for nu in np.linspace(-3.0, 3.0, 61):
            E = el.true_to_eccentric(nu, e)
            ref = 2 * math.atan(math.sqrt((1 - e) / (1 + e)) * math.tan(nu / 2))
            assert E == pytest.approx(ref, abs=1e-12)
            assert el.eccentric_to_true(E, e) == pytest.approx(nu, abs=1e-11)
            M = el.true_to_mean(nu, e)
            assert el.mean_to_true(M, e) == pytest.approx(nu, abs=1e-10)
    # revolutions are kept
    assert el.true_to_mean(TWO_PI * 3 + 1.0, 0.3) == pytest.approx(TWO_PI * 3 + el.true_to_mean(1.0, 0.3))
    assert el.mean_to_true(-TWO_PI + 0.5, 0.3) == pytest.approx(-TWO_PI + el.mean_to_true(0.5, 0.3))


def test_helpers():
    geo = 42164.1696
    assert el.period(MU, geo) == pytest.approx(86164.0905, rel=2e-6)  # sidereal day
    assert el.semi_major_axis_from_period(MU, el.period(MU, 7000.0)) == pytest.approx(7000.0, rel=1e-14)
    assert el.mean_motion(MU, 7000.0) * el.period(MU, 7000.0) == pytest.approx(TWO_PI)
    assert el.mean_motion(MU, -7000.0) == el.mean_motion(MU, 7000.0)
    assert el.circular_velocity(MU, R_EARTH) == pytest.approx(7.905, abs=1e-3)
    assert el.wrap_2pi(-1e-20) == 0.0 and el.wrap_2pi(TWO_PI) == 0.0
    assert el.wrap_2pi(-0.5) == pytest.approx(TWO_PI - 0.5)


def test_batch_forms_match_scalar():
    rng = np.random.default_rng(11)
    kep = np.column_stack([rng.uniform(6600, 40000, 50), rng.uniform(0, 0.9, 50),
                           rng.uniform(0, 3.1, 50), rng.uniform(0, 6.2, (50, 3))])
    rv = el.kep_to_cart_batch(MU, kep)
    mee = el.kep_to_mee_batch(kep)
    for j in range(50):
        np.testing.assert_array_equal(rv[j], el.kep_to_cart(MU, kep[j]))
        np.testing.assert_array_equal(mee[j], el.kep_to_mee(kep[j]))
    np.testing.assert_array_equal(el.cart_to_kep_batch(MU, rv)[7], el.cart_to_kep(MU, rv[7]))
    np.testing.assert_array_equal(el.cart_to_mee_batch(MU, rv)[7], el.cart_to_mee(MU, rv[7]))
    np.testing.assert_array_equal(el.mee_to_kep_batch(mee)[7], el.mee_to_kep(mee[7]))
    np.testing.assert_array_equal(el.mee_to_cart_batch(MU, mee)[7], el.mee_to_cart(MU, mee[7]))
