"""Warm-started eclipse entry/exit (_shadow) against astro.eclipse."""
import math

import numpy as np

from deploy_planner.astro.constants import R_EARTH
from deploy_planner.astro.eclipse import eclipse_entry_exit_mee
from deploy_planner.astro.elements import kep_to_mee
from deploy_planner.transfers.shape_based._shadow import eclipse_near, shadow_points_near


def _orbits(rng, n):
    for _ in range(n):
        a = rng.uniform(1.05, 8.0) * R_EARTH
        e = rng.uniform(0.0, 0.5)
        if a * (1.0 - e) < 1.02 * R_EARTH:
            continue
        kep = np.array([a, e, rng.uniform(0.0, math.pi), rng.uniform(0.0, 2 * math.pi),
                        rng.uniform(0.0, 2 * math.pi), 0.0])
        yield kep_to_mee(kep), rng.normal(size=3)


def _gap(x, y):
    return abs(math.remainder(x - y, 2 * math.pi))


def test_newton_from_nearby_guesses_matches_the_bisection():
    rng = np.random.default_rng(0)
    n = found = 0
    for mee, sun in _orbits(rng, 3000):
        has, l_in, l_out = eclipse_entry_exit_mee(mee, sun, R_EARTH)
        if not has:
            continue
        n += 1
        d = rng.normal(scale=0.01, size=2)
        ok, a, b = eclipse_near(mee, sun, R_EARTH, l_in + d[0], l_out + d[1])
        if ok:
            found += 1
            assert _gap(a, l_in) < 1e-13 and _gap(b, l_out) < 1e-13
    assert n > 500 and found >= n - 3  # a few grazing eclipses fall back to astro.eclipse


def test_wrong_guesses_are_never_accepted_and_fall_back():
    rng = np.random.default_rng(1)
    for mee, sun in _orbits(rng, 1500):
        has, l_in, l_out = eclipse_entry_exit_mee(mee, sun, R_EARTH)
        g = rng.uniform(0.0, 2 * math.pi, 2)
        ok, a, b = eclipse_near(mee, sun, R_EARTH, g[0], g[1])
        if ok:
            assert has and _gap(a, l_in) < 1e-13 and _gap(b, l_out) < 1e-13
        # the wrapper always gives the astro.eclipse answer (to the root tolerance)
        li, lo, h2 = shadow_points_near(mee, sun, R_EARTH, True, 0.3, True, g[0], g[1])
        assert h2 == has
        if has:
            assert _gap(li, l_in) < 1e-13 and _gap(lo, l_out) < 1e-13
        else:
            assert li == lo == 0.3
