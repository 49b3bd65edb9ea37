"""Low-precision Sun ephemeris and local time of the ascending node (LTAN).

Sun: the Astronomical Almanac low-precision formulae as given by Vallado
(Fundamentals of Astrodynamics and Applications, Algorithm 29 "SUN"),
about 0.01 deg over 1950-2050, geocentric, mean equator and equinox of date
(MOD); aberration is inside the mean-longitude constant, nutation is not
applied. T_TDB is approximated by T_UT1 = T_UTC (the ~70 s difference moves
the Sun by 3e-3 deg).

LTAN is a *mean* local solar time, the convention of mission specifications
(e.g. Sentinel "LTAN 18:00"): the local mean solar time at the node longitude,
LTAN = UT + lambda_node / 15 deg/h, with raan = GMST + lambda_node, i.e.

    raan = alpha_mean_sun + (LTAN - 12 h) * 15 deg/h,
    alpha_mean_sun = GMST - (UT - 12 h) * 15 deg/h.

The apparent Sun (``sun_right_ascension``) differs from the mean Sun by the
equation of time, EoT = (alpha_mean_sun - alpha_sun) / 15 deg/h, within
-14.3 to +16.5 min over the year: an orbit with mean LTAN 12:00 has its node
up to ~4.1 deg away from the apparent Sun's right ascension.
"""
import math

import numpy as np
from numba import njit

from .constants import AU, JD_J2000
from .elements import wrap_2pi
from .epochs import gmst

_DEG = math.pi / 180.0
_RAD_PER_HOUR = math.pi / 12.0


@njit(cache=True, nogil=True)
def _sun_ecliptic(jd):
    """(ecliptic longitude [rad], distance [AU], obliquity [rad]) of the Sun at jd."""
    t = (jd - JD_J2000) / 36525.0
    lam_m = 280.460 + 36000.771 * t
    m = (357.5291092 + 35999.05034 * t) * _DEG
    lam = (lam_m + 1.914666471 * math.sin(m) + 0.019994643 * math.sin(2.0 * m)) * _DEG
    r = 1.000140612 - 0.016708617 * math.cos(m) - 0.000139589 * math.cos(2.0 * m)
    eps = (23.439291 - 0.0130042 * t) * _DEG
    return lam, r, eps


@njit(cache=True, nogil=True)
def sun_position(jd):
    """Geocentric Sun position (3,) [km], mean equator and equinox of date, at Julian date jd."""
    lam, r, eps = _sun_ecliptic(jd)
    rk = r * AU
    out = np.empty(3)
    out[0] = rk * math.cos(lam)
    out[1] = rk * math.cos(eps) * math.sin(lam)
    out[2] = rk * math.sin(eps) * math.sin(lam)
    return out


@njit(cache=True, nogil=True)
def sun_direction(jd):
    """Unit vector (3,) from the Earth's centre towards the Sun at Julian date jd."""
    lam, r, eps = _sun_ecliptic(jd)
    out = np.empty(3)
    out[0] = math.cos(lam)
    out[1] = math.cos(eps) * math.sin(lam)
    out[2] = math.sin(eps) * math.sin(lam)
    return out


@njit(cache=True, nogil=True)
def sun_right_ascension(jd):
    """Right ascension [rad] in [0, 2 pi) of the (apparent, low-precision) Sun at jd."""
    lam, r, eps = _sun_ecliptic(jd)
    return wrap_2pi(math.atan2(math.cos(eps) * math.sin(lam), math.cos(lam)))


@njit(cache=True, nogil=True)
def mean_sun_right_ascension(jd):
    """Right ascension [rad] in [0, 2 pi) of the mean Sun: GMST - (UT - 12 h) 15 deg/h."""
    ut_hours = 24.0 * ((jd - 0.5) - math.floor(jd - 0.5))
    return wrap_2pi(gmst(jd) - (ut_hours - 12.0) * _RAD_PER_HOUR)


@njit(cache=True, nogil=True)
def equation_of_time(jd):
    """Equation of time [min]: apparent minus mean solar time, (alpha_mean - alpha_sun)/15 deg/h."""
    d = mean_sun_right_ascension(jd) - sun_right_ascension(jd)
    d = wrap_2pi(d + math.pi) - math.pi
    return d / _RAD_PER_HOUR * 60.0


@njit(cache=True, nogil=True)
def ltan_to_raan(ltan_hours, jd):
    """RAAN [rad] in [0, 2 pi) of the plane whose mean LTAN is ltan_hours [h] at jd."""
    return wrap_2pi(mean_sun_right_ascension(jd) + (ltan_hours - 12.0) * _RAD_PER_HOUR)


@njit(cache=True, nogil=True)
def raan_to_ltan(raan, jd):
    """Mean LTAN [h] in [0, 24) of a plane with RAAN raan [rad] at Julian date jd."""
    h = wrap_2pi(raan - mean_sun_right_ascension(jd) + math.pi) / _RAD_PER_HOUR
    return h if h < 24.0 else 0.0
