"""Cylindrical shadow: point test, analytic entry/exit, random orbits checked point by point."""
import math

import numpy as np
import pytest

from deploy_planner.astro import eclipse
from deploy_planner.astro.constants import MU_EARTH, R_EARTH
from deploy_planner.astro.elements import kep_to_cart, kep_to_cart_batch, kep_to_mee

MU, RE = MU_EARTH, R_EARTH
TWO_PI = 2.0 * math.pi


def ang(a, b):
    return abs((a - b + math.pi) % TWO_PI - math.pi)


def test_points_in_and_out_of_shadow():
    s = np.array([2.0, 0.0, 0.0])  # need not be unit
    inside = [[-7000.0, 0.0, 0.0], [-7000.0, 6000.0, 0.0], [-1e6, 0.0, -6300.0], [-1.0, 0.0, 0.0]]
    outside = [[7000.0, 0.0, 0.0], [-7000.0, 6400.0, 0.0], [0.0, 1000.0, 0.0], [-7000.0, 4600.0, 4600.0]]
    for r in inside:
        assert eclipse.in_shadow_cylindrical(np.array(r), s, RE)
    for r in outside:
        assert not eclipse.in_shadow_cylindrical(np.array(r), s, RE)


@pytest.mark.parametrize("r, sun_angle", [(7000.0, 0.0), (6578.0, 1.0), (42164.0, 4.0)])
def test_circular_equatorial_sun_in_plane(r, sun_angle):
    kep = np.array([r, 0.0, 0.0, 0.0, 0.0, 0.0])
    s = np.array([math.cos(sun_angle), math.sin(sun_angle), 0.0])
    has, nu_in, nu_out = eclipse.eclipse_entry_exit(MU, kep, s, RE)
    half = math.asin(RE / r)
    assert has
    assert ang(nu_in, sun_angle + math.pi - half) < 1e-12
    assert ang(nu_out, sun_angle + math.pi + half) < 1e-12


@pytest.mark.parametrize("beta_deg", [0.0, 20.0, 50.0, 66.0])
def test_circular_orbit_beta_angle(beta_deg):
    r = 7000.0
    beta = math.radians(beta_deg)
    kep = np.array([r, 0.0, 1.0, 0.5, 0.0, 0.0])
    rv = kep_to_cart(MU, np.array([r, 0.0, 1.0, 0.5, 0.0, 0.0]))
    p_hat = rv[:3] / r
    h_hat = np.cross(rv[:3], rv[3:])
    h_hat /= np.linalg.norm(h_hat)
    s = math.cos(beta) * p_hat + math.sin(beta) * h_hat  # Sun over nu = 0, beta above the plane
    has, nu_in, nu_out = eclipse.eclipse_entry_exit(MU, kep, s, RE)
    if r * math.sin(beta) >= RE:
        assert not has
        return
    half = math.acos(math.sqrt(r * r - RE * RE) / (r * math.cos(beta)))
    assert has
    assert ang(nu_in, math.pi - half) < 1e-11
    assert ang(nu_out, math.pi + half) < 1e-11


def test_grazing_eclipse_shorter_than_sampling_is_found():
    r = 7000.0
    beta = math.asin(RE / r * (1.0 - 1e-7))
    kep = np.array([r, 0.0, 0.0, 0.0, 0.0, 0.0])
    s = np.array([math.cos(beta), 0.0, math.sin(beta)])
    has, nu_in, nu_out = eclipse.eclipse_entry_exit(MU, kep, s, RE)
    half = math.acos(math.sqrt(r * r - RE * RE) / (r * math.cos(beta)))
    assert half < math.radians(0.1)
    assert has
    assert ang(nu_in, math.pi - half) < 1e-7 and ang(nu_out, math.pi + half) < 1e-7
    # just outside the critical angle: no eclipse
    s = np.array([math.cos(beta * 1.001), 0.0, math.sin(beta * 1.001)])
    assert not eclipse.eclipse_entry_exit(MU, kep, s, RE)[0]


