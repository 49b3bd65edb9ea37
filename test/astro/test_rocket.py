import math

import numpy as np
import pytest

from deploy_planner.astro.rocket import dv_for_mass_ratio, mass_after_dv, mass_history, propellant_for_dv


def test_rocket_equation_round_trip():
    m0, isp = 1000.0, 320.0
    for dv in (0.0, 0.01, 1.0, 4.5):
        mf = mass_after_dv(m0, dv, isp)
        assert propellant_for_dv(m0, dv, isp) == pytest.approx(m0 - mf)
        assert dv_for_mass_ratio(m0, mf, isp) == pytest.approx(dv, abs=1e-12)


def test_rocket_equation_value():
    # 1 km/s at Isp 300 s: m0 / mf = exp(1000 / (300 * 9.80665))
    assert mass_after_dv(1000.0, 1.0, 300.0) == pytest.approx(1000.0 / math.exp(1000.0 / 2941.995))


def test_mass_history_subtracts_each_release_after_its_leg():
    dv = np.array([0.1, 0.2, 0.05])
    released = np.array([10.0, 20.0, 0.0])  # the last leg is a disposal
    m0, isp, dry = 200.0, 300.0, 100.0
    prop, before, after, ok = mass_history(m0, dv, isp, released, dry)
    m = m0
    for k in range(3):
        p = m * (1 - math.exp(-dv[k] / (isp * 9.80665e-3)))
        assert prop[k] == pytest.approx(p)
        m -= p
        assert before[k] == pytest.approx(m)
        m -= released[k]
        assert after[k] == pytest.approx(m)
    assert ok
    assert after[-1] == pytest.approx(m0 - prop.sum() - released.sum())


def test_mass_history_flags_propellant_exhaustion():
    # 5 kg of propellant cannot give 2 km/s to a 135 kg stack at 300 s
    prop, before, after, ok = mass_history(135.0, np.array([2.0]), 300.0, np.array([30.0]), 100.0)
    assert not ok
    prop, before, after, ok = mass_history(135.0, np.array([0.01]), 300.0, np.array([30.0]), 100.0)
    assert ok
