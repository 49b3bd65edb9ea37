"""Izzo (2015) Lambert kernels in the non-dimensional x variable (private).

Reference: D. Izzo, "Revisiting Lambert's problem", Celest Mech Dyn Astr
121:1-15 (2015). Notation follows the paper: the problem is reduced to the
chord c, semi-perimeter s = (r1 + r2 + c)/2, lambda (|lambda| <= 1, negative
for transfer angles above 180 deg) and the non-dimensional time of flight
T = sqrt(2 mu / s^3) * tof. The unknown is x, with a = s / (2 (1 - x^2))
(x in (-1, 1) ellipse, x = 1 parabola, x > 1 hyperbola).

Everything here is non-dimensional except :func:`geometry` and
:func:`velocities`, which take and return the caller's consistent units.
"""
import math

from numba import njit

PI = math.pi
# degenerate-plane threshold: |r1 x r2| / (|r1| |r2|) below this means the
# plane of r1, r2 is numerically undefined (sin of the transfer angle)
PLANE_EPS = 1e-12


@njit(cache=True, nogil=True)
def geometry(r1, r2, prograde):
    """Reduce a Lambert boundary value to Izzo's (lambda, geometry) form.

    r1, r2 [L] (3,) position vectors; prograde: True for motion counter-clockwise
    about +z, False for clockwise.

    Returns (r1n [L], r2n [L], c [L], s [L], lam [-], rho [-], sigma [-],
    ir1 (3-tuple), ir2, it1, it2 (unit radial/tangential directions at r1, r2),
    degenerate [bool]). ``degenerate`` is True when r1 and r2 are (anti)parallel
    to within ``PLANE_EPS``: the orbit normal is then the unit vector normal to
    r1 closest to +z (closest to +x if r1 is along z), flipped for retrograde.
    """
    r1n = math.sqrt(r1[0] * r1[0] + r1[1] * r1[1] + r1[2] * r1[2])
    r2n = math.sqrt(r2[0] * r2[0] + r2[1] * r2[1] + r2[2] * r2[2])
    d0 = r2[0] - r1[0]
    d1 = r2[1] - r1[1]
    d2 = r2[2] - r1[2]
    c = math.sqrt(d0 * d0 + d1 * d1 + d2 * d2)
    s = 0.5 * (r1n + r2n + c)
    u1 = (r1[0] / r1n, r1[1] / r1n, r1[2] / r1n)
    u2 = (r2[0] / r2n, r2[1] / r2n, r2[2] / r2n)
    h0 = u1[1] * u2[2] - u1[2] * u2[1]
    h1 = u1[2] * u2[0] - u1[0] * u2[2]
    h2 = u1[0] * u2[1] - u1[1] * u2[0]
    hn = math.sqrt(h0 * h0 + h1 * h1 + h2 * h2)
    cth = u1[0] * u2[0] + u1[1] * u2[1] + u1[2] * u2[2]
    theta_s = math.atan2(hn, cth)  # short-way transfer angle in [0, pi]
    degenerate = hn < PLANE_EPS
    if degenerate:
        # normal: component of +z (or +x) orthogonal to r1
        ex, ey, ez = 0.0, 0.0, 1.0
        if abs(u1[2]) > 0.9:
            ex, ey, ez = 1.0, 0.0, 0.0
        dp = ex * u1[0] + ey * u1[1] + ez * u1[2]
        n0 = ex - dp * u1[0]
        n1 = ey - dp * u1[1]
        n2 = ez - dp * u1[2]
        nn = math.sqrt(n0 * n0 + n1 * n1 + n2 * n2)
        n0 /= nn
        n1 /= nn
        n2 /= nn
        if not prograde:
            n0, n1, n2 = -n0, -n1, -n2
        long_way = False
    else:
        # prograde: counter-clockwise about +z; h_z == 0 (plane containing z)
        # counts as prograde for the short way. Retrograde is the complement.
        long_way = h2 < 0.0
        if not prograde:
            long_way = not long_way
        sg = -1.0 if long_way else 1.0
        n0 = sg * h0 / hn
        n1 = sg * h1 / hn
        n2 = sg * h2 / hn
    # lambda = sqrt(r1 r2) cos(theta / 2) / s, free of the 1 - c/s cancellation
    lam = math.sqrt(r1n * r2n) * math.cos(0.5 * theta_s) / s
    if long_way:
        lam = -lam
    if lam > 1.0:
        lam = 1.0
    elif lam < -1.0:
        lam = -1.0
    if c > 0.0:
        rho = (r1n - r2n) / c
        sigma = 2.0 * math.sqrt(r1n * r2n) * math.sin(0.5 * theta_s) / c
    else:
        rho = 0.0
        sigma = 1.0
    t1 = (n1 * u1[2] - n2 * u1[1], n2 * u1[0] - n0 * u1[2], n0 * u1[1] - n1 * u1[0])
    t2x = n1 * u2[2] - n2 * u2[1]
    t2y = n2 * u2[0] - n0 * u2[2]
    t2z = n0 * u2[1] - n1 * u2[0]
    t2n = math.sqrt(t2x * t2x + t2y * t2y + t2z * t2z)
    t2 = (t2x / t2n, t2y / t2n, t2z / t2n)
    return r1n, r2n, c, s, lam, rho, sigma, u1, u2, t1, t2, degenerate


