"""Quadratures over the uniform node grid x_k = k h, k = 0..n-1, h = 1/(n-1).

Time (eq. 2.22) uses the cubic Hermite rule with the analytical derivative of the
integrand; the delta-v integral (which gives the mass through eq. 2.20, since
d ln m / dx = -|T/m| / (Is g0 xdot)) uses a four-point (cubic Lagrange) rule.
Both are fourth order, as the seed's AB3-AM4 predictor-corrector, with smaller
error constants (1/720 and 11/720 against 19/720 per step).
"""
import math

import numpy as np
from numba import njit


@njit(cache=True, nogil=True, error_model="numpy")
def hermite_cumulative(h, f, fp, out):
    """out[k] = integral of f from x_0 to x_k; f, fp = f and df/dx at the nodes (n,)."""
    n = f.shape[0]
    out[0] = 0.0
    c = h * h / 12.0
    for k in range(n - 1):
        out[k + 1] = out[k] + 0.5 * h * (f[k] + f[k + 1]) + c * (fp[k] - fp[k + 1])
    return out[n - 1]


@njit(cache=True, nogil=True, error_model="numpy")
def fourpoint_cumulative(h, g, out):
    """out[k] = integral of g from x_0 to x_k with cubic interpolation (n >= 4)."""
    n = g.shape[0]
    c = h / 24.0
    out[0] = 0.0
    out[1] = c * (9.0 * g[0] + 19.0 * g[1] - 5.0 * g[2] + g[3])
    for k in range(1, n - 2):
        out[k + 1] = out[k] + c * (-g[k - 1] + 13.0 * (g[k] + g[k + 1]) - g[k + 2])
    out[n - 1] = out[n - 2] + c * (g[n - 4] - 5.0 * g[n - 3] + 19.0 * g[n - 2] + 9.0 * g[n - 1])
    return out[n - 1]


# An interval whose thrust vector (T_in, T_out) turns by more than this [rad]
# holds a near-zero of |T| (a kink of |T/m|); it is integrated on cubic
# interpolants of the smooth components instead (docs/shape_based.md D8).
KINK_TURN = 0.35
KINK_COS = math.cos(KINK_TURN)
KINK_SAMPLES = 32


def _lagrange_weights():
    """Cubic-interpolation weights (3, KINK_SAMPLES, 4): interval offset, sample, node."""
    w = np.empty((3, KINK_SAMPLES, 4))
    for off in range(3):
        for m in range(KINK_SAMPLES):
            t = off + (m + 0.5) / KINK_SAMPLES
            a = t * (t - 1.0)
            b = (t - 2.0) * (t - 3.0)
            w[off, m] = (-b * (t - 1.0) / 6.0, t * b / 2.0, -a * (t - 3.0) / 2.0, a * (t - 2.0) / 6.0)
    return w


_W4 = _lagrange_weights()
_W4T = np.ascontiguousarray(np.transpose(_W4, (0, 2, 1)))  # (3, 4, KINK_SAMPLES)


@njit(cache=True, nogil=True, error_model="numpy")
def _kink(a_in, a_out, acc, k):
    """True if the vector (a_in, a_out) turns by more than KINK_TURN between nodes k, k+1."""
    return a_in[k] * a_in[k + 1] + a_out[k] * a_out[k + 1] < KINK_COS * acc[k] * acc[k + 1]


@njit(cache=True, nogil=True, error_model="numpy")
def _sub_quadrature(h, k, a_in, a_out, inv_xd):
    """int over interval k of |T/m| / xdot from cubic interpolants of the components."""
    n = a_in.shape[0]
    j0 = min(max(k - 1, 0), n - 4)
    wk = _W4[k - j0]
    acc = 0.0
    for m in range(KINK_SAMPLES):
        ai = 0.0
        ao = 0.0
        ix = 0.0
        for j in range(4):
            ai += wk[m, j] * a_in[j0 + j]
            ao += wk[m, j] * a_out[j0 + j]
            ix += wk[m, j] * inv_xd[j0 + j]
        acc += math.sqrt(ai * ai + ao * ao) * ix
    return acc * h / KINK_SAMPLES


