"""Interpolating functions chi(x) of the shape (seed 002 eqs. 2.23-2.27).

chi7 is the TOF-free function (eq. 2.26); chi8 adds the free coefficient a_s of
the TOF-imposed form (eq. 2.27), written as chi7 + a_s x^4 (1 - x)^4, which is
eq. 2.27 expanded. Both satisfy chi(0) = 0, chi(1) = 1 and chi', chi'', chi'''
= 0 at x = 0 and x = 1 (the last one makes the thrust vanish at both ends).
"""
from numba import njit


@njit(cache=True, nogil=True, error_model="numpy", inline="always")
def chi7(x):
    """(chi, chi', chi'', chi''') of eq. 2.26 at x in [0, 1] [-]."""
    x2 = x * x
    x3 = x2 * x
    c0 = x2 * x2 * (35.0 + x * (-84.0 + x * (70.0 - 20.0 * x)))
    c1 = x3 * (140.0 + x * (-420.0 + x * (420.0 - 140.0 * x)))
    c2 = x2 * (420.0 + x * (-1680.0 + x * (2100.0 - 840.0 * x)))
    c3 = x * (840.0 + x * (-5040.0 + x * (8400.0 - 4200.0 * x)))
    return c0, c1, c2, c3


@njit(cache=True, nogil=True, error_model="numpy", inline="always")
def bump8(x):
    """(B, B', B'', B''') of B(x) = x^4 (1 - x)^4, the a_s term of eq. 2.27 [-]."""
    y = 1.0 - x
    x2 = x * x
    y2 = y * y
    b0 = x2 * x2 * y2 * y2
    # B' = 4 x^3 y^3 (y - x)
    b1 = 4.0 * x2 * x * y2 * y * (y - x)
    # B'' = 4 x^2 y^2 (3 y^2 - 8 x y + 3 x^2)
    b2 = 4.0 * x2 * y2 * (3.0 * y2 - 8.0 * x * y + 3.0 * x2)
    # B''' = 24 x y (y - x) (1 - 7 x y)
    xy = x * y
    b3 = 24.0 * xy * (y - x) * (1.0 - 7.0 * xy)
    return b0, b1, b2, b3


@njit(cache=True, nogil=True, error_model="numpy", inline="always")
def chi8(x, a_s):
    """(chi, chi', chi'', chi''') of eq. 2.27 at x in [0, 1]; a_s = 0 gives chi7 [-]."""
    c0, c1, c2, c3 = chi7(x)
    if a_s == 0.0:
        return c0, c1, c2, c3
    b0, b1, b2, b3 = bump8(x)
    return c0 + a_s * b0, c1 + a_s * b1, c2 + a_s * b2, c3 + a_s * b3
