"""manifest@1 <-> :class:`deploy_planner.model.Manifest`.

Besides the schema: satellite ids unique, every orbit's periapsis above the
central body's surface (both checked by the domain constructors, reported with the
full JSON path), the start epoch a date, time and UTC offset from 1900 to before
2200 (``_common.start_epoch_jd``), and, when
``vehicle.payload_capacity`` [kg] is stated, the satellites' total mass within it.
"""
from __future__ import annotations

from dataclasses import fields
from typing import Any, Dict

from deploy_planner.model import Manifest, Satellite, Vehicle

from ._common import build, decode_orbit, encode_orbit, omit_none, start_epoch_jd
from .errors import DecodeError

NAME = "manifest"
VERSION = 1

#: True once model.Vehicle grows a ``payload_capacity`` field; until then the
#: capacity is checked here and not carried into the domain object.
_VEHICLE_HAS_CAPACITY = "payload_capacity" in {f.name for f in fields(Vehicle)}


def encode(m: Manifest) -> Dict[str, Any]:
    v = m.vehicle
    vehicle = {"dry_mass": v.dry_mass, "propellant": v.propellant, "isp": v.isp,
               "thrust": v.thrust, "n_thrusters": v.n_thrusters, "propulsion": v.propulsion}
    if getattr(v, "payload_capacity", None) is not None:
        vehicle["payload_capacity"] = v.payload_capacity
    return omit_none({
        "schema": f"{NAME}@{VERSION}",
        "id": m.id,
        "body": m.body,
        "strategy": m.strategy,
        "start_epoch": m.start_epoch,
        "vehicle": vehicle,
        "start_orbit": encode_orbit(m.start_orbit),
        "satellites": [omit_none({"id": s.id, "mass": s.mass, "orbit": encode_orbit(s.orbit),
                                  "slot": s.slot}) for s in m.satellites],
        "disposal_orbit": None if m.disposal_orbit is None else encode_orbit(m.disposal_orbit),
    })


def build_manifest(d: Dict[str, Any]) -> Manifest:
    start_epoch_jd("$.start_epoch", d["start_epoch"])
    vd = d["vehicle"]
    vkw = dict(dry_mass=vd["dry_mass"], propellant=vd["propellant"], isp=vd["isp"],
               thrust=vd.get("thrust", 0.0), n_thrusters=int(vd.get("n_thrusters", 1)),
               propulsion=vd.get("propulsion", "impulsive"))
    capacity = vd.get("payload_capacity")
    if _VEHICLE_HAS_CAPACITY:
        vkw["payload_capacity"] = capacity
    vehicle = build("$.vehicle", Vehicle, **vkw)
    sats = []
    for k, sd in enumerate(d["satellites"]):
        path = f"$.satellites[{k}]"
        orbit = decode_orbit(path + ".orbit", sd["orbit"])
        sats.append(build(path, Satellite, id=sd["id"], mass=sd["mass"], orbit=orbit,
                          slot=sd.get("slot")))
    if capacity is not None:
        total = sum(s.mass for s in sats)
        if total > capacity:
            raise DecodeError("$.vehicle.payload_capacity",
                              f"total satellite mass {total:g} kg exceeds the vehicle's payload "
                              f"capacity {capacity:g} kg")
    disposal = d.get("disposal_orbit")
    return build("$", Manifest, id=d["id"], vehicle=vehicle,
                 start_orbit=decode_orbit("$.start_orbit", d["start_orbit"]),
                 start_epoch=d["start_epoch"], satellites=tuple(sats),
                 disposal_orbit=None if disposal is None else decode_orbit("$.disposal_orbit", disposal),
                 body=d.get("body", "earth"), strategy=d.get("strategy", "auto"))
