"""Transfer reference frame, transfer angle and orbit descriptors (seed 002 section 2.4).

Each orbit of an arc (departure, target) is described in the arc's reference
frame (X, Y, Z), Z normal to the reference plane, by the descriptor

    orb = [p, F, G, node, cos_alpha, sin_alpha, cos(node), sin(node), tan_alpha]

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
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


@njit(cache=True, nogil=True)
def _dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


@njit(cache=True, nogil=True)
def _scale(a, c):
    return (a[0] * c, a[1] * c, a[2] * c)


@njit(cache=True, nogil=True)
def _unit(a):
    return _scale(a, 1.0 / math.sqrt(_dot(a, a)))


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
    r1 = (rv1[0], rv1[1], rv1[2])
    r2 = (rv2[0], rv2[1], rv2[2])
    h1 = _unit(_cross(r1, (rv1[3], rv1[4], rv1[5])))
    h2 = _unit(_cross(r2, (rv2[3], rv2[4], rv2[5])))
    hm = (h1[0] + h2[0], h1[1] + h2[1], h1[2] + h2[2])
    hm_n = math.sqrt(_dot(hm, hm))
    c = _cross(_unit(r1), _unit(r2))
    cn = math.sqrt(_dot(c, c))
    z = (0.0, 0.0, 0.0)
    use_mean = True
    if cn > ALIGNED_SIN:
        z = _scale(c, 1.0 / cn)
        if _dot(z, h1) < 0.0:
            z = _scale(z, -1.0)
        if hm_n < 1e-12 or _angle(z, _scale(hm, 1.0 / hm_n)) <= _angle(h1, h2) + FRAME_TILT_MARGIN:
            use_mean = False
    if use_mean:
        z = _scale(hm, 1.0 / hm_n)
    d = _dot(r1, z)
    x = _unit((r1[0] - d * z[0], r1[1] - d * z[1], r1[2] - d * z[2]))
    y = _cross(z, x)
    frame = np.empty((3, 3))
    for i in range(3):
        frame[0, i] = x[i]
        frame[1, i] = y[i]
        frame[2, i] = z[i]
    th = math.atan2(_dot(r2, y), _dot(r2, x))
    if th < 0.0:
        th += 2.0 * math.pi
    if th < math.pi:
        th += 2.0 * math.pi
    return frame, th, use_mean


@njit(cache=True, nogil=True)
def orbit_descriptor(mu, rv, frame):
    """Descriptor (9,) of the orbit through rv (layout in the module docstring).

    mu [km^3/s^2], rv (6,) [km, km/s], frame (3, 3) from reference_frame.
    cos_alpha <= 0 means the orbit moves clockwise about Z (not linkable).
    """
    r = (rv[0], rv[1], rv[2])
    v = (rv[3], rv[4], rv[5])
    h = _cross(r, v)
    hh = _dot(h, h)
    hu = _scale(h, 1.0 / math.sqrt(hh))
    rn = math.sqrt(_dot(r, r))
    vh = _cross(v, h)
    ev = (vh[0] / mu - r[0] / rn, vh[1] / mu - r[1] / rn, vh[2] / mu - r[2] / rn)
    xx = (frame[0, 0], frame[0, 1], frame[0, 2])
    yy = (frame[1, 0], frame[1, 1], frame[1, 2])
    zz = (frame[2, 0], frame[2, 1], frame[2, 2])
    nvec = _cross(zz, hu)
    sa = math.sqrt(_dot(nvec, nvec))
    if sa < 1e-14:
        nvec = xx
        sa = 0.0
    else:
        nvec = _scale(nvec, 1.0 / sa)
    m = _cross(hu, nvec)
    cn = _dot(nvec, xx)
    sn = _dot(nvec, yy)
    out = np.empty(9)
    out[0] = hh / mu
    out[1] = _dot(ev, nvec)
    out[2] = _dot(ev, m)
    out[3] = math.atan2(sn, cn)
    out[4] = _dot(hu, zz)
    out[5] = sa
    out[6] = math.cos(out[3])
    out[7] = math.sin(out[3])
    out[8] = sa / out[4] if out[4] != 0.0 else math.inf
    return out
