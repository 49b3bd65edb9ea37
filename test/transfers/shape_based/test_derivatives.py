"""Every analytical derivative of the shape against a 6th-order central finite difference."""
import math

import numpy as np
import pytest

from deploy_planner.transfers.shape_based._arc import arc_setup
from deploy_planner.transfers.shape_based._chi import bump8, chi7, chi8
from deploy_planner.transfers.shape_based._orbit import orbit_point
from deploy_planner.transfers.shape_based._shape import shape_geometry, shape_point

from .cases import LEO_CASES, TABLE_3_2, rv


def fd6(f, x, h):
    """6th-order central finite difference of the scalar function f at x."""
    return (-f(x - 3 * h) + 9 * f(x - 2 * h) - 45 * f(x - h) + 45 * f(x + h) - 9 * f(x + 2 * h)
            + f(x + 3 * h)) / (60.0 * h)


def check_chain(fun, n_deriv, xs, h, rtol):
    """fun(x) -> tuple whose items 0..n_deriv are a value and its successive derivatives."""
    for x in xs:
        vals = fun(x)
        scale = [max(abs(vals[j]), 1e-300) for j in range(n_deriv + 1)]
        for j in range(n_deriv):
            num = fd6(lambda t: fun(t)[j], x, h)
            ref = max(scale[j + 1], max(scale) * 1e-3)
            assert abs(num - vals[j + 1]) <= rtol * ref, (x, j, num, vals[j + 1])


ALL_CASES = [("table_3_2",) + TABLE_3_2] + [(n, None, k1, k2) for n, k1, k2 in LEO_CASES]


def setup(case):
    name, mu, k1, k2 = case
    if mu is None:
        from deploy_planner.astro.constants import MU_EARTH
        mu = MU_EARTH
    return mu, arc_setup(mu, rv(mu, k1), rv(mu, k2))


XS = np.linspace(0.03, 0.97, 9)


def test_chi7_derivatives_and_boundary_conditions():
    check_chain(chi7, 3, XS, 1e-3, 1e-9)
    for x, want in ((0.0, (0, 0, 0, 0)), (1.0, (1, 0, 0, 0))):
        assert np.allclose(chi7(x), want, atol=1e-12)  # eqs. 2.23-2.25 and chi''' = 0


@pytest.mark.parametrize("a_s", [-30.0, -1.0, 2.5, 40.0])
def test_chi8_derivatives_and_boundary_conditions(a_s):
    check_chain(lambda x: chi8(x, a_s), 3, XS, 1e-3, 1e-8)
    check_chain(bump8, 3, XS, 1e-3, 1e-7)
    # eq. 2.27 as printed
    x = 0.37
    poly = a_s * x**8 - (20 + 4 * a_s) * x**7 + (70 + 6 * a_s) * x**6 - (84 + 4 * a_s) * x**5 + (35 + a_s) * x**4
    assert chi8(x, a_s)[0] == pytest.approx(poly, rel=1e-13)
    for x, want in ((0.0, (0, 0, 0, 0)), (1.0, (1, 0, 0, 0))):
        assert np.allclose(chi8(x, a_s), want, atol=1e-9)


@pytest.mark.parametrize("case", ALL_CASES, ids=[c[0] for c in ALL_CASES])
@pytest.mark.parametrize("which", [0, 1])
def test_orbit_declination_and_distance_derivatives(case, which):
    mu, (frame, psi, o1, o2, st) = setup(case)
    orb = (o1, o2)[which]
    ths = np.linspace(0.1, psi - 0.1, 11)
    check_chain(lambda t: orbit_point(t, orb)[0:4], 3, ths, 1e-3, 1e-8)
    check_chain(lambda t: orbit_point(t, orb)[4:8], 3, ths, 1e-3, 1e-8)


