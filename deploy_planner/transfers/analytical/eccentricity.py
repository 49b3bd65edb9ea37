"""Laws that change the eccentricity at constant semi-major axis and argument of periapsis, and
Pollard's combined e + i law (section 2.3.3, pollard_ei_*)
(seed 003 section 2.3.2): Pollard (thrust perpendicular to the major axis, eq. 2.62) and Burt
(tangential thrust reversed at the minor-axis crossings, eq. 2.67).

Both give de/dt = k sqrt(1 - e^2), hence e(t) = sin(arcsin e0 +/- k t) (the seed's eqs. 2.65 and
2.70 print e0 + sin(k t), which is wrong; see docs/analytical_laws.md), with
k = (3/2) sqrt(a/mu) eps (Pollard) and k = (4/pi) sqrt(a/mu) eps (Burt).
Units: km, s, rad, km/s^2; 0 <= e < 1.
"""
import math

from numba import njit

POLLARD = 0
BURT = 1


@njit(cache=True, nogil=True)
def ecc_law_k(mu, a, eps, law):
    """Rate constant k [1/s] with de/dt = k sqrt(1 - e^2); law POLLARD (0) or BURT (1)."""
    c = 1.5 if law == POLLARD else 4.0 / math.pi
    return c * math.sqrt(a / mu) * eps


@njit(cache=True, nogil=True)
def ecc_rate(mu, a, e, eps, law):
    """Secular de/dt [1/s] while increasing e (eqs. 2.64, 2.69); da/dt = dargp/dt = 0."""
    return ecc_law_k(mu, a, eps, law) * math.sqrt(1.0 - e * e)


@njit(cache=True, nogil=True)
def ecc_transfer(mu, a, e0, ef, eps, law):
    """(delta-v [km/s], ToF [s]) from e0 to ef (eqs. 2.66, 2.71): delta-v = eps ToF =
    |arcsin ef - arcsin e0| * eps / k, i.e. (2/3) sqrt(mu/a) |.| (Pollard), (pi/4) sqrt(mu/a) |.| (Burt)."""
    k = ecc_law_k(mu, a, eps, law)
    tof = abs(math.asin(ef) - math.asin(e0)) / k
    return eps * tof, tof


@njit(cache=True, nogil=True)
def ecc_at(mu, a, e0, ef, eps, law, t):
    """Eccentricity e(t) [-] of the transfer e0 -> ef at t [s] (t clipped to [0, ToF])."""
    tof = ecc_transfer(mu, a, e0, ef, eps, law)[1]
    tt = min(max(t, 0.0), tof)
    s = 1.0 if ef >= e0 else -1.0
    return math.sin(math.asin(e0) + s * ecc_law_k(mu, a, eps, law) * tt)


@njit(cache=True, nogil=True)
def pollard_e_angles(nu, increase):
    """Pollard law (eq. 2.62): alpha = nu (increase e) or pi + nu (decrease), beta = 0 [rad].

    The thrust is fixed in inertial space, along the perifocal +y (semi-latus rectum) direction.
    """
    if increase:
        return nu, 0.0
    return nu + math.pi, 0.0


@njit(cache=True, nogil=True)
def burt_e_angles(ecc_anomaly, increase):
    """Burt law (eq. 2.67): alpha = 0 for cos E > 0, pi for cos E < 0 (increase e; reversed to
    decrease), beta = 0 [rad]."""
    fwd = math.cos(ecc_anomaly) >= 0.0
    if fwd == increase:
        return 0.0, 0.0
    return math.pi, 0.0


# ------------------------------------------------------------- Pollard combined e + i (2.3.3)

@njit(cache=True, nogil=True)
def _g_ei(e):
    """G(e) = ln((1 + e)/(1 - e)) - e, the integral of (1 + e^2)/(1 - e^2) [-]."""
    return math.log((1.0 + e) / (1.0 - e)) - e


