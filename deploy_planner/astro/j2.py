"""First-order secular J2 effects: rates, drift of a target orbit, RAAN-gap waits, SSO.

Secular rates (seed 000 eq. 2.3 and the classical first-order theory), with
n = sqrt(mu/a^3), p = a (1 - e^2), K = n J2 (R/p)^2:

    raan_dot = -3/2 K cos i
    argp_dot =  3/4 K (5 cos^2 i - 1)
    M_dot    =  n + 3/4 K sqrt(1 - e^2) (3 cos^2 i - 1)

Elements here are mean elements; elliptic orbits only (0 <= e < 1).
"""
import math

import numpy as np
from numba import njit

from .constants import DAY
from .elements import mean_to_true, normalize_kep, true_to_mean, wrap_2pi

TROPICAL_YEAR_DAYS = 365.2421897
SSO_RAAN_RATE = 2.0 * math.pi / (TROPICAL_YEAR_DAYS * DAY)  # rad/s, one turn per tropical year
RAAN_GAP_TOL = 1e-12  # rad; a RAAN gap below this is closed already
RATE_REL_TOL = 1e-14  # relative rate below this fraction of the rates is "no relative drift"


@njit(cache=True, nogil=True)
def secular_rates(mu, radius, j2, a, e, i):
    """Secular J2 rates (raan_dot, argp_dot, mean_anomaly_dot) [rad/s].

    mu [km^3/s^2], radius [km], j2 [-], a [km], e [-] in [0, 1), i [rad].
    mean_anomaly_dot includes the Keplerian mean motion n.
    """
    n = math.sqrt(mu / (a * a * a))
    p = a * (1.0 - e) * (1.0 + e)
    rp = radius / p
    kk = n * j2 * rp * rp
    c = math.cos(i)
    c2 = c * c
    raan_dot = -1.5 * kk * c
    argp_dot = 0.75 * kk * (5.0 * c2 - 1.0)
    m_dot = n + 0.75 * kk * math.sqrt((1.0 - e) * (1.0 + e)) * (3.0 * c2 - 1.0)
    return raan_dot, argp_dot, m_dot


@njit(cache=True, nogil=True)
def secular_rates_batch(mu, radius, j2, kep):
    """Row-wise :func:`secular_rates`: kep (n, 6) -> (n, 3) [raan_dot, argp_dot, M_dot] [rad/s]."""
    out = np.empty((kep.shape[0], 3))
    for j in range(kep.shape[0]):
        r0, r1, r2 = secular_rates(mu, radius, j2, kep[j, 0], kep[j, 1], kep[j, 2])
        out[j, 0] = r0
        out[j, 1] = r1
        out[j, 2] = r2
    return out


@njit(cache=True, nogil=True)
def drift_elements(mu, radius, j2, kep, dt):
    """Keplerian elements (6,) at t0 + dt of an orbit given by kep (6,) at t0.

    Secular J2 only (seed 000 section 2.1.3): a, e, i fixed; raan, argp and the
    mean anomaly advance at :func:`secular_rates`; nu is recomputed through the
    mean anomaly. dt [s] may be negative. The result follows the element
    conventions of :mod:`.elements` (a circular orbit keeps argp = 0 and its
    argument of latitude advances at argp_dot + M_dot; an equatorial one keeps
    raan = 0 and its longitude of periapsis advances at argp_dot +- raan_dot).
    """
    a = kep[0]
    e = kep[1]
    raan_dot, argp_dot, m_dot = secular_rates(mu, radius, j2, a, e, kep[2])
    m = true_to_mean(kep[5], e) + m_dot * dt
    out = kep.copy()
    out[3] = kep[3] + raan_dot * dt
    out[4] = kep[4] + argp_dot * dt
    out[5] = mean_to_true(wrap_2pi(m), e)
    return normalize_kep(out)


