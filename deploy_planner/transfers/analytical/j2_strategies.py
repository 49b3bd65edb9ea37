"""J2-exploiting low-thrust strategies for circular orbits: a, i, raan in a given ToF (seed 003 ch. 3).

Building blocks (averaged over a revolution, circular orbit, constant acceleration eps):

* coast: draan/dt = raan_dot(a, i) = -(3/2) sqrt(mu) J2 R^2 cos(i) a^-3.5 (eq. 3.1);
* "arc phase" (a, i): two tangential arcs of half-span psi centred at the nodes, elevation
  +beta / -beta (eqs. 3.8-3.24): d(sqrt(mu/a))/dt = -(2/pi) eps psi cos(beta),
  di/dt = (2/pi) eps sqrt(a/mu) sin(beta) sin(psi), thrust on for a fraction 2 psi/pi of the time,
  so delta-v = (2/pi) eps psi ToF; the thrust gives no secular raan change, J2 does;
* "raan phase": two out-of-plane arcs (|beta| = pi/2) of half-span psi centred at u = pi/2, 3pi/2
  (eqs. 3.27-3.32): draan/dt = (2/pi) eps sqrt(a/mu) sin(psi)/sin(i) + raan_dot(a, i);
* "inclination phase": as the arc phase with beta = pi/2 (eqs. 3.37-3.39).

Strategies (thesis assumes a0 < af; these kernels require it):

1. coast ToF1 at (a0, i0), then the (a, i) arc phase ToF2 (unknowns psi, beta, ToF1, ToF2);
2. (a, i) arc phase ToF1, then the raan phase ToF2 at (af, i_f) (ToF1 is free: chosen for
   minimum delta-v);
3. arc phase with beta = 0 (a only) ToF1, then the inclination phase ToF2 at af.

The raan target is raan_f - raan0 + 2 pi k: every kernel scans the integer k and returns the
feasible solution of least delta-v. Constants (mu, R, J2) are explicit arguments, so the seed's
example reproduces with the thesis constants (mu = 398600, R = 6378.136, J2 = 1082.63e-6).
Units: km, s, rad, km/s^2. Status codes as in deploy_planner.transfers.leg.
"""
import math

import numpy as np
from numba import njit

from ..leg import BAD_INPUT, NOT_CONVERGED, OK, THRUST_LIMIT
from ...astro.j2 import secular_rates

_NGRID = 400  # scan resolution for root bracketing
_HALF_PI = 0.5 * math.pi


@njit(cache=True, nogil=True)
def raan_rate_circular(mu, radius, j2, a, i):
    """J2 secular raan rate [rad/s] of a circular orbit (eq. 3.1), from astro.j2.secular_rates."""
    return secular_rates(mu, radius, j2, a, 0.0, i)[0]


# --------------------------------------------------------------------------- building blocks

@njit(cache=True, nogil=True)
def arc_tan_beta(a0, af, i0, i_f, psi):
    """tan(beta) of the (a, i) arc phase (eq. 3.12): 2 psi (i_f - i0) / (sin(psi) ln(af/a0)) [-]."""
    return 2.0 * psi * (i_f - i0) / (math.sin(psi) * math.log(af / a0))


@njit(cache=True, nogil=True)
def arc_tof(mu, a0, af, i0, i_f, eps, psi):
    """Duration [s] of the (a, i) arc phase with half-span psi [rad] (eq. 3.14)."""
    tb = arc_tan_beta(a0, af, i0, i_f, psi)
    return 0.5 * math.pi / (eps * psi) * (math.sqrt(mu / a0) - math.sqrt(mu / af)) * math.sqrt(1.0 + tb * tb)


@njit(cache=True, nogil=True)
def arc_dv(mu, a0, af, i0, i_f, psi):
    """Delta-v [km/s] of the (a, i) arc phase (eq. 3.24) = (2/pi) eps psi ToF."""
    tb = arc_tan_beta(a0, af, i0, i_f, psi)
    return (math.sqrt(mu / a0) - math.sqrt(mu / af)) * math.sqrt(1.0 + tb * tb)


