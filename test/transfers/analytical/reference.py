"""Independent numerical references for the analytical low-thrust laws.

Nothing here imports ``deploy_planner``: the element rates are the textbook Gauss equations
(Battin eq. 10.41), themselves checked against a finite-difference Jacobian of a plain
Cartesian -> Keplerian conversion (so a typo in a printed Gauss equation cannot leak in); orbit averages from ``scipy.integrate.quad_vec`` over the eccentric anomaly, and
trajectories from ``scipy.integrate.solve_ivp`` on the Cartesian two-body dynamics plus the
thrust acceleration.

Units: km, s, rad, km/s^2. Thrust laws are callables ``law(kep) -> (u_R, u_T, u_N)`` in the
RTN frame, where ``kep = [a, e, i, raan, argp, nu]``.
"""
import numpy as np
from scipy.integrate import quad_vec, solve_ivp

TWO_PI = 2.0 * np.pi


def kep2rv(kep, mu):
    a, e, i, raan, argp, nu = kep
    p = a * (1.0 - e * e)
    r = p / (1.0 + e * np.cos(nu))
    r_pf = np.array([r * np.cos(nu), r * np.sin(nu), 0.0])
    v_pf = np.sqrt(mu / p) * np.array([-np.sin(nu), e + np.cos(nu), 0.0])
    cO, sO, ci, si, cw, sw = np.cos(raan), np.sin(raan), np.cos(i), np.sin(i), np.cos(argp), np.sin(argp)
    q = np.array([
        [cO * cw - sO * sw * ci, -cO * sw - sO * cw * ci, sO * si],
        [sO * cw + cO * sw * ci, -sO * sw + cO * cw * ci, -cO * si],
        [sw * si, cw * si, ci],
    ])
    return np.concatenate((q @ r_pf, q @ v_pf))


def rv2kep(rv, mu):
    """Keplerian elements; for e = 0 the periapsis is put at the node (argp = 0, nu = u)."""
    r, v = rv[:3], rv[3:]
    rn = np.linalg.norm(r)
    h = np.cross(r, v)
    hn = np.linalg.norm(h)
    i = np.arccos(np.clip(h[2] / hn, -1.0, 1.0))
    n = np.cross([0.0, 0.0, 1.0], h)
    nn = np.linalg.norm(n)
    evec = np.cross(v, h) / mu - r / rn
    e = np.linalg.norm(evec)
    a = 1.0 / (2.0 / rn - v @ v / mu)
    raan = np.arctan2(n[1], n[0]) % TWO_PI
    nhat = n / nn
    mhat = np.cross(h / hn, nhat)
    u = np.arctan2(r @ mhat, r @ nhat) % TWO_PI
    if e < 1e-12:
        return np.array([a, e, i, raan, 0.0, u])
    argp = np.arctan2(evec @ mhat, evec @ nhat) % TWO_PI
    return np.array([a, e, i, raan, argp, (u - argp) % TWO_PI])


def rtn_basis(rv):
    r, v = rv[:3], rv[3:]
    rh = r / np.linalg.norm(r)
    nh = np.cross(r, v)
    nh /= np.linalg.norm(nh)
    return rh, np.cross(nh, rh), nh


def _wrap(x):
    return (x + np.pi) % TWO_PI - np.pi


def element_rates(kep, mu, u_rtn, step=1e-7):
    """d(a, e, i, raan, argp)/dt [km/s, 1/s, rad/s x3] under the RTN acceleration u_rtn [km/s^2].

    Central difference of rv2kep with respect to the velocity along the (unit) thrust direction.
    """
    u_rtn = np.asarray(u_rtn, dtype=float)
    mag = np.linalg.norm(u_rtn)
    if mag == 0.0:
        return np.zeros(5)
    rv = kep2rv(kep, mu)
    rh, th, nh = rtn_basis(rv)
    d = (u_rtn[0] * rh + u_rtn[1] * th + u_rtn[2] * nh) / mag
    dv = step * np.sqrt(mu / kep[0])
    kp = rv2kep(np.concatenate((rv[:3], rv[3:] + dv * d)), mu)
    km = rv2kep(np.concatenate((rv[:3], rv[3:] - dv * d)), mu)
    diff = kp[:5] - km[:5]
    diff[3:] = _wrap(diff[3:])
    return diff / (2.0 * dv) * mag


