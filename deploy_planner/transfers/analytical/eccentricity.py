"""Laws that change the eccentricity at constant semi-major axis and argument of periapsis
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