@njit(cache=True, nogil=True)
def arc_raan_change(mu, radius, j2, a0, af, i0, i_f, eps, psi, a, i):
    """J2 raan change [rad] from the start of the (a, i) arc phase to the point (a, i) on it.

    Integral of draan/di = -(3 pi mu J2 R^2 cos i)/(4 eps a^4 sin(beta) sin(psi)) along
    a = a0 exp((i - i0) k2 / 4), k2 = 4 ln(af/a0)/(i_f - i0) (eqs. 3.17-3.20, corrected), written
    without the exp(+/- k2 i) factors (which overflow) and regular at i_f = i0 (eq. 3.21):

        -(3 pi mu J2 R^2)/(32 eps psi a0^4) sqrt(1 + tan^2 beta)
            [ (a0/a)^4 (x sin i - cos i) - (x sin i0 - cos i0) ] / (1 + x^2),  x = (i_f - i0)/(4 ln(af/a0)).
    With (a, i) = (af, i_f) it is the phase total.
    """
    tb = arc_tan_beta(a0, af, i0, i_f, psi)
    x = (i_f - i0) / (4.0 * math.log(af / a0))
    q = (a0 / a) ** 4
    br = q * (x * math.sin(i) - math.cos(i)) - (x * math.sin(i0) - math.cos(i0))
    return (-(3.0 * math.pi * mu * j2 * radius * radius) / (32.0 * eps * psi * a0 ** 4)
            * math.sqrt(1.0 + tb * tb) * br / (1.0 + x * x))


@njit(cache=True, nogil=True)
def arc_state(mu, radius, j2, a0, af, i0, i_f, raan0, eps, psi, t):
    """(a, i, raan) [km, rad, rad] at time t [s] after the start of the (a, i) arc phase (eq. 3.13).

    t is clipped to the phase duration; raan0 is the raan at the start of the phase.
    """
    tb = arc_tan_beta(a0, af, i0, i_f, psi)
    tt = min(max(t, 0.0), arc_tof(mu, a0, af, i0, i_f, eps, psi))
    v = math.sqrt(mu / a0) - 2.0 * eps * psi * tt / (math.pi * math.sqrt(1.0 + tb * tb))
    a = mu / (v * v)
    i = i0 + (i_f - i0) * math.log(a / a0) / math.log(af / a0)
    return a, i, raan0 + arc_raan_change(mu, radius, j2, a0, af, i0, i_f, eps, psi, a, i)


@njit(cache=True, nogil=True)
def raan_phase_rate(mu, radius, j2, a, i, eps, psi):
    """draan/dt [rad/s] of the raan phase with half-span psi (may be negative) (eq. 3.29)."""
    return (2.0 * eps * math.sin(psi) / (math.pi * math.sin(i)) * math.sqrt(a / mu)
            + raan_rate_circular(mu, radius, j2, a, i))


@njit(cache=True, nogil=True)
def inc_phase(mu, radius, j2, a, i0, i_f, eps, psi):
    """(ToF [s], delta-v [km/s], raan change [rad]) of the inclination phase at a (eqs. 3.37-3.39).

    Arcs of half-span psi centred at the nodes, |beta| = pi/2; J2 drift integrated over i.
    """
    di = abs(i_f - i0)
    tof = 0.5 * math.pi * di / (eps * math.sin(psi)) * math.sqrt(mu / a)
    dv = 2.0 * eps * psi * tof / math.pi
    s = 1.0 if i_f >= i0 else -1.0
    draan = (-0.75 * math.pi * mu * j2 * radius * radius / (eps * a ** 4 * math.sin(psi))
             * s * (math.sin(i_f) - math.sin(i0)))
    return tof, dv, draan


@njit(cache=True, nogil=True)
def _check(mu, a0, af, i0, i_f, eps, tof):
    return (mu > 0.0 and a0 > 0.0 and af > a0 and eps > 0.0 and tof > 0.0
            and 0.0 < i0 < math.pi and 0.0 < i_f < math.pi)


@njit(cache=True, nogil=True)
def _bisect_k(fun_id, args, lo, hi, target):
    """Bisection of _residual(fun_id, args, x) - target on [lo, hi] (sign change assumed)."""
    flo = _residual(fun_id, args, lo) - target
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        fm = _residual(fun_id, args, mid) - target
        if (fm < 0.0) == (flo < 0.0):
            lo, flo = mid, fm
        else:
            hi = mid
        if hi - lo < 1e-14:
            break
    return 0.5 * (lo + hi)


