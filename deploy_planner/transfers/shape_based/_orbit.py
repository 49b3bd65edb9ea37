"""Declination and attractor distance along a Keplerian orbit as functions of the
reference-frame azimuth theta, with derivatives to third order (seed 002 section 2.6).

The seed writes these through the spherical triangles of its fig. 2.6 (angles
beta_i, Delta L_i, eqs. 2.40-2.69), measured from r1 (departure) and back from
r2 (target). Here both orbits use the same closed forms measured from the orbit's
ascending node on the reference plane (azimuth ``node``, inclination alpha):

    tan(delta) = tan(alpha) sin(w),   tan(u) = tan(w) / cos(alpha),   w = theta - node

which are the same triangles (eq. 2.43 with eq. 2.47 is sin(delta) = sin(alpha)
sin(w) / sqrt(1 - sin^2 alpha cos^2 w), eq. 2.51 is the relation for u) but stay
regular for alpha = 0 and at w = pi/2, where eqs. 2.52-2.54 divide by zero, and
need no node-side flags (eqs. 2.42, 2.57). Derivatives of the true longitude,
l' = u', replace Delta L_i' (docs/shape_based.md, decisions D3-D5).
"""
import math

from numba import njit


@njit(cache=True, nogil=True, error_model="numpy")
def orbit_point(theta, orb):
    """Declination and distance of the orbit ``orb`` at azimuth theta [rad].

    orb: descriptor (8,) [p km, F, G, node rad, cos_alpha, sin_alpha, cos node,
    sin node, tan_alpha] (see _frame). Returns (delta, delta', delta'', delta''', s, s',
    s'', s''') with delta [rad], s [km] and primes d/dtheta (rad^-n).
    """
    w = theta - orb[3]
    return orbit_point_sc(math.sin(w), math.cos(w), orb)


@njit(cache=True, nogil=True, error_model="numpy", inline="always")
def orbit_point_sc(sw, cw, orb):
    """orbit_point from sin and cos of w = theta - node (the grid loop rotates them)."""
    g0, isq, d1, d2, d3, s0, s1, s2, s3 = orbit_core(sw, cw, orb)
    return math.atan(g0), d1, d2, d3, s0, s1, s2, s3


@njit(cache=True, nogil=True, error_model="numpy", inline="always")
def orbit_core(sw, cw, orb):
    """(tan delta, 1 / sqrt(E), then the derivatives of delta and s of orbit_point) at w."""
    p = orb[0]
    ff = orb[1]
    gg = orb[2]
    ca = orb[4]
    sa = orb[5]
    ie0 = 1.0 / (ca * ca * cw * cw + sw * sw)  # 1 / E, E = 1 - sin^2(alpha) cos^2(w)
    # declination: delta = atan(g), g = tan(alpha) sin w; (1 + g^2) delta' = g',
    # and 1 + g^2 = E / cos^2(alpha)
    ta = orb[8]
    g0 = ta * sw
    g1 = ta * cw
    idd = ca * ca * ie0
    dd1 = 2.0 * g0 * g1
    dd2 = 2.0 * (g1 * g1 - g0 * g0)
    d1 = g1 * idd
    d2 = (-g0 - dd1 * d1) * idd
    d3 = (-g1 - dd2 * d1 - 2.0 * dd1 * d2) * idd
    # argument of latitude from the node: cos u, sin u and u' = cos(alpha) / E
    e1 = 2.0 * sa * sa * sw * cw
    e2 = 2.0 * sa * sa * (cw * cw - sw * sw)
    isq = math.sqrt(ie0)
    cu = ca * cw * isq
    su = sw * isq
    u1 = ca * ie0
    u2 = -u1 * e1 * ie0
    u3 = -u1 * (e2 - 2.0 * e1 * e1 * ie0) * ie0
    # q = 1 + F cos u + G sin u (eq. 2.77) and its derivatives (eqs. 2.81-2.83)
    qm1 = ff * cu + gg * su
    q0 = 1.0 + qm1
    pp = -ff * su + gg * cu
    q1 = pp * u1
    q2 = -qm1 * u1 * u1 + pp * u2
    q3 = -q1 * u1 * u1 - 3.0 * qm1 * u1 * u2 + pp * u3
    # s = p / q (eqs. 2.76, 2.78-2.80)
    iq = 1.0 / q0
    s0 = p * iq
    s1 = -s0 * q1 * iq
    s2 = s0 * iq * (2.0 * q1 * q1 * iq - q2)
    s3 = s0 * iq * (-6.0 * q1 * q1 * q1 * iq * iq + 6.0 * q1 * q2 * iq - q3)
    return g0, isq, d1, d2, d3, s0, s1, s2, s3
