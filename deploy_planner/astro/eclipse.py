"""Cylindrical Earth shadow: point test and eclipse entry/exit on a conic.

The shadow is the half-cylinder of radius ``radius`` behind the body, axis
along -sun_dir (Sun at infinity, no penumbra). ``sun_dir`` is the direction
from the body's centre to the Sun; it need not be normalised.

On an orbit with perifocal unit vectors P, Q and beta1 = P.s, beta2 = Q.s,
the point at true anomaly nu is in shadow iff it is on the night side,
d(nu) = beta1 cos nu + beta2 sin nu < 0, and Escobal's shadow function

    psi(nu) = R^2 (1 + e cos nu)^2 + p^2 (d(nu)^2 - 1)

is positive (psi > 0 <=> distance from the shadow axis < R). At the ends of
the night half-arc (d = 0) psi = (1 + e cos nu)^2 (R^2 - r^2) < 0 whenever the
orbit is above the surface there, so for orbits with r > R the shadow arc is
strictly inside the night half-arc; it is a single interval per revolution
(the usual property of the cylindrical model, checked point by point on
thousands of random orbits with e up to 0.95).
``eclipse_entry_exit`` samples psi on the night half-arc, refines its maximum
by golden-section search (which catches grazing eclipses shorter than the
sample spacing), and bisects the entry and exit to ~1e-14 rad.
"""
import math

import numpy as np
from numba import njit

from .elements import mee_to_kep, wrap_2pi

_N_SAMPLES = 256  # night half-arc samples, 0.7 deg apart
_INV_PHI = 0.6180339887498949


@njit(cache=True, nogil=True)
def in_shadow_cylindrical(r, sun_dir, radius):
    """True if position r (3,) [km] is inside the cylindrical shadow of a body of radius [km]."""
    sn = math.sqrt(sun_dir[0] ** 2 + sun_dir[1] ** 2 + sun_dir[2] ** 2)
    s = (r[0] * sun_dir[0] + r[1] * sun_dir[1] + r[2] * sun_dir[2]) / sn
    if s >= 0.0:
        return False
    return r[0] ** 2 + r[1] ** 2 + r[2] ** 2 - s * s < radius * radius


@njit(cache=True, nogil=True)
def _psi(nu, p, e, b1, b2, radius):
    """Shadow function psi(nu) [km^2] (positive = within radius of the shadow axis)."""
    c = math.cos(nu)
    d = b1 * c + b2 * math.sin(nu)
    w = 1.0 + e * c
    return radius * radius * w * w + p * p * (d * d - 1.0)


@njit(cache=True, nogil=True)
def _bisect(lo, hi, p, e, b1, b2, radius):
    """Root of psi in [lo, hi] with psi(lo) <= 0 < psi(hi) or the reverse."""
    flo = _psi(lo, p, e, b1, b2, radius)
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        if mid == lo or mid == hi:
            break
        fm = _psi(mid, p, e, b1, b2, radius)
        if (fm > 0.0) == (flo > 0.0):
            lo = mid
            flo = fm
        else:
            hi = mid
    return 0.5 * (lo + hi)


