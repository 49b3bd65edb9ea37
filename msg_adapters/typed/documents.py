"""Wire trees (the JSON documents of :mod:`msg_adapters.codec`) <-> deploy_planner_msgs messages.

``to_message(name, tree)`` builds the typed message of a document tree that is already valid
(made by ``codec.encode_doc`` or checked by ``codec.decode_tree``); ``to_tree(name, msg)``
reads any object with the message's fields (a compiled message, or one decoded from a bag's
schema by mcap-ros2-support or rosbags) into the tree of the document's current version,
which ``codec.decode_tree`` then checks field by field. Field names differ between the two
forms (the messages carry units: ``a`` is ``a_du``); :func:`message_path` turns a tree path
into the message's.
"""
from __future__ import annotations

import json
import re
from typing import Any, Callable, Dict, List, Optional

from ..errors import DecodeError
from . import _parameters
from .epoch import iso_to_sec_nsec, sec_nsec_to_iso

# -- helpers ------------------------------------------------------------------------------


def _msg():
    import deploy_planner_msgs.msg as m

    return m


def _opt(values) -> Optional[float]:
    """The value of a float64[<=1] field (None when empty)."""
    return float(values[0]) if len(values) else None


def _put_opt(tree: Dict[str, Any], key: str, values) -> None:
    """``tree[key]`` = the value of a float64[<=1] field, when it holds one."""
    if len(values):
        tree[key] = float(values[0])


def _opt_list(x) -> List[float]:
    return [] if x is None else [float(x)]


def _epoch_msg(text: str):
    sec, nsec = iso_to_sec_nsec(text)
    return _msg().Epoch(sec=sec, nanosec=nsec)


def _epoch_text(path: str, e) -> str:
    try:
        return sec_nsec_to_iso(e.sec, e.nanosec)
    except ValueError as exc:
        raise DecodeError(path, str(exc)) from None


def _or_none(text) -> Optional[str]:
    return None if text == "" else str(text)


# -- orbit, vehicle, satellites -------------------------------------------------------------

PROPULSION = ("impulsive", "low_thrust")  # Vehicle.PROPULSION_IMPULSIVE, PROPULSION_LOW_THRUST


def orbit_msg(d: Dict[str, Any]):
    return _msg().Orbit(a_du=float(d["a"]), e=float(d["e"]), i_deg=float(d["i"]),
                        raan_deg=float(d.get("raan", 0.0)), argp_deg=float(d.get("argp", 0.0)),
                        nu_deg=float(d.get("nu", 0.0)), ltan_h=_opt_list(d.get("ltan_h")))


def orbit_tree(o) -> Dict[str, Any]:
    d = {"a": float(o.a_du), "e": float(o.e), "i": float(o.i_deg), "raan": float(o.raan_deg),
         "argp": float(o.argp_deg), "nu": float(o.nu_deg)}
    _put_opt(d, "ltan_h", o.ltan_h)
    return d


def _vehicle_msg(d):
    m = _msg()
    prop = d.get("propulsion", "impulsive")
    return m.Vehicle(dry_mass_kg=float(d["dry_mass"]), propellant_kg=float(d["propellant"]),
                     isp_s=float(d["isp"]), thrust_n=float(d.get("thrust", 0.0)),
                     n_thrusters=int(d.get("n_thrusters", 1)), propulsion=PROPULSION.index(prop),
                     payload_capacity_kg=_opt_list(d.get("payload_capacity")))


def _vehicle_tree(v):
    p = int(v.propulsion)
    d = {"dry_mass": float(v.dry_mass_kg), "propellant": float(v.propellant_kg), "isp": float(v.isp_s),
         "thrust": float(v.thrust_n), "n_thrusters": int(v.n_thrusters),
         "propulsion": PROPULSION[p] if 0 <= p < len(PROPULSION) else p}
    _put_opt(d, "payload_capacity", v.payload_capacity_kg)
    return d


def manifest_msg(d):
    m = _msg()
    sats = [m.Satellite(id=s["id"], mass_kg=float(s["mass"]), orbit=orbit_msg(s["orbit"]),
                        slot_deg=_opt_list(s.get("slot"))) for s in d["satellites"]]
    disposal = d.get("disposal_orbit")
    return m.Manifest(id=d["id"], body=d.get("body", "earth"), strategy=d.get("strategy", "auto"),
                      start_epoch=_epoch_msg(d["start_epoch"]), vehicle=_vehicle_msg(d["vehicle"]),
                      start_orbit=orbit_msg(d["start_orbit"]), satellites=sats,
                      disposal_orbit=[] if disposal is None else [orbit_msg(disposal)])


