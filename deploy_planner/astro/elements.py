"""Element sets and anomalies: Keplerian, modified equinoctial (MEE), Cartesian.

Layouts (docs/conventions.md): ``kep = [a, e, i, raan, argp, nu]``,
``mee = [p, f, g, h, k, L]``, ``rv = [x, y, z, vx, vy, vz]``; km, km/s, rad.
Keplerian sets cover elliptic and hyperbolic conics (a < 0, e > 1); a
parabola (e = 1) has no finite a, use MEE (p is finite) for it.

Conventions for the singular Keplerian cases, applied by every conversion that
returns ``kep`` (see :func:`normalize_kep`):

- circular, e < ``E_TOL``: argp = 0 and nu is the argument of latitude;
- equatorial, sin i < ``I_TOL`` (i ~ 0 or ~ pi): raan = 0 and argp is measured
  from the x axis in the direction of motion (longitude of periapsis, with its
  sign reversed for a retrograde equatorial orbit);
- circular and equatorial: raan = argp = 0 and nu is the true longitude
  (again measured in the direction of motion);
- raan, argp, nu and L are wrapped to [0, 2 pi).

MEE are the direct (prograde) set: h, k = tan(i/2) (cos raan, sin raan) grow
without bound as i -> pi. The conversions stay finite and accurate up to
i = 180 deg - 1e-6 deg (|h|, |k| ~ 1e8); at i = pi exactly the node is taken on
the x axis and tan(i/2) = ``TAN_HALF_I_MAX`` = tan(pi/2) in floating point.
"""
import math

import numpy as np
from numba import njit

E_TOL = 1e-11  # eccentricity below which an orbit is treated as circular [-]
I_TOL = 1e-11  # sin(i) below which an orbit is treated as equatorial [-]
TAN_HALF_I_MAX = math.tan(0.5 * math.pi)  # ~1.6e16: tan(i/2) at i = pi (float) [-]

_TWO_PI = 2.0 * math.pi


@njit(cache=True, nogil=True)
def wrap_2pi(x):
    """Angle x [rad] wrapped to [0, 2 pi)."""
    y = x - _TWO_PI * math.floor(x / _TWO_PI)
    if y >= _TWO_PI or y < 0.0:
        return 0.0
    return y


@njit(cache=True, nogil=True)
def wrap_pi(x):
    """Angle x [rad] wrapped to [-pi, pi)."""
    return wrap_2pi(x + math.pi) - math.pi


# ----------------------------------------------------------------- anomalies
# The conversions between true and eccentric anomaly keep the revolution of
# their input (the difference E - nu lies in (-pi, pi)), so multi-revolution
# angles survive; with beta = e / (1 + sqrt(1 - e^2)),
#   E = nu - 2 atan(beta sin nu / (1 + beta cos nu)),
#   nu = E + 2 atan(beta sin E / (1 - beta cos E)),
# which have no tan(nu/2) singularity and denominators >= 1 - beta > 0.


@njit(cache=True, nogil=True)
def true_to_eccentric(nu, e):
    """Eccentric anomaly E [rad] from true anomaly nu [rad], 0 <= e < 1."""
    beta = e / (1.0 + math.sqrt((1.0 - e) * (1.0 + e)))
    return nu - 2.0 * math.atan(beta * math.sin(nu) / (1.0 + beta * math.cos(nu)))


@njit(cache=True, nogil=True)
def eccentric_to_true(E, e):
    """True anomaly nu [rad] from eccentric anomaly E [rad], 0 <= e < 1."""
    beta = e / (1.0 + math.sqrt((1.0 - e) * (1.0 + e)))
    return E + 2.0 * math.atan(beta * math.sin(E) / (1.0 - beta * math.cos(E)))


@njit(cache=True, nogil=True)
def eccentric_to_mean(E, e):
    """Mean anomaly M = E - e sin E [rad], 0 <= e < 1."""
    return E - e * math.sin(E)


