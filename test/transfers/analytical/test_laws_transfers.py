"""Chapter-2 transfers: delta-v, time of flight and time histories against numerical integration
of the averaged rates (solve_ivp, rtol 1e-11), limiting cases, and the Edelbaum law against the
orbit-averaged Gauss equations and (validate) a Cartesian low-thrust integration."""
import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from deploy_planner.transfers.analytical import eccentricity as ecc
from deploy_planner.transfers.analytical import edelbaum as ed
from deploy_planner.transfers.analytical import periapsis as per
from deploy_planner.transfers.analytical import plane, semimajor

from . import reference as ref

MU = 398600.4418
EPS = 2e-7


def integrate(rhs, y0, t_end, n=7):
    ts = np.linspace(0.0, t_end, n)
    sol = solve_ivp(rhs, (0.0, t_end), y0, method="DOP853", rtol=1e-11, atol=1e-13, t_eval=ts)
    return ts, sol.y


# ---------------------------------------------------------------- Edelbaum a + i, a + raan

@pytest.mark.parametrize("beta", [0.2, 1.0, 2.5])
def test_edelbaum_averaged_rates(beta):
    a = 9000.0
    v = math.sqrt(MU / a)
    kep = np.array([a, 1e-7, 0.8, 0.5, 0.0, 0.0])
    brk = (math.pi / 2, 3 * math.pi / 2)
    avg = ref.orbit_average(kep, MU, lambda k: (0.0, EPS * math.cos(beta), EPS * math.sin(ed.edelbaum_ai_yaw(beta, k[4] + k[5]))), brk)
    assert avg[0] == pytest.approx(2 * a * EPS * math.cos(beta) / v, rel=1e-6)  # eq. 2.20
    assert avg[2] == pytest.approx(2 * EPS * math.sin(beta) / (math.pi * v), rel=1e-6)  # eq. 2.25
    assert abs(avg[3]) < 1e-6 * abs(avg[2])
    brk = (0.0, math.pi)
    avg = ref.orbit_average(kep, MU, lambda k: (0.0, EPS * math.cos(beta), EPS * math.sin(ed.edelbaum_araan_yaw(beta, k[4] + k[5]))), brk)
    assert avg[3] == pytest.approx(2 * EPS * math.sin(beta) / (math.pi * v * math.sin(kep[2])), rel=1e-6)  # eq. 2.44
    assert abs(avg[2]) < 1e-6 * abs(avg[3])


@pytest.mark.parametrize("a0,af,di_deg", [(7000.0, 42164.0, 28.5), (7000.0, 7000.0, 10.0), (30000.0, 8000.0, -40.0),
                                          (8000.0, 12000.0, 0.0), (9000.0, 9000.0, 90.0)])
def test_edelbaum_ai_history_matches_integrated_averaged_dynamics(a0, af, di_deg):
    i0 = math.radians(30.0)
    i_f = i0 + math.radians(di_deg)
    dv, tof, beta0 = ed.edelbaum_ai_transfer(MU, a0, af, i0, i_f, EPS)
    assert dv == pytest.approx(EPS * tof, rel=1e-15)

    def rhs(t, y):
        b = ed.edelbaum_ai_state(MU, a0, af, i0, i_f, EPS, t)[2]  # yaw law beta(t), eq. 2.27
        return [-EPS * math.cos(b), 2 * EPS * math.sin(b) / (math.pi * y[0])]  # eqs. 2.21, 2.25

    ts, y = integrate(rhs, [math.sqrt(MU / a0), i0], tof)
    for t, v, i in zip(ts, y[0], y[1]):
        a_t, i_t, _ = ed.edelbaum_ai_state(MU, a0, af, i0, i_f, EPS, t)
        assert math.sqrt(MU / a_t) == pytest.approx(v, rel=1e-9)
        assert i_t == pytest.approx(i, abs=1e-9)
    assert y[0][-1] == pytest.approx(math.sqrt(MU / af), rel=1e-9)  # reaches the target
    assert y[1][-1] == pytest.approx(i_f, abs=1e-9)


