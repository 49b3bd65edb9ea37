"""Cheap analytical delta-v estimate between two orbits, for routing heuristics.

Model (all of it; nothing else is assumed):

1. The vehicle coasts ``wait`` seconds on orbit 1 while the target plane (orbit 2) also drifts;
   both raan move at their first-order secular J2 rates (astro.j2.secular_rates with each
   orbit's a, e, i). Orbit elements are given at the same epoch, the start of the wait.
2. After the wait the remaining plane change is the angle theta between the two orbit normals,
   cos theta = cos i1 cos i2 + sin i1 sin i2 cos(raan2 - raan1 + (rdot2 - rdot1) wait).
3. a and the plane change theta are made together by one Edelbaum transfer between the
   circular speeds v_k = sqrt(mu/a_k) (constant acceleration, optimal yaw, no J2 during the
   thrust phase): dv = sqrt((v1 - v2)^2 + 4 v1 v2 sin^2(pi theta / 4)). For theta > 2 rad
   (114.6 deg, where Edelbaum's solution leaves its domain) theta is clamped to 2 rad, which
   gives dv = v1 + v2 (the escape-and-return bound).
4. Eccentricity is added separately with Pollard's law at the larger semi-major axis:
   (2/3) sqrt(mu / max(a1, a2)) |arcsin e2 - arcsin e1|. argp and the phase are ignored.

It is neither a bound nor an optimum; it is consistent (zero for identical orbits, exact
Edelbaum for coplanar-node cases) and costs a few floating-point operations per pair.
Units: km, s, rad, km/s.
"""
import math

import numpy as np
from numba import njit

from ...astro.j2 import secular_rates
from .edelbaum import edelbaum_dv


@njit(cache=True, nogil=True)
def plane_angle(i1, raan1, i2, raan2):
    """Angle [rad] between the normals of two orbit planes (i, raan in rad)."""
    c = math.cos(i1) * math.cos(i2) + math.sin(i1) * math.sin(i2) * math.cos(raan2 - raan1)
    return math.acos(min(1.0, max(-1.0, c)))


@njit(cache=True, nogil=True)
def estimate_dv_one(mu, radius, j2, a1, e1, i1, raan1, a2, e2, i2, raan2, wait):
    """Delta-v estimate [km/s] from orbit 1 to orbit 2 after a coast of ``wait`` [s] (module doc)."""
    rd1 = secular_rates(mu, radius, j2, a1, e1, i1)[0]
    rd2 = secular_rates(mu, radius, j2, a2, e2, i2)[0]
    theta = plane_angle(i1, raan1 + rd1 * wait, i2, raan2 + rd2 * wait)
    dv = edelbaum_dv(math.sqrt(mu / a1), math.sqrt(mu / a2), min(theta, 2.0))
    if e1 != e2:
        dv += 2.0 / 3.0 * math.sqrt(mu / max(a1, a2)) * abs(math.asin(e2) - math.asin(e1))
    return dv


@njit(cache=True, nogil=True)
def estimate_dv(mu, radius, j2, kep1, kep2, wait):
    """Batch estimate: kep1 (n, 6) or (1, 6), kep2 (m, 6) or (1, 6), wait (k,) or (1,) [s].

    Rows are paired (j with j); an array with a single row is used for every pair.
    Returns (max(n, m, k),) delta-v [km/s]. Keplerian layout [a, e, i, raan, argp, nu].
    """
    n1, n2, n3 = kep1.shape[0], kep2.shape[0], wait.shape[0]
    n = max(n1, max(n2, n3))
    if (n1 != n and n1 != 1) or (n2 != n and n2 != 1) or (n3 != n and n3 != 1):
        raise ValueError("estimate_dv: batch sizes must match or be 1")
    out = np.empty(n)
    for j in range(n):
        p = kep1[j if n1 > 1 else 0]
        q = kep2[j if n2 > 1 else 0]
        out[j] = estimate_dv_one(mu, radius, j2, p[0], p[1], p[2], p[3], q[0], q[1], q[2], q[3],
                                 wait[j if n3 > 1 else 0])
    return out