@njit(cache=True, nogil=True)
def mean_to_eccentric(M, e):
    """Solve Kepler's equation E - e sin E = M for E [rad], 0 <= e < 1.

    M is reduced to [-pi, pi) and the solved E put back on M's revolution.
    On [0, pi] the root is bracketed by [M, min(M + e, pi)]; Halley steps from
    a cubic starter (exact for small M as e -> 1) are safeguarded by bisection,
    so convergence is guaranteed; the residual is at round-off level
    (|E - e sin E - M| <~ 4e-16 max(1, |M|)) for every e in [0, 1).
    """
    m = wrap_pi(M)
    shift = M - m
    sgn = 1.0
    if m < 0.0:
        sgn = -1.0
        m = -m
    if e == 0.0 or m == 0.0:
        return shift + sgn * m
    lo = m
    hi = min(m + e, math.pi)
    # starter: Danby's M + 0.85 e away from periapsis, cubic (1-e)E + eE^3/6 = M near it
    if m > 0.25:
        x = min(m + 0.85 * e, hi)
    else:
        q = 2.0 * (1.0 - e) / e
        r = 3.0 * m / e
        s = math.sqrt(q * q * q + r * r)
        x = math.copysign(abs(r + s) ** (1.0 / 3.0), r + s) - math.copysign(abs(s - r) ** (1.0 / 3.0), s - r)
    if not (lo < x < hi):
        x = 0.5 * (lo + hi)
    for _ in range(60):
        sx = math.sin(x)
        cx = math.cos(x)
        f = x - e * sx - m
        if f == 0.0:
            break
        if f > 0.0:
            hi = x
        else:
            lo = x
        fp = 1.0 - e * cx
        fpp = e * sx
        dx = f / fp
        dx = f / (fp - 0.5 * dx * fpp)
        xn = x - dx
        if not (lo < xn < hi):
            xn = 0.5 * (lo + hi)
        if abs(xn - x) <= 4e-16 * max(1.0, abs(x)):
            x = xn
            break
        x = xn
    return shift + sgn * x


@njit(cache=True, nogil=True)
def true_to_mean(nu, e):
    """Mean anomaly M [rad] from true anomaly nu [rad], 0 <= e < 1 (same revolution)."""
    return eccentric_to_mean(true_to_eccentric(nu, e), e)


@njit(cache=True, nogil=True)
def mean_to_true(M, e):
    """True anomaly nu [rad] from mean anomaly M [rad], 0 <= e < 1 (same revolution)."""
    return eccentric_to_true(mean_to_eccentric(M, e), e)


# ------------------------------------------------------------------- helpers


@njit(cache=True, nogil=True)
def period(mu, a):
    """Orbital period [s] of an ellipse of semi-major axis a [km], mu [km^3/s^2]."""
    return _TWO_PI * math.sqrt(a * a * a / mu)


@njit(cache=True, nogil=True)
def mean_motion(mu, a):
    """Mean motion sqrt(mu/|a|^3) [rad/s]; |a| so that hyperbolae (a < 0) work too."""
    aa = abs(a)
    return math.sqrt(mu / (aa * aa * aa))


@njit(cache=True, nogil=True)
def semi_major_axis_from_period(mu, T):
    """Semi-major axis [km] of the ellipse with period T [s]."""
    return (mu * (T / _TWO_PI) ** 2) ** (1.0 / 3.0)


@njit(cache=True, nogil=True)
def circular_velocity(mu, r):
    """Circular speed sqrt(mu/r) [km/s] at radius r [km]."""
    return math.sqrt(mu / r)


# ------------------------------------------------------------ Keplerian set


@njit(cache=True, nogil=True)
def normalize_kep(kep):
    """Apply the module's singular-case conventions to a Keplerian set (6,).

    The state is unchanged: for an equatorial orbit raan is folded into argp
    (argp += raan cos i / |cos i|), for a circular one argp into nu; angles are
    wrapped to [0, 2 pi).
    """
    out = kep.copy()
    e = kep[1]
    i = kep[2]
    raan = kep[3]
    argp = kep[4]
    nu = kep[5]
    if abs(math.sin(i)) < I_TOL:
        argp = argp + raan if math.cos(i) > 0.0 else argp - raan
        raan = 0.0
    if e < E_TOL:
        nu = nu + argp
        argp = 0.0
    out[3] = wrap_2pi(raan)
    out[4] = wrap_2pi(argp)
    out[5] = wrap_2pi(nu)
    return out