@njit(cache=True, nogil=True)
def drift_elements_batch(mu, radius, j2, kep, dt):
    """Batch :func:`drift_elements`: kep (n, 6), dt (m,) -> (max(n, m), 6).

    Pairs row j with dt[j] when n == m; one orbit at many times when n == 1;
    many orbits at one time when m == 1.
    """
    n = kep.shape[0]
    m = dt.shape[0]
    if n != m and n != 1 and m != 1:
        raise ValueError("drift_elements_batch: kep rows and dt length must match or be 1")
    count = max(n, m)
    out = np.empty((count, 6))
    for j in range(count):
        out[j] = drift_elements(mu, radius, j2, kep[j if n > 1 else 0], dt[j if m > 1 else 0])
    return out


@njit(cache=True, nogil=True)
def relative_raan_drift_wait(raan_from, raan_to, rate_from, rate_to):
    """Smallest wait t >= 0 [s] after which two drifting nodes coincide.

    A vehicle plane with RAAN raan_from [rad] drifting at rate_from [rad/s]
    meets a target plane raan_to drifting at rate_to:
    raan_from + rate_from t = raan_to + rate_to t (mod 2 pi). In seed 000
    eqs. 3.2a-c terms (d = vehicle / drifting orbit, 2 = target):
    gap = Omega_2 - Omega_d, rel = Omegadot_d - Omegadot_2, t = gap / rel, with
    gap taken in [0, 2 pi) when rel > 0 and in (-2 pi, 0] when rel < 0, i.e. a
    vehicle drifting "the wrong way" waits (2 pi - gap)/|rel|.
    Returns 0 if the gap is below RAAN_GAP_TOL (mod 2 pi), inf if the relative
    rate is below RATE_REL_TOL of the rates (or zero) and the gap is open.
    """
    gap = wrap_2pi(raan_to - raan_from)
    if gap < RAAN_GAP_TOL or 2.0 * math.pi - gap < RAAN_GAP_TOL:
        return 0.0
    rel = rate_from - rate_to
    if abs(rel) <= RATE_REL_TOL * max(abs(rate_from), abs(rate_to)) or rel == 0.0:
        return math.inf
    if rel > 0.0:
        return gap / rel
    return (2.0 * math.pi - gap) / (-rel)


@njit(cache=True, nogil=True)
def relative_raan_drift_wait_batch(raan_from, raan_to, rate_from, rate_to):
    """Element-wise :func:`relative_raan_drift_wait` over (n,) arrays -> (n,) [s]."""
    out = np.empty(raan_from.shape[0])
    for j in range(raan_from.shape[0]):
        out[j] = relative_raan_drift_wait(raan_from[j], raan_to[j], rate_from[j], rate_to[j])
    return out


def sso_inclination(mu, radius, j2, a, e=0.0):
    """Sun-synchronous inclination [rad] for a [km], e [-]: raan_dot = 2 pi per tropical year.

    Raises ValueError when no inclination gives that rate (a too large).
    """
    n = math.sqrt(mu / a ** 3)
    p = a * (1.0 - e * e)
    c = -SSO_RAAN_RATE / (1.5 * n * j2 * (radius / p) ** 2)
    if abs(c) > 1.0:
        raise ValueError(f"no sun-synchronous inclination for a = {a} km, e = {e}")
    return math.acos(c)


def a_for_raan_rate(mu, radius, j2, e, i, raan_dot):
    """Semi-major axis [km] whose secular J2 RAAN rate at (e, i [rad]) is raan_dot [rad/s].

    Seed 000 section 5.3.1 (eq. 2.3 with 5.2) finds it by root finding;
    raan_dot(a) = -3/2 sqrt(mu) R^2 J2 cos i / ((1 - e^2)^2 a^(7/2)) is a power
    law in a, so the root is taken in closed form (the tests check it against
    a bracketing root finder). Raises ValueError if the sign of raan_dot cannot
    be produced at this inclination (cos i and raan_dot must have opposite
    signs, both nonzero).
    """
    k = -1.5 * math.sqrt(mu) * radius ** 2 * j2 * math.cos(i) / (1.0 - e * e) ** 2
    if raan_dot == 0.0 or k == 0.0 or (k > 0.0) != (raan_dot > 0.0):
        raise ValueError(f"RAAN rate {raan_dot} rad/s not reachable at i = {i} rad")
    return (k / raan_dot) ** (2.0 / 7.0)
