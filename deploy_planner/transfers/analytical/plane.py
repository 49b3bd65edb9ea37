"""Pure plane changes of circular orbits by out-of-plane thrust (seed 003 sections 2.4, 2.5).

i-only (eq. 2.84): beta = sgn(cos u) sgn(i_f - i0) pi/2, di/dt = (2/pi) sqrt(a/mu) eps,
delta-v = (pi/2) v |i_f - i0|.
raan-only (eq. 2.88): beta = sgn(sin u) sgn(raan_f - raan0) pi/2,
draan/dt = (2/pi) sqrt(a/mu) eps / sin i, delta-v = (pi/2) v sin i |raan_f - raan0|.
a, e (= 0) and the other plane element keep their values on average. Units: km, s, rad, km/s^2.
"""
import math

from numba import njit


@njit(cache=True, nogil=True)
def inc_rate(mu, a, eps):
    """|di/dt| [rad/s] of the i-only law on a circular orbit (eq. 2.85)."""
    return 2.0 / math.pi * math.sqrt(a / mu) * eps


@njit(cache=True, nogil=True)
def inc_transfer(mu, a, i0, i_f, eps):
    """(delta-v [km/s], ToF [s]) of the i-only law (eq. 2.87)."""
    tof = abs(i_f - i0) / inc_rate(mu, a, eps)
    return eps * tof, tof


@njit(cache=True, nogil=True)
def inc_at(mu, a, i0, i_f, eps, t):
    """Inclination i(t) [rad] (eq. 2.86), t [s] clipped to [0, ToF]."""
    tof = inc_transfer(mu, a, i0, i_f, eps)[1]
    s = 1.0 if i_f >= i0 else -1.0
    return i0 + s * inc_rate(mu, a, eps) * min(max(t, 0.0), tof)


@njit(cache=True, nogil=True)
def inc_yaw(u, increase):
    """Elevation beta [rad] of the i-only law at argument of latitude u [rad] (eq. 2.84)."""
    s = 1.0 if math.cos(u) >= 0.0 else -1.0
    return s * (0.5 * math.pi if increase else -0.5 * math.pi)


@njit(cache=True, nogil=True)
def raan_rate(mu, a, i, eps):
    """|draan/dt| [rad/s] of the raan-only law on a circular orbit (eq. 2.89); 0 < i < pi."""
    return 2.0 / math.pi * math.sqrt(a / mu) * eps / math.sin(i)


@njit(cache=True, nogil=True)
def raan_transfer(mu, a, i, raan0, raan_f, eps):
    """(delta-v [km/s], ToF [s]) of the raan-only law (eq. 2.91); raan_f - raan0 used as given."""
    tof = abs(raan_f - raan0) / raan_rate(mu, a, i, eps)
    return eps * tof, tof


@njit(cache=True, nogil=True)
def raan_at(mu, a, i, raan0, raan_f, eps, t):
    """raan(t) [rad] (eq. 2.90), t [s] clipped to [0, ToF]."""
    tof = raan_transfer(mu, a, i, raan0, raan_f, eps)[1]
    s = 1.0 if raan_f >= raan0 else -1.0
    return raan0 + s * raan_rate(mu, a, i, eps) * min(max(t, 0.0), tof)


@njit(cache=True, nogil=True)
def raan_yaw(u, increase):
    """Elevation beta [rad] of the raan-only law at argument of latitude u [rad] (eq. 2.88)."""
    s = 1.0 if math.sin(u) >= 0.0 else -1.0
    return s * (0.5 * math.pi if increase else -0.5 * math.pi)