@njit(cache=True, nogil=True)
def _residual(fun_id, args, x):
    """Raan reached minus raan_f (without the 2 pi k) as a function of the scan variable x."""
    mu, radius, j2, a0, af, i0, i_f, raan0, raan_f, eps, tof = args
    if fun_id == 1:  # strategy 1, x = psi
        t2 = arc_tof(mu, a0, af, i0, i_f, eps, x)
        raan = (raan0 + raan_rate_circular(mu, radius, j2, a0, i0) * (tof - t2)
                + arc_raan_change(mu, radius, j2, a0, af, i0, i_f, eps, x, af, i_f))
        return raan - raan_f
    # strategy 3, x = psi1
    t1 = 0.5 * math.pi / (eps * x) * (math.sqrt(mu / a0) - math.sqrt(mu / af))
    s2 = 0.5 * math.pi * abs(i_f - i0) * math.sqrt(mu / af) / (eps * (tof - t1))
    psi2 = math.asin(min(s2, 1.0))
    raan1 = raan0 + arc_raan_change(mu, radius, j2, a0, af, i0, i0, eps, x, af, i0)
    return raan1 + inc_phase(mu, radius, j2, af, i0, i_f, eps, psi2)[2] - raan_f


@njit(cache=True, nogil=True)
def _psi_for_arc_tof(mu, a0, af, i0, i_f, eps, t):
    """Half-span psi in (0, pi/2] whose arc phase lasts t [s]; -1 if t is too short."""
    if arc_tof(mu, a0, af, i0, i_f, eps, _HALF_PI) > t:
        return -1.0
    lo, hi = 1e-9, _HALF_PI  # arc_tof decreases with psi
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if arc_tof(mu, a0, af, i0, i_f, eps, mid) > t:
            lo = mid
        else:
            hi = mid
        if hi - lo < 1e-15:
            break
    return 0.5 * (lo + hi)


@njit(cache=True, nogil=True)
def _root_dv(fun_id, args, x):
    """Delta-v [km/s] of the candidate with scan variable x (strategy 1: psi, 3: psi1)."""
    mu, radius, j2, a0, af, i0, i_f, raan0, raan_f, eps, tof = args
    if fun_id == 1:
        return arc_dv(mu, a0, af, i0, i_f, x)
    t1 = 0.5 * math.pi / (eps * x) * (math.sqrt(mu / a0) - math.sqrt(mu / af))
    s2 = min(0.5 * math.pi * abs(i_f - i0) * math.sqrt(mu / af) / (eps * (tof - t1)), 1.0)
    return t1 * eps * 2.0 * x / math.pi + math.asin(s2) / s2 * abs(i_f - i0) * math.sqrt(mu / af)


@njit(cache=True, nogil=True)
def _scan_roots(fun_id, args, lo, hi):
    """Least-delta-v root, over all k, of _residual = 2 pi k on [lo, hi]: (x, k), or (-1, 0).

    The residual is sampled on _NGRID cells; every k crossed in a cell is bisected.
    """
    h = (hi - lo) / _NGRID
    x0 = lo
    f0 = _residual(fun_id, args, x0)
    best_x, best_k, best_dv = -1.0, 0.0, 1e300
    for j in range(1, _NGRID + 1):
        x1 = lo + j * h
        f1 = _residual(fun_id, args, x1)
        kmin = math.ceil(min(f0, f1) / (2.0 * math.pi))
        kmax = math.floor(max(f0, f1) / (2.0 * math.pi))
        for k in range(kmin, kmax + 1):
            x = _bisect_k(fun_id, args, x0, x1, 2.0 * math.pi * k)
            dv = _root_dv(fun_id, args, x)
            if dv < best_dv:
                best_x, best_k, best_dv = x, float(k), dv
        x0, f0 = x1, f1
    return best_x, best_k


# --------------------------------------------------------------------------- strategies

@njit(cache=True, nogil=True)
def strategy1(mu, radius, j2, a0, af, i0, i_f, raan0, raan_f, eps, tof):
    """Strategy 1: J2 coast at (a0, i0), then the (a, i) arc phase (seed 003 section 3.2).

    Returns (status, psi [rad], beta [rad], tof1 [s], tof2 [s], dv [km/s], k): k is the number of
    full turns, raan(tof) = raan_f + 2 pi k. status THRUST_LIMIT if the arc phase cannot fit in tof.
    """
    if not _check(mu, a0, af, i0, i_f, eps, tof):
        return BAD_INPUT, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0
    psi_lo = _psi_for_arc_tof(mu, a0, af, i0, i_f, eps, tof)
    if psi_lo < 0.0:
        return THRUST_LIMIT, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0
    args = (mu, radius, j2, a0, af, i0, i_f, raan0, raan_f, eps, tof)
    psi, k = _scan_roots(1, args, psi_lo, _HALF_PI)
    if psi < 0.0:
        return NOT_CONVERGED, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0
    t2 = arc_tof(mu, a0, af, i0, i_f, eps, psi)
    beta = math.atan(arc_tan_beta(a0, af, i0, i_f, psi))
    return OK, psi, beta, tof - t2, t2, arc_dv(mu, a0, af, i0, i_f, psi), k