def test_no_eclipse_cases():
    kep = np.array([7000.0, 0.1, 0.0, 0.0, 0.0, 0.0])
    assert not eclipse.eclipse_entry_exit(MU, kep, np.array([0.0, 0.0, 1.0]), RE)[0]  # Sun on the normal
    assert not eclipse.eclipse_entry_exit(MU, np.array([-20000.0, 1.5, 0.0, 0.0, 0.0, 0.0]),
                                          np.array([1.0, 0.0, 0.0]), RE)[0]


def test_random_orbits_entry_exit_bound_the_sampled_shadow():
    rng = np.random.default_rng(21)
    nus = np.linspace(0.0, TWO_PI, 20000, endpoint=False)
    found = 0
    for _ in range(150):
        e = rng.uniform(0.0, 0.7)
        rp = RE + rng.uniform(200.0, 3000.0)
        kep = np.array([rp / (1 - e), e, rng.uniform(0, math.pi), rng.uniform(0, TWO_PI),
                        rng.uniform(0, TWO_PI), 0.0])
        s = rng.normal(size=3)
        s /= np.linalg.norm(s)
        has, nu_in, nu_out = eclipse.eclipse_entry_exit(MU, kep, s, RE)
        grid = np.tile(kep, (nus.size, 1))
        grid[:, 5] = nus
        pos = kep_to_cart_batch(MU, grid)[:, :3]
        along = pos @ s
        shade = (along < 0.0) & (np.einsum("ij,ij->i", pos, pos) - along ** 2 < RE * RE)
        if not has:
            assert not shade.any()
            continue
        found += 1
        arc = (nu_out - nu_in) % TWO_PI
        inside_arc = (nus - nu_in) % TWO_PI < arc
        near = np.minimum(np.abs((nus - nu_in + math.pi) % TWO_PI - math.pi),
                          np.abs((nus - nu_out + math.pi) % TWO_PI - math.pi))
        mismatch = (shade != inside_arc) & (near > 1e-9)
        assert not mismatch.any()
        # the shadow function changes sign at the returned anomalies
        for nu0, sign in ((nu_in, 1), (nu_out, -1)):
            for d, expect in ((-1e-7, sign < 0), (1e-7, sign > 0)):
                k = kep.copy()
                k[5] = nu0 + d
                assert eclipse.in_shadow_cylindrical(kep_to_cart(MU, k)[:3], s, RE) == expect
            k = kep.copy()
            k[5] = nu0
            r = kep_to_cart(MU, k)[:3]
            assert math.sqrt(r @ r - (r @ s) ** 2) == pytest.approx(RE, abs=1e-6)
            assert r @ s < 0
    assert found > 40


def test_mee_and_batch_forms():
    kep = np.array([8000.0, 0.1, 0.8, 1.0, 2.0, 0.0])
    s = np.array([0.3, -0.8, 0.2])
    has, nu_in, nu_out = eclipse.eclipse_entry_exit(MU, kep, s, RE)
    assert has
    has_l, l_in, l_out = eclipse.eclipse_entry_exit_mee(kep_to_mee(kep), s, RE)
    assert has_l
    assert ang(l_in, nu_in + 3.0) < 1e-12 and ang(l_out, nu_out + 3.0) < 1e-12
    out = eclipse.eclipse_entry_exit_batch(MU, np.array([kep, [7000.0, 0.0, 0.0, 0.0, 0.0, 0.0]]),
                                           np.array([0.0, 0.0, 1.0]), RE)
    assert out[1, 0] == 0.0
    out = eclipse.eclipse_entry_exit_batch(MU, kep[None, :], s, RE)
    np.testing.assert_array_equal(out[0], [1.0, nu_in, nu_out])
    assert eclipse.eclipse_exit_entry is eclipse.eclipse_entry_exit
