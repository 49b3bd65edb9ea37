"""Gravity loss of shape-based semi-major-axis changes (seed 002 Fig. 3.6, seed 000 Fig. 4.13)."""
import math

import numpy as np
import pytest

from deploy_planner.astro.constants import MU_EARTH, R_EARTH
from deploy_planner.transfers.shape_based.gravity_loss import (coaxial_hohmann_dv, gravity_loss,
                                                               gravity_loss_table, one_rev_dv)

A_DU = (1.1, 2.0, 4.0, 6.6108)  # seed 002's domain: 1 DU to GEO
E = (0.0, 0.1, 0.2, 0.29, 0.45, 0.6)


def test_coaxial_hohmann_is_the_classical_one_when_circular():
    r1, r2 = 7000.0, 8000.0
    at = 0.5 * (r1 + r2)
    v1, v2 = math.sqrt(MU_EARTH / r1), math.sqrt(MU_EARTH / r2)
    classic = (math.sqrt(MU_EARTH * (2 / r1 - 1 / at)) - v1) + (v2 - math.sqrt(MU_EARTH * (2 / r2 - 1 / at)))
    assert coaxial_hohmann_dv(MU_EARTH, r1, r2, 0.0) == pytest.approx(classic, rel=1e-14)
    # elliptic: never more than going through the circular orbits' figure by a lot, and
    # symmetric between raising and lowering
    assert coaxial_hohmann_dv(MU_EARTH, r1, r2, 0.3) == pytest.approx(
        coaxial_hohmann_dv(MU_EARTH, r2, r1, 0.3), rel=1e-12)


def test_gravity_loss_trend_of_fig_4_13():
    gl = gravity_loss_table(MU_EARTH, [a * R_EARTH for a in A_DU], E, 0.1, 200)
    assert np.all(np.isfinite(gl)) and np.all(gl > 0.0)  # low thrust never beats Hohmann here
    assert np.all(gl[:, 0] < 0.1)  # near zero when circular
    assert np.all(gl[:, E.index(0.29)] < 10.0)  # under 10 % below e = 0.3
    assert np.all(gl[:, E.index(0.6)] > 10.0)  # and not beyond
    assert np.all(np.diff(gl, axis=1) > 0.0)  # grows with e
    # independent of a (Keplerian scale invariance): the seed's "almost independent"
    assert np.allclose(gl, gl[:1], rtol=1e-6, atol=1e-8)


def test_lowering_and_raising_and_the_shape_dv_itself():
    a = 2.0 * R_EARTH
    for frac in (0.1, -0.09):
        assert 0.0 < gravity_loss(MU_EARTH, a, 0.0, frac, 200) < 0.2
    # the one-revolution shape is close to the circular-speed difference (Edelbaum, no plane change)
    dv = one_rev_dv(MU_EARTH, a, 1.1 * a, 0.0, 200)
    assert dv == pytest.approx(math.sqrt(MU_EARTH / a) - math.sqrt(MU_EARTH / (1.1 * a)), rel=2e-3)