@njit(cache=True, nogil=True)
def strategy2_given_tof1(mu, radius, j2, a0, af, i0, i_f, raan0, raan_f, eps, tof, tof1):
    """Strategy 2 for a chosen phase-1 duration tof1 [s] (seed 003 section 3.3, eq. 3.33).

    Returns (status, psi1, beta1, psi2 [rad], tof1, tof2 [s], dv, dv1, dv2 [km/s], k). psi2 < 0
    means the raan-phase thrust is reversed (raan decreased); dv2 = (2/pi) eps |psi2| tof2.
    The k with least |psi2| is chosen; THRUST_LIMIT if no k gives |sin psi2| <= 1.
    """
    z = (0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0)
    if not _check(mu, a0, af, i0, i_f, eps, tof) or not (0.0 < tof1 <= tof):
        return (BAD_INPUT,) + z[1:]
    psi1 = _psi_for_arc_tof(mu, a0, af, i0, i_f, eps, tof1)
    if psi1 < 0.0:
        return (THRUST_LIMIT,) + z[1:]
    beta1 = math.atan(arc_tan_beta(a0, af, i0, i_f, psi1))
    dv1 = arc_dv(mu, a0, af, i0, i_f, psi1)
    raan1 = raan0 + arc_raan_change(mu, radius, j2, a0, af, i0, i_f, eps, psi1, af, i_f)
    t2 = tof - tof1
    drift = raan_rate_circular(mu, radius, j2, af, i_f) * t2
    if t2 <= 0.0:
        # no second phase: feasible only if the raan already matches (mod 2 pi)
        r = raan1 - raan_f
        k = round(r / (2.0 * math.pi))
        if abs(r - 2.0 * math.pi * k) > 1e-9:
            return (THRUST_LIMIT,) + z[1:]
        return OK, psi1, beta1, 0.0, tof1, 0.0, dv1, dv1, 0.0, float(k)
    c = 2.0 * eps / (math.pi * math.sin(i_f)) * math.sqrt(af / mu) * t2
    # need raan1 + drift + c sin(psi2) = raan_f + 2 pi k
    base = raan_f - raan1 - drift
    k = round(-base / (2.0 * math.pi))
    s2 = (base + 2.0 * math.pi * k) / c
    if abs(s2) > 1.0:
        return (THRUST_LIMIT,) + z[1:]
    psi2 = math.asin(s2)
    dv2 = 2.0 * eps * abs(psi2) * t2 / math.pi
    return OK, psi1, beta1, psi2, tof1, t2, dv1 + dv2, dv1, dv2, float(k)


