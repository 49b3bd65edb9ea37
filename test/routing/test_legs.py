"""Route leg kernels (routing/legs.py) against the transfer layer's own APIs, row by row,
and the threaded population split against one call."""
import math

import numpy as np
import pytest

from deploy_planner.astro.bodies import EARTH
from deploy_planner.astro.constants import DAY, DEG
from deploy_planner.astro.j2 import drift_elements
from deploy_planner.routing import legs as L
from deploy_planner.transfers.analytical.edelbaum import edelbaum_dv
from deploy_planner.transfers.low_thrust import evaluate_low_thrust
from deploy_planner.transfers.low_thrust_j2_drift import low_thrust_j2_drift
from deploy_planner.transfers.low_thrust_phasing import low_thrust_phasing
from deploy_planner.transfers.phasing import MODELS
from deploy_planner.transfers.shape_based._multirev import ETA_RTOL

B = EARTH
DU = B.du
JD0 = 2460676.5
KEP1 = np.array([1.05 * DU, 0.02, 66.0 * DEG, 0.0, 0.0, 0.0])
KEP2 = np.array([1.09 * DU, 0.03, 66.0 * DEG, 161.0 * DEG, 0.0, 0.0])  # seed 000 Table 4.10 ID 4


def _j2d(kep1, kep2_ref, dt, a_d, i_d, m0, fidelity, workers=1):
    n = a_d.size
    return L.run_rows(L.lt_j2_drift_rows,
                      ((B.mu, B.radius, B.j2), (np.repeat(kep1[None], n, 0), np.repeat(kep2_ref[None], n, 0),
                                                np.full(n, dt), a_d, i_d, np.full(n, m0))),
                      (3500.0, 0.5, JD0, B.radius, fidelity, 50, 20000, ETA_RTOL), workers)


def test_shape_based_j2_drift_rows_equal_the_transfer_api():
    rng = np.random.default_rng(0)
    a_d = rng.uniform(1.0314, 1.3, 6) * DU
    i_d = rng.uniform(66.0, 68.0, 6) * DEG
    dt = 3.7 * DAY  # the target is given 3.7 d before departure
    dv, prop, dur, arr, st, nrev = _j2d(KEP1, KEP2, dt, a_d, i_d, 90.0, L.LT_SHAPE_BASED)
    lb = low_thrust_j2_drift(B, KEP1, KEP2, dt, a_d, i_d, 90.0, 3500.0, 0.5, JD0 + dt / DAY)
    assert (st == 0).all() and lb.feasible.all()
    np.testing.assert_allclose(prop.sum(axis=1), lb.propellant, rtol=1e-12)
    np.testing.assert_allclose(dur, lb.durations, rtol=1e-12)
    np.testing.assert_allclose(dv, lb.dv, rtol=1e-12)
    np.testing.assert_array_equal(nrev, lb.extras["n_rev"])
    # release elements: the target drifted to arrival; the kernel's own arrival closes the node
    for j in range(6):
        tgt = drift_elements(B.mu, B.radius, B.j2, KEP2, dt + dur[j].sum())
        np.testing.assert_allclose(arr[j, :4], tgt[:4], rtol=0, atol=1e-9 * DU)
        np.testing.assert_allclose(lb.arrival_kep[j, :3], tgt[:3], rtol=1e-6)
        gap = (lb.arrival_kep[j, 3] - tgt[3] + math.pi) % (2 * math.pi) - math.pi
        assert abs(gap) < 1e-9
        u_k = lb.arrival_kep[j, 4] + lb.arrival_kep[j, 5]
        u_r = arr[j, 4] + arr[j, 5]
        assert abs((u_k - u_r + math.pi) % (2 * math.pi) - math.pi) < 1e-9


def test_threaded_rows_bit_identical_to_one_call():
    rng = np.random.default_rng(1)
    a_d = rng.uniform(1.0314, 1.3, 7) * DU
    i_d = rng.uniform(66.0, 68.0, 7) * DEG
    one = _j2d(KEP1, KEP2, 0.0, a_d, i_d, 100.0, L.LT_SHAPE_BASED, workers=1)
    two = _j2d(KEP1, KEP2, 0.0, a_d, i_d, 100.0, L.LT_SHAPE_BASED, workers=3)
    for x, y in zip(one, two):
        np.testing.assert_array_equal(x, y)


