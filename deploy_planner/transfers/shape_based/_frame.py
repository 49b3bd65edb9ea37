"""Transfer reference frame, transfer angle and orbit descriptors (seed 002 section 2.4).

Each orbit of an arc (departure, target) is described in the arc's reference
frame (X, Y, Z), Z normal to the reference plane, by the descriptor

    orb = [p, F, G, node, cos_alpha, sin_alpha]

p the semi-latus rectum [km]; node the reference-frame azimuth of the orbit's
ascending node on the reference plane [rad]; alpha the inclination of the orbit
on the reference plane [rad]; F, G the eccentricity vector projected on the node
direction N and on M = h x N [-], so that the orbit radius at argument of
latitude u (measured from that node) is p / (1 + F cos u + G sin u).
"""
import math

import numpy as np
from numba import njit

# Reference plane of eq. 2.29 (plane of r1, r2) is replaced by the mean plane of
# eq. 2.30 when r1, r2 are (nearly) aligned, i.e. when the eq. 2.29 normal is
# tilted from the mean orbit normal by more than the angle between the orbit
# normals plus this margin [rad] (docs/shape_based.md, decision D2).
FRAME_TILT_MARGIN = 5.0 * math.pi / 180.0
ALIGNED_SIN = 1e-10  # |r1^ x r2^| below which r1, r2 count as aligned [-]


@njit(cache=True, nogil=True)
def _cross(a, b):
    return np.array([a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]])


@njit(cache=True, nogil=True)
def _dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


@njit(cache=True, nogil=True)
def _unit(a):
    return a / math.sqrt(_dot(a, a))


@njit(cache=True, nogil=True)
def _angle(a, b):
    """Angle between unit vectors a, b [rad], accurate for small angles."""
    c = _cross(a, b)
    return math.atan2(math.sqrt(_dot(c, c)), _dot(a, b))


@njit(cache=True, nogil=True)
def reference_frame(rv1, rv2):
    """Reference frame and transfer angle of an arc from rv1 to rv2 (eqs. 2.29-2.31).

    rv1, rv2: Cartesian departure and target states (6,) [km, km/s].
    Returns (frame, psi, used_mean_plane): frame (3, 3) rows X, Y, Z (inertial
    unit vectors; X along r1 projected on the plane, Z the plane normal, on the
    side of h1); psi the transfer angle [rad] in [pi, 3 pi) (eq. 2.31);
    used_mean_plane True when the eq. 2.30 plane was used.
    """
    r1 = rv1[:3].copy()
    r2 = rv2[:3].copy()
    h1 = _unit(_cross(r1, rv1[3:]))
    h2 = _unit(_cross(r2, rv2[3:]))
    hm = h1 + h2
    hm_n = math.sqrt(_dot(hm, hm))
    c = _cross(_unit(r1), _unit(r2))
    cn = math.sqrt(_dot(c, c))
    use_mean = True
    if cn > ALIGNED_SIN:
        z = c / cn
        if _dot(z, h1) < 0.0:
            z = -z
        if hm_n < 1e-12 or _angle(z, hm / hm_n) <= _angle(h1, h2) + FRAME_TILT_MARGIN:
            use_mean = False
    if use_mean:
        z = hm / hm_n
    x = r1 - _dot(r1, z) * z
    x = _unit(x)
    y = _cross(z, x)
    frame = np.empty((3, 3))
    frame[0] = x
    frame[1] = y
    frame[2] = z
    th = math.atan2(_dot(r2, y), _dot(r2, x))
    if th < 0.0:
        th += 2.0 * math.pi
    if th < math.pi:
        th += 2.0 * math.pi
    return frame, th, use_mean


@njit(cache=True, nogil=True)
def orbit_descriptor(mu, rv, frame):
    """Descriptor [p, F, G, node, cos_alpha, sin_alpha] (6,) of the orbit through rv.

    mu [km^3/s^2], rv (6,) [km, km/s], frame (3, 3) from reference_frame.
    cos_alpha <= 0 means the orbit moves clockwise about Z (not linkable).
    """
    r = rv[:3].copy()
    v = rv[3:].copy()
    h = _cross(r, v)
    hh = _dot(h, h)
    hu = h / math.sqrt(hh)
    rn = math.sqrt(_dot(r, r))
    ev = _cross(v, h) / mu - r / rn
    zz = frame[2]
    nvec = _cross(zz, hu)
    sa = math.sqrt(_dot(nvec, nvec))
    if sa < 1e-14:
        nvec = frame[0].copy()
        sa = 0.0
    else:
        nvec = nvec / sa
    m = _cross(hu, nvec)
    out = np.empty(6)
    out[0] = hh / mu
    out[1] = _dot(ev, nvec)
    out[2] = _dot(ev, m)
    out[3] = math.atan2(_dot(nvec, frame[1]), _dot(nvec, frame[0]))
    out[4] = _dot(hu, zz)
    out[5] = sa
    return out


@njit(cache=True, nogil=True)
def azimuth(r, frame):
    """Reference-frame azimuth of position r (3,) [rad] in (-pi, pi]."""
    return math.atan2(_dot(r, frame[1]), _dot(r, frame[0]))
