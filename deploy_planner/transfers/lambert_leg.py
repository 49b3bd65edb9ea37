"""Impulsive Lambert leg between two orbits (seed 000 §3.1, seed 001 §3.1).

The vehicle leaves orbit 1 at a departure true anomaly, reaches orbit 2 at an
arrival true anomaly after a time of flight; the two impulses match the
velocities at both ends. Seed 001 makes the two anomalies and the time of
flight the leg's variables. The transfer conic must be an ellipse and its
periapsis, when the arc passes through it, must stay above a minimum radius.

The transfer turns in the sense of the departure orbit's motion (short or
long way, whichever keeps the angular momentum on the side of orbit 1's).

Anomalies are in the singular-case convention of
:func:`deploy_planner.astro.elements.normalize_kep`: the true anomaly of an
eccentric orbit, the argument of latitude of a circular inclined one, the
true longitude of a circular equatorial one.
"""
import math

import numpy as np
from numba import njit

from ..astro.elements import kep_to_cart, normalize_kep
from ..astro.j2 import drift_elements
from ..astro.lambert import lambert_kernel
from ..astro.rocket import propellant_for_dv
from . import leg as _leg

# |r1 x r2| / (|r1| |r2|) below this: the two points are (anti)parallel and the
# transfer plane is undefined; the arrival point is nudged along orbit 2 by
# COLLINEAR_NUDGE [rad], which changes the cost by about v * nudge (mm/s in LEO).
COLLINEAR_EPS = 1e-9
COLLINEAR_NUDGE = 1e-6


@njit(cache=True, nogil=True)
def _cross(a, b):
    out = np.empty(3)
    out[0] = a[1] * b[2] - a[2] * b[1]
    out[1] = a[2] * b[0] - a[0] * b[2]
    out[2] = a[0] * b[1] - a[1] * b[0]
    return out


@njit(cache=True, nogil=True)
def _norm(a):
    return math.sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2])


@njit(cache=True, nogil=True)
def directed_lambert(mu, r1, r2, tof, h_ref):
    """Zero-revolution Lambert arc from r1 to r2 [km] in tof [s] turning like h_ref.

    h_ref (3,): a vector along the angular momentum the transfer should share
    (the departure orbit's). Returns (v1, v2 [km/s], status) with status from
    the Lambert kernel (0 = solved).
    """
    n_short = _cross(r1, r2)
    want_short = (n_short[0] * h_ref[0] + n_short[1] * h_ref[1] + n_short[2] * h_ref[2]) >= 0.0
    prograde = (n_short[2] >= 0.0) if want_short else (n_short[2] < 0.0)
    return lambert_kernel(mu, r1, r2, tof, 0, True, prograde)


@njit(cache=True, nogil=True)
def transfer_conic_check(mu, r1, v1, r2, v2, r_min):
    """Status of a transfer arc: HYPERBOLIC_TRANSFER when not an ellipse,
    PERIGEE_TOO_LOW when the arc passes a periapsis below r_min [km], else OK."""
    rn = _norm(r1)
    vv = v1[0] * v1[0] + v1[1] * v1[1] + v1[2] * v1[2]
    energy = 0.5 * vv - mu / rn
    if energy >= 0.0:
        return _leg.HYPERBOLIC_TRANSFER
    a = -mu / (2.0 * energy)
    h = _cross(r1, v1)
    p = (h[0] * h[0] + h[1] * h[1] + h[2] * h[2]) / mu
    e = math.sqrt(max(0.0, 1.0 - p / a))
    rp = a * (1.0 - e)
    if rp >= r_min:
        return _leg.OK
    # the arc contains the periapsis when it leaves inbound and arrives outbound
    # (for a zero-revolution arc shorter than a period)
    inbound = (r1[0] * v1[0] + r1[1] * v1[1] + r1[2] * v1[2]) < 0.0
    outbound = (r2[0] * v2[0] + r2[1] * v2[1] + r2[2] * v2[2]) > 0.0
    if inbound and outbound:
        return _leg.PERIGEE_TOO_LOW
    if min(rn, _norm(r2)) < r_min:
        return _leg.PERIGEE_TOO_LOW
    return _leg.OK