def test_edelbaum_araan_history_matches_integrated_averaged_dynamics():
    a0, af, inc, r0, rf = 7000.0, 9000.0, math.radians(60.0), 0.2, 0.2 + math.radians(15.0)
    dv, tof, _ = ed.edelbaum_araan_transfer(MU, a0, af, inc, r0, rf, EPS)

    def rhs(t, y):
        b = ed.edelbaum_araan_state(MU, a0, af, inc, r0, rf, EPS, t)[2]
        return [-EPS * math.cos(b), 2 * EPS * math.sin(b) / (math.pi * y[0] * math.sin(inc))]

    ts, y = integrate(rhs, [math.sqrt(MU / a0), r0], tof)
    for t, v, r in zip(ts, y[0], y[1]):
        a_t, r_t, _ = ed.edelbaum_araan_state(MU, a0, af, inc, r0, rf, EPS, t)
        assert math.sqrt(MU / a_t) == pytest.approx(v, rel=1e-9)
        assert r_t == pytest.approx(r, abs=1e-9)
    assert y[1][-1] == pytest.approx(rf, abs=1e-9)
    v0, vf = math.sqrt(MU / a0), math.sqrt(MU / af)
    x = 0.5 * math.pi * math.sin(inc) * (rf - r0)
    assert dv == pytest.approx(math.sqrt(v0 ** 2 + vf ** 2 - 2 * v0 * vf * math.cos(x)), rel=1e-14)  # eq. 2.48


def test_edelbaum_limiting_cases():
    v = math.sqrt(MU / 8000.0)
    assert ed.edelbaum_ai_transfer(MU, 8000.0, 8000.0, 0.9, 0.9, EPS)[0] == 0.0  # no change, no cost
    for a0, af in [(7000.0, 42164.0), (42164.0, 7000.0)]:
        dv = ed.edelbaum_ai_transfer(MU, a0, af, 0.5, 0.5, EPS)[0]
        assert dv == pytest.approx(abs(math.sqrt(MU / a0) - math.sqrt(MU / af)), rel=1e-13)
    # pure plane change: exact Edelbaum value 2 v sin(pi di / 4) (a varies during the transfer);
    # it tends to (pi/2) v |di| (the constant-a i-only law, eq. 2.87) as di -> 0 and is below it
    for di in [1e-4, 0.1, 0.5, -0.5]:
        dv = ed.edelbaum_ai_transfer(MU, 8000.0, 8000.0, 0.9, 0.9 + di, EPS)[0]
        assert dv == pytest.approx(2 * v * math.sin(math.pi * abs(di) / 4), rel=1e-13)
        assert dv <= plane.inc_transfer(MU, 8000.0, 0.9, 0.9 + di, EPS)[0]
    dv = ed.edelbaum_ai_transfer(MU, 8000.0, 8000.0, 0.9, 0.9 + 1e-4, EPS)[0]
    assert dv == pytest.approx(0.5 * math.pi * v * 1e-4, rel=1e-8)


@pytest.mark.validate
def test_edelbaum_ai_against_cartesian_integration():
    """Full (not averaged) two-body + thrust integration, yaw law from the kernel, ~40 revolutions.

    Tolerances: 2e-3 relative on a, 2e-3 rad on i (averaging error of order eps / (mu/a^2)).
    """
    a0, af, i0, i_f, eps = 7000.0, 7600.0, 0.5, 0.5 + math.radians(3.0), 5e-6
    dv, tof, _ = ed.edelbaum_ai_transfer(MU, a0, af, i0, i_f, eps)

    state = {"t": 0.0}

    def law(k):
        b = ed.edelbaum_ai_state(MU, a0, af, i0, i_f, eps, state["t"])[2]
        y = ed.edelbaum_ai_yaw(b, k[4] + k[5])
        return (0.0, eps * math.cos(y), eps * math.sin(y))

    def rhs(t, y):
        state["t"] = t
        return rhs_c(t, y)

    rv0 = ref.kep2rv(np.array([a0, 0.0, i0, 0.3, 0.0, 0.0]), MU)

    def rhs_c(t, y):
        r = y[:3]
        k = ref.rv2kep(y, MU)
        uR, uT, uN = law(k)
        rh, th, nh = ref.rtn_basis(y)
        return np.concatenate((y[3:], -MU * r / np.linalg.norm(r) ** 3 + uR * rh + uT * th + uN * nh))

    sol = solve_ivp(rhs, (0.0, tof), rv0, method="DOP853", rtol=1e-10, atol=1e-8)
    kf = ref.rv2kep(sol.y[:, -1], MU)
    assert kf[0] == pytest.approx(af, rel=2e-3)
    assert kf[2] == pytest.approx(i_f, abs=2e-3)
    assert kf[1] < 5e-3