@njit(cache=True, nogil=True)
def eclipse_entry_exit(mu, kep, sun_dir, radius):
    """Cylindrical-shadow entry and exit on the orbit kep (6,): (has_eclipse, nu_entry, nu_exit).

    mu [km^3/s^2] (unused by the geometry, kept for a uniform kernel
    signature), kep = [a km, e, i, raan, argp, nu rad], sun_dir (3,) towards
    the Sun, radius [km] of the shadowing body. Angles are true anomalies
    [rad] in [0, 2 pi): the spacecraft enters the shadow at nu_entry and leaves
    it at nu_exit moving forward (nu_exit may be < nu_entry across 2 pi).
    Elliptic orbits (e < 1) above the surface; has_eclipse is False (and the
    angles 0) when the orbit never enters the shadow, or for e >= 1.
    """
    a = kep[0]
    e = kep[1]
    if not (e < 1.0):
        return False, 0.0, 0.0
    p = a * (1.0 - e) * (1.0 + e)
    cO = math.cos(kep[3])
    sO = math.sin(kep[3])
    cw = math.cos(kep[4])
    sw = math.sin(kep[4])
    ci = math.cos(kep[2])
    si = math.sin(kep[2])
    sn = math.sqrt(sun_dir[0] ** 2 + sun_dir[1] ** 2 + sun_dir[2] ** 2)
    sx = sun_dir[0] / sn
    sy = sun_dir[1] / sn
    sz = sun_dir[2] / sn
    b1 = (cO * cw - sO * sw * ci) * sx + (sO * cw + cO * sw * ci) * sy + sw * si * sz
    b2 = (-cO * sw - sO * cw * ci) * sx + (-sO * sw + cO * cw * ci) * sy + cw * si * sz
    bn = math.sqrt(b1 * b1 + b2 * b2)
    if bn < 1e-15:
        return False, 0.0, 0.0
    # night half-arc (d < 0) is centred on the anti-Sun direction in the orbit plane
    start = math.atan2(b2, b1) + 0.5 * math.pi
    step = math.pi / (_N_SAMPLES - 1)
    kmax = 0
    fmax = -math.inf
    first_pos = -1
    last_pos = -1
    for k in range(_N_SAMPLES):
        f = _psi(start + k * step, p, e, b1, b2, radius)
        if f > fmax:
            fmax = f
            kmax = k
        if f > 0.0:
            if first_pos < 0:
                first_pos = k
            last_pos = k
    if first_pos < 0:
        # no positive sample: look for a grazing maximum between neighbours
        lo = start + max(kmax - 1, 0) * step
        hi = start + min(kmax + 1, _N_SAMPLES - 1) * step
        x1 = hi - _INV_PHI * (hi - lo)
        x2 = lo + _INV_PHI * (hi - lo)
        f1 = _psi(x1, p, e, b1, b2, radius)
        f2 = _psi(x2, p, e, b1, b2, radius)
        for _ in range(80):
            if f1 > 0.0 or f2 > 0.0 or hi - lo < 1e-15:
                break
            if f1 > f2:
                hi = x2
                x2 = x1
                f2 = f1
                x1 = hi - _INV_PHI * (hi - lo)
                f1 = _psi(x1, p, e, b1, b2, radius)
            else:
                lo = x1
                x1 = x2
                f1 = f2
                x2 = lo + _INV_PHI * (hi - lo)
                f2 = _psi(x2, p, e, b1, b2, radius)
        if not (f1 > 0.0 or f2 > 0.0):
            return False, 0.0, 0.0
        top = x1 if f1 > f2 else x2
        lo0 = start + max(kmax - 1, 0) * step
        hi0 = start + min(kmax + 1, _N_SAMPLES - 1) * step
        nu_in = _bisect(lo0, top, p, e, b1, b2, radius)
        nu_out = _bisect(top, hi0, p, e, b1, b2, radius)
    else:
        nu_in = start if first_pos == 0 else _bisect(
            start + (first_pos - 1) * step, start + first_pos * step, p, e, b1, b2, radius)
        nu_out = start + math.pi if last_pos == _N_SAMPLES - 1 else _bisect(
            start + last_pos * step, start + (last_pos + 1) * step, p, e, b1, b2, radius)
    return True, wrap_2pi(nu_in), wrap_2pi(nu_out)


# the name used in the planning notes
eclipse_exit_entry = eclipse_entry_exit


@njit(cache=True, nogil=True)
def eclipse_entry_exit_mee(mee, sun_dir, radius):
    """As :func:`eclipse_entry_exit` for an orbit given in MEE (6,); returns true longitudes L [rad]."""
    kep = mee_to_kep(mee)
    has, nu_in, nu_out = eclipse_entry_exit(1.0, kep, sun_dir, radius)
    if not has:
        return False, 0.0, 0.0
    offset = mee[5] - kep[5]
    return True, wrap_2pi(nu_in + offset), wrap_2pi(nu_out + offset)


@njit(cache=True, nogil=True)
def eclipse_entry_exit_batch(mu, kep, sun_dir, radius):
    """Row-wise :func:`eclipse_entry_exit`: kep (n, 6) -> (n, 3) [has (0/1), nu_entry, nu_exit]."""
    out = np.empty((kep.shape[0], 3))
    for j in range(kep.shape[0]):
        has, a, b = eclipse_entry_exit(mu, kep[j], sun_dir, radius)
        out[j, 0] = 1.0 if has else 0.0
        out[j, 1] = a
        out[j, 2] = b
    return out