def manifest_tree(msg):
    sats = []
    for s in msg.satellites:
        sd = {"id": str(s.id), "mass": float(s.mass_kg), "orbit": orbit_tree(s.orbit)}
        _put_opt(sd, "slot", s.slot_deg)
        sats.append(sd)
    d = {"schema": "manifest@1", "id": str(msg.id), "body": str(msg.body), "strategy": str(msg.strategy),
         "start_epoch": _epoch_text("$.start_epoch", msg.start_epoch),
         "vehicle": _vehicle_tree(msg.vehicle), "start_orbit": orbit_tree(msg.start_orbit),
         "satellites": sats}
    if len(msg.disposal_orbit):
        d["disposal_orbit"] = orbit_tree(msg.disposal_orbit[0])
    return d


# -- constraints ----------------------------------------------------------------------------

def constraints_msg(d):
    m = _msg()
    return m.Constraints(
        max_mission_days=_opt_list(d.get("max_mission_days")),
        max_release_days=[m.ReleaseDeadline(satellite_id=k, days=float(v))
                          for k, v in d.get("max_release_days", {}).items()],
        propellant_budget_kg=_opt_list(d.get("propellant_budget")),
        penalty_factor=float(d.get("penalty_factor", 1.0e3)),
        optimiser=_parameters.to_parameters(d.get("optimiser", {})))


def constraints_tree(msg):
    d = {"schema": "constraints@1", "penalty_factor": float(msg.penalty_factor)}
    _put_opt(d, "max_mission_days", msg.max_mission_days)
    _put_opt(d, "propellant_budget", msg.propellant_budget_kg)
    deadlines = {}
    for k, r in enumerate(msg.max_release_days):
        sid = str(r.satellite_id)
        if sid in deadlines:
            raise DecodeError(f"$.max_release_days[{k}].satellite_id", f"satellite {sid[:64]!r} is given twice")
        deadlines[sid] = float(r.days)
    d["max_release_days"] = deadlines
    d["optimiser"] = _parameters.from_parameters("$.optimiser", msg.optimiser)
    return d


# -- legs, plans ----------------------------------------------------------------------------

def _named(path: str, items, value: Callable) -> Dict[str, Any]:
    out = {}
    for k, it in enumerate(items):
        name = str(it.name)
        if name in out:
            raise DecodeError(f"{path}[{k}].name", f"{name[:64]!r} is given twice")
        out[name] = value(it)
    return out


def leg_msg(d):
    m = _msg()
    return m.Leg(kind=d["kind"], propellant_kg=float(d["propellant"]),
                 durations=[m.LegPart(name=k, duration_d=float(v)) for k, v in d["durations"].items()],
                 dv_km_s=[float(x) for x in d.get("dv", [])],
                 variables=[m.LegVariable(name=k, value=float(v)) for k, v in d.get("variables", {}).items()])


def leg_tree(path: str, leg):
    return {"kind": str(leg.kind), "propellant": float(leg.propellant_kg),
            "durations": _named(path + ".durations", leg.durations, lambda p: float(p.duration_d)),
            "dv": [float(x) for x in leg.dv_km_s],
            "variables": _named(path + ".variables", leg.variables, lambda v: float(v.value))}


def _plan_msg(d):
    m = _msg()
    disposal = d.get("disposal")
    return m.Plan(order=list(d["order"]),
                  releases=[m.Release(satellite_id=r["satellite_id"], leg=leg_msg(r["leg"]),
                                      epoch=_epoch_msg(r["epoch"]), arrival=orbit_msg(r["arrival"]),
                                      mass_after_kg=float(r["mass_after"])) for r in d["releases"]],
                  propellant_kg=float(d["propellant"]), duration_d=float(d["duration"]),
                  feasible=bool(d["feasible"]), violations=list(d.get("violations", [])),
                  disposal=[] if disposal is None else [leg_msg(disposal)], found_by=d.get("found_by", ""))


def _plan_tree(path: str, p):
    rels = []
    for j, r in enumerate(p.releases):
        rp = f"{path}.releases[{j}]"
        rels.append({"satellite_id": str(r.satellite_id), "leg": leg_tree(rp + ".leg", r.leg),
                     "epoch": _epoch_text(rp + ".epoch", r.epoch), "arrival": orbit_tree(r.arrival),
                     "mass_after": float(r.mass_after_kg)})
    d = {"order": [str(x) for x in p.order], "releases": rels, "propellant": float(p.propellant_kg),
         "duration": float(p.duration_d), "feasible": bool(p.feasible),
         "violations": [str(v) for v in p.violations],
         "disposal": leg_tree(path + ".disposal", p.disposal[0]) if len(p.disposal) else None}
    if p.found_by:
        d["found_by"] = str(p.found_by)
    return d


def plan_set_msg(d):
    return _msg().PlanSet(run_id=d["run_id"], manifest_id=d["manifest_id"], body=d.get("body", "earth"),
                          final=bool(d.get("final", True)), plans=[_plan_msg(p) for p in d["plans"]])


