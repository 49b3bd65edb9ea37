"""Single-arc TOF-free form: boundary conditions, seed 002 numbers, eq. 2.1, LegBatch."""
import math

import numpy as np
import pytest

from deploy_planner.astro.constants import MU_EARTH, R_EARTH
from deploy_planner.transfers.leg import BAD_INPUT, OK
from deploy_planner.transfers.shape_based import arc_profile, single_arc
from deploy_planner.transfers.shape_based._frame import reference_frame

from .cases import D, TABLE_3_2, rv


def test_boundary_states_are_matched_exactly():
    mu, k1, k2 = TABLE_3_2
    rv1, rv2 = rv(mu, k1), rv(mu, k2)
    p = arc_profile(mu, rv1, rv2, 3800.0, 1000.0, n_nodes=60)
    assert np.allclose(p["position"][0], rv1[:3], rtol=0, atol=1e-8)
    assert np.allclose(p["velocity"][0], rv1[3:], rtol=0, atol=1e-12)
    assert np.allclose(p["position"][-1], rv2[:3], rtol=0, atol=1e-8)
    assert np.allclose(p["velocity"][-1], rv2[3:], rtol=0, atol=1e-12)
    # null thrust at both ends (chi''' = 0, section 2.3.1)
    assert p["thrust"][0] < 1e-9 and p["thrust"][-1] < 1e-9
    assert math.pi <= p["psi"] < 3 * math.pi


def test_seed_table_3_3_tof_free():
    """seed 002 Table 3.3, TOF free: 7.15 kg, 10.48 N, 24.02 h (dry mass 1000 kg, Isp 3800 s)."""
    mu, k1, k2 = TABLE_3_2
    leg = single_arc(mu, rv(mu, k1), rv(mu, k2), 3800.0, 1000.0, n_nodes=100, backward=True)
    assert leg.status[0] == OK
    assert leg.mass_after[0] == pytest.approx(1000.0)
    assert leg.propellant[0] == pytest.approx(7.15, rel=0.01)
    assert leg.extras["peak_thrust"][0] == pytest.approx(10.48, rel=0.01)
    assert leg.extras["tof"][0] / 3600.0 == pytest.approx(24.02, rel=0.001)


def test_forward_and_backward_agree():
    mu, k1, k2 = TABLE_3_2
    bwd = single_arc(mu, rv(mu, k1), rv(mu, k2), 3800.0, 1000.0, backward=True)
    fwd = single_arc(mu, rv(mu, k1), rv(mu, k2), 3800.0, bwd.extras["mass_before"][0])
    assert fwd.mass_after[0] == pytest.approx(1000.0, rel=1e-12)
    assert fwd.propellant[0] == pytest.approx(bwd.propellant[0], rel=1e-12)
    assert fwd.extras["peak_thrust"][0] == pytest.approx(bwd.extras["peak_thrust"][0], rel=1e-12)


# eq. 2.1: the peak of |T/m| vanishes with the gap between the orbits
GAP_ORBITS = {
    "eccentric": np.array([1.6 * R_EARTH, 0.6, 20 * D, 30 * D, 40 * D, 10 * D]),
    "polar": np.array([1.1 * R_EARTH, 0.05, 90 * D, 120 * D, 70 * D, 200 * D]),
    "retrograde": np.array([1.2 * R_EARTH, 0.1, 140 * D, 250 * D, 300 * D, 80 * D]),
}
GAP_DIRECTION = np.array([0.05 * R_EARTH, -0.03, 2 * D, 3 * D, -4 * D, 0.0])


@pytest.mark.parametrize("name", list(GAP_ORBITS))
@pytest.mark.parametrize("dnu", [200 * D, 300 * D, 400 * D])
def test_peak_thrust_tends_to_zero_with_the_gap(name, dnu):
    k1 = GAP_ORBITS[name]
    peaks = []
    for eps in (1e-1, 1e-2, 1e-3, 1e-4):
        k2 = k1 + eps * GAP_DIRECTION
        k2[5] = k1[5] + dnu
        leg = single_arc(MU_EARTH, rv(MU_EARTH, k1), rv(MU_EARTH, k2), 3000.0, 100.0)
        assert leg.status[0] == OK
        peaks.append(leg.extras["peak_thrust"][0])
    peaks = np.array(peaks)
    # identical orbits: the shape is the Kepler arc and the thrust is zero
    k2 = k1.copy()
    k2[5] = k1[5] + dnu
    zero = single_arc(MU_EARTH, rv(MU_EARTH, k1), rv(MU_EARTH, k2), 3000.0, 100.0)
    assert zero.extras["peak_thrust"][0] < 1e-9 * peaks[0]
    # linear decay: each tenfold smaller gap gives a tenfold smaller peak
    ratio = peaks[1:] / peaks[:-1]
    assert np.all(np.abs(ratio - 0.1) < 0.03), ratio


def test_reference_frame_psi_range_and_mean_plane_for_aligned_states():
    k1 = np.array([1.3 * R_EARTH, 0.1, 30 * D, 0.0, 0.0, 0.0])
    for dnu in (10 * D, 170 * D, 190 * D, 350 * D):
        k2 = k1.copy()
        k2[0] *= 1.05
        k2[5] = dnu
        frame, psi, mean = reference_frame(rv(MU_EARTH, k1), rv(MU_EARTH, k2))
        assert math.pi <= psi < 3 * math.pi
        assert not mean
        assert psi == pytest.approx(dnu + (2 * math.pi if dnu < math.pi else 0.0), abs=1e-12)
    # aligned positions on different planes: eq. 2.30 (mean plane)
    k2 = k1.copy()
    k2[2] += 1 * D
    frame, psi, mean = reference_frame(rv(MU_EARTH, k1), rv(MU_EARTH, k2))
    assert mean and psi == pytest.approx(2 * math.pi, abs=1e-6)
    h1 = np.cross(rv(MU_EARTH, k1)[:3], rv(MU_EARTH, k1)[3:])
    assert np.dot(frame[2], h1 / np.linalg.norm(h1)) > math.cos(1 * D)


def test_batch_and_bad_input():
    mu, k1, k2 = TABLE_3_2
    rv1 = np.array([rv(mu, k1), rv(mu, k1)])
    k_retro = k2.copy()
    k_retro[2] = 175 * D  # plane change > 90 deg: orbit 2 runs clockwise about the reference normal
    rv2 = np.array([rv(mu, k2), rv(mu, k_retro)])
    leg = single_arc(mu, rv1, rv2, 3800.0, np.array([1000.0, 1000.0]), jd0=2451545.0)
    assert leg.n == 2
    assert list(leg.status) == [OK, BAD_INPUT]
    assert leg.arrival_jd[0] == pytest.approx(2451545.0 + leg.duration[0] / 86400.0)
    assert leg.arrival_kep[0] == pytest.approx(k2, rel=1e-9)
    assert leg.dv[0, 0] > 0 and leg.part_names == ("transfer",)
