"""Rocket equation and vehicle mass bookkeeping (seed 000 eq. 3.1).

The propellant of a leg is found from its delta-v and the vehicle mass at
the start of that leg; a released satellite's mass leaves the vehicle after
its leg, so propellant (not delta-v) is what a multi-release route minimises.
"""
import math

import numpy as np
from numba import njit

from .constants import G0_KM


@njit(cache=True, nogil=True)
def propellant_for_dv(m0, dv, isp):
    """Propellant [kg] burnt to give mass m0 [kg] a delta-v dv [km/s] at Isp [s]."""
    return m0 * (1.0 - math.exp(-dv / (isp * G0_KM)))


@njit(cache=True, nogil=True)
def mass_after_dv(m0, dv, isp):
    """Mass [kg] after a delta-v dv [km/s] from m0 [kg] at Isp [s]."""
    return m0 * math.exp(-dv / (isp * G0_KM))


@njit(cache=True, nogil=True)
def dv_for_mass_ratio(m0, mf, isp):
    """Delta-v [km/s] that takes m0 [kg] down to mf [kg] at Isp [s]."""
    return isp * G0_KM * math.log(m0 / mf)


@njit(cache=True, nogil=True)
def mass_history(m0, dv, isp, released, dry_mass):
    """Vehicle mass along a route of legs, each followed by one release.

    m0: initial wet mass [kg]; dv: delta-v of each leg [km/s], (n,);
    isp [s]; released: satellite mass released after each leg [kg], (n,)
    (0 for a leg with no release, e.g. disposal); dry_mass [kg].

    Returns (propellant (n,) [kg], mass_before_release (n,) [kg],
    mass_after_release (n,) [kg], ok) where ok is False when the propellant
    would take the vehicle below dry mass plus the satellites still aboard.
    """
    n = dv.shape[0]
    prop = np.empty(n)
    before = np.empty(n)
    after = np.empty(n)
    aboard = 0.0
    for k in range(n):
        aboard += released[k]
    m = m0
    ok = True
    for k in range(n):
        p = propellant_for_dv(m, dv[k], isp)
        m -= p
        aboard -= released[k]
        prop[k] = p
        before[k] = m
        if m - released[k] < dry_mass + aboard - 1e-9:
            ok = False
        m -= released[k]
        after[k] = m
    return prop, before, after, ok