@njit(cache=True, nogil=True)
def kep_to_cart(mu, kep):
    """Cartesian state rv (6,) [km, km/s] from Keplerian elements kep (6,).

    mu [km^3/s^2]; kep = [a km, e, i, raan, argp, nu rad], e != 1.
    """
    a = kep[0]
    e = kep[1]
    p = a * (1.0 - e) * (1.0 + e)
    cn = math.cos(kep[5])
    sn = math.sin(kep[5])
    r = p / (1.0 + e * cn)
    sq = math.sqrt(mu / p)
    # perifocal position and velocity
    xp = r * cn
    yp = r * sn
    vxp = -sq * sn
    vyp = sq * (e + cn)
    cO = math.cos(kep[3])
    sO = math.sin(kep[3])
    cw = math.cos(kep[4])
    sw = math.sin(kep[4])
    ci = math.cos(kep[2])
    si = math.sin(kep[2])
    # first two columns of R3(-raan) R1(-i) R3(-argp)
    p11 = cO * cw - sO * sw * ci
    p21 = sO * cw + cO * sw * ci
    p31 = sw * si
    q11 = -cO * sw - sO * cw * ci
    q21 = -sO * sw + cO * cw * ci
    q31 = cw * si
    rv = np.empty(6)
    rv[0] = p11 * xp + q11 * yp
    rv[1] = p21 * xp + q21 * yp
    rv[2] = p31 * xp + q31 * yp
    rv[3] = p11 * vxp + q11 * vyp
    rv[4] = p21 * vxp + q21 * vyp
    rv[5] = p31 * vxp + q31 * vyp
    return rv


@njit(cache=True, nogil=True)
def cart_to_kep(mu, rv):
    """Keplerian elements kep (6,) from a Cartesian state rv (6,) [km, km/s].

    mu [km^3/s^2]. Elliptic and hyperbolic states (a < 0 for hyperbolae); an
    exactly parabolic state returns a = +inf. Angles come from atan2 of
    projections on an orthonormal in-plane frame, so no acos conditioning
    problem at i ~ 0, i ~ pi or e ~ 0; singular cases follow the module's
    conventions.
    """
    x, y, z = rv[0], rv[1], rv[2]
    vx, vy, vz = rv[3], rv[4], rv[5]
    r = math.sqrt(x * x + y * y + z * z)
    v2 = vx * vx + vy * vy + vz * vz
    rdotv = x * vx + y * vy + z * vz
    hx = y * vz - z * vy
    hy = z * vx - x * vz
    hz = x * vy - y * vx
    hxy = math.sqrt(hx * hx + hy * hy)
    hn = math.sqrt(hxy * hxy + hz * hz)
    inc = math.atan2(hxy, hz)
    alpha = 2.0 / r - v2 / mu
    a = 1.0 / alpha if alpha != 0.0 else math.inf
    # eccentricity vector
    c1 = v2 / mu - 1.0 / r
    c2 = rdotv / mu
    ex = c1 * x - c2 * vx
    ey = c1 * y - c2 * vy
    ez = c1 * z - c2 * vz
    e = math.sqrt(ex * ex + ey * ey + ez * ez)
    # in-plane frame: n = node direction (x axis if equatorial), m = h x n
    equatorial = hxy < I_TOL * hn
    if equatorial:
        raan = 0.0
        # project the x axis into the orbit plane
        nx = 1.0 - hx * hx / (hn * hn)
        ny = -hx * hy / (hn * hn)
        nz = -hx * hz / (hn * hn)
        nn = math.sqrt(nx * nx + ny * ny + nz * nz)
        nx /= nn
        ny /= nn
        nz /= nn
    else:
        raan = math.atan2(hx, -hy)
        nx = -hy / hxy
        ny = hx / hxy
        nz = 0.0
    mx = (hy * nz - hz * ny) / hn
    my = (hz * nx - hx * nz) / hn
    mz = (hx * ny - hy * nx) / hn
    u = math.atan2(x * mx + y * my + z * mz, x * nx + y * ny + z * nz)
    if e < E_TOL:
        argp = 0.0
        nu = u
    else:
        # e cos nu = h^2/(mu r) - 1, e sin nu = h (r.v)/(mu r)
        nu = math.atan2(hn * rdotv / (mu * r), hn * hn / (mu * r) - 1.0)
        argp = u - nu
    kep = np.empty(6)
    kep[0] = a
    kep[1] = e
    kep[2] = inc
    kep[3] = wrap_2pi(raan)
    kep[4] = wrap_2pi(argp)
    kep[5] = wrap_2pi(nu)
    return kep