# ---------------------------------------------------------------- a laws

@pytest.mark.parametrize("e", [0.0, 0.2, 0.6])
@pytest.mark.parametrize("a0,af", [(7000.0, 12000.0), (26000.0, 9000.0)])
def test_max_a_and_burt_a_histories(e, a0, af):
    for rate, transfer, sma in [
        (lambda a: semimajor.max_a_rates(MU, a, e, EPS)[0], semimajor.max_a_transfer, semimajor.max_a_sma),
        (lambda a: semimajor.burt_a_rate(MU, a, e, EPS), semimajor.burt_a_transfer, semimajor.burt_a_sma),
    ]:
        res = transfer(MU, a0, af, e, EPS)
        dv, tof = res[0], res[1]
        assert dv == pytest.approx(EPS * tof, rel=1e-14)
        s = 1.0 if af > a0 else -1.0
        ts, y = integrate(lambda t, y: [s * rate(y[0])], [a0], tof)  # e frozen
        for t, a in zip(ts, y[0]):
            assert sma(MU, a0, af, e, EPS, t) == pytest.approx(a, rel=1e-9)
        assert y[0][-1] == pytest.approx(af, rel=1e-9)
        if e == 0.0:
            assert dv == pytest.approx(abs(math.sqrt(MU / a0) - math.sqrt(MU / af)), rel=1e-13)


def test_burt_a_seed_delta_v_is_the_tangential_integral_only():
    e = 0.4
    dv, tof, dv_t = semimajor.burt_a_transfer(MU, 8000.0, 10000.0, e, EPS)
    seed_259 = 2 * abs(math.sqrt(MU / 8000.0) - math.sqrt(MU / 10000.0)) * math.sqrt(1 - e * e) / (2 + e * e)
    assert dv_t == pytest.approx(seed_259, rel=1e-14)
    assert dv == pytest.approx(seed_259 * math.sqrt(1 + (3 * math.pi * e / (4 * math.sqrt(1 - e * e))) ** 2), rel=1e-13)


def test_max_a_frozen_e_error_grows_with_e():
    """Integrating the coupled averaged (a, e) rates shows how much e drifts under the max-rate law."""
    a0, af = 8000.0, 12000.0
    drift = []
    for e0 in (0.1, 0.5):
        def rhs(t, y):
            return list(semimajor.max_a_rates(MU, y[0], y[1], EPS))
        ev = lambda t, y: y[0] - af  # noqa: E731
        ev.terminal = True
        sol = solve_ivp(rhs, (0.0, 1e9), [a0, e0], events=ev, rtol=1e-10, atol=1e-12)
        drift.append(sol.y[1][-1] - e0)
    assert drift[0] < -1e-3 and drift[1] < drift[0]


# ---------------------------------------------------------------- e laws