def test_orbit_point_matches_seed_spherical_triangle():
    """eqs. 2.43, 2.44, 2.47, 2.48 (departure orbit, node at r1) against the node form."""
    for alpha in (0.05, 0.4, 1.2):
        orb = np.array([1.0, 0.0, 0.0, 0.0, math.cos(alpha), math.sin(alpha), 1.0, 0.0, math.tan(alpha)])
        psi = 5.0
        for x in (0.1, 0.3, 0.55, 0.8):
            th = psi * x
            sb = math.sqrt(1 - (math.sin(alpha) * math.cos(th)) ** 2)
            beta = math.acos(math.sin(alpha) * math.cos(th))
            sin_d = math.sin(alpha) * math.sin(th) / sb  # eq. 2.43
            d = math.asin(sin_d)
            beta1 = psi * math.sin(alpha) * math.sin(th) / math.sin(beta)  # eq. 2.48
            d1 = (psi * math.sin(alpha) * math.cos(th) - beta1 * math.cos(beta) * sin_d) / (
                math.cos(d) * math.sin(beta))  # eq. 2.44
            got = orbit_point(th, orb)
            assert got[0] == pytest.approx(d, abs=1e-13)
            assert psi * got[1] == pytest.approx(d1, rel=1e-11, abs=1e-13)


@pytest.mark.parametrize("case", ALL_CASES, ids=[c[0] for c in ALL_CASES])
@pytest.mark.parametrize("a_s", [0.0, 3.0])
def test_shape_derivatives(case, a_s):
    mu, (frame, psi, o1, o2, st) = setup(case)
    g = lambda x: shape_geometry(x, psi, o1, o2, a_s)
    check_chain(lambda x: g(x)[0:4], 3, XS, 1e-3, 1e-8)  # s (eq. 2.39)
    check_chain(lambda x: g(x)[4:8], 3, XS, 1e-3, 1e-8)  # delta (eq. 2.38)
    check_chain(lambda x: g(x)[8:12], 3, XS, 1e-3, 1e-8)  # r (eq. 2.34)
    check_chain(lambda x: g(x)[12:15], 2, XS, 1e-3, 1e-8)  # z (eq. 2.35)


@pytest.mark.parametrize("case", ALL_CASES, ids=[c[0] for c in ALL_CASES])
def test_xddot_is_half_the_derivative_of_xdot_squared(case):
    """eq. 2.16 with the corrected eq. 2.17 (the printed one fails this test)."""
    mu, (frame, psi, o1, o2, st) = setup(case)
    for x in XS:
        num = 0.5 * fd6(lambda t: shape_point(mu, t, psi, o1, o2, 0.0)[0], x, 1e-3)
        xdd = shape_point(mu, x, psi, o1, o2, 0.0)[1]
        assert num == pytest.approx(xdd, rel=1e-7, abs=1e-9 * abs(shape_point(mu, x, psi, o1, o2, 0.0)[0]))


def test_printed_eq_2_17_would_fail():
    """Guard: the seed's De' (without the factor 2) disagrees with the finite difference."""
    mu, (frame, psi, o1, o2, st) = setup(ALL_CASES[0])
    x = 0.4
    s0, s1, _, _, _, _, _, _, r0, r1, r2, r3, *_ = shape_geometry(x, psi, o1, o2, 0.0)

    def de(t):
        s, _, _, _, _, _, _, _, r, rp, rpp, *_ = shape_geometry(t, psi, o1, o2, 0.0)
        return s**3 * (r * psi**2 - rpp + 2 * rp**2 / r)

    de_num = fd6(de, x, 1e-3)
    de_seed = 3 * s1 / s0 * de(x) + s0**3 * (r1 * psi**2 - r3 + (2 * r0 * r1 * r2 - r1**3) / r0**2)
    de_ours = 3 * s1 / s0 * de(x) + s0**3 * (r1 * psi**2 - r3 + (4 * r0 * r1 * r2 - 2 * r1**3) / r0**2)
    assert de_ours == pytest.approx(de_num, rel=1e-8)
    assert abs(de_seed - de_num) > 1e-4 * abs(de_num)