def test_analytical_j2_drift_rows_are_edelbaum_per_leg():
    a_d = np.array([1.2 * DU])
    i_d = np.array([67.0 * DEG])
    kep1 = KEP1.copy()
    kep1[1] = 0.0
    kep2 = KEP2.copy()
    kep2[1] = 0.0
    dv, prop, dur, arr, st, nrev = _j2d(kep1, kep2, 0.0, a_d, i_d, 100.0, L.LT_ANALYTICAL)
    v = lambda a: math.sqrt(B.mu / a)  # noqa: E731
    assert dv[0, 0] == pytest.approx(edelbaum_dv(v(kep1[0]), v(a_d[0]), 1.0 * DEG), rel=1e-12)
    assert dv[0, 1] == pytest.approx(edelbaum_dv(v(a_d[0]), v(kep2[0]), 1.0 * DEG), rel=1e-12)
    c = 3500.0 * 9.80665e-3
    assert prop[0, 0] == pytest.approx(100.0 * (1 - math.exp(-dv[0, 0] / c)), rel=1e-12)
    assert dur[0, 0] == pytest.approx(prop[0, 0] * c * 1e3 / 0.5, rel=1e-12)
    assert st[0] == 0 and dur[0, 1] > 0 and (nrev == 0).all()
    # the nodes meet at arrival
    tgt = drift_elements(B.mu, B.radius, B.j2, kep2, dur[0].sum())
    assert arr[0, 3] == pytest.approx(tgt[3], abs=1e-12)


@pytest.mark.parametrize("fidelity", [L.LT_SHAPE_BASED, L.LT_ANALYTICAL], ids=["shape_based", "analytical"])
def test_direct_rows_equal_evaluate_low_thrust(fidelity):
    k1 = np.array([[1.05 * DU, 0.0, 66.0 * DEG, 10.0 * DEG, 0.0, 0.3],
                   [1.08 * DU, 0.01, 67.0 * DEG, 10.0 * DEG, 0.1, 1.0]])
    k2 = np.array([[1.1 * DU, 0.0, 66.5 * DEG, 10.05 * DEG, 0.0, 0.0],
                   [1.06 * DU, 0.02, 66.0 * DEG, 10.0 * DEG, 0.0, 0.0]])
    m0 = np.array([100.0, 80.0])
    dv, prop, tof, arr, st, nrev = L.lt_direct_rows(B.mu, B.radius, B.j2, k1, k2, np.zeros(2), m0, 3500.0,
                                                    0.5, JD0, fidelity, 50, 20000, ETA_RTOL)
    name = "shape_based" if fidelity == L.LT_SHAPE_BASED else "analytical"
    lb = evaluate_low_thrust(B, k1, k2, m0, 3500.0, 0.5, JD0, fidelity=name, j2_secular=True)
    assert (st == 0).all() and lb.feasible.all()
    # the multi-rev iteration stops at its tolerances; compiled inside another kernel the
    # floating-point path differs (measured 2e-7 relative), hence 1e-5 for shape-based
    rtol = 1e-5 if fidelity == L.LT_SHAPE_BASED else 1e-12
    np.testing.assert_allclose(prop, lb.propellant, rtol=rtol)
    np.testing.assert_allclose(tof, lb.durations[:, 0], rtol=rtol)
    if fidelity == L.LT_SHAPE_BASED:
        assert (nrev >= 1).all()
        burn = prop * 3500.0 * 9.80665 / 0.5  # full-thrust burn time of that propellant [s]
        assert (tof > burn).all()


def test_phasing_rows_with_gravity_loss_equal_low_thrust_phasing():
    kep = np.array([1.1568 * DU, 0.0, 53.0 * DEG, 0.0, 0.0, 0.0])
    nu_slot = np.array([72.0, 144.0]) * DEG
    dv, prop, dur, nrev, st = L.lt_phasing_rows(B.mu, np.full(2, kep[0]), np.zeros(2), np.zeros(2), nu_slot,
                                                np.full(2, 300.0), 3500.0, 0.97, B.radius,
                                                MODELS["circular_hohmann"], math.nan)
    lb = low_thrust_phasing(B, kep, nu_slot, 300.0, 3500.0, JD0, f_bound=0.97)
    np.testing.assert_allclose(prop, lb.propellant, rtol=1e-12)
    np.testing.assert_allclose(dur, lb.duration, rtol=1e-12)
    assert (lb.extras["gravity_loss"] > 0).all()
    # gl = 0 is the impulsive manoeuvre: cheaper than with the (measured) loss
    _, prop0, dur0, _, _ = L.lt_phasing_rows(B.mu, np.full(2, kep[0]), np.zeros(2), np.zeros(2), nu_slot,
                                             np.full(2, 300.0), 3500.0, 0.97, B.radius,
                                             MODELS["circular_hohmann"], 0.0)
    assert (prop0 < prop).all()
    np.testing.assert_allclose(dur0, dur, rtol=1e-12)
    assert int(nrev[0]) == 5  # seed 000 §5.2.2 case 2: 72 deg at a_1 = 1.1568 DU needs N_rev = 5
