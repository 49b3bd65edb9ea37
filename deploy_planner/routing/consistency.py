"""Physical-consistency checks of a :class:`~deploy_planner.model.Plan` against its manifest.

Used by the tests on every plan they produce, and usable on any received plan document.
:func:`check_plan` returns a list of human-readable problems (empty: consistent):

* mass: the vehicle mass after each release equals the previous mass minus that
  leg's propellant minus the released satellite; after the last event it equals
  the initial mass minus all propellant minus all payload; for a plan marked
  feasible it never drops below the dry mass (plus the payload still aboard);
* time: release epochs never decrease, and the time between consecutive
  releases equals the leg's duration;
* plane: at each release the arrival RAAN (and a, e, i) equal the target orbit's
  drifted to the release epoch (secular J2 from the start epoch, RAAN from LTAN
  at the start epoch for sun-synchronous targets; docs/routing.md);
* totals: the plan's propellant and duration equal the sums over its legs;
* stop: a route that stopped for lack of propellant (docs/routing.md "Propellant
  shortfall") has only ``not_flown`` legs from its stop on (disposal included), each
  burning nothing and releasing nothing (the mass stays), and is not feasible; their
  times and orbits are checked as those of any leg.

A plan that releases n of the manifest's N satellites (seed 000 §5.3.2) carries only
those n: its initial mass is the manifest's minus the satellites it does not release.

Tolerances (:data:`TOLERANCES`) account for the millisecond rounding of ISO epochs.
"""
from __future__ import annotations

import math
from typing import List

import numpy as np

from ..astro.epochs import iso_to_jd
from ..astro.j2 import drift_elements
from ..model import Manifest, Plan

#: leg kind of the legs a route does not fly after a propellant stop (routing.legs.NOT_FLOWN)
NOT_FLOWN = "not_flown"

#: mass [kg], time [d], angle [deg], relative a
TOLERANCES = {"mass": 1e-6, "days": 2e-8 * 10, "deg": 1e-5, "a_rel": 1e-9}


def _wrap180(x: float) -> float:
    return (x + 180.0) % 360.0 - 180.0


