import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from deploy_planner.astro.bodies import EARTH
from deploy_planner.astro.constants import G0_KM, J2_EARTH, MU_EARTH, R_EARTH
from deploy_planner.astro.elements import cart_to_kep, kep_to_cart, wrap_2pi
from deploy_planner.astro.j2 import drift_elements, secular_rates
from deploy_planner.transfers import j2_drift
from deploy_planner.transfers import leg as L

JD0 = 2461000.5
d = math.radians
DU = R_EARTH
# seed 000 Table 3.2
KP1 = np.array([1.1 * DU, 0.1, d(67.0), d(30.0), 0.0, 0.0])
KP2 = np.array([1.3 * DU, 0.0, d(67.0), 0.0, 0.0, 0.0])


def run(a_d_du, tof1=2900.0, tof2=3500.0, correct=True, kep1=KP1, kep2=KP2, i_d=67.0,
        dt_ref=0.0, r_min=0.0):
    return j2_drift(EARTH, kep1, kep2, dt_ref, [a_d_du * DU], [d(i_d)], [tof1], [tof2], 100.0,
                    350.0, JD0, r_min=r_min, correct_leg2=correct)


def expected_wait(a_d_du, tof1, tof2, correct, kep1=KP1, kep2=KP2, i_d=67.0, dt_ref=0.0):
    rate_d = secular_rates(MU_EARTH, R_EARTH, J2_EARTH, a_d_du * DU, 0.0, d(i_d))[0]
    rate_2 = secular_rates(MU_EARTH, R_EARTH, J2_EARTH, kep2[0], kep2[1], kep2[2])[0]
    raan_2 = kep2[3] + rate_2 * (dt_ref + tof1 + (tof2 if correct else 0.0))
    gap = wrap_2pi(raan_2 - kep1[3])
    rel = rate_d - rate_2
    return gap / rel if rel > 0 else (2 * math.pi - gap) / (-rel)


@pytest.mark.parametrize("a_d", [1.06, 1.2, 1.29, 1.31, 1.45])
@pytest.mark.parametrize("correct", [True, False])
def test_wait_follows_eq_3_2_on_both_sides_of_the_target(a_d, correct):
    # below a2 the drift orbit regresses faster and closes the 30 deg gap directly;
    # above a2 it regresses slower and must drift the other way round (360 - gap)
    res = run(a_d, correct=correct)
    assert res.status[0] == L.OK
    assert res.durations[0, 1] == pytest.approx(expected_wait(a_d, 2900.0, 3500.0, correct),
                                                rel=1e-12)
    if a_d < 1.3:
        assert res.durations[0, 1] < res.durations[0, 1] + 1  # finite
    long_way = run(1.45).durations[0, 1]
    short_way = run(1.2).durations[0, 1]
    assert long_way > 5 * short_way


@pytest.mark.parametrize("correct", [True, False])
def test_nodes_coincide_at_the_epoch_the_strategy_promises(correct):
    tof1, tof2, a_d = 2900.0, 3500.0, 1.2
    res = run(a_d, tof1, tof2, correct)
    t_wait = res.durations[0, 1]
    rate_d = secular_rates(MU_EARTH, R_EARTH, J2_EARTH, a_d * DU, 0.0, d(67.0))[0]
    vehicle_raan = KP1[3] + rate_d * t_wait
    target_epoch = tof1 + t_wait + (tof2 if correct else 0.0)
    target_raan = drift_elements(MU_EARTH, R_EARTH, J2_EARTH, KP2, target_epoch)[3]
    diff = wrap_2pi(vehicle_raan - target_raan + math.pi) - math.pi
    assert abs(diff) < 1e-9
    # the vehicle arrives on the target orbit as it is at the arrival epoch
    arr = res.arrival_kep[0]
    assert arr[3] == pytest.approx(drift_elements(MU_EARTH, R_EARTH, J2_EARTH, KP2,
                                                  tof1 + t_wait + tof2)[3], abs=1e-12)
    assert res.arrival_jd[0] == pytest.approx(JD0 + (tof1 + t_wait + tof2) / 86400.0)


def test_correcting_for_the_second_leg_saves_propellant():
    assert run(1.2, correct=True).propellant[0] < run(1.2, correct=False).propellant[0]


def test_second_leg_burns_with_the_mass_left_after_the_first():
    res = run(1.2)
    c = 350.0 * G0_KM
    total_dv = res.dv[0].sum()
    assert res.propellant[0] == pytest.approx(100.0 * (1 - math.exp(-total_dv / c)), rel=1e-12)
    p1, p2 = res.extras["propellant_per_leg"][0]
    assert p1 == pytest.approx(100.0 * (1 - math.exp(-(res.dv[0, 0] + res.dv[0, 1]) / c)))
    assert res.mass_after[0] == pytest.approx(100.0 - p1 - p2)


def test_same_plane_needs_no_wait():
    kep2 = KP2.copy()
    kep2[3] = KP1[3]
    res = run(1.2, kep2=kep2, correct=False)
    # only the target's own drift during the first leg is left to close
    assert res.status[0] == L.OK and res.durations[0, 1] < 0.2 * 86400
    assert res.durations[0, 1] == pytest.approx(
        expected_wait(1.2, 2900.0, 3500.0, False, kep2=kep2), rel=1e-12)


