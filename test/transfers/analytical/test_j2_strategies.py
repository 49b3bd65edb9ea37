"""Seed 003 chapter 3 strategies: the printed example (thesis constants) within 0.5 %, the arc
averages against the orbit-averaged Gauss equations, and each strategy's closed forms against a
numerical integration of the averaged (a, i, raan) dynamics with J2 drift (solve_ivp)."""
import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from deploy_planner.astro.j2 import secular_rates
from deploy_planner.transfers.analytical import j2_strategies as js
from deploy_planner.transfers.leg import BAD_INPUT, OK, THRUST_LIMIT

from . import reference as ref

# thesis constants (seed 003): mu, R, J2
MU, R, J2 = 398600.0, 6378.136, 1082.63e-6
DAY = 86400.0
D = math.radians
EX = (MU, R, J2, 10000.0, 24200.0, D(51.0), D(56.0), 0.0, D(150.0), 1.5e-7, 600 * DAY)


def close(x, seed, rel=5e-3):
    return abs(x - seed) <= rel * abs(seed)


def test_strategy1_seed_example():
    st, psi, beta, t1, t2, dv, k = js.strategy1(*EX)
    assert st == OK
    assert close(math.degrees(psi), 67.02) and close(math.degrees(beta), 14.1)
    assert close(t1 / DAY, 359.1) and close(t2 / DAY, 240.9) and close(dv, 2.32)
    assert k == -2.0  # raan wound through -570 deg = 150 deg - 2 turns


def test_strategy2_seed_example():
    # at the printed phase-1 duration, 474.07 d
    st, psi1, beta1, psi2, t1, t2, dv, dv1, dv2, k = js.strategy2_given_tof1(*EX, 474.07 * DAY)
    assert st == OK
    assert close(math.degrees(psi1), 33.75) and close(math.degrees(beta1), 11.82)
    assert close(t2 / DAY, 125.93) and close(dv, 2.31)
    # psi2 is ill-conditioned there (d psi2 / d ToF1 ~ 1.2 deg/day): 0.315 deg against 0.29
    assert 0.25 < math.degrees(psi2) < 0.35
    # the second printed case, ToF1 = 505 d: psi2 = 61.66 deg
    assert close(math.degrees(js.strategy2_given_tof1(*EX, 505 * DAY)[3]), 61.66)
    # the minimiser over ToF1 (continuous, not the seed's grid): psi2 -> 0, dv 0.26 % below 2.31
    st, psi1, beta1, psi2, t1, t2, dv, dv1, dv2, k = js.strategy2(*EX)
    assert st == OK
    assert close(t1 / DAY, 474.07) and close(t2 / DAY, 125.93) and close(dv, 2.31)
    assert close(math.degrees(psi1), 33.75) and close(math.degrees(beta1), 11.82)
    assert abs(math.degrees(psi2)) < 1e-3


def test_strategy3_seed_example():
    st, psi1, psi2, t1, t2, dv, dv1, dv2, k = js.strategy3(*EX)
    assert st == OK
    assert close(math.degrees(psi1), 34.21) and close(math.degrees(psi2), 17.56)
    assert close(t1 / DAY, 457.7) and close(t2 / DAY, 142.3)
    assert close(dv, 2.6201)  # measured 2.6148 (-0.20 %)