@njit(cache=True, nogil=True)
def hyp2f1b(z):
    """Gauss 2F1(3, 1; 5/2; z) by its power series, |z| < 1 [-]."""
    sj = 1.0
    cj = 1.0
    for j in range(200):
        cj = cj * (3.0 + j) * (1.0 + j) / (2.5 + j) * z / (j + 1.0)
        sj += cj
        if abs(cj) <= 1e-17 * abs(sj):
            break
    return sj


@njit(cache=True, nogil=True)
def tof_lagrange(x, lam, m):
    """Lagrange's time-of-flight equation in Izzo's variables, T(x) [-]."""
    umx2 = (1.0 - x) * (1.0 + x)
    a = 1.0 / umx2
    if a > 0.0:
        alfa = 2.0 * math.acos(x)
        beta = 2.0 * math.asin(min(1.0, math.sqrt(lam * lam / a)))
        if lam < 0.0:
            beta = -beta
        return a * math.sqrt(a) * ((alfa - math.sin(alfa)) - (beta - math.sin(beta)) + 2.0 * PI * m) / 2.0
    alfa = 2.0 * math.acosh(x)
    beta = 2.0 * math.asinh(math.sqrt(-lam * lam / a))
    if lam < 0.0:
        beta = -beta
    return -a * math.sqrt(-a) * ((beta - math.sinh(beta)) - (alfa - math.sinh(alfa))) / 2.0


@njit(cache=True, nogil=True)
def tof(x, lam, m):
    """Non-dimensional time of flight T(x; lambda, M) [-].

    Battin's hypergeometric series for |x - 1| < 0.01, Lagrange's form for
    0.01 <= |x - 1| < 0.2, Lancaster-Blanchard elsewhere (Izzo 2015, sec. 2-3).
    """
    dist = abs(x - 1.0)
    if 0.01 <= dist < 0.2:
        return tof_lagrange(x, lam, m)
    e = (x - 1.0) * (x + 1.0)
    rho = abs(e)
    z = math.sqrt(1.0 + lam * lam * e)
    if dist < 0.01:
        eta = z - lam * x
        s1 = 0.5 * (1.0 - lam - x * eta)
        q = 4.0 / 3.0 * hyp2f1b(s1)
        t = (eta * eta * eta * q + 4.0 * lam * eta) / 2.0
        if m > 0:
            t += m * PI / (rho * math.sqrt(rho))
        return t
    y = math.sqrt(rho)
    if e < 0.0:
        g = x * z - lam * e
        d = m * PI + math.acos(max(-1.0, min(1.0, g)))
    else:
        if lam * x > 0.0:
            # z - lam x = (1 - lam^2) / (z + lam x): no cancellation for x >> 1
            zml = (1.0 - lam * lam) / (z + lam * x)
            g = x * zml + lam
        else:
            zml = z - lam * x
            g = x * z - lam * e
        d = math.log(y * zml + g)
    return (x - lam * z - d / y) / e


@njit(cache=True, nogil=True)
def dtdx(x, t, lam):
    """First three derivatives of T(x), given t = T(x) (Izzo 2015, eq. 22)."""
    l2 = lam * lam
    l3 = l2 * lam
    umx2 = (1.0 - x) * (1.0 + x)
    y = math.sqrt(1.0 - l2 * umx2)
    y2 = y * y
    y3 = y2 * y
    dt = (3.0 * t * x - 2.0 + 2.0 * l3 * x / y) / umx2
    ddt = (3.0 * t + 5.0 * x * dt + 2.0 * (1.0 - l2) * l3 / y3) / umx2
    dddt = (7.0 * x * ddt + 8.0 * dt - 6.0 * (1.0 - l2) * l2 * l3 * x / (y3 * y2)) / umx2
    return dt, ddt, dddt


