"""Helpers shared by the per-document modules: domain construction with path
translation, and the orbit, leg and epoch parts that several documents embed."""
from __future__ import annotations

import re
from typing import Any, Callable, Dict, Optional

from deploy_planner.astro.bodies import CentralBody
from deploy_planner.astro.epochs import iso_to_jd
from deploy_planner.model import Leg, ModelError, Orbit

from .errors import DecodeError, join_path


def build(path: str, ctor: Callable, /, **kwargs):
    """``ctor(**kwargs)``, with a :class:`ModelError` re-raised as DecodeError at ``path`` + its field."""
    try:
        return ctor(**kwargs)
    except ModelError as exc:
        raise DecodeError(join_path(path, exc.field), exc.reason) from None


def check_model(path: str, fn: Callable, *args) -> None:
    """Run a domain check (e.g. ``planning.check_optimiser``) translating ModelError."""
    try:
        fn(*args)
    except ModelError as exc:
        raise DecodeError(join_path(path, exc.field), exc.reason) from None


#: An epoch on the wire (docs/wire_formats.md, Conventions): RFC 3339 date-time, i.e. date,
#: time to the second (fraction optional, at most 9 digits) and a UTC offset (Z or +-hh:mm).
EPOCH_FORMAT = re.compile(r"[0-9]{4}-[0-9]{2}-[0-9]{2}T[0-9]{2}:[0-9]{2}:[0-9]{2}(\.[0-9]{1,9})?"
                          r"(Z|[+-][0-9]{2}:[0-9]{2})")
_EPOCH_WORDS = "must be a date, a time and a UTC offset, e.g. 2026-01-01T00:00:00Z or 2026-01-01T02:00:00+02:00"


def epoch_jd(path: str, text: str) -> float:
    """Julian date of an epoch string (EPOCH_FORMAT), DecodeError at ``path`` if it is not one."""
    if not isinstance(text, str) or EPOCH_FORMAT.fullmatch(text) is None:
        raise DecodeError(path, f"{_EPOCH_WORDS}; got {str(text)[:48]!r}")
    try:
        return iso_to_jd(text)
    except (TypeError, ValueError, OverflowError):
        raise DecodeError(path, f"{text!r} is not a valid date and time (month, day, hour, minute, "
                          "second or offset out of range)") from None


def start_epoch_jd(path: str, text: str) -> float:
    """Julian date of a mission's start epoch: :func:`epoch_jd`, and within
    ``planning.EPOCH_MIN`` (included) .. ``planning.EPOCH_MAX`` (excluded)."""
    from deploy_planner.planning import EPOCH_MAX, EPOCH_MIN

    jd = epoch_jd(path, text)
    if not iso_to_jd(EPOCH_MIN) <= jd < iso_to_jd(EPOCH_MAX):
        raise DecodeError(path, f"must be from {EPOCH_MIN} to before {EPOCH_MAX}, got {text!r}")
    return jd


# -- orbit -------------------------------------------------------------------------------

def encode_orbit(o: Orbit) -> Dict[str, Any]:
    d = {"a": o.a, "e": o.e, "i": o.i, "raan": o.raan, "argp": o.argp, "nu": o.nu}
    if o.ltan_h is not None:
        d["ltan_h"] = o.ltan_h
    return d


def decode_orbit(path: str, d: Dict[str, Any], body: Optional[CentralBody] = None) -> Orbit:
    """Orbit from its (schema-validated) object; checked above ``body``'s surface if given."""
    orbit = build(path, Orbit, a=d["a"], e=d["e"], i=d["i"], raan=d.get("raan", 0.0),
                  argp=d.get("argp", 0.0), nu=d.get("nu", 0.0), ltan_h=d.get("ltan_h"))
    if body is not None:
        # Orbit.check_above_surface names "<field_name>.a"; pass "" to get plain "a".
        try:
            orbit.check_above_surface(body, "")
        except ModelError as exc:
            raise DecodeError(join_path(path, exc.field.lstrip(".")), exc.reason) from None
    return orbit


# -- leg ---------------------------------------------------------------------------------

def encode_leg(leg: Leg) -> Dict[str, Any]:
    return {
        "kind": leg.kind,
        "propellant": float(leg.propellant),
        "durations": {str(k): float(v) for k, v in leg.durations.items()},
        "dv": [float(x) for x in leg.dv],
        "variables": {str(k): _num(v) for k, v in leg.variables.items()},
    }


def decode_leg(path: str, d: Dict[str, Any]) -> Leg:
    return Leg(kind=d["kind"], propellant=d["propellant"], durations=dict(d["durations"]),
               dv=list(d.get("dv", [])), variables=dict(d.get("variables", {})))


def _num(v):
    return v if isinstance(v, int) and not isinstance(v, bool) else float(v)


def omit_none(d: Dict[str, Any]) -> Dict[str, Any]:
    """Drop optional fields that are None (the decoders read absent and null alike)."""
    return {k: v for k, v in d.items() if v is not None}
