"""Single arc with imposed time of flight (seed 002 section 2.3.2): Newton on a_s of chi8.

TOF(a_s) = int_0^1 dx / xdot(x; a_s) (eq. 2.28) is integrated with the Hermite
rule of the TOF-free form (more accurate than the seed's Cavalieri-Simpson) and
solved from a_s = 0 (the TOF-free shape) by Newton's method with a central
difference derivative, halving steps that leave the flyable domain (xdot^2 > 0).
"""
import math

import numpy as np
from numba import njit

from ...astro.constants import DAY
from ...astro.elements import cart_to_kep_batch
from ..leg import NOT_CONVERGED, OK, LegBatch
from ._arc import arc_integrate, arc_nodes, arc_setup
from ._quadrature import hermite_cumulative
from .single_arc import PART_NAMES, arc_profile


@njit(cache=True, nogil=True)
def _tof(mu, psi, o1, o2, a_s, w):
    """Time of flight [s] of the chi8(a_s) shape, nan if not flyable; w work (7, n)."""
    n = w.shape[1]
    st = arc_nodes(mu, psi, o1, o2, a_s, w[0], w[1], w[2], w[3], w[4])
    if st != OK:
        return np.nan
    return hermite_cumulative(1.0 / (n - 1), w[0], w[1], w[5])


@njit(cache=True, nogil=True)
def solve_a_s(mu, psi, o1, o2, tof, n, rtol, max_iter):
    """a_s such that TOF(a_s) = tof [s] to relative tolerance rtol.

    Returns (status, a_s, iterations); status NOT_CONVERGED if the tolerance is
    not reached in max_iter Newton steps.
    """
    w = np.empty((7, n))
    a = 0.0
    f = _tof(mu, psi, o1, o2, a, w) - tof
    if not math.isfinite(f):
        return NOT_CONVERGED, np.nan, 0
    for it in range(1, max_iter + 1):
        if abs(f) <= rtol * tof:
            return OK, a, it - 1
        da = 1e-4 * max(1.0, abs(a))
        fp = _tof(mu, psi, o1, o2, a + da, w)
        fm = _tof(mu, psi, o1, o2, a - da, w)
        if not (math.isfinite(fp) and math.isfinite(fm)) or fp == fm:
            return NOT_CONVERGED, a, it
        step = -f * 2.0 * da / (fp - fm)
        for _ in range(40):
            fn = _tof(mu, psi, o1, o2, a + step, w) - tof
            if math.isfinite(fn) and abs(fn) < abs(f):
                break
            step *= 0.5
        else:
            return NOT_CONVERGED, a, it
        a += step
        f = fn
    if abs(f) <= rtol * tof:
        return OK, a, max_iter
    return NOT_CONVERGED, a, max_iter


@njit(cache=True, nogil=True)
def tof_imposed_batch(mu, rv1, rv2, tof, n, isp, mass, backward, rtol, max_iter, out):
    """Rows of rv1, rv2 (m, 6), tof, mass (m,) -> out (m, 9):
    status, psi, tof [s], dv [km/s], m0, m1 [kg], peak thrust [N], a_s, iterations."""
    w = np.empty((7, n))
    for j in range(rv1.shape[0]):
        frame, psi, o1, o2, st = arc_setup(mu, rv1[j], rv2[j])
        out[j, :] = np.nan
        out[j, 0] = st
        out[j, 1] = psi
        if st != OK:
            continue
        st, a_s, it = solve_a_s(mu, psi, o1, o2, tof[j], n, rtol, max_iter)
        out[j, 0] = st
        out[j, 7] = a_s
        out[j, 8] = it
        if st != OK:
            continue
        st, t, dv, m0, m1, peak = arc_integrate(psi, o1, o2, a_s, mu, isp, mass[j], backward, w)
        out[j, 0] = st
        out[j, 2] = t
        out[j, 3] = dv
        out[j, 4] = m0
        out[j, 5] = m1
        out[j, 6] = peak
    return out


def tof_imposed_arc(mu, rv1, rv2, tof, isp, mass, n_nodes=100, backward=False, jd0=0.0,
                    rtol=1e-10, max_iter=30, profile=False):
    """Shape-based arc rv1 -> rv2 with time of flight tof [s] (scalar or (m,)).

    Other arguments and the LegBatch as :func:`single_arc`; extras add a_s [-]
    and newton_iterations. Status NOT_CONVERGED when no flyable chi8 shape gives tof.
    """
    rv1 = np.atleast_2d(np.asarray(rv1, dtype=float))
    rv2 = np.atleast_2d(np.asarray(rv2, dtype=float))
    m = max(rv1.shape[0], rv2.shape[0])
    rv1 = np.broadcast_to(rv1, (m, 6)).copy()
    rv2 = np.broadcast_to(rv2, (m, 6)).copy()
    tofs = np.broadcast_to(np.asarray(tof, dtype=float), (m,)).copy()
    masses = np.broadcast_to(np.asarray(mass, dtype=float), (m,)).copy()
    out = np.empty((m, 9))
    tof_imposed_batch(mu, rv1, rv2, tofs, int(n_nodes), float(isp), masses, bool(backward),
                      float(rtol), int(max_iter), out)
    status = out[:, 0].astype(np.int64)
    leg = LegBatch(
        propellant=out[:, 4] - out[:, 5],
        dv=out[:, 3:4].copy(),
        durations=out[:, 2:3].copy(),
        part_names=PART_NAMES,
        arrival_kep=cart_to_kep_batch(mu, rv2),
        arrival_jd=jd0 + out[:, 2] / DAY,
        mass_after=out[:, 5].copy(),
        status=status,
        extras={"peak_thrust": out[:, 6].copy(), "psi": out[:, 1].copy(),
                "mass_before": out[:, 4].copy(), "tof": out[:, 2].copy(),
                "a_s": out[:, 7].copy(), "newton_iterations": out[:, 8].astype(np.int64)},
    )
    if profile and status[0] == OK:
        leg.profile = arc_profile(mu, rv1[0], rv2[0], isp, masses[0], n_nodes, backward, out[0, 7])
    return leg