def plan_set_tree(msg):
    return {"schema": "plan@2", "run_id": str(msg.run_id), "manifest_id": str(msg.manifest_id),
            "body": str(msg.body), "final": bool(msg.final),
            "plans": [_plan_tree(f"$.plans[{k}]", p) for k, p in enumerate(msg.plans)]}


# -- timeline ------------------------------------------------------------------------------

EVENT_KINDS = ("burn", "coast", "drift_wait", "phasing", "release", "disposal")  # TimelineEvent.KIND_*
#: details key -> TimelineEvent float64[<=1] field
_DETAIL_NUMBERS = {"propellant": "propellant_kg", "dv": "dv_km_s", "n_rev": "n_rev", "a_d": "a_d_du",
                   "i_d": "i_d_deg", "mass_after": "mass_after_kg"}
_DETAIL_TEXTS = ("part", "leg_kind")


def _event_msg(e):
    m = _msg()
    det = dict(e.get("details", {}))
    kw = {}
    for key, field in _DETAIL_NUMBERS.items():
        kw[field] = _opt_list(det.pop(key, None))
    for key in _DETAIL_TEXTS:
        kw[key] = str(det.pop(key, ""))
    elements = det.pop("elements", None)
    durations = det.pop("durations", {})
    if det:
        raise ValueError(f"timeline event details {sorted(det)} have no field in TimelineEvent")
    sid = e.get("satellite_id")
    return m.TimelineEvent(kind=EVENT_KINDS.index(e["kind"]), start=_epoch_msg(e["start"]),
                           end=_epoch_msg(e["end"]), satellite_id="" if sid is None else sid,
                           elements=[] if elements is None else [orbit_msg(elements)],
                           durations=[m.LegPart(name=k, duration_d=float(v)) for k, v in durations.items()],
                           **kw)


def _event_tree(path: str, ev):
    k = int(ev.kind)
    det: Dict[str, Any] = {key: str(getattr(ev, key)) for key in _DETAIL_TEXTS if getattr(ev, key)}
    for key, field in _DETAIL_NUMBERS.items():
        _put_opt(det, key, getattr(ev, field))
    if len(ev.elements):
        det["elements"] = orbit_tree(ev.elements[0])
    if len(ev.durations):
        det["durations"] = _named(path + ".durations", ev.durations, lambda p: float(p.duration_d))
    return {"kind": EVENT_KINDS[k] if 0 <= k < len(EVENT_KINDS) else k,
            "start": _epoch_text(path + ".start", ev.start), "end": _epoch_text(path + ".end", ev.end),
            "satellite_id": _or_none(ev.satellite_id), "details": det}


def timeline_msg(d):
    rid = d.get("request_id")
    return _msg().Timeline(run_id=d["run_id"], manifest_id=d["manifest_id"], plan_index=int(d["plan_index"]),
                           events=[_event_msg(e) for e in d["events"]], request_id=rid or "")


def timeline_tree(msg):
    d = {"schema": "timeline@2", "run_id": str(msg.run_id), "manifest_id": str(msg.manifest_id),
         "plan_index": int(msg.plan_index),
         "events": [_event_tree(f"$.events[{k}]", e) for k, e in enumerate(msg.events)]}
    if msg.request_id:
        d["request_id"] = str(msg.request_id)
    return d


# -- select, cancel, status, error ----------------------------------------------------------

def select_msg(d):
    idx = d.get("plan_index")
    return _msg().Select(run_id=d["run_id"], plan_index=-1 if idx is None else int(idx),
                         policy=d.get("policy") or "", request_id=d.get("request_id") or "")


def select_tree(msg):
    d = {"schema": "select@2", "run_id": str(msg.run_id)}
    if int(msg.plan_index) != -1:
        d["plan_index"] = int(msg.plan_index)
    if msg.policy:
        d["policy"] = str(msg.policy)
    if msg.request_id:
        d["request_id"] = str(msg.request_id)
    return d


def cancel_msg(d):
    return _msg().Cancel(run_id=d["run_id"], request_id=d["request_id"])


def cancel_tree(msg):
    return {"schema": "cancel@1", "run_id": str(msg.run_id), "request_id": str(msg.request_id)}


def status_msg(d):
    return _msg().Status(run_id=d["run_id"], node=d.get("node", ""), state=d["state"],
                         generation=int(d["generation"]), evaluations=int(d["evaluations"]),
                         front_size=int(d["front_size"]), hypervolume=_opt_list(d.get("hypervolume")),
                         eta_s=_opt_list(d.get("eta_s")), request_id=d.get("request_id") or "")