@pytest.mark.parametrize("psi,beta", [(0.3, 0.2), (1.2, -0.7), (math.pi / 2, 0.0)])
def test_arc_phase_rates_against_orbit_average(psi, beta):
    """Two arcs of half-span psi at the nodes, yaw +beta / -beta (eq. 3.10), and no raan change."""
    eps, a = 1e-7, 12000.0
    kep = np.array([a, 1e-7, 0.9, 0.4, 0.0, 0.0])

    def law(k):
        u = (k[4] + k[5]) % (2 * math.pi)
        if min(u, 2 * math.pi - u) <= psi:
            return (0.0, eps * math.cos(beta), eps * math.sin(beta))
        if abs(u - math.pi) <= psi:
            return (0.0, eps * math.cos(beta), -eps * math.sin(beta))
        return (0.0, 0.0, 0.0)

    avg = ref.orbit_average(kep, MU, law, breaks_E=(psi, math.pi - psi, math.pi + psi, 2 * math.pi - psi))
    n = math.sqrt(MU * a)
    assert avg[0] == pytest.approx(4 * a * a * psi * eps * math.cos(beta) / (math.pi * n), rel=1e-6)
    assert avg[2] == pytest.approx(2 * eps * a * math.sin(beta) * math.sin(psi) / (math.pi * n), rel=1e-6, abs=1e-18)
    assert abs(avg[3]) < 1e-6 * eps / math.sqrt(MU / a)


def test_raan_phase_rate_against_orbit_average():
    eps, a, inc, psi = 1e-7, 20000.0, 1.0, 0.6
    kep = np.array([a, 1e-7, inc, 0.4, 0.0, 0.0])

    def law(k):
        u = (k[4] + k[5]) % (2 * math.pi)
        if abs(u - math.pi / 2) <= psi:
            return (0.0, 0.0, eps)
        if abs(u - 3 * math.pi / 2) <= psi:
            return (0.0, 0.0, -eps)
        return (0.0, 0.0, 0.0)

    h = math.pi / 2
    avg = ref.orbit_average(kep, MU, law, breaks_E=(h - psi, h + psi, 3 * h - psi, 3 * h + psi))
    thrust_part = js.raan_phase_rate(MU, R, J2, a, inc, eps, psi) - js.raan_rate_circular(MU, R, J2, a, inc)
    assert avg[3] == pytest.approx(thrust_part, rel=1e-6)
    assert abs(avg[0]) < 1e-9 and abs(avg[2]) < 1e-6 * thrust_part


def averaged_rhs(eps, psi, beta, raan_thrust=False):
    """Averaged (a, i, raan) rates: arc phase (eq. 3.10) or raan phase (eq. 3.29), plus J2."""
    def rhs(t, y):
        a, i, _ = y
        rd = secular_rates(MU, R, J2, a, 0.0, i)[0]
        if raan_thrust:
            return [0.0, 0.0, 2 * eps * math.sin(psi) / (math.pi * math.sin(i)) * math.sqrt(a / MU) + rd]
        n = math.sqrt(MU * a)
        return [4 * a * a * psi * eps * math.cos(beta) / (math.pi * n),
                2 * eps * a * math.sin(beta) * math.sin(psi) / (math.pi * n), rd]
    return rhs


def run(rhs, y0, t0, t1):
    sol = solve_ivp(rhs, (t0, t1), y0, method="DOP853", rtol=1e-12, atol=1e-12)
    return sol.y[:, -1]


def test_strategy1_closed_forms_against_integrated_averaged_dynamics():
    mu, r, j2, a0, af, i0, i_f, o0, of, eps, tof = EX
    st, psi, beta, t1, t2, dv, k = js.strategy1(*EX)
    y = [a0, i0, o0 + secular_rates(MU, R, J2, a0, 0.0, i0)[0] * t1]
    yf = run(averaged_rhs(eps, psi, beta), y, t1, tof)
    assert yf[0] == pytest.approx(af, rel=1e-9)
    assert yf[1] == pytest.approx(i_f, abs=1e-9)
    assert yf[2] == pytest.approx(of + 2 * math.pi * k, abs=1e-7)
    # history (eq. 3.13 and the raan integral) at mid-phase
    ym = run(averaged_rhs(eps, psi, beta), y, t1, t1 + 0.5 * t2)
    am, im, om = js.arc_state(MU, R, J2, a0, af, i0, i_f, y[2], eps, psi, 0.5 * t2)
    assert am == pytest.approx(ym[0], rel=1e-9) and im == pytest.approx(ym[1], abs=1e-9)
    assert om == pytest.approx(ym[2], abs=1e-8)