@njit(cache=True, nogil=True)
def pollard_ei_beta(e0, ef, i0, i_f, argp):
    """Constant yaw beta [rad] of Pollard's e + i law (eq. 2.77, corrected), |beta| < pi/2.

    tan beta = (3 pi/4) (i_f - i0) / (cos(argp) |G(ef) - G(e0)|), G(e) = ln((1+e)/(1-e)) - e.
    Needs ef != e0 and argp = 0 or pi (the law keeps argp only there, eq. 2.73).
    """
    return math.atan(0.75 * math.pi * (i_f - i0) / (math.cos(argp) * abs(_g_ei(ef) - _g_ei(e0))))


@njit(cache=True, nogil=True)
def pollard_ei_rates(mu, a, e, i, argp, eps, beta, increase_e):
    """Secular (de/dt, di/dt, dargp/dt) [1/s, rad/s, rad/s] of Pollard's e + i law (eqs. 2.73, 2.75).

    de/dt = +/-(3/2) eps cos(beta) sqrt(p/mu);
    di/dt = (2/pi) eps sin(beta) sqrt(a/mu) cos(argp) (1 + e^2)/sqrt(1 - e^2);
    dargp/dt = -(2/pi) eps sin(beta) sqrt(a/mu) cot(i) sin(argp) (1 + e^2)/sqrt(1 - e^2)
    (the seed's eq. 2.73 lacks the factor eps); da/dt = draan/dt = 0.
    """
    s = 1.0 if increase_e else -1.0
    q = 2.0 / math.pi * eps * math.sin(beta) * math.sqrt(a / mu) * (1.0 + e * e) / math.sqrt(1.0 - e * e)
    de = s * 1.5 * eps * math.cos(beta) * math.sqrt(a * (1.0 - e * e) / mu)
    return de, q * math.cos(argp), -q * math.sin(argp) / math.tan(i)


@njit(cache=True, nogil=True)
def pollard_ei_transfer(mu, a, e0, ef, i0, i_f, argp, eps):
    """(delta-v [km/s], ToF [s], beta [rad]) of Pollard's e + i law (eq. 2.81):
    delta-v = (2/3) sqrt(mu/a) |arcsin ef - arcsin e0| / cos(beta)."""
    beta = pollard_ei_beta(e0, ef, i0, i_f, argp)
    dv = 2.0 / 3.0 * math.sqrt(mu / a) * abs(math.asin(ef) - math.asin(e0)) / math.cos(beta)
    return dv, dv / eps, beta


@njit(cache=True, nogil=True)
def pollard_ei_state(mu, a, e0, ef, i0, i_f, argp, eps, t):
    """(e(t), i(t)) [-, rad] of Pollard's e + i law at t [s] (eq. 2.78 and the integral of 2.76).

    e(t) = sin(arcsin e0 +/- (3/2) cos(beta) sqrt(a/mu) eps t);
    i(t) = i0 + (4/(3 pi)) tan(beta) cos(argp) |G(e(t)) - G(e0)|, equivalent to eq. 2.79.
    """
    dv, tof, beta = pollard_ei_transfer(mu, a, e0, ef, i0, i_f, argp, eps)
    tt = min(max(t, 0.0), tof)
    s = 1.0 if ef >= e0 else -1.0
    e = math.sin(math.asin(e0) + s * 1.5 * math.cos(beta) * math.sqrt(a / mu) * eps * tt)
    i = i0 + 4.0 / (3.0 * math.pi) * math.tan(beta) * math.cos(argp) * abs(_g_ei(e) - _g_ei(e0))
    return e, i


@njit(cache=True, nogil=True)
def pollard_ei_angles(nu, ecc_anomaly, beta, increase_e):
    """(alpha, beta) [rad] of Pollard's e + i law (eq. 2.72): alpha as Pollard's e law, the yaw
    +beta where cos E > 0 and -beta where cos E < 0 (beta from pollard_ei_beta, signed)."""
    b = beta if math.cos(ecc_anomaly) >= 0.0 else -beta
    return (nu if increase_e else nu + math.pi), b