@njit(cache=True, nogil=True)
def householder(t_target, x0, lam, m, tol, max_iter):
    """Householder (3rd order) iterations on T(x) = t_target.

    Returns (x, dT/dx at the last iterate, converged). Converged means the
    last step was below tol and every iterate stayed finite.
    """
    x = x0
    dt = 0.0
    for _ in range(max_iter):
        t = tof(x, lam, m)
        dt, ddt, dddt = dtdx(x, t, lam)
        delta = t - t_target
        dt2 = dt * dt
        den = dt * (dt2 - delta * ddt) + dddt * delta * delta / 6.0
        if den == 0.0 or not math.isfinite(den):
            return x, dt, False
        xn = x - delta * (dt2 - delta * ddt / 2.0) / den
        if not math.isfinite(xn):
            return x, dt, False
        step = abs(xn - x)
        x = xn
        if step < tol:
            return x, dt, True
    return x, dt, False


@njit(cache=True, nogil=True)
def initial_guess_0(t_target, lam):
    """Single-revolution initial guess x0(T) (Izzo 2015, eq. 30)."""
    l2 = lam * lam
    t00 = math.acos(lam) + lam * math.sqrt(max(0.0, 1.0 - l2))
    t1 = 2.0 / 3.0 * (1.0 - l2 * lam)
    if t_target >= t00:
        return -(t_target - t00) / (t_target - t00 + 4.0)
    if t_target <= t1:
        return 2.5 * t1 * (t1 - t_target) / (t_target * (1.0 - l2 * l2 * lam)) + 1.0
    return (t_target / t00) ** (math.log(2.0) / math.log(t1 / t00)) - 1.0


@njit(cache=True, nogil=True)
def initial_guess_m(t_target, m, left):
    """Multi-revolution initial guesses x0l / x0r (Izzo 2015, eq. 31)."""
    if left:
        tmp = ((m * PI + PI) / (8.0 * t_target)) ** (2.0 / 3.0)
    else:
        tmp = ((8.0 * t_target) / (m * PI)) ** (2.0 / 3.0)
    return (tmp - 1.0) / (tmp + 1.0)


@njit(cache=True, nogil=True)
def t_min(lam, m):
    """Minimum time of flight for M revolutions by Halley iterations on dT/dx = 0.

    Returns (x_min, T_min, converged) [-].
    """
    x = 0.0
    t = tof(0.0, lam, m)
    for _ in range(20):
        dt, ddt, dddt = dtdx(x, t, lam)
        den = ddt * ddt - dt * dddt / 2.0
        if den == 0.0 or not math.isfinite(den):
            return x, t, False
        xn = x - dt * ddt / den
        if not (-1.0 < xn < 1.0):
            return x, t, False
        step = abs(xn - x)
        x = xn
        t = tof(x, lam, m)
        if step < 1e-13:
            return x, t, True
    return x, t, False


@njit(cache=True, nogil=True)
def velocities(mu, x, r1n, r2n, c, s, lam, rho, sigma, ir1, ir2, it1, it2, v1, v2):
    """Terminal velocities from x (Izzo 2015, sec. 2), written into v1, v2 [L/T]."""
    gamma = math.sqrt(mu * s / 2.0)
    y = math.sqrt(1.0 - lam * lam * (1.0 - x) * (1.0 + x))
    a1 = lam * y - x
    a2 = lam * y + x
    vr1 = gamma * (a1 - rho * a2) / r1n
    vr2 = -gamma * (a1 + rho * a2) / r2n
    if lam * x < 0.0:
        # y + lam x = (1 - lam^2) / (y - lam x): long-way, strongly hyperbolic
        vt = gamma * sigma * (1.0 - lam * lam) / (y - lam * x)
    else:
        vt = gamma * sigma * (y + lam * x)
    vt1 = vt / r1n
    vt2 = vt / r2n
    for k in range(3):
        v1[k] = vr1 * ir1[k] + vt1 * it1[k]
        v2[k] = vr2 * ir2[k] + vt2 * it2[k]
