"""UTC epochs: ISO-8601 text (the domain's and the files' form) <-> ``Epoch`` {sec, nanosec}.

``sec`` counts POSIX seconds (no leap seconds) from 1970-01-01T00:00:00Z and may be negative;
``nanosec`` is in [0, 1e9). The text written back is UTC with a ``Z`` and the fraction of a
second in milliseconds, as the planner writes its epochs (``deploy_planner.astro.epochs.
jd_to_iso``), or in micro- or nanoseconds when the instant needs them:
``2026-01-01T02:00:00+02:00`` comes back as ``2026-01-01T00:00:00.000Z``, the same instant.
"""
from __future__ import annotations

import datetime as _dt
from typing import Tuple

from .._common import EPOCH_FORMAT

_UNIX_ORDINAL = _dt.date(1970, 1, 1).toordinal()
_DAY = 86400
NANO = 1_000_000_000


def iso_to_sec_nsec(text: str) -> Tuple[int, int]:
    """(sec, nanosec) of an RFC 3339 date-time (ValueError if it is not one)."""
    if not isinstance(text, str) or EPOCH_FORMAT.fullmatch(text) is None:
        raise ValueError(f"not an RFC 3339 date-time: {str(text)[:48]!r}")
    date = _dt.date(int(text[0:4]), int(text[5:7]), int(text[8:10]))
    h, m, s = int(text[11:13]), int(text[14:16]), int(text[17:19])
    if h > 23 or m > 59 or s > 59:
        raise ValueError(f"time of day out of range: {text!r}")
    rest = text[19:]
    nsec = 0
    if rest.startswith("."):
        n = len(rest) - len(rest[1:].lstrip("0123456789"))  # "." and the digits
        nsec = int(rest[1:n].ljust(9, "0"))
        rest = rest[n:]
    offset = 0
    if rest != "Z":
        sign = 1 if rest[0] == "+" else -1
        oh, om = int(rest[1:3]), int(rest[4:6])
        if oh > 23 or om > 59:
            raise ValueError(f"UTC offset out of range: {text!r}")
        offset = sign * (oh * 3600 + om * 60)
    sec = (date.toordinal() - _UNIX_ORDINAL) * _DAY + h * 3600 + m * 60 + s - offset
    return sec, nsec


def sec_nsec_to_iso(sec: int, nsec: int) -> str:
    """UTC ISO-8601 text of (sec, nanosec) (ValueError for nanosec outside [0, 1e9) or a date
    outside years 1..9999)."""
    sec, nsec = int(sec), int(nsec)
    if not 0 <= nsec < NANO:
        raise ValueError(f"nanosec must be in [0, 1e9), got {nsec}")
    days, sod = divmod(sec, _DAY)
    ordinal = _UNIX_ORDINAL + days
    if not 1 <= ordinal <= _dt.date.max.toordinal():
        raise ValueError(f"sec {sec} is outside the years 1 to 9999")
    d = _dt.date.fromordinal(ordinal)
    h, rem = divmod(sod, 3600)
    m, s = divmod(rem, 60)
    frac = f".{nsec // 1_000_000:03d}" if nsec % 1_000_000 == 0 else (
        f".{nsec // 1000:06d}" if nsec % 1000 == 0 else f".{nsec:09d}")
    return f"{d.year:04d}-{d.month:02d}-{d.day:02d}T{h:02d}:{m:02d}:{s:02d}{frac}Z"