@pytest.mark.parametrize("law_id", [ecc.POLLARD, ecc.BURT])
@pytest.mark.parametrize("e0,ef", [(0.0, 0.6), (0.7, 0.1), (0.2, 0.2)])
def test_ecc_histories(law_id, e0, ef):
    a = 20000.0
    dv, tof = ecc.ecc_transfer(MU, a, e0, ef, EPS, law_id)
    c = (2.0 / 3.0) if law_id == ecc.POLLARD else math.pi / 4.0
    assert dv == pytest.approx(c * math.sqrt(MU / a) * abs(math.asin(ef) - math.asin(e0)), rel=1e-13, abs=1e-15)
    if tof == 0.0:
        assert dv == 0.0
        return
    s = 1.0 if ef > e0 else -1.0
    ts, y = integrate(lambda t, y: [s * ecc.ecc_rate(MU, a, y[0], EPS, law_id)], [e0], tof)
    for t, e in zip(ts, y[0]):
        assert ecc.ecc_at(MU, a, e0, ef, EPS, law_id, t) == pytest.approx(e, abs=1e-10)
    assert y[0][-1] == pytest.approx(ef, abs=1e-10)
    # the printed e(t) = e0 + sin(k t) (eqs. 2.65, 2.70) agrees only when e0 = 0
    k = ecc.ecc_law_k(MU, a, EPS, law_id)
    assert (abs(e0 + s * math.sin(k * tof) - ef) > 1e-3) == (e0 != 0.0)


# ---------------------------------------------------------------- plane and argp laws

def test_plane_laws_delta_v_and_history():
    a, v = 7500.0, math.sqrt(MU / 7500.0)
    dv, tof = plane.inc_transfer(MU, a, 0.9, 1.2, EPS)
    assert dv == pytest.approx(0.5 * math.pi * v * 0.3, rel=1e-13)
    assert plane.inc_at(MU, a, 0.9, 1.2, EPS, tof) == pytest.approx(1.2, abs=1e-14)
    assert plane.inc_at(MU, a, 0.9, 1.2, EPS, 0.5 * tof) == pytest.approx(1.05, abs=1e-14)
    dv, tof = plane.raan_transfer(MU, a, 1.0, 0.5, 0.1, EPS)
    assert dv == pytest.approx(0.5 * math.pi * v * math.sin(1.0) * 0.4, rel=1e-13)
    assert plane.raan_at(MU, a, 1.0, 0.5, 0.1, EPS, tof) == pytest.approx(0.1, abs=1e-14)
    assert plane.inc_transfer(MU, a, 0.9, 0.9, EPS)[0] == 0.0


@pytest.mark.parametrize("law_id", [per.TRANSVERSE, per.RADIAL, per.PARALLEL])
def test_argp_delta_v(law_id):
    a, e, dw = 12000.0, 0.3, 0.7
    p = a * (1 - e * e)
    dv, tof = per.argp_transfer(MU, a, e, 1.0, 1.0 + dw, EPS, law_id)
    expect = {per.TRANSVERSE: 0.5 * math.pi * math.sqrt(MU / a) * e / (2 - e * e) * dw,
              per.RADIAL: math.sqrt(MU / p) * dw,
              per.PARALLEL: 2 * e / 3 * math.sqrt(MU / p) * dw}[law_id]
    assert dv == pytest.approx(expect, rel=1e-13)
    assert per.argp_at(MU, a, e, 1.0, 1.0 + dw, EPS, law_id, tof) == pytest.approx(1.0 + dw, abs=1e-13)
    assert per.argp_transfer(MU, a, e, 1.0, 1.0, EPS, law_id)[0] == 0.0