def status_tree(msg):
    d = {"schema": "status@2", "run_id": str(msg.run_id), "state": str(msg.state),
         "generation": int(msg.generation), "evaluations": int(msg.evaluations),
         "front_size": int(msg.front_size)}
    _put_opt(d, "hypervolume", msg.hypervolume)
    _put_opt(d, "eta_s", msg.eta_s)
    if msg.node:
        d["node"] = str(msg.node)
    if msg.request_id:
        d["request_id"] = str(msg.request_id)
    return d


def error_msg(d):
    return _msg().ErrorReport(topic=d["topic"], path=d["path"], reason=d["reason"],
                              source_type=d.get("source_schema") or "", raw=d["raw"],
                              raw_truncated=bool(d.get("raw_truncated", False)), node=d.get("node", ""),
                              request_id=d.get("request_id") or "")


def error_tree(msg):
    d = {"schema": "error@2", "source_schema": _or_none(msg.source_type), "topic": str(msg.topic),
         "path": str(msg.path), "reason": str(msg.reason), "raw": str(msg.raw),
         "raw_truncated": bool(msg.raw_truncated)}
    if msg.node:
        d["node"] = str(msg.node)
    if msg.request_id:
        d["request_id"] = str(msg.request_id)
    return d


# -- paths ---------------------------------------------------------------------------------

#: tree key -> message field, where they differ (by the key's parent where it matters)
_RENAME = {"a": "a_du", "i": "i_deg", "raan": "raan_deg", "argp": "argp_deg", "nu": "nu_deg",
           "mass": "mass_kg", "dry_mass": "dry_mass_kg", "isp": "isp_s", "thrust": "thrust_n",
           "payload_capacity": "payload_capacity_kg", "slot": "slot_deg", "mass_after": "mass_after_kg",
           "propellant_budget": "propellant_budget_kg", "duration": "duration_d", "dv": "dv_km_s",
           "propellant": "propellant_kg", "source_schema": "source_type",
           "a_d": "a_d_du", "i_d": "i_d_deg"}  # (a_d, i_d: a timeline event's; legs' are named variables)
#: named lists of the trees -> the field of the message element that holds the value
_NAMED_LISTS = {"max_release_days": "days", "durations": "duration_d", "variables": "value"}
#: message fields that hold an optional message as an array of at most one
_OPTIONAL_MESSAGES = ("disposal", "disposal_orbit", "elements")
_SEGMENT = re.compile(r"\.([A-Za-z_][A-Za-z0-9_]*)|\[(\d+)\]|\[(\"(?:[^\"\\]|\\.)*\")\]")


def message_path(tree_path: str, msg=None, key_error: bool = False) -> str:
    """The message-field path of a tree path (``$.satellites[2].orbit.a`` ->
    ``$.satellites[2].orbit.a_du``); keys of named lists (max_release_days, leg durations and
    variables) become indices when ``msg`` is given. A setting of the constraints' optimiser
    keeps its dotted name (``$.optimiser.mopso.n_particles``: the parameter named
    ``mopso.n_particles``, or a setting under it), which says more than its index.
    ``key_error``: the error is about a named list's key (its ``satellite_id`` or ``name``),
    not its value. A timeline event's ``details`` are fields of the event itself."""
    if not tree_path.startswith("$"):
        return tree_path
    parts: list = []
    pos = 1
    while pos < len(tree_path):
        m = _SEGMENT.match(tree_path, pos)
        if m is None:
            return tree_path
        key, index, quoted = m.groups()
        try:
            parts.append(key if key is not None else int(index) if index is not None else json.loads(quoted))
        except ValueError:
            return tree_path
        pos = m.end()
    if parts and parts[0] == "optimiser":
        return tree_path
    out, node = ["$"], msg
    for j, p in enumerate(parts):
        if isinstance(p, int):
            out.append(f"[{p}]")
            node = _index(node, p)
            continue
        prev = parts[j - 1] if j else None
        if prev in _NAMED_LISTS and node is not None:
            k = _find(node, p)
            if k is None:
                return tree_path
            owner = "satellite_id" if prev == "max_release_days" else "name"
            out.append(f"[{k}].{owner if key_error else _NAMED_LISTS[prev]}")
            node = None
            continue
        if p == "details" and isinstance(prev, int):  # the event's own fields
            continue
        field = _RENAME.get(p, p)
        out.append(f".{field}")
        node = getattr(node, field, None) if node is not None else None
        if field in _OPTIONAL_MESSAGES and j + 1 < len(parts):
            out.append("[0]")
            node = _index(node, 0)
    return "".join(out)


def _index(node, k):
    try:
        return node[k]
    except (TypeError, IndexError, KeyError):
        return None


def _find(items, key):
    for k, it in enumerate(items):
        if str(getattr(it, "satellite_id", getattr(it, "name", None))) == key:
            return k
    return None