def test_strategy2_closed_forms_against_integrated_averaged_dynamics():
    mu, r, j2, a0, af, i0, i_f, o0, of, eps, tof = EX
    st, psi1, beta1, psi2, t1, t2, dv, dv1, dv2, k = js.strategy2_given_tof1(*EX, 490 * DAY)
    assert st == OK
    y = run(averaged_rhs(eps, psi1, beta1), [a0, i0, o0], 0.0, t1)
    assert y[0] == pytest.approx(af, rel=1e-9) and y[1] == pytest.approx(i_f, abs=1e-9)
    yf = run(averaged_rhs(eps, psi2, 0.0, raan_thrust=True), y, t1, tof)
    assert yf[2] == pytest.approx(of + 2 * math.pi * k, abs=1e-7)
    assert dv == pytest.approx(dv1 + 2 * eps * abs(psi2) * t2 / math.pi, rel=1e-14)


def test_strategy3_closed_forms_against_integrated_averaged_dynamics():
    mu, r, j2, a0, af, i0, i_f, o0, of, eps, tof = EX
    st, psi1, psi2, t1, t2, dv, dv1, dv2, k = js.strategy3(*EX)
    y = run(averaged_rhs(eps, psi1, 0.0), [a0, i0, o0], 0.0, t1)
    assert y[0] == pytest.approx(af, rel=1e-9) and y[1] == pytest.approx(i0, abs=1e-12)
    yf = run(averaged_rhs(eps, psi2, math.pi / 2), y, t1, tof)
    assert yf[0] == pytest.approx(af, rel=1e-12)
    assert yf[1] == pytest.approx(i_f, abs=1e-9)
    assert yf[2] == pytest.approx(of + 2 * math.pi * k, abs=1e-7)
    assert dv1 == pytest.approx(math.sqrt(MU / a0) - math.sqrt(MU / af), rel=1e-14)


def test_printed_eq_3_20_overflows_and_corrected_form_is_regular():
    """exp(k2 i) in the printed k1, k3 overflows for small |i_f - i0|; the kernel's form does not."""
    a0, af, i0 = 7000.0, 20000.0, D(50.0)
    for di in (D(5.0), D(0.01), 0.0, D(-3.0)):
        v = js.arc_raan_change(MU, R, J2, a0, af, i0, i0 + di, 1e-7, 0.5, af, i0 + di)
        assert math.isfinite(v)
    # continuity at i_f = i0 (eq. 3.21 with the factor pi)
    eps, psi = 1e-7, 0.5
    lim = 3 * math.pi * MU * J2 * R ** 2 * math.cos(i0) / (32 * eps * psi) * (af ** -4 - a0 ** -4)
    assert js.arc_raan_change(MU, R, J2, a0, af, i0, i0, eps, psi, af, i0) == pytest.approx(lim, rel=1e-13)
    assert js.arc_raan_change(MU, R, J2, a0, af, i0, i0 + 1e-6, eps, psi, af, i0 + 1e-6) == pytest.approx(lim, rel=1e-4)


def test_strategy_status_codes():
    bad = list(EX)
    bad[4] = 9000.0  # af < a0
    assert js.strategy1(*bad)[0] == BAD_INPUT
    short = list(EX)
    short[-1] = 50 * DAY
    assert js.strategy1(*short)[0] == THRUST_LIMIT
    assert js.strategy2(*short)[0] == THRUST_LIMIT
    assert js.strategy3(*short)[0] == THRUST_LIMIT
    flat = list(EX)
    flat[6] = flat[5]
    assert js.strategy3(*flat)[0] == BAD_INPUT
    assert js.strategy1(*flat)[0] == OK  # beta = 0 branch


