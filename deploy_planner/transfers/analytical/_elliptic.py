"""Complete elliptic integrals K(m), E(m) in the parameter convention (m = k^2), as numba kernels.

Same convention as ``scipy.special.ellipk`` / ``ellipe``; computed with the arithmetic-geometric
mean, which converges quadratically (about 6 iterations to machine precision for m < 0.999).
"""
import math

from numba import njit


@njit(cache=True, nogil=True)
def ellipk(m):
    """Complete elliptic integral of the first kind K(m), 0 <= m < 1 [-]."""
    a = 1.0
    b = math.sqrt(1.0 - m)
    for _ in range(60):
        if abs(a - b) <= 1e-16 * a:
            break
        a, b = 0.5 * (a + b), math.sqrt(a * b)
    return 0.5 * math.pi / a


@njit(cache=True, nogil=True)
def ellipe(m):
    """Complete elliptic integral of the second kind E(m), 0 <= m <= 1 [-]."""
    if m == 1.0:
        return 1.0
    a = 1.0
    b = math.sqrt(1.0 - m)
    c2sum = 0.5 * m  # sum 2^(n-1) c_n^2, with c_0^2 = m
    pw = 0.5
    for _ in range(60):
        c = 0.5 * (a - b)
        if abs(c) <= 1e-17 * a:
            break
        a, b = 0.5 * (a + b), math.sqrt(a * b)
        pw *= 2.0
        c2sum += pw * c * c
    return (1.0 - c2sum) * 0.5 * math.pi / a
