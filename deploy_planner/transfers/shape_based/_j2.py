"""Secular J2 RAAN correction of the multi-revolution form (seed 000 section 4.1.3).

After each revolution (arc plus the eclipse coast after it) the vehicle's orbit and
the target orbit are rotated about the polar axis by their secular J2 RAAN drift
(astro.j2.secular_rates, first order). Only the RAAN is advanced: the argument of
periapsis and the anomaly are kept (docs/low_thrust_strategies.md, L2).

Rotating an orbit's RAAN by d [rad] in modified equinoctial elements
[p, f, g, h, k, L] rotates (f, g) and (h, k) by d and adds d to L (the point keeps
its true anomaly and argument of latitude).
"""
import math

from numba import njit

from ...astro.elements import wrap_pi
from ...astro.j2 import secular_rates


@njit(cache=True, nogil=True)
def raan_rate_mee(mu, radius, j2, mee):
    """Secular J2 RAAN rate [rad/s] of the orbit mee (6,) [km, -, -, -, -, rad].

    mu [km^3/s^2], radius [km] the J2 reference radius, j2 [-].
    """
    e2 = mee[1] * mee[1] + mee[2] * mee[2]
    a = mee[0] / (1.0 - e2)
    i = 2.0 * math.atan(math.sqrt(mee[3] * mee[3] + mee[4] * mee[4]))
    return secular_rates(mu, radius, j2, a, math.sqrt(e2), i)[0]


@njit(cache=True, nogil=True)
def raan_of_mee(mee):
    """RAAN [rad] in (-pi, pi] of the orbit mee (6,); 0 for an equatorial orbit (h = k = 0)."""
    return math.atan2(mee[4], mee[3])


@njit(cache=True, nogil=True)
def rotate_raan_mee(mee, d):
    """Rotate the orbit mee (6,) in place about the polar axis by d [rad] (RAAN + d)."""
    c = math.cos(d)
    s = math.sin(d)
    f = mee[1]
    g = mee[2]
    mee[1] = c * f - s * g
    mee[2] = s * f + c * g
    h = mee[3]
    k = mee[4]
    mee[3] = c * h - s * k
    mee[4] = s * h + c * k
    mee[5] += d


@njit(cache=True, nogil=True)
def raan_gap(mee_a, mee_b):
    """RAAN of mee_b minus RAAN of mee_a [rad], wrapped to (-pi, pi].

    0 when either orbit is equatorial (its node is undefined and J2 does not move
    its plane).
    """
    if mee_a[3] == 0.0 and mee_a[4] == 0.0:
        return 0.0
    if mee_b[3] == 0.0 and mee_b[4] == 0.0:
        return 0.0
    return wrap_pi(raan_of_mee(mee_b) - raan_of_mee(mee_a))
