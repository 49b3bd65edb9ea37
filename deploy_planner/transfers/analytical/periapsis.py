"""Laws that rotate the line of apsides at constant a and e (seed 003 section 2.6.2).

TRANSVERSE (Burt 1, eq. 2.96): u_T = +/-eps, sign of sin E (reversed at the major-axis crossings),
    dargp/dt = (2/pi) sqrt(a/mu) (2 - e^2)/e eps,  delta-v = (pi/2) sqrt(mu/a) e/(2 - e^2) |dw|;
RADIAL (Burt 2, eq. 2.101): u_R = +/-eps constant,
    dargp/dt = sqrt(p/mu) eps,                      delta-v = sqrt(mu/p) |dw|;
PARALLEL (Pollard, eq. 2.105): thrust fixed along the major axis (towards apoapsis to increase w),
    dargp/dt = (3/(2e)) sqrt(p/mu) eps,             delta-v = (2e/3) sqrt(mu/p) |dw|.
All in-plane (beta = 0), so i and raan do not change. Units: km, s, rad, km/s^2; 0 < e < 1.
"""
import math

from numba import njit

TRANSVERSE = 0
RADIAL = 1
PARALLEL = 2


@njit(cache=True, nogil=True)
def argp_rate(mu, a, e, eps, law):
    """Secular dargp/dt [rad/s] while increasing argp (eqs. 2.98, 2.102, 2.108)."""
    p = a * (1.0 - e * e)
    if law == TRANSVERSE:
        return 2.0 / math.pi * math.sqrt(a / mu) * (2.0 - e * e) / e * eps
    if law == RADIAL:
        return math.sqrt(p / mu) * eps
    return 1.5 / e * math.sqrt(p / mu) * eps


@njit(cache=True, nogil=True)
def argp_transfer(mu, a, e, argp0, argp_f, eps, law):
    """(delta-v [km/s], ToF [s]) from argp0 to argp_f [rad] (eqs. 2.100, 2.104, 2.110)."""
    tof = abs(argp_f - argp0) / argp_rate(mu, a, e, eps, law)
    return eps * tof, tof


@njit(cache=True, nogil=True)
def argp_at(mu, a, e, argp0, argp_f, eps, law, t):
    """argp(t) [rad] (eqs. 2.99, 2.103, 2.109), t [s] clipped to [0, ToF]."""
    tof = argp_transfer(mu, a, e, argp0, argp_f, eps, law)[1]
    s = 1.0 if argp_f >= argp0 else -1.0
    return argp0 + s * argp_rate(mu, a, e, eps, law) * min(max(t, 0.0), tof)


@njit(cache=True, nogil=True)
def argp_direction(e, nu, law, increase):
    """Unit thrust direction (u_R, u_T, u_N)/eps [-] of the law at true anomaly nu [rad]."""
    s = 1.0 if increase else -1.0
    if law == TRANSVERSE:
        return 0.0, (s if math.sin(nu) >= 0.0 else -s), 0.0
    if law == RADIAL:
        return s, 0.0, 0.0
    return -s * math.cos(nu), s * math.sin(nu), 0.0
