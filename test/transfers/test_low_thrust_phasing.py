"""Low-thrust phasing by the impulsive approximation with gravity loss (seed 000 section 4.3)."""
import math

import numpy as np
import pytest

from deploy_planner.astro.bodies import EARTH
from deploy_planner.astro.constants import R_EARTH
from deploy_planner.transfers.impulsive import phasing
from deploy_planner.transfers.leg import OK
from deploy_planner.transfers.low_thrust_phasing import low_thrust_phasing

GEO = np.array([6.6109 * R_EARTH, 0.0, 0.0, 0.0, 0.0, 0.0])  # seed 000 Table 4.8
JD0 = 2459050.5
PHASES = np.radians([30.0, 90.0, 150.0])


def test_circular_orbit_is_the_impulsive_table_4_9():
    """GL ~ 0 on a circular orbit: the low-thrust approximation is the impulsive one."""
    lt = low_thrust_phasing(EARTH, GEO, PHASES, 1000.0, 3000.0, JD0, thrust=0.5)
    imp = phasing(EARTH, GEO, PHASES, 1000.0, 3000.0, JD0, model="circular_hohmann")
    assert np.all(lt.status == OK)
    assert np.all((lt.extras["gravity_loss"] > 0.0) & (lt.extras["gravity_loss"] < 0.1))
    assert np.allclose(lt.propellant, imp.propellant, rtol=1e-3)
    assert np.array_equal(lt.durations, imp.durations)
    assert np.array_equal(lt.extras["n_rev"], imp.extras["n_rev"])
    # Table 4.9 impulsive column (seed 000): 1.8696, 2.6795, 3.5034 d
    assert lt.duration / 86400.0 == pytest.approx([1.8696, 2.6795, 3.5034], rel=2e-4)
    # burn time at 0.5 N: m_prop Isp g0 / T
    assert lt.extras["burn_time"] == pytest.approx(lt.propellant * 3000.0 * 9.80665 / 0.5, rel=1e-12)


def test_gravity_loss_scales_the_delta_v():
    kep = np.array([1.5 * R_EARTH, 0.2, 0.9, 0.3, 0.4, 0.0])
    imp = phasing(EARTH, kep, PHASES, 500.0, 3000.0, JD0, model="circular_hohmann")
    given = low_thrust_phasing(EARTH, kep, PHASES, 500.0, 3000.0, JD0, gravity_loss_pct=7.0)
    assert np.allclose(given.dv, 1.07 * imp.dv, rtol=1e-13)
    assert np.all(given.propellant > imp.propellant)
    measured = low_thrust_phasing(EARTH, kep, PHASES, 500.0, 3000.0, JD0)
    gl = measured.extras["gravity_loss"]
    assert np.all((gl > 0.3) & (gl < 3.0))  # e = 0.2, <= 10 % a change: about 1.6 %
    assert np.allclose(measured.dv, (1 + gl[:, None] / 100) * imp.dv, rtol=1e-13)
    assert math.isnan(measured.extras["burn_time"][0])


def test_no_phasing_needed_costs_nothing():
    lt = low_thrust_phasing(EARTH, GEO, [0.0], 1000.0, 3000.0, JD0)
    assert lt.status[0] == OK and lt.propellant[0] == 0.0 and lt.duration[0] == 0.0
