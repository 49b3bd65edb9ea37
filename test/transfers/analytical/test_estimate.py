"""estimate_dv: limiting cases, agreement with the Edelbaum kernel and J2 waits, batch = loop."""
import math

import numpy as np
import pytest

from deploy_planner.astro.constants import J2_EARTH, MU_EARTH, R_EARTH
from deploy_planner.astro.j2 import relative_raan_drift_wait, secular_rates
from deploy_planner.transfers.analytical import edelbaum as ed
from deploy_planner.transfers.analytical.estimate import estimate_dv, estimate_dv_one, plane_angle

MU, R, J2 = MU_EARTH, R_EARTH, J2_EARTH


def one(k1, k2, wait=0.0, j2=J2):
    return estimate_dv_one(MU, R, j2, *k1[:4], *k2[:4], wait)


def test_identical_orbits_cost_nothing():
    k = np.array([7000.0, 0.0, 0.9, 1.0, 0.0, 0.0])
    assert one(k, k) == 0.0
    assert one(k, k, wait=1e6) == 0.0  # both planes drift together


def test_same_node_reduces_to_edelbaum_and_to_delta_v_of_speeds():
    k1 = np.array([7000.0, 0.0, 0.9, 1.0, 0.0, 0.0])
    k2 = np.array([9000.0, 0.0, 1.1, 1.0, 0.0, 0.0])
    assert one(k1, k2) == pytest.approx(ed.edelbaum_ai_transfer(MU, 7000.0, 9000.0, 0.9, 1.1, 1e-7)[0], rel=1e-12)
    k2[2] = 0.9
    assert one(k1, k2) == pytest.approx(math.sqrt(MU / 7000.0) - math.sqrt(MU / 9000.0), rel=1e-12)


def test_raan_term_uses_the_plane_angle_and_j2_wait_closes_it():
    k1 = np.array([7000.0, 0.0, 1.0, 0.0, 0.0, 0.0])
    k2 = np.array([8000.0, 0.0, 1.0, 0.3, 0.0, 0.0])
    theta = plane_angle(1.0, 0.0, 1.0, 0.3)
    assert theta == pytest.approx(2 * math.asin(math.sin(1.0) * math.sin(0.15)), rel=1e-12)
    assert one(k1, k2, j2=0.0) == pytest.approx(ed.edelbaum_dv(math.sqrt(MU / 7000.0), math.sqrt(MU / 8000.0), theta), rel=1e-12)
    r1 = secular_rates(MU, R, J2, 7000.0, 0.0, 1.0)[0]
    r2 = secular_rates(MU, R, J2, 8000.0, 0.0, 1.0)[0]
    w = relative_raan_drift_wait(0.0, 0.3, r1, r2)
    assert one(k1, k2, wait=w) == pytest.approx(math.sqrt(MU / 7000.0) - math.sqrt(MU / 8000.0), rel=1e-6)
    assert one(k1, k2, wait=0.99 * w) < one(k1, k2)  # nearly closed gap is cheaper


def test_eccentricity_term_and_large_plane_change_clamp():
    k1 = np.array([7000.0, 0.0, 1.0, 0.0, 0.0, 0.0])
    k2 = np.array([7000.0, 0.3, 1.0, 0.0, 0.0, 0.0])
    assert one(k1, k2) == pytest.approx(2 / 3 * math.sqrt(MU / 7000.0) * math.asin(0.3), rel=1e-12)
    k3 = np.array([7000.0, 0.0, 1.0 + 2.5, 0.0, 0.0, 0.0])
    assert one(k1, k3) == pytest.approx(2 * math.sqrt(MU / 7000.0), rel=1e-12)


def test_batch_equals_loop_and_broadcasts():
    rng = np.random.default_rng(7)
    n = 200
    k1 = np.column_stack([rng.uniform(6800, 30000, n), rng.uniform(0, 0.2, n), rng.uniform(0.1, 3.0, n),
                          rng.uniform(0, 6.28, n), np.zeros(n), np.zeros(n)])
    k2 = k1[::-1].copy()
    w = rng.uniform(0, 1e7, n)
    out = estimate_dv(MU, R, J2, k1, k2, w)
    ref = [one(k1[j], k2[j], w[j]) for j in range(n)]
    assert np.allclose(out, ref, rtol=1e-15, atol=0)
    out1 = estimate_dv(MU, R, J2, k1[:1], k2, np.zeros(1))
    assert np.allclose(out1, [one(k1[0], k2[j]) for j in range(n)], rtol=1e-15, atol=0)
    with pytest.raises(ValueError):
        estimate_dv(MU, R, J2, k1[:3], k2[:4], np.zeros(1))