@pytest.mark.parametrize("e0,ef,di", [(0.1, 0.5, 0.1), (0.6, 0.2, -0.05), (0.3, 0.4, 0.0)])
@pytest.mark.parametrize("argp", [0.0, math.pi])
def test_pollard_e_i_history_and_printed_eq_2_79(e0, ef, di, argp):
    a, i0 = 15000.0, 0.5
    i_f = i0 + di
    dv, tof, beta = ecc.pollard_ei_transfer(MU, a, e0, ef, i0, i_f, argp, EPS)
    assert dv == pytest.approx(EPS * tof, rel=1e-14)
    inc = ef > e0
    ts, y = integrate(lambda t, y: list(ecc.pollard_ei_rates(MU, a, y[0], y[1], argp, EPS, beta, inc)[:2]), [e0, i0], tof)
    for t, e, i in zip(ts, y[0], y[1]):
        et, it = ecc.pollard_ei_state(MU, a, e0, ef, i0, i_f, argp, EPS, t)
        assert et == pytest.approx(e, abs=1e-10) and it == pytest.approx(i, abs=1e-10)
    assert y[0][-1] == pytest.approx(ef, abs=1e-10) and y[1][-1] == pytest.approx(i_f, abs=1e-10)
    if di == 0.0:
        assert beta == 0.0 and dv == pytest.approx(ecc.ecc_transfer(MU, a, e0, ef, EPS, ecc.POLLARD)[0], rel=1e-14)

    # eq. 2.79 as printed ends in "+ sin(...)"; with "- sin(...)" (i.e. - e(t)) it is the same curve
    def eq_2_79(t, last_sign):
        s = 1.0 if inc else -1.0
        A = math.asin(e0) / 2
        arg = math.asin(e0) + s * 1.5 * math.cos(beta) * EPS * math.sqrt(a / MU) * t
        X = arg / 2
        g = (math.cos(X) - math.sin(X)) / (math.cos(X) + math.sin(X))
        br = 2 * math.log((math.cos(A) - math.sin(A)) / (math.cos(A) + math.sin(A))) + e0 - 2 * math.log(g) + last_sign * math.sin(arg)
        return i0 + s * 4 * math.cos(argp) * math.tan(beta) / (3 * math.pi) * br

    for t in ts:
        assert eq_2_79(t, -1.0) == pytest.approx(ecc.pollard_ei_state(MU, a, e0, ef, i0, i_f, argp, EPS, t)[1], abs=1e-12)
    if di != 0.0:
        assert abs(eq_2_79(0.0, +1.0) - i0) > 1e-3  # the printed sign does not even start at i0


@pytest.mark.parametrize("a_lim", [15000.0, 20000.0, 30000.0])
def test_edelbaum_constrained_history_against_integration(a_lim):
    a0, af, i0, i_f = 7000.0, 12000.0, 0.3, 0.3 + math.radians(60.0)
    dv, tof, t1, t2 = ed.edelbaum_ai_lim_transfer(MU, a0, af, i0, i_f, a_lim, EPS)
    dv_free = ed.edelbaum_ai_transfer(MU, a0, af, i0, i_f, EPS)[0]
    assert dv >= dv_free * (1 - 1e-14)
    assert t1 <= t2 <= tof

    def rhs(t, y):
        b = ed.edelbaum_ai_lim_state(MU, a0, af, i0, i_f, a_lim, EPS, t)[2]
        return [-EPS * math.cos(b), 2 * EPS * math.sin(b) / (math.pi * y[0])]

    ts = np.unique(np.concatenate((np.linspace(0, tof, 9), [t1, t2])))
    sol = solve_ivp(rhs, (0.0, tof), [math.sqrt(MU / a0), i0], method="DOP853", rtol=1e-11, atol=1e-13, t_eval=ts)
    for t, v, i in zip(ts, sol.y[0], sol.y[1]):
        a_t, i_t, _ = ed.edelbaum_ai_lim_state(MU, a0, af, i0, i_f, a_lim, EPS, t)
        assert math.sqrt(MU / a_t) == pytest.approx(v, rel=1e-8)
        assert i_t == pytest.approx(i, abs=1e-8)
        assert a_t <= a_lim * (1 + 1e-12)
    assert sol.y[0][-1] == pytest.approx(math.sqrt(MU / af), rel=1e-8)
    assert sol.y[1][-1] == pytest.approx(i_f, abs=1e-8)


def test_edelbaum_constrained_is_continuous_at_the_touching_limit():
    a0, af, i0, i_f = 7000.0, 12000.0, 0.3, 0.3 + math.radians(60.0)
    v0, vf = math.sqrt(MU / a0), math.sqrt(MU / af)
    b0 = ed.edelbaum_beta0(v0, vf, i_f - i0)
    a_touch = MU / (v0 * math.sin(b0)) ** 2  # apex of the free transfer
    free = ed.edelbaum_ai_transfer(MU, a0, af, i0, i_f, EPS)[0]
    assert ed.edelbaum_ai_lim_transfer(MU, a0, af, i0, i_f, a_touch * 1.001, EPS)[0] == free
    near = ed.edelbaum_ai_lim_transfer(MU, a0, af, i0, i_f, a_touch * 0.999999, EPS)[0]
    assert near == pytest.approx(free, rel=1e-6)
