"""Domain types of deploy_planner, as plain dataclasses.

Interface units (DESIGN.md): distances in DU of the central body, angles in
degrees, masses in kg, thrust in N, Isp in s, durations in days, epochs as
UTC ISO-8601 strings. Conversion to kernel units (km, rad, s, Julian date)
happens here and nowhere else above the kernels.

Every constructor checks its fields and raises :class:`ModelError` naming the
field and the reason; the wire adapters add the JSON path in front.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Optional

import numpy as np

from .astro.bodies import CentralBody, body_by_name
from .astro.constants import DAY, DEG

PROPULSION_KINDS = ("impulsive", "low_thrust")


class ModelError(ValueError):
    """Invalid domain value: ``field`` names what is wrong, ``reason`` why.

    ``document`` names the wire document the field belongs to (``"manifest"`` or
    ``"constraints"``) when the raiser knows it, e.g. a constraint that is only wrong
    for a given manifest; None leaves it to the caller.
    """

    def __init__(self, field_name: str, reason: str, document: Optional[str] = None):
        super().__init__(f"{field_name}: {reason}")
        self.field = field_name
        self.reason = reason
        self.document = document


def wrap_deg(x: float) -> float:
    """An angle [deg] in [0, 360): ``x % 360`` is 360.0 for tiny negative x (-1e-300 % 360)."""
    y = x % 360.0
    return 0.0 if y >= 360.0 else y


def _finite(name: str, value) -> float:
    try:
        x = float(value)
    except (TypeError, ValueError, OverflowError):
        raise ModelError(name, f"must be a number, got {value!r}") from None
    if not math.isfinite(x):
        raise ModelError(name, f"must be finite, got {value!r}")
    return x


def _positive(name: str, value) -> float:
    x = _finite(name, value)
    if x <= 0.0:
        raise ModelError(name, f"must be positive, got {x}")
    return x


def _non_negative(name: str, value) -> float:
    x = _finite(name, value)
    if x < 0.0:
        raise ModelError(name, f"must be non-negative, got {x}")
    return x


@dataclass(frozen=True)
class Orbit:
    """Keplerian orbit at the epoch it is given for.

    a [DU], e [-], i, raan, argp, nu [deg]. ``ltan_h`` (local time of the
    ascending node, hours) may replace the RAAN of a sun-synchronous orbit;
    the RAAN is then found at the epoch of use (:meth:`raan_at`).
    """

    a: float
    e: float = 0.0
    i: float = 0.0
    raan: float = 0.0
    argp: float = 0.0
    nu: float = 0.0
    ltan_h: Optional[float] = None

    def __post_init__(self):
        object.__setattr__(self, "a", _positive("a", self.a))
        e = _finite("e", self.e)
        if not 0.0 <= e < 1.0:
            raise ModelError("e", f"must be in [0, 1) for a closed orbit, got {e}")
        object.__setattr__(self, "e", e)
        i = _finite("i", self.i)
        if not 0.0 <= i <= 180.0:
            raise ModelError("i", f"must be in [0, 180] deg, got {i}")
        object.__setattr__(self, "i", i)
        for name in ("raan", "argp", "nu"):
            object.__setattr__(self, name, wrap_deg(_finite(name, getattr(self, name))))
        if self.ltan_h is not None:
            lt = _finite("ltan_h", self.ltan_h)
            if not 0.0 <= lt < 24.0:
                raise ModelError("ltan_h", f"must be in [0, 24) h, got {lt}")
            object.__setattr__(self, "ltan_h", lt)

    def check_above_surface(self, body: CentralBody, field_name: str = "orbit") -> None:
        rp_km = self.a * (1.0 - self.e) * body.du
        if rp_km <= body.radius:
            raise ModelError(
                f"{field_name}.a",
                f"periapsis radius {rp_km:.1f} km is not above the {body.name}'s surface "
                f"({body.radius:.1f} km)",
            )

    def raan_at(self, jd: float) -> float:
        """RAAN [deg] at Julian date jd (from LTAN when given, else the stored RAAN)."""
        if self.ltan_h is None:
            return self.raan
        from .astro.sun import ltan_to_raan

        return wrap_deg(math.degrees(ltan_to_raan(self.ltan_h, jd)))

    def to_kep(self, body: CentralBody, jd: Optional[float] = None) -> np.ndarray:
        """Kernel layout [a km, e, i, raan, argp, nu rad] (RAAN from LTAN at jd if set)."""
        raan = self.raan if jd is None else self.raan_at(jd)
        return np.array(
            [self.a * body.du, self.e, self.i * DEG, raan * DEG, self.argp * DEG, self.nu * DEG]
        )

    @classmethod
    def from_kep(cls, kep, body: CentralBody) -> "Orbit":
        a, e, i, raan, argp, nu = (float(x) for x in kep)
        return cls(a / body.du, min(max(e, 0.0), 1.0 - 1e-15), math.degrees(i),
                   math.degrees(raan), math.degrees(argp), math.degrees(nu))


@dataclass(frozen=True)
class Satellite:
    """A payload: ``id``, ``mass`` [kg], its target ``orbit``, and ``slot`` [deg],
    the anomaly offset of its slot when several satellites share one orbit
    (None: any anomaly)."""

    id: str
    mass: float
    orbit: Orbit
    slot: Optional[float] = None

    def __post_init__(self):
        if not isinstance(self.id, str) or not self.id:
            raise ModelError("id", "must be a non-empty string")
        object.__setattr__(self, "mass", _positive("mass", self.mass))
        if self.slot is not None:
            object.__setattr__(self, "slot", wrap_deg(_finite("slot", self.slot)))


@dataclass(frozen=True)
class Vehicle:
    """The deployer.

    dry_mass [kg] excludes payloads and propellant; propellant [kg] is the
    loaded propellant; isp [s]; thrust [N] per thruster and n_thrusters;
    propulsion: "impulsive" or "low_thrust"; payload_capacity [kg]: the most
    payload the vehicle can carry (None: not stated).
    """

    dry_mass: float
    propellant: float
    isp: float
    thrust: float = 0.0
    n_thrusters: int = 1
    propulsion: str = "impulsive"
    payload_capacity: Optional[float] = None

    def __post_init__(self):
        object.__setattr__(self, "dry_mass", _positive("dry_mass", self.dry_mass))
        object.__setattr__(self, "propellant", _non_negative("propellant", self.propellant))
        object.__setattr__(self, "isp", _positive("isp", self.isp))
        object.__setattr__(self, "thrust", _non_negative("thrust", self.thrust))
        if not isinstance(self.n_thrusters, int) or self.n_thrusters < 1:
            raise ModelError("n_thrusters", f"must be a positive integer, got {self.n_thrusters!r}")
        if self.propulsion not in PROPULSION_KINDS:
            raise ModelError("propulsion", f"must be one of {PROPULSION_KINDS}, got {self.propulsion!r}")
        if self.propulsion == "low_thrust" and self.thrust <= 0.0:
            raise ModelError("thrust", "a low-thrust vehicle needs a positive thrust")
        if self.payload_capacity is not None:
            object.__setattr__(self, "payload_capacity",
                               _positive("payload_capacity", self.payload_capacity))

    @property
    def total_thrust(self) -> float:
        """Thrust of all thrusters together [N]."""
        return self.thrust * self.n_thrusters

    def wet_mass(self, payload_mass: float) -> float:
        """Initial mass [kg] with the given payload aboard."""
        return self.dry_mass + self.propellant + payload_mass


def adapter_sized_dry_mass(supported_mass: float) -> float:
    """Vehicle mass M_v [kg] from the supported mass M_s [kg], seed 000 eq. 5.1.

    M_v = 0.0755 M_s + 50.252 + M_s; M_v includes M_s, so the structure alone
    is M_v - M_s (linear regression of launcher-adapter masses).
    """
    ms = _non_negative("supported_mass", supported_mass)
    return 0.0755 * ms + 50.252 + ms


@dataclass(frozen=True)
class Manifest:
    """What the planner is asked to deploy: vehicle, start orbit and epoch,
    satellites, optional disposal orbit, central body and strategy."""

    id: str
    vehicle: Vehicle
    start_orbit: Orbit
    start_epoch: str
    satellites: tuple
    disposal_orbit: Optional[Orbit] = None
    body: str = "earth"
    strategy: str = "auto"

    def __post_init__(self):
        if not isinstance(self.id, str) or not self.id:
            raise ModelError("id", "must be a non-empty string")
        object.__setattr__(self, "satellites", tuple(self.satellites))
        if not self.satellites:
            raise ModelError("satellites", "at least one satellite is needed")
        seen = set()
        cap = self.vehicle.payload_capacity
        if cap is not None and self.payload_mass > cap:
            raise ModelError("vehicle.payload_capacity",
                             f"payload {self.payload_mass:g} kg exceeds the capacity {cap:g} kg")
        for k, sat in enumerate(self.satellites):
            if sat.id in seen:
                raise ModelError(f"satellites[{k}].id", f"duplicate id {sat.id!r}")
            seen.add(sat.id)
        try:
            body = body_by_name(self.body)
        except ValueError as exc:
            raise ModelError("body", str(exc)) from None
        self.start_orbit.check_above_surface(body, "start_orbit")
        for k, sat in enumerate(self.satellites):
            sat.orbit.check_above_surface(body, f"satellites[{k}].orbit")
        if self.disposal_orbit is not None:
            self.disposal_orbit.check_above_surface(body, "disposal_orbit")
        from .astro.epochs import iso_to_jd

        try:
            iso_to_jd(self.start_epoch)
        except (TypeError, ValueError) as exc:
            raise ModelError("start_epoch", f"not a UTC ISO-8601 epoch: {exc}") from None

    @property
    def central_body(self) -> CentralBody:
        return body_by_name(self.body)

    @property
    def start_jd(self) -> float:
        from .astro.epochs import iso_to_jd

        return iso_to_jd(self.start_epoch)

    @property
    def payload_mass(self) -> float:
        return sum(s.mass for s in self.satellites)

    @property
    def initial_mass(self) -> float:
        return self.vehicle.wet_mass(self.payload_mass)


@dataclass(frozen=True)
class Constraints:
    """Mission limits (None: unconstrained) and optimiser settings.

    max_mission_days [d]; max_release_days: {satellite id: latest release [d]
    after start}; propellant_budget [kg]; penalty_factor F of seed 000 eq. 2.10;
    optimiser: free-form settings of the chosen optimiser.
    """

    max_mission_days: Optional[float] = None
    max_release_days: dict = field(default_factory=dict)
    propellant_budget: Optional[float] = None
    penalty_factor: float = 1.0e3
    optimiser: dict = field(default_factory=dict)

    def __post_init__(self):
        if self.max_mission_days is not None:
            object.__setattr__(self, "max_mission_days",
                               _positive("max_mission_days", self.max_mission_days))
        if self.propellant_budget is not None:
            object.__setattr__(self, "propellant_budget",
                               _positive("propellant_budget", self.propellant_budget))
        object.__setattr__(self, "penalty_factor", _positive("penalty_factor", self.penalty_factor))
        checked = {}
        for sid, days in dict(self.max_release_days).items():
            checked[str(sid)] = _positive(f"max_release_days.{sid}", days)
        object.__setattr__(self, "max_release_days", checked)


@dataclass
class Leg:
    """One transfer of a plan: ``kind`` (phasing, j2_drift, lambert, low_thrust_j2_drift, ...),
    per-part durations [d] and delta-v [km/s], propellant [kg], strategy variables
    (e.g. a_d [DU], i_d [deg])."""

    kind: str
    propellant: float
    durations: dict
    dv: list = field(default_factory=list)
    variables: dict = field(default_factory=dict)

    @property
    def duration(self) -> float:
        return float(sum(self.durations.values()))


@dataclass
class Release:
    """The release of one satellite: the leg that brought the vehicle there,
    the release epoch (UTC ISO), the arrival elements, the vehicle mass after."""

    satellite_id: str
    leg: Leg
    epoch: str
    arrival: Orbit
    mass_after: float


@dataclass
class Plan:
    """One point of the Pareto front: release order and releases, totals
    (propellant [kg], duration [d]), feasibility and the violated constraints."""

    order: list
    releases: list
    propellant: float
    duration: float
    feasible: bool = True
    violations: list = field(default_factory=list)
    disposal: Optional[Leg] = None
    #: which optimiser of the run found this point ("mopso", "beam", ...; "" when not known)
    found_by: str = ""


@dataclass
class TimelineEvent:
    """A dated event: ``kind`` (burn, coast, drift_wait, phasing, release, disposal),
    start and end epochs (UTC ISO), and details."""

    kind: str
    start: str
    end: str
    satellite_id: Optional[str] = None
    details: dict = field(default_factory=dict)


@dataclass
class Timeline:
    plan_index: int
    events: list


def days(seconds: float) -> float:
    return seconds / DAY