def test_strategy1_zero_inclination_change_matches_integration():
    args = list(EX)
    args[6] = args[5]
    st, psi, beta, t1, t2, dv, k = js.strategy1(*args)
    assert st == OK and beta == 0.0
    y = [args[3], args[5], secular_rates(MU, R, J2, args[3], 0.0, args[5])[0] * t1]
    yf = run(averaged_rhs(args[9], psi, 0.0), y, t1, args[-1])
    assert yf[2] == pytest.approx(args[8] + 2 * math.pi * k, abs=1e-7)
    assert dv == pytest.approx(math.sqrt(MU / args[3]) - math.sqrt(MU / args[4]), rel=1e-13)


@pytest.mark.parametrize("frac", [0.2, 0.5, 0.8, 0.95])
def test_strategy_histories_against_integrated_averaged_dynamics(frac):
    mu, r, j2, a0, af, i0, i_f, o0, of, eps, tof = EX
    t = frac * tof
    # strategy 1
    st, psi, beta, t1, t2, dv, k = js.strategy1(*EX)
    if t <= t1:
        y = [a0, i0, o0 + secular_rates(MU, R, J2, a0, 0.0, i0)[0] * t]
    else:
        y0 = [a0, i0, o0 + secular_rates(MU, R, J2, a0, 0.0, i0)[0] * t1]
        y = run(averaged_rhs(eps, psi, beta), y0, t1, t)
    h = js.strategy1_state(MU, R, J2, a0, af, i0, i_f, o0, eps, psi, t1, t)
    assert h[0] == pytest.approx(y[0], rel=1e-9) and h[1] == pytest.approx(y[1], abs=1e-9)
    assert h[2] == pytest.approx(y[2], abs=1e-7)
    # strategy 2 (at ToF1 = 490 d so that the raan phase does something)
    st, psi1, beta1, psi2, t1, t2, dv, dv1, dv2, k = js.strategy2_given_tof1(*EX, 490 * DAY)
    y = run(averaged_rhs(eps, psi1, beta1), [a0, i0, o0], 0.0, min(t, t1))
    if t > t1:
        y = run(averaged_rhs(eps, psi2, 0.0, raan_thrust=True), y, t1, t)
    h = js.strategy2_state(MU, R, J2, a0, af, i0, i_f, o0, eps, psi1, psi2, t1, t)
    assert h[0] == pytest.approx(y[0], rel=1e-9) and h[1] == pytest.approx(y[1], abs=1e-9)
    assert h[2] == pytest.approx(y[2], abs=1e-7)
    # strategy 3
    st, psi1, psi2, t1, t2, dv, dv1, dv2, k = js.strategy3(*EX)
    y = run(averaged_rhs(eps, psi1, 0.0), [a0, i0, o0], 0.0, min(t, t1))
    if t > t1:
        y = run(averaged_rhs(eps, psi2, math.pi / 2), y, t1, t)
    h = js.strategy3_state(MU, R, J2, a0, af, i0, i_f, o0, eps, psi1, psi2, t1, t)
    assert h[0] == pytest.approx(y[0], rel=1e-9) and h[1] == pytest.approx(y[1], abs=1e-9)
    assert h[2] == pytest.approx(y[2], abs=1e-7)


def test_strategies_batch_equals_scalar_calls():
    rng = np.random.default_rng(11)
    n = 6
    a0 = rng.uniform(7000, 12000, n)
    cols = [a0, a0 + rng.uniform(2000, 15000, n), rng.uniform(0.5, 1.2, n), rng.uniform(0.5, 1.2, n),
            rng.uniform(0, 6, n), rng.uniform(0, 6, n), np.full(n, 1.5e-7), rng.uniform(300, 900, n) * DAY]
    for s, fun in ((1, js.strategy1), (2, js.strategy2), (3, js.strategy3)):
        out = js.strategies_batch(s, MU, R, J2, *cols)
        assert out.shape == (n, len(js.STRATEGY_COLUMNS))
        for j in range(n):
            r = fun(MU, R, J2, *(c[j] for c in cols))
            assert out[j, 0] == r[0]
            assert out[j, 6] == (r[5] if s != 2 else r[6])
            assert out[j, 4] == (r[3] if s != 2 else r[4])
