"""Universal-variable Kepler propagation against high-accuracy numerical integration."""
import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from deploy_planner.astro import kepler
from deploy_planner.astro.constants import MU_EARTH
from deploy_planner.astro.elements import kep_to_cart, period

MU = MU_EARTH


def integrate(rv0, dt):
    def rhs(_t, y):
        r = y[:3]
        return np.r_[y[3:], -MU * r / np.linalg.norm(r) ** 3]

    sol = solve_ivp(rhs, (0.0, dt), rv0, method="DOP853", rtol=1e-12, atol=1e-12)
    assert sol.success
    return sol.y[:, -1]


CASES = {
    # name: (kep, dt [s], relative tolerance on position)
    "leo_quarter": ([7000.0, 0.001, 0.9, 0.3, 0.2, 0.1], 1500.0, 1e-9),
    "elliptic_multi_period": ([12000.0, 0.6, 0.5, 1.0, 2.0, 0.3], 5.3 * period(MU, 12000.0), 1e-8),
    "elliptic_backward": ([9000.0, 0.3, 1.2, 4.0, 1.0, 2.0], -2.4 * period(MU, 9000.0), 1e-8),
    "near_parabolic": ([6700.0 / 0.001, 0.999, 0.4, 0.1, 0.3, 0.0], 20000.0, 1e-8),
    "hyperbolic": ([-15000.0, 1.5, 0.3, 0.5, 0.2, -0.5], 8000.0, 1e-9),
    "hyperbolic_backward": ([-15000.0, 1.5, 0.3, 0.5, 0.2, 0.5], -6000.0, 1e-9),
}


@pytest.mark.parametrize("name", sorted(CASES))
def test_propagate_matches_dop853(name):
    kep, dt, tol = CASES[name]
    rv0 = kep_to_cart(MU, np.array(kep))
    r, v = kepler.propagate(MU, rv0[:3], rv0[3:], dt)
    ref = integrate(rv0, dt)
    assert np.linalg.norm(r - ref[:3]) / np.linalg.norm(ref[:3]) < tol
    assert np.linalg.norm(v - ref[3:]) / np.linalg.norm(ref[3:]) < tol


def test_exactly_parabolic_matches_dop853():
    rp = 7000.0
    r0 = np.array([rp, 0.0, 0.0])
    v0 = np.array([0.0, math.sqrt(2 * MU / rp), 0.0])
    r, v = kepler.propagate(MU, r0, v0, 3000.0)
    ref = integrate(np.r_[r0, v0], 3000.0)
    assert np.linalg.norm(r - ref[:3]) / np.linalg.norm(ref[:3]) < 1e-9
    # Barker's equation gives the true anomaly reached
    D = math.tan(math.atan2(r[1], r[0]) / 2)
    p = 2 * rp
    assert 0.5 * math.sqrt(p ** 3 / MU) * (D + D ** 3 / 3) == pytest.approx(3000.0, rel=1e-10)


def test_full_periods_return_to_start():
    rv0 = kep_to_cart(MU, np.array([26560.0, 0.7, 1.1, 0.4, 0.8, 2.0]))
    T = period(MU, 26560.0)
    r, v = kepler.propagate(MU, rv0[:3], rv0[3:], 100 * T)
    np.testing.assert_allclose(r, rv0[:3], rtol=0, atol=1e-6)
    np.testing.assert_allclose(v, rv0[3:], rtol=0, atol=1e-9)


def test_forward_then_backward_is_identity():
    rv0 = kep_to_cart(MU, np.array([8000.0, 0.2, 0.5, 0.1, 0.2, 0.3]))
    r, v = kepler.propagate(MU, rv0[:3], rv0[3:], 12345.0)
    r2, v2 = kepler.propagate(MU, r, v, -12345.0)
    np.testing.assert_allclose(np.r_[r2, v2], rv0, rtol=1e-11, atol=1e-10)


def test_energy_and_angular_momentum_conserved():
    rng = np.random.default_rng(5)
    for _ in range(200):
        e = rng.choice([rng.uniform(0, 0.95), rng.uniform(1.05, 3.0)])
        rp = rng.uniform(6600, 20000)
        a = rp / (1 - e)
        kep = np.array([a, e, rng.uniform(0, 3.1), rng.uniform(0, 6.28), rng.uniform(0, 6.28), 0.3])
        rv0 = kep_to_cart(MU, kep)
        dt = rng.uniform(-30000, 30000)
        r, v = kepler.propagate(MU, rv0[:3], rv0[3:], dt)
        en0 = rv0[3:] @ rv0[3:] / 2 - MU / np.linalg.norm(rv0[:3])
        en = v @ v / 2 - MU / np.linalg.norm(r)
        assert en == pytest.approx(en0, rel=1e-10)
        np.testing.assert_allclose(np.cross(r, v), np.cross(rv0[:3], rv0[3:]),
                                   rtol=0, atol=1e-10 * np.linalg.norm(np.cross(rv0[:3], rv0[3:])))


def test_batch_matches_scalar():
    kep = np.array([[7000.0, 0.01, 0.5, 0.0, 0.0, 0.0], [-20000.0, 1.3, 0.2, 1.0, 1.0, 0.1]])
    rv = np.array([kep_to_cart(MU, k) for k in kep])
    dt = np.array([1000.0, -500.0])
    r, v = kepler.propagate_batch(MU, rv[:, :3], rv[:, 3:], dt)
    for j in range(2):
        rj, vj = kepler.propagate(MU, rv[j, :3], rv[j, 3:], dt[j])
        np.testing.assert_array_equal(r[j], rj)
        np.testing.assert_array_equal(v[j], vj)
