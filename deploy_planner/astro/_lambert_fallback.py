"""Bracketed universal-variable Lambert solver, the fallback for Izzo (private).

The boundary value is written with the universal variable psi = (Delta E)^2
(Bate, Mueller & White 1971, sec. 5.3; Vallado, Algorithm 58), in the same
non-dimensional frame as :mod:`._izzo` (lengths in units of the semi-perimeter
s, times in sqrt(s^3/mu)):

    y(psi)  = r1 + r2 + A (psi S(psi) - 1) / sqrt(C(psi)),   A = sqrt(2) lambda
    F(psi)  = (y / C)^(3/2) S + A sqrt(y)  = tau = T / sqrt(2)

y is evaluated in the closed form y = r1 + r2 - 2 lambda cos(sqrt(psi)/2)
sgn(sin(sqrt(psi)/2)) (cosh for psi < 0), exact where C(psi) -> 0.
Single revolution: psi in (-inf, 4 pi^2), F increasing. M revolutions: psi in
((2 pi M)^2, (2 pi (M+1))^2), F convex with one minimum psi_min found by
bisection on the sign of dF/dpsi; the part below psi_min is Izzo's right
branch (x > x_min), the part above it the left branch. Each root is found by
Newton steps safeguarded by a bracket that always holds a sign change
(a Newton step leaving the bracket or not halving the residual is replaced by
bisection), so the solver cannot diverge; it stops at a relative residual of
1e-15 or a bracket width of 1e-15 max(1, |psi|).

The converged psi is mapped back to Izzo's x (1 - x^2 = C psi / (2 y)) so that
the velocities are rebuilt with Izzo's radial/tangential formulas, which stay
well conditioned at 180 deg where the Lagrange-coefficient form (division by
g ~ A) does not.
"""
import math

from numba import njit

PI = math.pi
TWO_PI = 2.0 * math.pi

OK = 0
NO_SOLUTION = 2
NOT_CONVERGED = 3


@njit(cache=True, nogil=True)
def stumpff_cs(psi):
    """Stumpff C(psi), S(psi) and their derivatives dC/dpsi, dS/dpsi [-]."""
    if abs(psi) < 0.1:
        # series: C = sum (-psi)^k / (2k+2)!, S = sum (-psi)^k / (2k+3)!
        c = 0.0
        s = 0.0
        dc = 0.0
        ds = 0.0
        fc = 2.0  # (2k+2)!
        fs = 6.0  # (2k+3)!
        pk = 1.0  # (-psi)^k
        pkm1 = 0.0  # d/dpsi of (-psi)^k
        for k in range(10):
            c += pk / fc
            s += pk / fs
            dc += pkm1 / fc
            ds += pkm1 / fs
            pkm1 = -(k + 1.0) * pk
            pk = -pk * psi
            fc *= (2.0 * k + 3.0) * (2.0 * k + 4.0)
            fs *= (2.0 * k + 4.0) * (2.0 * k + 5.0)
        return c, s, dc, ds
    if psi > 0.0:
        sq = math.sqrt(psi)
        sh = math.sin(0.5 * sq)
        c = 2.0 * sh * sh / psi
        s = (sq - math.sin(sq)) / (psi * sq)
    else:
        sq = math.sqrt(-psi)
        sh = math.sinh(0.5 * sq)
        c = 2.0 * sh * sh / (-psi)
        s = (math.sinh(sq) - sq) / (-psi * sq)
    dc = (1.0 - psi * s - 2.0 * c) / (2.0 * psi)
    ds = (c - 3.0 * s) / (2.0 * psi)
    return c, s, dc, ds


@njit(cache=True, nogil=True)
def y_of_psi(psi, r1, r2, lam):
    """BMW's y(psi) in closed form, non-dimensional [-]."""
    if psi > 0.0:
        h = 0.5 * math.sqrt(psi)
        cf = math.cos(h) if math.sin(h) >= 0.0 else -math.cos(h)
    else:
        cf = math.cosh(0.5 * math.sqrt(-psi))
    return r1 + r2 - 2.0 * lam * cf


@njit(cache=True, nogil=True)
def time_fn(psi, r1, r2, lam):
    """(F(psi), dF/dpsi, code): code 0 regular, 1 y <= 0 (F -> 0), 2 C <= 0 (F -> inf)."""
    a = math.sqrt(2.0) * lam
    y = y_of_psi(psi, r1, r2, lam)
    if y <= 0.0:
        return 0.0, 0.0, 1
    c, s, dc, ds = stumpff_cs(psi)
    if not c > 0.0:
        return math.inf, 0.0, 2
    chi = math.sqrt(y / c)
    sy = math.sqrt(y)
    f = chi * chi * chi * s + a * sy
    df = chi * chi * chi * (ds - 1.5 * s * dc / c) + a / 8.0 * (3.0 * s * sy / c + a / chi)
    if not math.isfinite(f):
        return math.inf, 0.0, 2
    return f, df, 0