@njit(cache=True, nogil=True)
def strategy2(mu, radius, j2, a0, af, i0, i_f, raan0, raan_f, eps, tof):
    """Strategy 2 with the phase-1 duration chosen for least total delta-v.

    Scan of tof1 over the feasible range (_NGRID cells) and golden-section refinement around
    the best cell (the delta-v has a kink at psi2 = 0, where the minimum usually sits).
    Arguments as strategy1 (mu [km^3/s^2], radius [km], a [km], angles [rad], eps [km/s^2],
    tof [s]); returns the tuple of strategy2_given_tof1 (angles [rad], times [s], delta-v [km/s]).
    """
    z = (0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0)
    if not _check(mu, a0, af, i0, i_f, eps, tof):
        return (BAD_INPUT,) + z[1:]
    t_min = arc_tof(mu, a0, af, i0, i_f, eps, _HALF_PI)
    if t_min > tof:
        return (THRUST_LIMIT,) + z[1:]
    n = 4 * _NGRID
    best_j = -1
    best = 1e300
    h = (tof - t_min) / n
    for j in range(n + 1):
        r = strategy2_given_tof1(mu, radius, j2, a0, af, i0, i_f, raan0, raan_f, eps, tof, t_min + j * h)
        if r[0] == OK and r[6] < best:
            best, best_j = r[6], j
    if best_j < 0:
        return (THRUST_LIMIT,) + z[1:]
    lo = t_min + max(best_j - 1, 0) * h
    hi = min(t_min + (best_j + 1) * h, tof)
    g = 0.5 * (math.sqrt(5.0) - 1.0)
    x1 = hi - g * (hi - lo)
    x2 = lo + g * (hi - lo)
    f1 = _dv2(mu, radius, j2, a0, af, i0, i_f, raan0, raan_f, eps, tof, x1)
    f2 = _dv2(mu, radius, j2, a0, af, i0, i_f, raan0, raan_f, eps, tof, x2)
    for _ in range(100):
        if f1 <= f2:
            hi, x2, f2 = x2, x1, f1
            x1 = hi - g * (hi - lo)
            f1 = _dv2(mu, radius, j2, a0, af, i0, i_f, raan0, raan_f, eps, tof, x1)
        else:
            lo, x1, f1 = x1, x2, f2
            x2 = lo + g * (hi - lo)
            f2 = _dv2(mu, radius, j2, a0, af, i0, i_f, raan0, raan_f, eps, tof, x2)
        if hi - lo < 1e-6:
            break
    r = strategy2_given_tof1(mu, radius, j2, a0, af, i0, i_f, raan0, raan_f, eps, tof, 0.5 * (lo + hi))
    if r[0] == OK and r[6] <= best:
        return r
    return strategy2_given_tof1(mu, radius, j2, a0, af, i0, i_f, raan0, raan_f, eps, tof, t_min + best_j * h)


@njit(cache=True, nogil=True)
def _dv2(mu, radius, j2, a0, af, i0, i_f, raan0, raan_f, eps, tof, tof1):
    r = strategy2_given_tof1(mu, radius, j2, a0, af, i0, i_f, raan0, raan_f, eps, tof, tof1)
    return r[6] if r[0] == OK else 1e300


@njit(cache=True, nogil=True)
def strategy3(mu, radius, j2, a0, af, i0, i_f, raan0, raan_f, eps, tof):
    """Strategy 3: arc phase with beta = 0 (a only), then the inclination phase at af (section 3.4).

    Returns (status, psi1, psi2 [rad], tof1, tof2 [s], dv, dv1, dv2 [km/s], k). Needs i_f != i0
    (BAD_INPUT otherwise: with no inclination phase the raan cannot be matched).
    """
    z = (0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0)
    if not _check(mu, a0, af, i0, i_f, eps, tof) or i_f == i0:
        return (BAD_INPUT,) + z[1:]
    dva = math.sqrt(mu / a0) - math.sqrt(mu / af)
    t2_min = 0.5 * math.pi * abs(i_f - i0) * math.sqrt(mu / af) / eps  # psi2 = pi/2
    t1_min = dva / eps  # psi1 = pi/2
    if t1_min + t2_min >= tof:
        return (THRUST_LIMIT,) + z[1:]
    # psi1 in [psi1_lo, pi/2], where psi1_lo makes tof2 = t2_min
    psi1_lo = 0.5 * math.pi * dva / (eps * (tof - t2_min))
    args = (mu, radius, j2, a0, af, i0, i_f, raan0, raan_f, eps, tof)
    psi1, k = _scan_roots(3, args, psi1_lo * (1.0 + 1e-12), _HALF_PI)
    if psi1 < 0.0:
        return (NOT_CONVERGED,) + z[1:]
    t1 = 0.5 * math.pi * dva / (eps * psi1)
    t2 = tof - t1
    psi2 = math.asin(min(0.5 * math.pi * abs(i_f - i0) * math.sqrt(mu / af) / (eps * t2), 1.0))
    dv2 = inc_phase(mu, radius, j2, af, i0, i_f, eps, psi2)[1]
    return OK, psi1, psi2, t1, t2, dva + dv2, dva, dv2, k


# --------------------------------------------------------------------------- time histories

@njit(cache=True, nogil=True)
def strategy1_state(mu, radius, j2, a0, af, i0, i_f, raan0, eps, psi, tof1, t):
    """(a, i, raan) [km, rad, rad] at t [s] of strategy 1 (coast tof1, then the arc phase)."""
    rd = raan_rate_circular(mu, radius, j2, a0, i0)
    if t <= tof1:
        return a0, i0, raan0 + rd * t
    return arc_state(mu, radius, j2, a0, af, i0, i_f, raan0 + rd * tof1, eps, psi, t - tof1)


