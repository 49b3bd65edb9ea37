"""Cost of one transfer between two orbits, for every strategy that applies.

Domain-level study behind ``deploy-ops transfer`` and the seed 000 §3.2
example: each strategy's continuous variables are sampled densely (seeded,
uniform within bounds) and the non-dominated (propellant, duration) points
are kept. The routing optimisers replace the sampling inside a route; this
module answers "what does this one transfer cost?".
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Optional

import numpy as np

from .astro.bodies import CentralBody
from .astro.constants import DAY, DEG
from .astro.elements import period
from .model import Orbit
from .routing.pareto import knee_point, non_dominated
from .transfers import j2_drift, lambert, phasing
from .transfers.leg import LegBatch

SAME_PLANE_TOL_DEG = 1e-6
SAME_SHAPE_TOL = 1e-9


@dataclass
class StrategyFront:
    """Non-dominated candidates of one strategy: ``variables`` (n, k) named by
    ``variable_names`` (interface units), and the matching legs."""

    strategy: str
    variable_names: tuple
    variables: np.ndarray
    legs: LegBatch
    evaluated: int
    feasible: int
    notes: list = field(default_factory=list)

    @property
    def propellant(self) -> np.ndarray:
        return self.legs.propellant

    @property
    def duration_days(self) -> np.ndarray:
        return self.legs.duration / DAY

    def picks(self) -> dict:
        """Cheapest, fastest and knee indices into the front (empty front: {})."""
        if self.legs.n == 0:
            return {}
        f = np.column_stack((self.propellant, self.duration_days))
        return {"cheapest": int(np.argmin(f[:, 0])), "fastest": int(np.argmin(f[:, 1])),
                "knee": knee_point(f)}


def _front(strategy, names, x, legs: LegBatch, notes) -> StrategyFront:
    ok = legs.feasible
    f = np.column_stack((legs.propellant, legs.duration))
    f[~ok] = np.inf
    idx = non_dominated(f)
    sub = LegBatch(legs.propellant[idx], legs.dv[idx], legs.durations[idx], legs.part_names,
                   legs.arrival_kep[idx], legs.arrival_jd[idx], legs.mass_after[idx],
                   legs.status[idx], {k: np.asarray(v)[idx] for k, v in legs.extras.items()})
    return StrategyFront(strategy, names, x[idx], sub, int(ok.size), int(ok.sum()), notes)


def same_plane(o1: Orbit, o2: Orbit) -> bool:
    if abs(o1.i - o2.i) > SAME_PLANE_TOL_DEG:
        return False
    if o1.i < SAME_PLANE_TOL_DEG or 180.0 - o1.i < SAME_PLANE_TOL_DEG:
        return True
    gap = abs((o1.raan - o2.raan + 180.0) % 360.0 - 180.0)
    return gap <= SAME_PLANE_TOL_DEG


def same_orbit(o1: Orbit, o2: Orbit) -> bool:
    if not same_plane(o1, o2):
        return False
    if abs(o1.a - o2.a) > SAME_SHAPE_TOL * o1.a or abs(o1.e - o2.e) > SAME_SHAPE_TOL:
        return False
    if o1.e < SAME_SHAPE_TOL:
        return True
    return abs((o1.argp - o2.argp + 180.0) % 360.0 - 180.0) <= SAME_PLANE_TOL_DEG


def study(body: CentralBody, orbit_from: Orbit, orbit_to: Orbit, mass: float, isp: float,
          jd0: float, samples: int = 20000, seed: int = 0, r_min: Optional[float] = None,
          a_d_bounds_du: Optional[tuple] = None, i_d_bounds_deg: Optional[tuple] = None,
          tof_max_s: Optional[float] = None, phasing_f: float = 0.9) -> list:
    """Fronts of every applicable strategy for one transfer.

    Strategies: "phasing" (two readings) when both orbits are the same orbit;
    "lambert" (direct, arrival anomaly and time of flight free) otherwise; and
    "j2_drift" when the planes differ in RAAN and J2 is non-zero. Bounds
    default to: a_d within [0.95 min(a1, a2), 1.15 max(a1, a2)], i_d between
    i1 and i2, each time of flight in (0, the larger period] (seed 000 Table 3.3).
    """
    rng = np.random.default_rng(seed)
    kep1 = orbit_from.to_kep(body, jd0)
    kep2 = orbit_to.to_kep(body, jd0)
    fronts = []
    if same_orbit(orbit_from, orbit_to):
        gap = (orbit_to.nu - orbit_from.nu) % 360.0
        for model in ("tangent_ellipse", "circular_hohmann"):
            legs = phasing(body, kep1, [kep2[5]], mass, isp, jd0, f_bound=phasing_f,
                           r_min=r_min, model=model)
            fronts.append(StrategyFront(f"phasing[{model}]", ("phase_gap_deg",),
                                        np.array([[gap]]), legs, 1, int(legs.feasible.sum())))
        return fronts
    t_max = tof_max_s or max(period(body.mu, kep1[0]), period(body.mu, kep2[0]))
    n = int(samples)
    nu2 = rng.uniform(0.0, 2.0 * math.pi, n)
    tof = rng.uniform(0.0, t_max, n)
    legs = lambert(body, kep1, kep2, 0.0, kep1[5], nu2, tof, mass, isp, jd0, r_min=r_min)
    x = np.column_stack((nu2 / DEG, tof / DAY))
    fronts.append(_front("lambert", ("nu_arrival_deg", "tof_days"), x, legs, []))
    if body.j2 != 0.0 and not same_plane(orbit_from, orbit_to):
        lo_a, hi_a = a_d_bounds_du or (0.95 * min(orbit_from.a, orbit_to.a),
                                        1.15 * max(orbit_from.a, orbit_to.a))
        lo_i, hi_i = i_d_bounds_deg or (min(orbit_from.i, orbit_to.i), max(orbit_from.i, orbit_to.i))
        notes = []
        if abs(orbit_from.i - 90.0) < 1e-9 and abs(orbit_to.i - 90.0) < 1e-9 and lo_i == hi_i:
            notes.append("polar planes do not drift: i_d must leave 90 deg (give i_d bounds)")
        a_d = rng.uniform(lo_a, hi_a, n) * body.du
        i_d = rng.uniform(lo_i, hi_i, n) * DEG
        tof1 = rng.uniform(0.0, t_max, n)
        tof2 = rng.uniform(0.0, t_max, n)
        names = ("a_d_du", "i_d_deg", "tof1_days", "tof2_days")
        if lo_i == hi_i == orbit_from.i == orbit_to.i:
            sweeps = (math.pi, math.pi)  # coplanar legs: seed 000 Table 3.1 as printed
        else:
            # a plane change on a half-revolution arc is ill-conditioned: free sweeps
            sweeps = (rng.uniform(0.5 * math.pi, 1.5 * math.pi, n),
                      rng.uniform(0.5 * math.pi, 1.5 * math.pi, n))
            names += ("sweep1_deg", "sweep2_deg")
        legs = j2_drift(body, kep1, kep2, 0.0, a_d, i_d, tof1, tof2, mass, isp, jd0, r_min=r_min,
                        sweep1=sweeps[0], sweep2=sweeps[1])
        cols = [a_d / body.du, i_d / DEG, tof1 / DAY, tof2 / DAY]
        if len(names) == 6:
            cols += [sweeps[0] / DEG, sweeps[1] / DEG]
        fronts.append(_front("j2_drift", names, np.column_stack(cols), legs, notes))
    return fronts