# ----------------------------------------------------------------- MEE set


@njit(cache=True, nogil=True)
def kep_to_mee(kep):
    """Modified equinoctial elements mee (6,) from Keplerian kep (6,), i < pi."""
    a, e, i, raan, argp, nu = kep[0], kep[1], kep[2], kep[3], kep[4], kep[5]
    lp = raan + argp
    t = math.tan(0.5 * i) if i < math.pi else TAN_HALF_I_MAX
    mee = np.empty(6)
    mee[0] = a * (1.0 - e) * (1.0 + e)
    mee[1] = e * math.cos(lp)
    mee[2] = e * math.sin(lp)
    mee[3] = t * math.cos(raan)
    mee[4] = t * math.sin(raan)
    mee[5] = wrap_2pi(lp + nu)
    return mee


@njit(cache=True, nogil=True)
def mee_to_kep(mee):
    """Keplerian kep (6,) from modified equinoctial mee (6,) (module conventions)."""
    p, f, g, h, k, L = mee[0], mee[1], mee[2], mee[3], mee[4], mee[5]
    e = math.sqrt(f * f + g * g)
    t = math.sqrt(h * h + k * k)
    inc = 2.0 * math.atan(t)
    kep = np.empty(6)
    kep[0] = p / ((1.0 - e) * (1.0 + e)) if e != 1.0 else math.inf
    kep[1] = e
    kep[2] = inc
    raan = math.atan2(k, h)
    lp = math.atan2(g, f)
    kep[3] = raan
    kep[4] = lp - raan
    kep[5] = L - lp
    return normalize_kep(kep)


@njit(cache=True, nogil=True)
def mee_to_cart(mu, mee):
    """Cartesian rv (6,) [km, km/s] from modified equinoctial mee (6,), mu [km^3/s^2]."""
    p, f, g, h, k, L = mee[0], mee[1], mee[2], mee[3], mee[4], mee[5]
    cL = math.cos(L)
    sL = math.sin(L)
    al2 = h * h - k * k
    s2 = 1.0 + h * h + k * k
    w = 1.0 + f * cL + g * sL
    r = p / w
    hk2 = 2.0 * h * k
    sq = math.sqrt(mu / p) / s2
    rv = np.empty(6)
    rv[0] = r / s2 * (cL + al2 * cL + hk2 * sL)
    rv[1] = r / s2 * (sL - al2 * sL + hk2 * cL)
    rv[2] = 2.0 * r / s2 * (h * sL - k * cL)
    rv[3] = -sq * (sL + al2 * sL - hk2 * cL + g - f * hk2 + al2 * g)
    rv[4] = -sq * (-cL + al2 * cL + hk2 * sL - f + g * hk2 + al2 * f)
    rv[5] = 2.0 * sq * (h * cL + k * sL + f * h + g * k)
    return rv