@njit(cache=True, nogil=True)
def strategy2_state(mu, radius, j2, a0, af, i0, i_f, raan0, eps, psi1, psi2, tof1, t):
    """(a, i, raan) [km, rad, rad] at t [s] of strategy 2 (arc phase tof1, then the raan phase)."""
    if t <= tof1:
        return arc_state(mu, radius, j2, a0, af, i0, i_f, raan0, eps, psi1, t)
    raan1 = raan0 + arc_raan_change(mu, radius, j2, a0, af, i0, i_f, eps, psi1, af, i_f)
    return af, i_f, raan1 + raan_phase_rate(mu, radius, j2, af, i_f, eps, psi2) * (t - tof1)


@njit(cache=True, nogil=True)
def strategy3_state(mu, radius, j2, a0, af, i0, i_f, raan0, eps, psi1, psi2, tof1, t):
    """(a, i, raan) [km, rad, rad] at t [s] of strategy 3 (a-only arcs tof1, then the i phase).

    In the inclination phase i changes linearly, di/dt = +/-(2/pi) eps sqrt(af/mu) sin(psi2), and
    raan follows the J2 integral of inc_phase up to the current i.
    """
    if t <= tof1:
        return arc_state(mu, radius, j2, a0, af, i0, i0, raan0, eps, psi1, t)
    raan1 = raan0 + arc_raan_change(mu, radius, j2, a0, af, i0, i0, eps, psi1, af, i0)
    tof2 = inc_phase(mu, radius, j2, af, i0, i_f, eps, psi2)[0]
    s = 1.0 if i_f >= i0 else -1.0
    i = i0 + s * 2.0 / math.pi * eps * math.sqrt(af / mu) * math.sin(psi2) * min(t - tof1, tof2)
    return af, i, raan1 + inc_phase(mu, radius, j2, af, i0, i, eps, psi2)[2]


# --------------------------------------------------------------------------- batches

STRATEGY_COLUMNS = ("status", "psi1", "beta1", "psi2", "tof1", "tof2", "dv", "dv1", "dv2", "k")


@njit(cache=True, nogil=True)
def strategies_batch(strategy, mu, radius, j2, a0, af, i0, i_f, raan0, raan_f, eps, tof):
    """Strategy 1, 2 or 3 for n candidates: arrays a0 ... tof of shape (n,) (units as strategy1).

    Returns (n, 10) float64 with columns STRATEGY_COLUMNS: status, psi1 [rad], beta1 [rad],
    psi2 [rad], tof1 [s], tof2 [s], dv, dv1, dv2 [km/s], k. Columns a strategy has no use for
    are 0 (strategy 1: psi1 = psi, beta1 = beta, dv1 = dv; strategy 3: beta1 = 0, beta2 = pi/2).
    """
    n = a0.shape[0]
    out = np.zeros((n, 10))
    for j in range(n):
        if strategy == 1:
            r1 = strategy1(mu, radius, j2, a0[j], af[j], i0[j], i_f[j], raan0[j], raan_f[j], eps[j], tof[j])
            out[j, 0], out[j, 1], out[j, 2], out[j, 4], out[j, 5] = r1[0], r1[1], r1[2], r1[3], r1[4]
            out[j, 6], out[j, 7], out[j, 9] = r1[5], r1[5], r1[6]
        elif strategy == 2:
            r2 = strategy2(mu, radius, j2, a0[j], af[j], i0[j], i_f[j], raan0[j], raan_f[j], eps[j], tof[j])
            out[j, 0], out[j, 1], out[j, 2], out[j, 3], out[j, 4] = r2[0], r2[1], r2[2], r2[3], r2[4]
            out[j, 5], out[j, 6], out[j, 7], out[j, 8], out[j, 9] = r2[5], r2[6], r2[7], r2[8], r2[9]
        else:
            r3 = strategy3(mu, radius, j2, a0[j], af[j], i0[j], i_f[j], raan0[j], raan_f[j], eps[j], tof[j])
            out[j, 0], out[j, 1], out[j, 3], out[j, 4], out[j, 5] = r3[0], r3[1], r3[2], r3[3], r3[4]
            out[j, 6], out[j, 7], out[j, 8], out[j, 9] = r3[5], r3[6], r3[7], r3[8]
    return out
