"""Two-body (Kepler) propagation with universal variables.

All kernels take plain floats/arrays in consistent units (km, s, km^3/s^2 for
Earth problems) and are compiled with numba (cache=True).
"""
import math

import numpy as np
from numba import njit


@njit(cache=True, nogil=True)
def stumpff_c2(z):
    """Stumpff C(z) = (1 - cos sqrt z)/z, series near z = 0 [-]."""
    if z > 1e-3:
        s = math.sqrt(z)
        return (1.0 - math.cos(s)) / z
    if z < -1e-3:
        s = math.sqrt(-z)
        return (math.cosh(s) - 1.0) / (-z)
    return 0.5 - z / 24.0 + z * z / 720.0 - z * z * z / 40320.0


@njit(cache=True, nogil=True)
def stumpff_c3(z):
    """Stumpff S(z) = (sqrt z - sin sqrt z)/z^1.5, series near z = 0 [-]."""
    if z > 1e-3:
        s = math.sqrt(z)
        return (s - math.sin(s)) / (s * s * s)
    if z < -1e-3:
        s = math.sqrt(-z)
        return (math.sinh(s) - s) / (s * s * s)
    return 1.0 / 6.0 - z / 120.0 + z * z / 5040.0 - z * z * z / 362880.0


@njit(cache=True, nogil=True)
def propagate(mu, r0, v0, dt):
    """Propagate a two-body state by dt.

    mu [L^3/T^2], r0 [L] (3,), v0 [L/T] (3,), dt [T] (any sign).
    Returns (r, v) at t0 + dt in the same units. Elliptic motion is reduced
    modulo the period first so long times of flight keep full precision.
    """
    rn = math.sqrt(r0[0] ** 2 + r0[1] ** 2 + r0[2] ** 2)
    vn2 = v0[0] ** 2 + v0[1] ** 2 + v0[2] ** 2
    rv = r0[0] * v0[0] + r0[1] * v0[1] + r0[2] * v0[2]
    alpha = 2.0 / rn - vn2 / mu  # 1/a
    sqmu = math.sqrt(mu)
    if alpha > 1e-12:
        period = 2.0 * math.pi / math.sqrt(mu * alpha ** 3)
        dt = dt - period * math.floor(dt / period)
        if dt > 0.5 * period:
            dt -= period
    # initial guess
    if alpha > 1e-12:
        chi = sqmu * dt * alpha
    elif alpha < -1e-12:
        a = 1.0 / alpha
        sgn = 1.0 if dt >= 0.0 else -1.0
        num = -2.0 * mu * alpha * dt
        den = rv + sgn * math.sqrt(-mu * a) * (1.0 - rn * alpha)
        chi = sgn * math.sqrt(-a) * math.log(max(num / den, 1e-300)) if den != 0.0 else 0.0
        if not math.isfinite(chi) or chi == 0.0:
            chi = sqmu * dt / rn
    else:
        chi = sqmu * dt / rn
    # Laguerre-Conway iterations on the universal Kepler equation
    n_lc = 5.0
    for _ in range(60):
        z = alpha * chi * chi
        c2 = stumpff_c2(z)
        c3 = stumpff_c3(z)
        chi2 = chi * chi
        f = rv / sqmu * chi2 * c2 + (1.0 - alpha * rn) * chi2 * chi * c3 + rn * chi - sqmu * dt
        fp = rv / sqmu * chi * (1.0 - z * c3) + (1.0 - alpha * rn) * chi2 * c2 + rn
        fpp = rv / sqmu * (1.0 - z * c2) + (1.0 - alpha * rn) * chi * (1.0 - z * c3)
        disc = (n_lc - 1.0) ** 2 * fp * fp - n_lc * (n_lc - 1.0) * f * fpp
        sq = math.sqrt(abs(disc))
        den = fp + sq if fp >= 0.0 else fp - sq
        if den == 0.0:
            break
        dchi = n_lc * f / den
        chi -= dchi
        if abs(dchi) <= 1e-14 * max(1.0, abs(chi)):
            break
    z = alpha * chi * chi
    c2 = stumpff_c2(z)
    c3 = stumpff_c3(z)
    chi2 = chi * chi
    f = 1.0 - chi2 / rn * c2
    g = dt - chi2 * chi / sqmu * c3
    r = np.empty(3)
    for k in range(3):
        r[k] = f * r0[k] + g * v0[k]
    rnew = math.sqrt(r[0] ** 2 + r[1] ** 2 + r[2] ** 2)
    fdot = sqmu / (rn * rnew) * chi * (z * c3 - 1.0)
    gdot = 1.0 - chi2 / rnew * c2
    v = np.empty(3)
    for k in range(3):
        v[k] = fdot * r0[k] + gdot * v0[k]
    return r, v


@njit(cache=True, nogil=True)
def propagate_batch(mu, r0, v0, dt):
    """Batch form of :func:`propagate`: r0, v0 (n, 3), dt (n,) -> r, v (n, 3)."""
    n = r0.shape[0]
    r = np.empty((n, 3))
    v = np.empty((n, 3))
    for j in range(n):
        rj, vj = propagate(mu, r0[j], v0[j], dt[j])
        r[j] = rj
        v[j] = vj
    return r, v