@njit(cache=True, nogil=True)
def cart_to_mee(mu, rv):
    """Modified equinoctial mee (6,) from Cartesian rv (6,) [km, km/s], mu [km^3/s^2].

    Computed without passing through Keplerian elements, so e = 0 and i = 0 are
    regular. tan(i/2) uses sin i/(1 + cos i) for a prograde orbit and
    (1 - cos i)/sin i for a retrograde one, keeping full relative precision
    up to i = pi - 1e-8 rad.
    """
    x, y, z = rv[0], rv[1], rv[2]
    vx, vy, vz = rv[3], rv[4], rv[5]
    r = math.sqrt(x * x + y * y + z * z)
    rdotv = x * vx + y * vy + z * vz
    v2 = vx * vx + vy * vy + vz * vz
    hx = y * vz - z * vy
    hy = z * vx - x * vz
    hz = x * vy - y * vx
    hn = math.sqrt(hx * hx + hy * hy + hz * hz)
    ux = hx / hn
    uy = hy / hn
    uz = hz / hn
    sxy2 = ux * ux + uy * uy
    if uz >= 0.0:
        h = -uy / (1.0 + uz)
        k = ux / (1.0 + uz)
    elif sxy2 > 0.0:
        h = -uy * (1.0 - uz) / sxy2
        k = ux * (1.0 - uz) / sxy2
    else:
        h = TAN_HALF_I_MAX
        k = 0.0
    s2 = 1.0 + h * h + k * k
    fx = (1.0 - k * k + h * h) / s2
    fy = 2.0 * h * k / s2
    fz = -2.0 * k / s2
    gx = 2.0 * h * k / s2
    gy = (1.0 + k * k - h * h) / s2
    gz = 2.0 * h / s2
    c1 = v2 / mu - 1.0 / r
    c2 = rdotv / mu
    ex = c1 * x - c2 * vx
    ey = c1 * y - c2 * vy
    ez = c1 * z - c2 * vz
    mee = np.empty(6)
    mee[0] = hn * hn / mu
    mee[1] = ex * fx + ey * fy + ez * fz
    mee[2] = ex * gx + ey * gy + ez * gz
    mee[3] = h
    mee[4] = k
    mee[5] = wrap_2pi(math.atan2(x * gx + y * gy + z * gz, x * fx + y * fy + z * fz))
    return mee


# -------------------------------------------------------------- batch forms


@njit(cache=True, nogil=True)
def kep_to_cart_batch(mu, kep):
    """Row-wise :func:`kep_to_cart`: kep (n, 6) -> rv (n, 6)."""
    out = np.empty((kep.shape[0], 6))
    for j in range(kep.shape[0]):
        out[j] = kep_to_cart(mu, kep[j])
    return out


@njit(cache=True, nogil=True)
def cart_to_kep_batch(mu, rv):
    """Row-wise :func:`cart_to_kep`: rv (n, 6) -> kep (n, 6)."""
    out = np.empty((rv.shape[0], 6))
    for j in range(rv.shape[0]):
        out[j] = cart_to_kep(mu, rv[j])
    return out


@njit(cache=True, nogil=True)
def kep_to_mee_batch(kep):
    """Row-wise :func:`kep_to_mee`: kep (n, 6) -> mee (n, 6)."""
    out = np.empty((kep.shape[0], 6))
    for j in range(kep.shape[0]):
        out[j] = kep_to_mee(kep[j])
    return out


@njit(cache=True, nogil=True)
def mee_to_kep_batch(mee):
    """Row-wise :func:`mee_to_kep`: mee (n, 6) -> kep (n, 6)."""
    out = np.empty((mee.shape[0], 6))
    for j in range(mee.shape[0]):
        out[j] = mee_to_kep(mee[j])
    return out


@njit(cache=True, nogil=True)
def mee_to_cart_batch(mu, mee):
    """Row-wise :func:`mee_to_cart`: mee (n, 6) -> rv (n, 6)."""
    out = np.empty((mee.shape[0], 6))
    for j in range(mee.shape[0]):
        out[j] = mee_to_cart(mu, mee[j])
    return out


@njit(cache=True, nogil=True)
def cart_to_mee_batch(mu, rv):
    """Row-wise :func:`cart_to_mee`: rv (n, 6) -> mee (n, 6)."""
    out = np.empty((rv.shape[0], 6))
    for j in range(rv.shape[0]):
        out[j] = cart_to_mee(mu, rv[j])
    return out