@njit(cache=True, nogil=True)
def lambert_between_states(mu, rv1, rv2, tof, r_min):
    """Two-impulse transfer between Cartesian states rv1 -> rv2 (6,) [km, km/s] in tof [s].

    Returns (dv1 [km/s], dv2 [km/s], v_transfer_1 (3,), status).
    """
    r1 = rv1[:3].copy()
    r2 = rv2[:3].copy()
    v_dep = np.zeros(3)
    if not (tof > 0.0):
        return 0.0, 0.0, v_dep, _leg.BAD_INPUT
    h_ref = _cross(r1, rv1[3:])
    v1, v2, st = directed_lambert(mu, r1, r2, tof, h_ref)
    if st != 0:
        return 0.0, 0.0, v_dep, _leg.LAMBERT_FAILED
    status = transfer_conic_check(mu, r1, v1, r2, v2, r_min)
    dv1 = math.sqrt((v1[0] - rv1[3]) ** 2 + (v1[1] - rv1[4]) ** 2 + (v1[2] - rv1[5]) ** 2)
    dv2 = math.sqrt((rv2[3] - v2[0]) ** 2 + (rv2[4] - v2[1]) ** 2 + (rv2[5] - v2[2]) ** 2)
    return dv1, dv2, v1, status


@njit(cache=True, nogil=True)
def states_for_leg(mu, kep1, kep2, nu1, nu2):
    """Cartesian states on orbit 1 at true anomaly nu1 and on orbit 2 at nu2,
    nudging nu2 when the two positions are collinear (see COLLINEAR_EPS)."""
    k1 = kep1.copy()
    k1[5] = nu1
    k2 = kep2.copy()
    k2[5] = nu2
    rv1 = kep_to_cart(mu, k1)
    rv2 = kep_to_cart(mu, k2)
    c = _cross(rv1[:3], rv2[:3])
    if _norm(c) < COLLINEAR_EPS * _norm(rv1[:3]) * _norm(rv2[:3]):
        k2[5] = nu2 - COLLINEAR_NUDGE
        rv2 = kep_to_cart(mu, k2)
    return rv1, rv2


@njit(cache=True, nogil=True)
def lambert_leg_batch(mu, radius, j2, kep1, kep2_ref, dt_ref, nu1, nu2, tof, m0, isp, r_min,
                      rendezvous):
    """Lambert legs for n candidates.

    kep1 (6,): departure orbit [km, rad] at the departure epoch; kep2_ref (6,):
    arrival orbit at its reference epoch, dt_ref [s] = departure epoch minus
    that reference epoch; the arrival orbit is drifted (secular J2 with
    radius [km], j2 [-]; j2 = 0 gives pure Keplerian motion) to the arrival
    epoch. nu1 (n,) [rad]: departure true anomaly; nu2 (n,) [rad]: arrival true
    anomaly on the drifted orbit, ignored when ``rendezvous`` (the arrival point
    is then the target body itself, drifted to the arrival epoch); tof (n,) [s];
    m0 [kg] vehicle mass at departure; isp [s]; r_min [km].

    Returns dv (n, 2) [km/s], propellant (n,) [kg], arrival_kep (n, 6),
    status (n,).
    """
    n = tof.shape[0]
    kep1 = normalize_kep(kep1)
    dv = np.zeros((n, 2))
    prop = np.zeros(n)
    arrival = np.zeros((n, 6))
    status = np.zeros(n, dtype=np.int64)
    for j in range(n):
        k2 = drift_elements(mu, radius, j2, kep2_ref, dt_ref + tof[j])
        nu_arr = k2[5] if rendezvous else nu2[j]
        rv1, rv2 = states_for_leg(mu, kep1, k2, nu1[j], nu_arr)
        d1, d2, _, st = lambert_between_states(mu, rv1, rv2, tof[j], r_min)
        dv[j, 0] = d1
        dv[j, 1] = d2
        prop[j] = propellant_for_dv(m0, d1 + d2, isp)
        k2[5] = nu_arr
        arrival[j] = k2
        status[j] = st
    return dv, prop, arrival, status