def gauss_rates(kep, mu, u_rtn):
    """Textbook Gauss equations (Battin 10.41), for cross-checking element_rates."""
    a, e, i, raan, argp, nu = kep
    uR, uT, uN = u_rtn
    p = a * (1 - e * e)
    h = np.sqrt(mu * p)
    r = p / (1 + e * np.cos(nu))
    u = argp + nu
    da = 2 * a * a / h * (e * np.sin(nu) * uR + p / r * uT)
    de = (p * np.sin(nu) * uR + ((p + r) * np.cos(nu) + r * e) * uT) / h
    di = r * np.cos(u) / h * uN
    dO = r * np.sin(u) / (h * np.sin(i)) * uN
    dw = (-p * np.cos(nu) * uR + (p + r) * np.sin(nu) * uT) / (h * e) - r * np.sin(u) * np.cos(i) / (h * np.sin(i)) * uN
    return np.array([da, de, di, dO, dw])


def nu_from_E(E, e):
    return 2.0 * np.arctan2(np.sqrt(1 + e) * np.sin(E / 2), np.sqrt(1 - e) * np.cos(E / 2))


def E_from_nu(nu, e):
    return 2.0 * np.arctan2(np.sqrt(1 - e) * np.sin(nu / 2), np.sqrt(1 + e) * np.cos(nu / 2))


def orbit_average(kep, mu, law, breaks_E=(), rates=None):
    """Time average over one revolution of d(a, e, i, raan, argp)/dt at frozen elements.

    law(kep_with_nu) -> u_rtn. Integration variable is the eccentric anomaly E in [0, 2 pi]
    (dt = (1 - e cos E) dE / n); breaks_E lists the switching points of the law. ``rates``
    defaults to the textbook Gauss equations (smooth, so quad converges to 1e-10); the
    finite-difference Jacobian (element_rates) is the independent check of those equations.
    """
    rates = gauss_rates if rates is None else rates
    e = kep[1]
    scale = np.array([1.0 / kep[0], 1.0, 1.0, 1.0, 1.0])  # comparable magnitudes for the error norm
    pts = sorted({float(b) % TWO_PI for b in breaks_E} | {0.0, TWO_PI})

    def f(E):
        kk = np.array(kep, dtype=float)
        kk[5] = nu_from_E(E, e)
        return rates(kk, mu, law(kk)) * scale * (1 - e * np.cos(E))

    out = np.zeros(5)
    for lo, hi in zip(pts[:-1], pts[1:]):
        if hi > lo:
            out += quad_vec(f, lo, hi, epsabs=1e-20, epsrel=1e-10, norm="max", limit=200)[0]
    return out / (TWO_PI * scale)


def integrate_cartesian(kep0, mu, law, t_end, rtol=1e-10, atol=1e-9, max_step=np.inf, events=None,
                        dense_output=False):
    """Integrate r'' = -mu r / r^3 + u(law) with DOP853; returns the solve_ivp result.

    law(kep) -> u_rtn, evaluated on the osculating elements of the current state, so any
    switching rule of the law is applied exactly as written.
    """
    def rhs(t, y):
        r = y[:3]
        rn = np.linalg.norm(r)
        kep = rv2kep(y, mu)
        uR, uT, uN = law(kep)
        rh, th, nh = rtn_basis(y)
        acc = -mu * r / rn ** 3 + uR * rh + uT * th + uN * nh
        return np.concatenate((y[3:], acc))

    return solve_ivp(rhs, (0.0, t_end), kep2rv(kep0, mu), method="DOP853", rtol=rtol, atol=atol,
                     max_step=max_step, events=events, dense_output=dense_output)
