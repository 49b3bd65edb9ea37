"""Trajectory shaping and the recovered dynamics at one node (seed 002 sections 2.2, 2.5).

x in [0, 1] is the non-dimensional anomaly (eq. 2.3), theta = psi x the azimuth
in the reference frame; primes are d/dx. The attractor distance s and the
declination delta interpolate the departure and target orbits through chi
(eqs. 2.36-2.39); r = s cos(delta), z = s sin(delta) (eqs. 2.33-2.35). With the
in-plane thrust along the in-plane velocity (eq. 2.13):

    xdot^2 = mu r / De,  De = s^3 (r psi^2 - r'' + 2 r'^2 / r)                (2.15)
    xddot  = (mu r' - xdot^2 De') / (2 De)                                    (2.16)
    De'    = 3 (s'/s) De + s^3 (r' psi^2 - r''' + (4 r r' r'' - 2 r'^3) / r^2) (2.17, corrected)
    T_in/m = (2 psi r' xdot^2 + r psi xddot) / cos(gamma)                     (2.18)
    T_out/m = z'' xdot^2 + z' xddot + mu z / s^3                              (2.19)

(eq. 2.17 as printed has (2 r r' r'' - r'^3) / r^2: a factor 2 is missing,
docs/shape_based.md decision D6.)
"""
import math

from numba import njit

from ._chi import chi8
from ._orbit import orbit_core
from ._series import atan_small, sin_cos_small


@njit(cache=True, nogil=True, error_model="numpy")
def shape_geometry(x, psi, o1, o2, a_s):
    """Shape at x: distance, declination, in-plane radius and height with x-derivatives.

    x [-], psi transfer angle [rad], o1, o2 orbit descriptors (see _frame), a_s the
    chi8 coefficient (0 for the TOF-free chi7).
    Returns (s, s', s'', s''', delta, delta', delta'', delta''', r, r', r'', r''',
    z, z', z''): km and rad, primes d/dx.
    """
    th = psi * x
    return shape_geometry_sc(x, math.sin(th), math.cos(th), psi, o1, o2, a_s)


@njit(cache=True, nogil=True, error_model="numpy", inline="always")
def shape_geometry_sc(x, sth, cth, psi, o1, o2, a_s):
    """shape_geometry with sin and cos of theta = psi x given (sth, cth)."""
    return _geometry(x, sth, cth, psi, o1, o2, a_s, 0)


@njit(cache=True, nogil=True, error_model="numpy", inline="always")
def _geometry(x, sth, cth, psi, o1, o2, a_s, tier):
    """shape_geometry_sc; tier (a constant after inlining) 0: libm atan, sin, cos;
    1-3: the call-free series of _series (all |delta| <= TIER_BOUND[tier])."""
    g1, _, a1, a2, a3, b0, b1, b2, b3 = orbit_core(sth * o1[6] - cth * o1[7], cth * o1[6] + sth * o1[7], o1)
    g2, _, e1, e2, e3, f0, f1, f2, f3 = orbit_core(sth * o2[6] - cth * o2[7], cth * o2[6] + sth * o2[7], o2)
    if tier > 0:
        a0 = atan_small(g1, tier)
        e0 = atan_small(g2, tier)
    else:
        a0 = math.atan(g1)
        e0 = math.atan(g2)
    c0, c1, c2, c3 = chi8(x, a_s)
    p2 = psi * psi
    p3 = p2 * psi
    # theta-derivatives -> x-derivatives
    a1 *= psi
    a2 *= p2
    a3 *= p3
    b1 *= psi
    b2 *= p2
    b3 *= p3
    dl0 = e0 - a0
    dl1 = e1 * psi - a1
    dl2 = e2 * p2 - a2
    dl3 = e3 * p3 - a3
    ds0 = f0 - b0
    ds1 = f1 * psi - b1
    ds2 = f2 * p2 - b2
    ds3 = f3 * p3 - b3
    # eqs. 2.36-2.39
    d0 = a0 + c0 * dl0
    d1 = a1 + c0 * dl1 + c1 * dl0
    d2 = a2 + c0 * dl2 + 2.0 * c1 * dl1 + c2 * dl0
    d3 = a3 + c0 * dl3 + 3.0 * c1 * dl2 + 3.0 * c2 * dl1 + c3 * dl0
    s0 = b0 + c0 * ds0
    s1 = b1 + c0 * ds1 + c1 * ds0
    s2 = b2 + c0 * ds2 + 2.0 * c1 * ds1 + c2 * ds0
    s3 = b3 + c0 * ds3 + 3.0 * c1 * ds2 + 3.0 * c2 * ds1 + c3 * ds0
    # eqs. 2.33-2.35
    if tier > 0:
        sd, cd = sin_cos_small(d0, tier)
    else:
        sd = math.sin(d0)
        cd = math.cos(d0)
    d1s = d1 * d1
    k1 = 2.0 * s1 * d1 + s0 * d2
    k2 = s2 - s0 * d1s
    r0 = s0 * cd
    r1 = -s0 * d1 * sd + s1 * cd
    r2 = -k1 * sd + k2 * cd
    r3 = -(3.0 * (s2 * d1 + s1 * d2) + s0 * (d3 - d1s * d1)) * sd + (s3 - 3.0 * d1 * (s1 * d1 + s0 * d2)) * cd
    z0 = s0 * sd
    z1 = s0 * d1 * cd + s1 * sd
    z2 = k1 * cd + k2 * sd
    return s0, s1, s2, s3, d0, d1, d2, d3, r0, r1, r2, r3, z0, z1, z2