@njit(cache=True, nogil=True, error_model="numpy")
def _sub_quadrature_buf(h, k, a_in, a_out, inv_xd, buf):
    """_sub_quadrature with the samples first stored in buf (>= KINK_SAMPLES,) by a
    loop without a reduction (vectorised), then summed in four interleaved partial
    sums (not in order: the result differs from _sub_quadrature by round-off, a few
    ulp of the interval's increment; docs/shape_based.md, "Speed")."""
    n = a_in.shape[0]
    j0 = min(max(k - 1, 0), n - 4)
    wk = _W4T[k - j0]
    p0, p1, p2, p3 = a_in[j0], a_in[j0 + 1], a_in[j0 + 2], a_in[j0 + 3]
    q0, q1, q2, q3 = a_out[j0], a_out[j0 + 1], a_out[j0 + 2], a_out[j0 + 3]
    r0, r1, r2, r3 = inv_xd[j0], inv_xd[j0 + 1], inv_xd[j0 + 2], inv_xd[j0 + 3]
    for m in range(KINK_SAMPLES):
        w0, w1, w2, w3 = wk[0, m], wk[1, m], wk[2, m], wk[3, m]
        ai = w0 * p0
        ai += w1 * p1
        ai += w2 * p2
        ai += w3 * p3
        ao = w0 * q0
        ao += w1 * q1
        ao += w2 * q2
        ao += w3 * q3
        ix = w0 * r0
        ix += w1 * r1
        ix += w2 * r2
        ix += w3 * r3
        buf[m] = math.sqrt(ai * ai + ao * ao) * ix
    s0 = buf[0]
    s1 = buf[1]
    s2 = buf[2]
    s3 = buf[3]
    for m in range(4, KINK_SAMPLES, 4):
        s0 += buf[m]
        s1 += buf[m + 1]
        s2 += buf[m + 2]
        s3 += buf[m + 3]
    return ((s0 + s1) + (s2 + s3)) * h / KINK_SAMPLES


@njit(cache=True, nogil=True, error_model="numpy")
def dv_cumulative(h, a_in, a_out, acc, inv_xd, g, out):
    """Cumulative int |T/m| / xdot dx over the grid (n >= 4) into out; returns the total.

    a_in, a_out, acc = |T/m| [km/s^2], inv_xd [s] at the nodes; g (n,) holds
    |T/m| / xdot (overwritten when a kink is found and n >= KINK_SAMPLES: work array).
    Smooth intervals use the four-point rule on g; intervals where the thrust
    direction turns by more than KINK_TURN use a midpoint rule of KINK_SAMPLES
    points on the cubic interpolants of a_in, a_out and inv_xd.
    """
    n = g.shape[0]
    fourpoint_cumulative(h, g, out)
    for k in range(n - 1, 0, -1):
        out[k] -= out[k - 1]
    # out[k + 1] is now the increment of interval k. A kink also pollutes the
    # four-point stencils of the neighbouring intervals: redo k-1, k, k+1. The
    # end intervals are not tested: |T| = 0 at x = 0, 1 by construction.
    last = -2
    for k in range(1, n - 2):
        if _kink(a_in, a_out, acc, k):
            for j in range(max(k - 1, last + 1), k + 2):
                if n >= KINK_SAMPLES:  # g is no longer needed: the samples' work array
                    out[j + 1] = _sub_quadrature_buf(h, j, a_in, a_out, inv_xd, g)
                else:
                    out[j + 1] = _sub_quadrature(h, j, a_in, a_out, inv_xd)
            last = k + 1
    out[0] = 0.0
    for k in range(1, n):
        out[k] += out[k - 1]
    return out[n - 1]