def test_polar_planes_never_drift_together():
    kep1 = np.array([7000.0, 0.0, d(90.0), d(10.0), 0.0, 0.0])
    kep2 = np.array([7400.0, 0.0, d(90.0), d(40.0), 0.0, 0.0])
    res = run(7200.0 / DU, kep1=kep1, kep2=kep2, i_d=90.0)
    assert res.status[0] == L.NO_RAAN_DRIFT
    # departing from 90 deg is what makes the polar planes drift (seed 000 §3.2)
    res = run(7200.0 / DU, kep1=kep1, kep2=kep2, i_d=85.0)
    assert res.status[0] == L.OK


def test_non_positive_variables_are_bad_input():
    assert run(1.2, tof1=0.0).status[0] == L.BAD_INPUT
    assert run(1.2, tof2=-1.0).status[0] == L.BAD_INPUT


def _j2_rhs(t, y):
    r = y[:3]
    rn = np.linalg.norm(r)
    z2 = (r[2] / rn) ** 2
    k = 1.5 * J2_EARTH * MU_EARTH * R_EARTH ** 2 / rn ** 5
    a = -MU_EARTH * r / rn ** 3
    a = a + k * np.array([r[0] * (5 * z2 - 1), r[1] * (5 * z2 - 1), r[2] * (5 * z2 - 3)])
    return np.concatenate((y[3:], a))


def _mean_raan_after(kep, t_end):
    """RAAN averaged over the last revolution of a J2-perturbed integration."""
    period = 2 * math.pi * math.sqrt(kep[0] ** 3 / MU_EARTH)
    t_eval = np.linspace(t_end - period, t_end, 64)
    sol = solve_ivp(_j2_rhs, (0.0, t_end), kep_to_cart(MU_EARTH, kep), method="DOP853",
                    rtol=1e-10, atol=1e-9, t_eval=t_eval)
    raans = np.array([cart_to_kep(MU_EARTH, sol.y[:, k])[3] for k in range(sol.y.shape[1])])
    return math.atan2(np.sin(raans).mean(), np.cos(raans).mean())


def test_wait_closes_the_gap_under_integrated_j2_dynamics():
    """Independent check: integrate the J2 equations of motion of the drift orbit
    and of the target orbit over the computed wait; their mean nodes meet."""
    kep1 = np.array([7000.0, 0.0, d(67.0), d(3.0), 0.0, 0.0])
    kep2 = np.array([7500.0, 0.0, d(67.0), 0.0, 0.0, 0.0])
    tof1 = math.pi * math.sqrt(7000.0 ** 3 / MU_EARTH)  # stays on its own orbit
    res = run(7000.0 / DU, tof1=tof1, tof2=3000.0, correct=False, kep1=kep1, kep2=kep2)
    assert res.status[0] == L.OK
    assert res.dv[0, :2].sum() < 1e-5  # the collinear nudge only
    t_wait = res.durations[0, 1]
    assert 3 * 86400 < t_wait < 10 * 86400
    # the vehicle drifts from the end of leg 1, the target from the start
    vehicle = _mean_raan_after(kep1, t_wait)
    target = _mean_raan_after(kep2, tof1 + t_wait)
    assert abs(math.degrees(vehicle - target)) < 0.05
    # the gap was 3 deg at the start: half way through the wait it is still open
    half = _mean_raan_after(kep1, 0.5 * t_wait)
    assert abs(math.degrees(half - _mean_raan_after(kep2, tof1 + 0.5 * t_wait))) > 1.0


def test_free_sweeps_avoid_the_ill_conditioned_half_revolution_plane_change():
    """Planes 5 deg apart in inclination: the Table 3.1 half-revolution legs pay
    for a plane fixed by nearly opposite vectors; a sweep away from pi does not."""
    kep1 = np.array([7000.0, 0.0, d(60.0), d(20.0), 0.0, 0.0])
    kep2 = np.array([7300.0, 0.0, d(65.0), 0.0, 0.0, 0.0])
    half = j2_drift(EARTH, kep1, kep2, 0.0, [7100.0], [d(62.0)], [2950.0], [3000.0], 100.0, 300.0,
                    JD0)
    sweeps = np.linspace(0.6 * math.pi, 1.4 * math.pi, 33)
    n = sweeps.size
    swept = j2_drift(EARTH, kep1, kep2, 0.0, np.full(n, 7100.0), np.full(n, d(62.0)),
                     np.full(n, 2950.0), np.full(n, 3000.0), 100.0, 300.0, JD0,
                     sweep1=np.full(n, math.pi), sweep2=sweeps)
    assert swept.feasible.any()
    best = swept.dv[swept.feasible].sum(axis=1).min()
    assert best < 0.5 * half.dv[0].sum()
    # the pi sweep reproduces the Table 3.1 kernel exactly
    k = int(np.argmin(np.abs(sweeps - math.pi)))
    assert sweeps[k] == pytest.approx(math.pi)
    assert swept.dv[k] == pytest.approx(half.dv[0], rel=1e-12)