@njit(cache=True, nogil=True, error_model="numpy", inline="always")
def shape_dynamics(mu, psi, s0, s1, r0, r1, r2, r3, z0, z1, z2):
    """xdot^2, xddot and thrust per unit mass from the shape (eqs. 2.15-2.19).

    mu [km^3/s^2], psi [rad], s, r, z and their x-derivatives [km].
    Returns (xdot^2 [1/s^2], xddot [1/s^2], T_in/m [km/s^2], T_out/m [km/s^2]);
    xdot^2 <= 0 (shape not flyable with zero radial thrust, requirement 2) is
    returned as is and xddot, T are then meaningless.
    """
    p2 = psi * psi
    ir = 1.0 / r0
    is0 = 1.0 / s0
    s3 = s0 * s0 * s0
    de = s3 * (r0 * p2 - r2 + 2.0 * r1 * r1 * ir)
    ide = 1.0 / de
    xd2 = mu * r0 * ide
    de1 = 3.0 * s1 * is0 * de + s3 * (r1 * p2 - r3 + (4.0 * r0 * r1 * r2 - 2.0 * r1 * r1 * r1) * ir * ir)
    xdd = 0.5 * (mu * r1 - xd2 * de1) * ide
    a_in = (2.0 * r1 * xd2 * ir + xdd) * math.sqrt(r1 * r1 + r0 * r0 * p2)
    a_out = z2 * xd2 + z1 * xdd + mu * z0 * is0 * is0 * is0
    return xd2, xdd, a_in, a_out


@njit(cache=True, nogil=True, error_model="numpy")
def shape_point(mu, x, psi, o1, o2, a_s):
    """Dynamics at x: (xdot^2, xddot, T_in/m, T_out/m, r, r', z, z') (units as above)."""
    th = psi * x
    return shape_point_sc(mu, x, math.sin(th), math.cos(th), psi, o1, o2, a_s)


@njit(cache=True, nogil=True, error_model="numpy", inline="always")
def shape_point_sc(mu, x, sth, cth, psi, o1, o2, a_s):
    """shape_point with sin and cos of theta = psi x given."""
    s0, s1, s2, s3, d0, d1, d2, d3, r0, r1, r2, r3, z0, z1, z2 = shape_geometry_sc(x, sth, cth, psi, o1, o2, a_s)
    xd2, xdd, a_in, a_out = shape_dynamics(mu, psi, s0, s1, r0, r1, r2, r3, z0, z1, z2)
    return xd2, xdd, a_in, a_out, r0, r1, z0, z1


@njit(cache=True, nogil=True, error_model="numpy", inline="always")
def shape_point_small(mu, x, sth, cth, psi, o1, o2, a_s, tier):
    """(xdot^2, xddot, T_in/m, T_out/m) of shape_point_sc with the series of _series
    (no libm call); valid when every declination is within TIER_BOUND[tier] (see arc_nodes)."""
    s0, s1, s2, s3, d0, d1, d2, d3, r0, r1, r2, r3, z0, z1, z2 = _geometry(x, sth, cth, psi, o1, o2, a_s, tier)
    return shape_dynamics(mu, psi, s0, s1, r0, r1, r2, r3, z0, z1, z2)