def check_plan(plan: Plan, manifest: Manifest, tol: dict = None) -> List[str]:
    """Problems found in ``plan`` (module docstring); an empty list means consistent."""
    tol = {**TOLERANCES, **(tol or {})}
    out: List[str] = []
    body = manifest.central_body
    jd0 = manifest.start_jd
    by_id = {s.id: s for s in manifest.satellites}
    v = manifest.vehicle
    # n of N (seed 000 §5.3.2): only the satellites a plan releases are carried
    carried = sum(by_id[r.satellite_id].mass for r in plan.releases if r.satellite_id in by_id)
    mass = manifest.initial_mass - (manifest.payload_mass - carried)
    aboard = carried
    initial = mass
    if sorted(plan.order) != sorted(r.satellite_id for r in plan.releases):
        out.append("order and releases name different satellites")
    prop_sum = 0.0
    t_prev = 0.0
    jd_prev = jd0
    released = 0.0
    stopped = False
    for k, rel in enumerate(plan.releases):
        sat = by_id.get(rel.satellite_id)
        if sat is None:
            out.append(f"release {k}: unknown satellite {rel.satellite_id!r}")
            continue
        if k < len(plan.order) and plan.order[k] != rel.satellite_id:
            out.append(f"release {k}: order says {plan.order[k]!r}, release is {rel.satellite_id!r}")
        if rel.leg.kind == NOT_FLOWN or stopped:
            out += _check_not_flown(f"release {k} ({sat.id})", rel.leg, plan)
            stopped = True
        else:
            released += sat.mass
            prop_sum += rel.leg.propellant
            aboard -= sat.mass
            mass = mass - rel.leg.propellant - sat.mass
        if abs(mass - rel.mass_after) > tol["mass"]:
            out.append(f"release {k} ({sat.id}): mass after {rel.mass_after:.9g} kg, bookkeeping gives "
                       f"{mass:.9g} kg")
        if plan.feasible and mass < v.dry_mass + aboard - tol["mass"]:
            out.append(f"release {k} ({sat.id}): vehicle mass {mass:.6g} kg below dry mass + payload "
                       f"aboard {v.dry_mass + aboard:.6g} kg")
        jd = iso_to_jd(rel.epoch)
        if jd < jd_prev - tol["days"]:
            out.append(f"release {k} ({sat.id}): epoch {rel.epoch} before the previous release")
        t = jd - jd0
        if abs((t - t_prev) - rel.leg.duration) > tol["days"]:
            out.append(f"release {k} ({sat.id}): {t - t_prev:.9g} d since the previous event, "
                       f"leg lasts {rel.leg.duration:.9g} d")
        t_prev, jd_prev = t, jd
        target = sat.orbit.to_kep(body, jd0)
        drifted = drift_elements(body.mu, body.radius, body.j2, target, (jd - jd0) * 86400.0)
        arr = rel.arrival
        d_raan = _wrap180(arr.raan - math.degrees(drifted[3]))
        if arr.i > 1e-6 and abs(d_raan) > tol["deg"]:
            out.append(f"release {k} ({sat.id}): RAAN {arr.raan:.6f} deg, target plane at that epoch "
                       f"{math.degrees(drifted[3]) % 360:.6f} deg (off by {d_raan:.3g})")
        if abs(arr.a * body.du - drifted[0]) > tol["a_rel"] * drifted[0] or abs(arr.e - drifted[1]) > 1e-9 \
                or abs(arr.i - math.degrees(drifted[2])) > tol["deg"]:
            out.append(f"release {k} ({sat.id}): arrival a, e, i differ from the target orbit")
    t_end = t_prev
    if plan.disposal is not None and (stopped or plan.disposal.kind == NOT_FLOWN):
        out += _check_not_flown("disposal", plan.disposal, plan)
    if plan.disposal is not None:
        prop_sum += plan.disposal.propellant
        mass -= plan.disposal.propellant
        t_end += plan.disposal.duration
        if plan.feasible and mass < v.dry_mass - tol["mass"]:
            out.append(f"disposal: vehicle mass {mass:.6g} kg below dry mass {v.dry_mass:.6g} kg")
    expected_final = initial - prop_sum - released
    if abs(mass - expected_final) > tol["mass"]:
        out.append(f"final mass {mass:.9g} kg != initial - propellant - payload {expected_final:.9g} kg")
    if abs(plan.propellant - prop_sum) > tol["mass"]:
        out.append(f"plan propellant {plan.propellant:.9g} kg != sum of legs {prop_sum:.9g} kg")
    if abs(plan.duration - t_end) > tol["days"]:
        out.append(f"plan duration {plan.duration:.9g} d != last event {t_end:.9g} d")
    if plan.feasible and plan.violations:
        out.append("plan marked feasible with violations")
    return out


def _check_not_flown(where: str, leg, plan: Plan) -> List[str]:
    out = []
    if leg.kind != NOT_FLOWN:
        out.append(f"{where}: a {leg.kind} leg after the route stopped for lack of propellant")
    if leg.propellant != 0.0:
        out.append(f"{where}: a leg not flown burns {leg.propellant:g} kg")
    if plan.feasible:
        out.append(f"{where}: a leg not flown in a plan marked feasible")
    return out


def assert_consistent(plans, manifest: Manifest, tol: dict = None) -> None:
    """Raise AssertionError listing the problems of every inconsistent plan."""
    msgs = []
    for k, p in enumerate(plans):
        msgs += [f"plan {k}: {m}" for m in check_plan(p, manifest, tol)]
    if msgs:
        raise AssertionError("\n".join(msgs))


__all__ = ["TOLERANCES", "check_plan", "assert_consistent"]
