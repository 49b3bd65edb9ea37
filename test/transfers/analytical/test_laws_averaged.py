"""Chapter-2 laws against orbit averages of the Cartesian-Jacobian element rates (reference.py).

Each test freezes the elements, applies the kernel's own thrust-direction law over one
revolution and averages the osculating rates with scipy quad; the kernel's analytical secular
rate must agree to the stated relative tolerance (finite-difference Jacobian: ~1e-9).
"""
import math

import numpy as np
import pytest
from scipy.integrate import quad

from deploy_planner.transfers.analytical import eccentricity as ecc
from deploy_planner.transfers.analytical import periapsis as per
from deploy_planner.transfers.analytical import plane, semimajor
from deploy_planner.transfers.analytical._elliptic import ellipe, ellipk

from . import reference as ref

MU = 398600.4418
EPS = 1e-7  # km/s^2
RTOL = 1e-7


def rtn(eps, alpha, beta):
    return (eps * math.cos(beta) * math.sin(alpha), eps * math.cos(beta) * math.cos(alpha), eps * math.sin(beta))


def test_reference_jacobian_matches_textbook_gauss():
    rng = np.random.default_rng(3)
    for _ in range(20):
        kep = np.array([rng.uniform(7000, 40000), rng.uniform(0.01, 0.8), rng.uniform(0.1, 3.0),
                        rng.uniform(0, 6.28), rng.uniform(0, 6.28), rng.uniform(0, 6.28)])
        u = rng.normal(size=3) * 1e-7
        fd = ref.element_rates(kep, MU, u)
        an = ref.gauss_rates(kep, MU, u)
        scale = np.abs(an) + 1e-3 * np.abs(an).max(initial=0) * np.array([1, 0, 0, 0, 0]) + 1e-16
        assert np.all(np.abs(fd - an) <= 1e-6 * scale + 1e-15)


@pytest.mark.parametrize("m", [0.0, 1e-6, 0.3, 0.7, 0.95, 0.9999])
def test_elliptic_integrals_match_scipy(m):
    from scipy.special import ellipe as se, ellipk as sk
    assert ellipk(m) == pytest.approx(sk(m), rel=1e-14)
    assert ellipe(m) == pytest.approx(se(m), rel=1e-13)


@pytest.mark.parametrize("e", [0.0, 0.1, 0.5, 0.8])
def test_max_a_f_and_g_match_quadrature(e):
    f = quad(lambda t: math.sqrt(1 + e * e + 2 * e * math.cos(t)) / (1 + e * math.cos(t)) ** 2, 0, 2 * math.pi,
             epsrel=1e-13, limit=200)[0]
    g = quad(lambda t: (e + math.cos(t)) / ((1 + e * math.cos(t)) ** 2 * math.sqrt(1 + e * e + 2 * e * math.cos(t))),
             0, 2 * math.pi, epsrel=1e-12, epsabs=1e-13, limit=200)[0]
    assert semimajor.max_a_f(e) == pytest.approx(f, rel=1e-12)
    assert semimajor.max_a_g(e) == pytest.approx(g, rel=1e-10, abs=1e-13)


@pytest.mark.parametrize("e", [0.05, 0.3, 0.6])
@pytest.mark.parametrize("raising", [True, False])
def test_max_a_rates_against_orbit_average(e, raising):
    kep = np.array([12000.0, e, 0.9, 0.4, 0.7, 0.0])
    law = lambda k: rtn(EPS, *semimajor.max_a_angles(k[1], k[5], raising))  # noqa: E731
    avg = ref.orbit_average(kep, MU, law)
    da, de = semimajor.max_a_rates(MU, kep[0], e, EPS)
    s = 1.0 if raising else -1.0
    assert avg[0] == pytest.approx(s * da, rel=RTOL)
    assert avg[1] == pytest.approx(s * de, rel=1e-6)
    # the seed's claim "Delta e_2pi = 0" is false: the eccentricity drifts (circularises when raising)
    assert s * avg[1] < -1e-3 * abs(avg[0]) / kep[0]
    assert abs(avg[2]) < 1e-15 and abs(avg[3]) < 1e-15 and abs(avg[4]) < 1e-6 * abs(avg[0]) / kep[0]


@pytest.mark.parametrize("e", [0.05, 0.3, 0.7])
@pytest.mark.parametrize("raising", [True, False])
def test_burt_a_law_keeps_e_and_gives_eq_2_55(e, raising):
    kep = np.array([9000.0, e, 0.5, 1.0, 2.0, 0.0])

    def law(k):
        E = ref.E_from_nu(k[5], k[1])
        return rtn(EPS, *semimajor.burt_a_angles(k[1], E, raising))

    avg = ref.orbit_average(kep, MU, law, breaks_E=(0.0, math.pi))
    s = 1.0 if raising else -1.0
    assert avg[0] == pytest.approx(s * semimajor.burt_a_rate(MU, kep[0], e, EPS), rel=RTOL)
    assert abs(avg[1]) < 1e-7 * abs(avg[0]) / kep[0]  # de/dt = 0
    assert abs(avg[4]) < 1e-7 * abs(avg[0]) / kep[0]  # dargp/dt = 0


def test_burt_a_wrong_sign_of_radial_part_changes_e():
    """With u_R of the opposite sign (positive where sin E < 0) e is not held: the sign matters."""
    e = 0.3
    kep = np.array([9000.0, e, 0.5, 1.0, 2.0, 0.0])

    def law(k):
        E = ref.E_from_nu(k[5], k[1])
        return rtn(EPS, *semimajor.burt_a_angles(k[1], -E, True))

    avg = ref.orbit_average(kep, MU, law, breaks_E=(0.0, math.pi))
    assert abs(avg[1]) > 0.1 * abs(avg[0]) / kep[0]


