"""Call-free series of the node loop (_series) against libm, and the series node loop
against the per-point libm path (docs/shape_based.md, speed)."""
import math

import numpy as np
import pytest
from numba import njit

from deploy_planner.astro.constants import MU_EARTH, R_EARTH
from deploy_planner.astro.elements import kep_to_cart
from deploy_planner.transfers.leg import OK
from deploy_planner.transfers.shape_based._arc import arc_nodes, arc_setup, node_masses
from deploy_planner.transfers.shape_based._series import (SMALL_EXP, TIER_BOUND, atan_small, exp_small,
                                                          sin_cos_small)
from deploy_planner.transfers.shape_based._shape import shape_point

D = math.pi / 180.0


@njit(cache=True)
def _eval(x, tier):
    out = np.empty((4, x.size))
    for i in range(x.size):
        if tier == 1:
            out[0, i] = atan_small(x[i], 1)
            out[1, i], out[2, i] = sin_cos_small(x[i], 1)
        elif tier == 2:
            out[0, i] = atan_small(x[i], 2)
            out[1, i], out[2, i] = sin_cos_small(x[i], 2)
        else:
            out[0, i] = atan_small(x[i], 3)
            out[1, i], out[2, i] = sin_cos_small(x[i], 3)
        out[3, i] = exp_small(x[i] * (SMALL_EXP / TIER_BOUND[tier]))
    return out


def _ulp(v, ref):
    return np.max(np.abs(v - ref) / np.spacing(np.abs(ref)))


@pytest.mark.parametrize("tier", [1, 2, 3])
def test_series_are_libm_within_one_ulp(tier):
    b = TIER_BOUND[tier]
    rng = np.random.default_rng(tier)
    x = np.r_[rng.uniform(-b, b, 50000), np.logspace(-300, math.log10(b), 300), 0.0, b]
    x = np.r_[x, -x]
    out = _eval(x, tier)
    assert _ulp(out[0], np.arctan(x)) <= 1.0
    assert _ulp(out[1], np.sin(x)) <= 1.0
    assert _ulp(out[2], np.cos(x)) <= 1.0
    assert _ulp(out[3], np.exp(x * (SMALL_EXP / b))) <= 1.0


@pytest.mark.parametrize("di,a_s,tier", [(0.1, 0.0, 3), (0.5, 0.0, 2), (0.5, -30.0, 2), (2.0, 0.0, 1),
                                          (2.0, -30.0, 1), (30.0, 0.0, 0)])
def test_node_loop_matches_the_libm_point_kernel(di, a_s, tier):
    """Series tiers 3, 2, 1 (small inclination gaps) and the libm loop (tier 0) on one arc."""
    k1 = np.array([1.3 * R_EARTH, 0.1, 30 * D, 10 * D, 20 * D, 0.0])
    k2 = np.array([1.4 * R_EARTH, 0.08, (30 + di) * D, 10 * D, 25 * D, 90 * D])
    rv1 = kep_to_cart(MU_EARTH, k1)
    rv2 = kep_to_cart(MU_EARTH, k2)
    frame, psi, o1, o2, st = arc_setup(MU_EARTH, rv1, rv2)
    assert st == OK
    bound = (o1[8] + o2[8]) * (1.0 + abs(a_s) / 256.0)
    assert tier == next((t for t in (3, 2, 1) if bound <= TIER_BOUND[t]), 0)
    n = 50
    w = np.empty((7, n))
    assert arc_nodes(MU_EARTH, psi, o1, o2, a_s, w[0], w[1], w[2], w[3], w[4]) == OK
    for k in range(n):
        xd2, xdd, ai, ao, _, _, _, _ = shape_point(MU_EARTH, k / (n - 1), psi, o1, o2, a_s)
        scale = math.hypot(ai, ao) + 1e-30
        assert w[0, k] == pytest.approx(1.0 / math.sqrt(xd2), rel=1e-12)
        assert w[1, k] == pytest.approx(-xdd * xd2 ** -1.5, rel=1e-10, abs=1e-12 * abs(w[1]).max())
        assert abs(w[3, k] - ai) <= 1e-11 * max(scale, abs(w[3]).max())
        assert abs(w[4, k] - ao) <= 1e-11 * max(scale, abs(w[4]).max())


def test_node_masses_series_and_libm_agree():
    dv = np.linspace(0.0, 0.9 * SMALL_EXP * 3500.0 * 9.80665e-3, 50)  # series path
    big = dv * 3.0  # libm path
    for arr in (dv, big):
        out = node_masses(arr, 3500.0, 100.0, True, np.empty(50))
        ref = 100.0 * np.exp((arr[-1] - arr) / (3500.0 * 9.80665e-3))
        assert np.allclose(out, ref, rtol=4e-16, atol=0.0)


def test_series_loop_flags_the_same_unflyable_shapes():
    """BAD_INPUT from the series loop (checked after the loop) where a node has xdot^2 <= 0."""
    from deploy_planner.transfers.leg import BAD_INPUT
    k1 = np.array([1.3 * R_EARTH, 0.1, 30 * D, 10 * D, 20 * D, 0.0])
    k2 = np.array([2.6 * R_EARTH, 0.3, 30 * D, 10 * D, 25 * D, 300 * D])
    frame, psi, o1, o2, st = arc_setup(MU_EARTH, kep_to_cart(MU_EARTH, k1), kep_to_cart(MU_EARTH, k2))
    assert st == OK and (o1[8] + o2[8]) < 1e-9  # coplanar: series path for any a_s below
    n = 50
    w = np.empty((7, n))
    seen = set()
    for a_s in np.linspace(-900.0, 900.0, 61):
        bad = any(not (shape_point(MU_EARTH, k / (n - 1), psi, o1, o2, a_s)[0] > 0.0) for k in range(n))
        got = arc_nodes(MU_EARTH, psi, o1, o2, a_s, w[0], w[1], w[2], w[3], w[4])
        assert got == (BAD_INPUT if bad else OK), a_s
        seen.add(bad)
    assert seen == {True, False}
