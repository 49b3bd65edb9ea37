"""Elliptic-orbit laws flown on the full (not averaged) two-body + thrust dynamics (validate).

The kernel's thrust-direction law is applied to the osculating state at every step of a DOP853
integration (rtol 1e-10) for the kernel's time of flight. The osculating elements are averaged
over the last revolution (short-period terms in argp reach eps/(g e) ~ 1e-2 rad here, so final
osculating values would not test anything) and compared with the kernel's time history at the
middle of that revolution. Tolerances: 3e-3 relative on the changed element, 3e-3 (a relative,
e and argp absolute) on the held ones; eps/g ~ 1e-3.
"""
import math

import numpy as np
import pytest

from deploy_planner.transfers.analytical import eccentricity as ecc
from deploy_planner.transfers.analytical import periapsis as per
from deploy_planner.transfers.analytical import semimajor

from . import reference as ref

MU = 398600.4418
EPS = 2e-6


def fly(kep0, law, tof):
    """Mean elements over the last revolution and the time of its middle [s]."""
    sol = ref.integrate_cartesian(kep0, MU, law, tof, dense_output=True)
    kf = ref.rv2kep(sol.y[:, -1], MU)
    period = 2 * math.pi * math.sqrt(kf[0] ** 3 / MU)
    ts = np.linspace(tof - period, tof, 401)
    kk = np.array([ref.rv2kep(sol.sol(t), MU) for t in ts])
    return np.trapezoid(kk, ts, axis=0) / period, tof - 0.5 * period


def rtn(alpha, beta):
    return (EPS * math.cos(beta) * math.sin(alpha), EPS * math.cos(beta) * math.cos(alpha), EPS * math.sin(beta))


@pytest.mark.validate
@pytest.mark.parametrize("law_id", [ecc.POLLARD, ecc.BURT])
def test_ecc_laws_cartesian(law_id):
    a, e0, ef = 12000.0, 0.1, 0.25
    kep0 = np.array([a, e0, 0.7, 0.3, 1.0, 0.0])
    dv, tof = ecc.ecc_transfer(MU, a, e0, ef, EPS, law_id)

    def law(k):
        if law_id == ecc.POLLARD:
            return rtn(*ecc.pollard_e_angles(k[5], True))
        return rtn(*ecc.burt_e_angles(ref.E_from_nu(k[5], k[1]), True))

    km, tm = fly(kep0, law, tof)
    assert km[1] == pytest.approx(ecc.ecc_at(MU, a, e0, ef, EPS, law_id, tm), rel=3e-3)
    assert km[0] == pytest.approx(a, rel=3e-3)
    # argp has no first-order secular rate (orbit-average tests), but a second-order drift
    # linear in eps: measured mean drift 0.0202 / 0.0101 / 0.0051 rad (Burt) and
    # 0.0021 / 0.0010 / 0.0005 rad (Pollard) at eps = 4e-6 / 2e-6 / 1e-6 km/s^2 for this case
    assert abs(km[4] - kep0[4]) < (0.015 if law_id == ecc.BURT else 3e-3)


@pytest.mark.validate
def test_burt_a_law_cartesian():
    a0, af, e = 10000.0, 11000.0, 0.3
    kep0 = np.array([a0, e, 0.7, 0.3, 1.0, 0.0])
    dv, tof, _ = semimajor.burt_a_transfer(MU, a0, af, e, EPS)
    km, tm = fly(kep0, lambda k: rtn(*semimajor.burt_a_angles(k[1], ref.E_from_nu(k[5], k[1]), True)), tof)
    assert km[0] == pytest.approx(semimajor.burt_a_sma(MU, a0, af, e, EPS, tm), rel=3e-3)
    assert abs(km[1] - e) < 3e-3
    assert abs(km[4] - kep0[4]) < 3e-3


@pytest.mark.validate
@pytest.mark.parametrize("law_id", [per.TRANSVERSE, per.RADIAL, per.PARALLEL])
def test_argp_laws_cartesian(law_id):
    a, e, w0, wf = 12000.0, 0.3, 1.0, 1.2
    kep0 = np.array([a, e, 0.7, 0.3, w0, 0.0])
    dv, tof = per.argp_transfer(MU, a, e, w0, wf, EPS, law_id)

    def law(k):
        d = per.argp_direction(k[1], k[5], law_id, True)
        return (EPS * d[0], EPS * d[1], EPS * d[2])

    km, tm = fly(kep0, law, tof)
    assert km[4] - w0 == pytest.approx(per.argp_at(MU, a, e, w0, wf, EPS, law_id, tm) - w0, rel=3e-3)
    assert km[0] == pytest.approx(a, rel=3e-3)
    assert abs(km[1] - e) < 3e-3