@njit(cache=True, nogil=True)
def _g(psi, r1, r2, lam, tau, sgn):
    f, df, code = time_fn(psi, r1, r2, lam)
    if code == 1:
        return -sgn * tau, 0.0
    if code == 2:
        return sgn * math.inf, 0.0
    return sgn * (f - tau), sgn * df


@njit(cache=True, nogil=True)
def bracket_root(lo, hi, r1, r2, lam, tau, sgn):
    """Root of sgn (F - tau) on [lo, hi], given g(lo) < 0 < g(hi).

    Returns (psi, converged).
    """
    psi = 0.5 * (lo + hi)
    dx_old = hi - lo
    for _ in range(400):
        g, dg = _g(psi, r1, r2, lam, tau, sgn)
        if abs(g) <= 1e-15 * tau:
            return psi, True
        if g < 0.0:
            lo = psi
        else:
            hi = psi
        if hi - lo <= 1e-15 * max(1.0, abs(psi)):
            return 0.5 * (lo + hi), True
        pn = psi - g / dg if dg > 0.0 else lo - 1.0
        if lo < pn < hi and abs(pn - psi) < 0.5 * dx_old:
            dx_old = abs(pn - psi)
            psi = pn
        else:
            dx_old = hi - lo
            psi = 0.5 * (lo + hi)
    return psi, False


@njit(cache=True, nogil=True)
def psi_to_x(psi, r1, r2, lam, m):
    """Izzo's x for a universal-variable solution psi with m revolutions [-]."""
    y = y_of_psi(psi, r1, r2, lam)
    c, s, dc, ds = stumpff_cs(psi)
    q = c * psi / (2.0 * y)  # 1 - x^2 = a_min / a
    if psi <= 0.0:
        return math.sqrt(1.0 - q)
    beta = 2.0 * math.asin(min(1.0, abs(lam) * math.sqrt(max(0.0, q))))
    if lam < 0.0:
        beta = -beta
    alpha = math.sqrt(psi) - TWO_PI * m + beta
    return math.cos(0.5 * alpha)


@njit(cache=True, nogil=True)
def solve_x(r1, r2, lam, t_izzo, m, left):
    """Solve for Izzo's x with the bracketed universal-variable method.

    r1, r2: radii in units of the semi-perimeter [-]; lam: Izzo's lambda [-];
    t_izzo: Izzo's T = sqrt(2 mu / s^3) tof [-]; m: revolutions; left: branch
    for m > 0 (x below x_min). Returns (x, status) with status OK,
    NO_SOLUTION (T below T_min for m) or NOT_CONVERGED.
    """
    tau = t_izzo / math.sqrt(2.0)
    if m == 0:
        hi = 4.0 * PI * PI
        lo = -4.0 * PI * PI
        while True:
            g, dg = _g(lo, r1, r2, lam, tau, 1.0)
            if g < 0.0:
                break
            lo *= 2.0
            if lo < -5.0e5:
                return math.nan, NOT_CONVERGED
        psi, ok = bracket_root(lo, hi, r1, r2, lam, tau, 1.0)
        if not ok:
            return math.nan, NOT_CONVERGED
        return psi_to_x(psi, r1, r2, lam, 0), OK
    pa = (TWO_PI * m) ** 2
    pb = (TWO_PI * (m + 1)) ** 2
    lo = pa
    hi = pb
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        f, df, code = time_fn(mid, r1, r2, lam)
        if code != 0 or not math.isfinite(df):
            return math.nan, NOT_CONVERGED
        if df < 0.0:
            lo = mid
        else:
            hi = mid
        if hi - lo <= 1e-15 * hi:
            break
    pmin = 0.5 * (lo + hi)
    fmin, df, code = time_fn(pmin, r1, r2, lam)
    if code != 0:
        return math.nan, NOT_CONVERGED
    if tau <= fmin:
        if tau < fmin * (1.0 - 1e-12):
            return math.nan, NO_SOLUTION
        return psi_to_x(pmin, r1, r2, lam, m), OK
    if left:
        psi, ok = bracket_root(pmin, pb, r1, r2, lam, tau, 1.0)
    else:
        psi, ok = bracket_root(pa, pmin, r1, r2, lam, tau, -1.0)
    if not ok:
        return math.nan, NOT_CONVERGED
    return psi_to_x(psi, r1, r2, lam, m), OK
