"""plan@2 <-> :class:`~msg_adapters.messages.PlanSet` of :class:`deploy_planner.model.Plan`.

plan@2 adds ``final`` (false: an interim front of a run still going on, on
/deploy/plan/interim) and, per plan, the optional ``found_by`` (the optimiser that found
it). plan@1 is still read (``final`` true, ``found_by`` empty).

This is also the layout of the ``plan.json`` that ``deploy-ops plan`` writes.
Checks beyond the schema, per plan: ``order`` has no repeated id and equals
the releases' satellite ids in sequence (one release per satellite); release epochs are UTC ISO-8601 and
non-decreasing; the vehicle mass after each release does not grow; arrival
orbits are above the body's surface; a plan marked feasible has no violations.
"""
from __future__ import annotations

from typing import Any, Dict

from deploy_planner.astro.bodies import body_by_name
from deploy_planner.model import Plan, Release

from ._common import decode_leg, decode_orbit, encode_leg, encode_orbit, epoch_jd
from .errors import DecodeError
from .messages import PlanSet

NAME = "plan"
VERSION = 2


def encode_plan(p: Plan) -> Dict[str, Any]:
    return {
        "order": list(p.order),
        "releases": [{"satellite_id": r.satellite_id, "leg": encode_leg(r.leg), "epoch": r.epoch,
                      "arrival": encode_orbit(r.arrival), "mass_after": float(r.mass_after)}
                     for r in p.releases],
        "propellant": float(p.propellant),
        "duration": float(p.duration),
        "feasible": bool(p.feasible),
        "violations": [str(v) for v in p.violations],
        "disposal": None if p.disposal is None else encode_leg(p.disposal),
        **({"found_by": p.found_by} if p.found_by else {}),
    }


def encode(ps: PlanSet) -> Dict[str, Any]:
    return {"schema": f"{NAME}@{VERSION}", "run_id": ps.run_id, "manifest_id": ps.manifest_id,
            "body": ps.body, "final": bool(ps.final), "plans": [encode_plan(p) for p in ps.plans]}


def _build_plan(path: str, d: Dict[str, Any], body) -> Plan:
    order = d["order"]
    seen = set()
    for j, sid in enumerate(order):
        if sid in seen:
            raise DecodeError(f"{path}.order[{j}]", f"satellite {sid!r} appears twice in the order")
        seen.add(sid)
    rels = d["releases"]
    if len(rels) != len(order):
        raise DecodeError(f"{path}.releases", f"{len(rels)} releases for an order of {len(order)}")
    releases = []
    last_jd = None
    last_mass = None
    for j, rd in enumerate(rels):
        rp = f"{path}.releases[{j}]"
        if rd["satellite_id"] != order[j]:
            raise DecodeError(rp + ".satellite_id",
                              f"release {j} is of {rd['satellite_id']!r} but order[{j}] is {order[j]!r}")
        jd = epoch_jd(rp + ".epoch", rd["epoch"])
        if last_jd is not None and jd < last_jd:
            raise DecodeError(rp + ".epoch", "release epochs must not decrease along the order")
        last_jd = jd
        if last_mass is not None and rd["mass_after"] > last_mass:
            raise DecodeError(rp + ".mass_after",
                              f"vehicle mass grows from {last_mass:g} to {rd['mass_after']:g} kg")
        last_mass = rd["mass_after"]
        releases.append(Release(satellite_id=rd["satellite_id"], leg=decode_leg(rp + ".leg", rd["leg"]),
                                epoch=rd["epoch"], arrival=decode_orbit(rp + ".arrival", rd["arrival"], body),
                                mass_after=rd["mass_after"]))
    violations = list(d.get("violations", []))
    if d["feasible"] and violations:
        raise DecodeError(f"{path}.feasible", "a feasible plan cannot list violations")
    disposal = d.get("disposal")
    return Plan(order=list(order), releases=releases, propellant=d["propellant"],
                duration=d["duration"], feasible=d["feasible"], violations=violations,
                disposal=None if disposal is None else decode_leg(f"{path}.disposal", disposal),
                found_by=d.get("found_by", ""))


def build(d: Dict[str, Any]) -> PlanSet:
    body_name = d.get("body", "earth")
    body = body_by_name(body_name)
    plans = [_build_plan(f"$.plans[{k}]", pd, body) for k, pd in enumerate(d["plans"])]
    return PlanSet(run_id=d["run_id"], manifest_id=d["manifest_id"], plans=plans, body=body_name,
                   final=d.get("final", True))
