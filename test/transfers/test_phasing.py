import math

import numpy as np
import pytest

from deploy_planner.astro.constants import MU_EARTH, R_EARTH
from deploy_planner.astro.kepler import propagate
from deploy_planner.transfers.phasing import CIRCULAR_HOHMANN, TANGENT_ELLIPSE, phasing_batch, phasing_kernel

GEO_A = 6.6109 * R_EARTH

# seed 000 Table 4.9: phase [deg] -> (impulsive-approximation time [d], propellant [kg])
TABLE_4_9 = {30: (1.8696, 6.1383), 90: (2.6795, 9.4832), 150: (3.5034, 10.6436)}


def total_time(r):
    return (r[3] + r[4] + r[5] + r[6]) / 86400.0


@pytest.mark.parametrize("phase", sorted(TABLE_4_9))
def test_seed000_table_4_9_impulsive_column(phase):
    r = phasing_kernel(MU_EARTH, GEO_A, 0.0, 0.0, math.radians(phase), 1000.0, 3000.0, 0.9,
                       R_EARTH, CIRCULAR_HOHMANN, 0)
    t_seed, p_seed = TABLE_4_9[phase]
    assert total_time(r) == pytest.approx(t_seed, rel=2e-4)
    # the propellant comes out 0.1-0.25 % below the table (docs/validation.md)
    assert r[2] == pytest.approx(p_seed, rel=3e-3)
    assert r[2] < p_seed
    assert r[8] > 0.9 * GEO_A


def test_revolutions_grow_until_the_semi_major_axis_bound_holds():
    revs = []
    for f in (0.5, 0.8, 0.9, 0.95, 0.99):
        r = phasing_kernel(MU_EARTH, GEO_A, 0.0, 0.0, math.radians(150.0), 1000.0, 3000.0, f,
                           R_EARTH, TANGENT_ELLIPSE, 0)
        assert r[8] > f * GEO_A
        revs.append(r[7])
        # one revolution fewer would break the bound
        if r[7] > 1:
            t1 = 2 * math.pi * math.sqrt(GEO_A ** 3 / MU_EARTH)
            t2 = t1 - (150.0 / 360.0) * t1 / (r[7] - 1)
            a2 = (MU_EARTH * (t2 / (2 * math.pi)) ** 2) ** (1 / 3)
            assert a2 <= f * GEO_A
    assert revs == sorted(revs) and revs[-1] > revs[0]


@pytest.mark.parametrize("e, nu_v, gap_deg, direction", [
    (0.0, 0.0, 40.0, 0), (0.0, 1.0, 300.0, 0), (0.15, 0.0, 60.0, 1),
    (0.15, 2.0, 200.0, -1), (0.25, 4.0, 10.0, 0),
])
def test_tangent_ellipse_meets_the_slot(e, nu_v, gap_deg, direction):
    """Independent check: propagate the vehicle on its phasing ellipse and the
    slot on the orbit; they coincide when the vehicle burns back."""
    from deploy_planner.astro.elements import kep_to_cart, true_to_mean, mean_to_true
    a = 9000.0
    nu_slot = nu_v + math.radians(gap_deg)
    r = phasing_kernel(MU_EARTH, a, e, nu_v, nu_slot, 500.0, 300.0, 0.8, R_EARTH + 200.0,
                       TANGENT_ELLIPSE, direction)
    assert r[9] == 0
    dv_out, t_coast, t_wait = r[0], r[3], r[5]
    kep = np.array([a, e, 0.5, 0.3, 0.7, nu_v])
    rv_v = kep_to_cart(MU_EARTH, kep)
    r_v, v_v = propagate(MU_EARTH, rv_v[:3], rv_v[3:], t_coast)
    # vehicle at periapsis: burn along the velocity (speed up or slow down)
    speed = np.linalg.norm(v_v)
    a2 = r[8]
    v_new = math.sqrt(MU_EARTH * (2 / np.linalg.norm(r_v) - 1 / a2))
    r_end, _ = propagate(MU_EARTH, r_v, v_v * (v_new / speed), t_wait)
    rv_s = kep_to_cart(MU_EARTH, np.array([a, e, 0.5, 0.3, 0.7, nu_slot]))
    r_slot, _ = propagate(MU_EARTH, rv_s[:3], rv_s[3:], t_coast + t_wait)
    assert np.linalg.norm(r_end - r_slot) < 1e-6 * a
    assert abs(v_new - speed) == pytest.approx(dv_out, rel=1e-12)


def test_orbit_below_minimum_radius_is_flagged():
    r = phasing_kernel(MU_EARTH, 7500.0, 0.15, 0.0, 1.0, 500.0, 300.0, 0.8, R_EARTH + 200.0,
                       TANGENT_ELLIPSE, 0)
    assert r[9] == 2 and r[2] == 0.0


def test_zero_gap_costs_nothing():
    r = phasing_kernel(MU_EARTH, 7000.0, 0.01, 1.0, 1.0, 100.0, 300.0, 0.9, R_EARTH,
                       TANGENT_ELLIPSE, 0)
    assert r[2] == 0.0 and total_time(r) == 0.0


def test_seed_rule_picks_the_side_of_the_shorter_gap():
    ahead = phasing_kernel(MU_EARTH, 7000.0, 0.0, 0.0, math.radians(60.0), 100.0, 300.0, 0.8,
                           R_EARTH, TANGENT_ELLIPSE, 0)
    behind = phasing_kernel(MU_EARTH, 7000.0, 0.0, 0.0, math.radians(300.0), 100.0, 300.0, 0.8,
                            R_EARTH, TANGENT_ELLIPSE, 0)
    assert ahead[8] < 7000.0 < behind[8]


def test_batch_matches_scalar():
    rng = np.random.default_rng(0)
    n = 50
    a1 = rng.uniform(7000, 40000, n)
    e1 = rng.uniform(0, 0.2, n)
    nu_v = rng.uniform(0, 2 * math.pi, n)
    nu_s = rng.uniform(0, 2 * math.pi, n)
    m0 = rng.uniform(100, 1000, n)
    dv, prop, dur, n_rev, a_wait, status = phasing_batch(
        MU_EARTH, a1, e1, nu_v, nu_s, m0, 300.0, 0.85, R_EARTH, TANGENT_ELLIPSE, 0)
    for j in range(n):
        r = phasing_kernel(MU_EARTH, a1[j], e1[j], nu_v[j], nu_s[j], m0[j], 300.0, 0.85, R_EARTH,
                           TANGENT_ELLIPSE, 0)
        assert prop[j] == r[2] and n_rev[j] == r[7] and status[j] == r[9]
        assert dur[j].sum() == pytest.approx(total_time(r) * 86400.0)


@pytest.mark.parametrize("phase", sorted(TABLE_4_9))
def test_table_4_9_propellant_is_reproduced_by_the_seeds_bookkeeping(phase):
    """The table's propellant equals each Hohmann transfer's propellant taken
    from the initial 1000 kg with g0 = 9.81 (docs/validation.md); the model
    itself keeps the updated-mass bookkeeping checked above."""
    r = phasing_kernel(MU_EARTH, GEO_A, 0.0, 0.0, math.radians(phase), 1000.0, 3000.0, 0.9,
                       R_EARTH, CIRCULAR_HOHMANN, 0)
    seed_reading = 2.0 * 1000.0 * (1.0 - math.exp(-r[0] / (3000.0 * 9.81e-3)))
    assert seed_reading == pytest.approx(TABLE_4_9[phase][1], rel=5e-5)
