"""Central-body record: the attractor is a parameter, so heliocentric problems work too."""
from dataclasses import dataclass

from . import constants as c


@dataclass(frozen=True)
class CentralBody:
    """A central attractor.

    mu: gravitational parameter [km^3/s^2]; radius: equatorial radius [km];
    j2: second zonal harmonic [-]; du: the distance unit of the interfaces [km]
    (Earth: its equatorial radius; Sun: the astronomical unit).
    """

    name: str
    mu: float
    radius: float
    j2: float
    du: float

    def to_km(self, value_du: float) -> float:
        return value_du * self.du

    def to_du(self, value_km: float) -> float:
        return value_km / self.du


EARTH = CentralBody("earth", c.MU_EARTH, c.R_EARTH, c.J2_EARTH, c.R_EARTH)
SUN = CentralBody("sun", c.MU_SUN, c.R_SUN, 0.0, c.AU)

BODIES = {b.name: b for b in (EARTH, SUN)}


def body_by_name(name: str) -> CentralBody:
    try:
        return BODIES[name.lower()]
    except KeyError:
        raise ValueError(f"unknown central body {name!r}; known: {sorted(BODIES)}") from None