@pytest.mark.parametrize("law_id", [ecc.POLLARD, ecc.BURT])
@pytest.mark.parametrize("e", [0.02, 0.3, 0.7])
@pytest.mark.parametrize("increase", [True, False])
def test_eccentricity_laws_against_orbit_average(law_id, e, increase):
    kep = np.array([15000.0, e, 1.1, 0.3, 0.8, 0.0])

    def law(k):
        if law_id == ecc.POLLARD:
            return rtn(EPS, *ecc.pollard_e_angles(k[5], increase))
        return rtn(EPS, *ecc.burt_e_angles(ref.E_from_nu(k[5], k[1]), increase))

    avg = ref.orbit_average(kep, MU, law, breaks_E=(math.pi / 2, 3 * math.pi / 2))
    s = 1.0 if increase else -1.0
    rate = ecc.ecc_rate(MU, kep[0], e, EPS, law_id)
    assert avg[1] == pytest.approx(s * rate, rel=RTOL)
    assert abs(avg[0]) < 1e-7 * rate * kep[0]
    assert abs(avg[4]) < 1e-7 * rate / e


@pytest.mark.parametrize("law_id", [per.TRANSVERSE, per.RADIAL, per.PARALLEL])
@pytest.mark.parametrize("e", [0.05, 0.4, 0.75])
@pytest.mark.parametrize("increase", [True, False])
def test_argp_laws_against_orbit_average(law_id, e, increase):
    kep = np.array([11000.0, e, 0.7, 2.0, 1.3, 0.0])

    def law(k):
        d = per.argp_direction(k[1], k[5], law_id, increase)
        return (EPS * d[0], EPS * d[1], EPS * d[2])

    avg = ref.orbit_average(kep, MU, law, breaks_E=(0.0, math.pi))
    s = 1.0 if increase else -1.0
    rate = per.argp_rate(MU, kep[0], e, EPS, law_id)
    assert avg[4] == pytest.approx(s * rate, rel=RTOL)
    assert abs(avg[0]) < 1e-7 * rate * kep[0]
    assert abs(avg[1]) < 1e-7 * rate
    assert abs(avg[2]) < 1e-15 and abs(avg[3]) < 1e-15


@pytest.mark.parametrize("inc", [0.3, 1.2, 2.5])
@pytest.mark.parametrize("increase", [True, False])
def test_plane_laws_against_orbit_average(inc, increase):
    # near-circular (e = 1e-6) so that the reference conversion stays regular
    kep = np.array([8000.0, 1e-6, inc, 0.9, 0.0, 0.0])
    s = 1.0 if increase else -1.0
    law_i = lambda k: rtn(EPS, 0.0, plane.inc_yaw(k[4] + k[5], increase))  # noqa: E731
    law_o = lambda k: rtn(EPS, 0.0, plane.raan_yaw(k[4] + k[5], increase))  # noqa: E731
    brk = tuple(x for x in np.arange(4) * math.pi / 2)
    avg_i = ref.orbit_average(kep, MU, law_i, breaks_E=brk)
    avg_o = ref.orbit_average(kep, MU, law_o, breaks_E=brk)
    assert avg_i[2] == pytest.approx(s * plane.inc_rate(MU, kep[0], EPS), rel=1e-6)
    assert abs(avg_i[3]) < 1e-6 * plane.inc_rate(MU, kep[0], EPS)
    assert avg_o[3] == pytest.approx(s * plane.raan_rate(MU, kep[0], inc, EPS), rel=1e-6)
    assert abs(avg_o[2]) < 1e-6 * plane.raan_rate(MU, kep[0], inc, EPS)


@pytest.mark.parametrize("e,argp,beta,increase", [(0.3, 0.0, 0.4, True), (0.5, math.pi, -0.3, False),
                                                  (0.2, 0.7, 0.5, True)])
def test_pollard_e_i_rates_against_orbit_average(e, argp, beta, increase):
    """Eqs. 2.73 and 2.75, including the factor eps in dargp/dt that eq. 2.73 lacks."""
    kep = np.array([15000.0, e, 1.0, 0.3, argp, 0.0])

    def law(k):
        return rtn(EPS, *ecc.pollard_ei_angles(k[5], ref.E_from_nu(k[5], k[1]), beta, increase))

    avg = ref.orbit_average(kep, MU, law, breaks_E=(math.pi / 2, 3 * math.pi / 2))
    de, di, dw = ecc.pollard_ei_rates(MU, kep[0], e, kep[2], argp, EPS, beta, increase)
    assert avg[1] == pytest.approx(de, rel=RTOL)
    assert avg[2] == pytest.approx(di, rel=RTOL)
    assert avg[4] == pytest.approx(dw, rel=RTOL, abs=1e-20)
    assert abs(avg[0]) < 1e-7 * abs(de) * kep[0]
    # raan is held only on the law's domain sin(argp) = 0; elsewhere it drifts (the seed's
    # "Delta Omega_2pi = 0" after eq. 2.82 assumes argp = 0 or pi)
    if math.sin(argp) ** 2 < 1e-20:
        assert abs(avg[3]) < 1e-7 * abs(di)
    else:
        assert abs(avg[3]) > 0.1 * abs(di)
