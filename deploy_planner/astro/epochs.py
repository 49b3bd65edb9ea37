"""Epochs: UTC ISO-8601 strings <-> Julian dates, MJD, Greenwich mean sidereal time.

Inside the kernels an epoch is a Julian date (float). UTC is treated as a
uniform time scale (no leap seconds; ``23:59:60`` is rejected) and UT1 = UTC
for sidereal time (|UT1 - UTC| < 0.9 s, i.e. < 4e-3 deg of Earth rotation).
A float JD resolves about 40 microseconds near the present epoch, so the ISO
form carries milliseconds and round trips exactly at that resolution.
"""
import math
from datetime import datetime, timedelta, timezone

from numba import njit

from .constants import JD_J2000, MJD_OFFSET

_JD_UNIX_EPOCH = 2440587.5  # 1970-01-01T00:00:00Z
_UNIX_EPOCH = datetime(1970, 1, 1, tzinfo=timezone.utc)
_MS_PER_DAY = 86400000


def iso_to_jd(text):
    """Julian date of a UTC ISO-8601 epoch such as ``"2026-01-01T00:00:00Z"``.

    Accepts fractional seconds, a ``Z`` or numeric offset (converted to UTC),
    or no zone (read as UTC), and a bare date (midnight). Raises ValueError.
    """
    s = text.strip()
    if s.endswith(("Z", "z")):
        s = s[:-1] + "+00:00"
    try:
        t = datetime.fromisoformat(s)
    except ValueError:
        raise ValueError(f"not an ISO-8601 UTC epoch: {text!r}") from None
    if t.tzinfo is None:
        t = t.replace(tzinfo=timezone.utc)
    d = t - _UNIX_EPOCH
    return _JD_UNIX_EPOCH + d.days + (d.seconds + d.microseconds * 1e-6) / 86400.0


def jd_to_iso(jd):
    """UTC ISO-8601 string ``YYYY-MM-DDTHH:MM:SS.sssZ`` of a Julian date (rounded to 1 ms)."""
    if not math.isfinite(jd):
        raise ValueError(f"Julian date must be finite, got {jd!r}")
    days = math.floor(jd - _JD_UNIX_EPOCH)
    ms = round((jd - _JD_UNIX_EPOCH - days) * _MS_PER_DAY)
    t = _UNIX_EPOCH + timedelta(days=int(days), milliseconds=int(ms))
    return t.strftime("%Y-%m-%dT%H:%M:%S.") + f"{t.microsecond // 1000:03d}Z"


def jd_to_mjd(jd):
    """Modified Julian date of a Julian date [d]."""
    return jd - MJD_OFFSET


def mjd_to_jd(mjd):
    """Julian date of a modified Julian date [d]."""
    return mjd + MJD_OFFSET


@njit(cache=True, nogil=True)
def gmst(jd):
    """Greenwich mean sidereal time [rad] in [0, 2 pi) at Julian date jd (UT1 ~ UTC).

    IAU 1982 (Vallado, Fundamentals of Astrodynamics, eq. 3-47):
    GMST = 67310.54841 s + (876600 h + 8640184.812866 s) T + 0.093104 s T^2
    - 6.2e-6 s T^3, T in Julian centuries of UT1 from J2000.
    """
    t = (jd - JD_J2000) / 36525.0
    sec = 67310.54841 + (876600.0 * 3600.0 + 8640184.812866) * t + (0.093104 - 6.2e-6 * t) * t * t
    sec = sec - 86400.0 * math.floor(sec / 86400.0)
    return sec / 86400.0 * 2.0 * math.pi
