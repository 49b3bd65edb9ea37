"""Gravity loss of a shape-based semi-major-axis change (seed 002 eq. 3.2 / Fig. 3.6,
seed 000 eq. 4.2 / Fig. 4.13).

    GL = 100 (dv_LT / dv_H - 1)   [%]

dv_LT: one shape-based arc (TOF free, chi7) of one revolution, from the
periapsis of the orbit (a, e) to the periapsis of the coaxial orbit
(a (1 + da_frac), e), same plane and apsidal line (psi = 2 pi). dv_H: the
cheaper of the two coaxial apse-to-apse two-impulse ("elliptic Hohmann")
transfers between the same orbits (periapsis of 1 -> apoapsis of 2, or apoapsis
of 1 -> periapsis of 2). Both are Keplerian and scale-free: GL depends on e and
da_frac only, not on a or mu (tested).

Run (the table of docs/low_thrust_strategies.md):
    NUMBA_CACHE_DIR=.numba_cache .venv/bin/python -m deploy_planner.transfers.shape_based.gravity_loss
"""
import math

import numpy as np
from numba import njit

from ...astro.elements import kep_to_cart
from ..leg import OK
from ._arc import arc_integrate, arc_setup


@njit(cache=True, nogil=True)
def _vis_viva(mu, r, a):
    return math.sqrt(mu * (2.0 / r - 1.0 / a))


@njit(cache=True, nogil=True)
def coaxial_hohmann_dv(mu, a1, a2, e):
    """Delta-v [km/s] of the cheaper apse-to-apse two-impulse transfer between the
    coaxial orbits (a1, e) and (a2, e) [km, -]; the classical Hohmann for e = 0."""
    rp1 = a1 * (1.0 - e)
    ra1 = a1 * (1.0 + e)
    rp2 = a2 * (1.0 - e)
    ra2 = a2 * (1.0 + e)
    at = 0.5 * (rp1 + ra2)
    dv_a = abs(_vis_viva(mu, rp1, at) - _vis_viva(mu, rp1, a1)) + abs(_vis_viva(mu, ra2, a2) - _vis_viva(mu, ra2, at))
    at = 0.5 * (ra1 + rp2)
    dv_b = abs(_vis_viva(mu, ra1, at) - _vis_viva(mu, ra1, a1)) + abs(_vis_viva(mu, rp2, a2) - _vis_viva(mu, rp2, at))
    return min(dv_a, dv_b)


@njit(cache=True, nogil=True)
def one_rev_dv(mu, a1, a2, e, n_nodes):
    """Delta-v [km/s] of the one-revolution shape-based arc from the periapsis of
    (a1, e) to the periapsis of (a2, e) [km, -] (module doc), or nan if not flyable.
    The plane is inclined 30 deg (any plane gives the same figure)."""
    k1 = np.array([a1, e, 0.5235987755982988, 0.0, 0.0, 0.0])
    k2 = k1.copy()
    k2[0] = a2
    frame, psi, o1, o2, st = arc_setup(mu, kep_to_cart(mu, k1), kep_to_cart(mu, k2))
    if st != OK:
        return math.nan
    w = np.empty((7, n_nodes))
    st, tof, dv, m0, m1, peak = arc_integrate(psi, o1, o2, 0.0, mu, 3000.0, 1.0, False, w)
    if st != OK:
        return math.nan
    return dv


@njit(cache=True, nogil=True)
def gravity_loss(mu, a, e, da_frac, n_nodes):
    """GL [%] (eq. 4.2) of a semi-major-axis change from (a [km], e) by da_frac
    (a2 = a (1 + da_frac), da_frac > -1, != 0) with n_nodes shape nodes."""
    a2 = a * (1.0 + da_frac)
    return 100.0 * (one_rev_dv(mu, a, a2, e, n_nodes) / coaxial_hohmann_dv(mu, a, a2, e) - 1.0)


def gravity_loss_table(mu, a_values, e_values, da_frac=0.1, n_nodes=200):
    """GL [%] on the grid a_values [km] x e_values [-]: array (len(a), len(e))."""
    out = np.empty((len(a_values), len(e_values)))
    for i, a in enumerate(a_values):
        for j, e in enumerate(e_values):
            out[i, j] = gravity_loss(float(mu), float(a), float(e), float(da_frac), int(n_nodes))
    return out


def main():
    """Print the gravity-loss table of docs/low_thrust_strategies.md (10 % a change)."""
    from ...astro.constants import MU_EARTH, R_EARTH

    a_du = (1.1, 2.0, 4.0, 6.6108)
    e_values = (0.0, 0.05, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6)
    for frac in (0.1, -0.1):
        gl = gravity_loss_table(MU_EARTH, [a * R_EARTH for a in a_du], e_values, frac, 200)
        print(f"da/a = {frac:+.0%}")
        print("| a [DU] | " + " | ".join(f"e {e:g}" for e in e_values) + " |")
        print("| --- " * (len(e_values) + 1) + "|")
        for a, row in zip(a_du, gl):
            print(f"| {a:g} | " + " | ".join(f"{g:.2f}" for g in row) + " |")


if __name__ == "__main__":
    main()
