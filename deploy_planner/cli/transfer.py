"""Print the cost of one transfer between two orbits for each strategy available.

Orbits come from the command line (``--from a,e,i,raan,argp,nu`` in DU and
degrees) or from a YAML file (``deploy-ops transfer FILE.yaml``) of the form::

    body: earth
    epoch: "2026-01-01T00:00:00Z"
    vehicle: {mass: 100, isp: 350}
    from: {a: 1.1, e: 0.1, i: 67, raan: 30, argp: 0, nu: 0}
    to:   {a: 1.3, e: 0.0, i: 67, raan: 0}
    bounds: {a_d: [1.05, 1.5], i_d: [67, 67], tof_max_days: 0.0644}
    samples: 20000
    seed: 1
    r_min: 0.0        # km; default the body's radius
"""
import json
import math

import numpy as np
import yaml

from ..astro.bodies import body_by_name
from ..astro.epochs import iso_to_jd
from ..model import ModelError, Orbit
from ..single_transfer import study
from ._format import table

HELP = "cost of one transfer between two orbits, per strategy"
ORBIT_KEYS = ("a", "e", "i", "raan", "argp", "nu")


def add_arguments(parser):
    parser.add_argument("file", nargs="?", help="YAML file with from/to orbits (see above)")
    parser.add_argument("--from", dest="orbit_from", help="a,e,i,raan,argp,nu (DU, deg)")
    parser.add_argument("--to", dest="orbit_to", help="a,e,i,raan,argp,nu (DU, deg)")
    parser.add_argument("--mass", type=float, help="vehicle mass at departure [kg]")
    parser.add_argument("--isp", type=float, help="specific impulse [s]")
    parser.add_argument("--body", default=None, help="central body (earth, sun)")
    parser.add_argument("--epoch", default=None, help="departure epoch, UTC ISO-8601")
    parser.add_argument("--samples", type=int, default=None, help="samples per strategy")
    parser.add_argument("--seed", type=int, default=None)
    parser.add_argument("--json", action="store_true", help="print the fronts as JSON")


def _orbit(value, name) -> Orbit:
    if isinstance(value, str):
        parts = [p for p in value.split(",") if p.strip()]
        if not 1 <= len(parts) <= 6:
            raise ValueError(f"{name}: expected up to 6 comma-separated values a,e,i,raan,argp,nu")
        value = dict(zip(ORBIT_KEYS, (float(p) for p in parts)))
    if not isinstance(value, dict):
        raise ValueError(f"{name}: expected a mapping of orbital elements")
    unknown = set(value) - set(ORBIT_KEYS) - {"ltan_h"}
    if unknown:
        raise ValueError(f"{name}: unknown element(s) {sorted(unknown)}")
    try:
        return Orbit(**value)
    except ModelError as exc:
        raise ValueError(f"{name}.{exc.field}: {exc.reason}") from None


def load_request(args) -> dict:
    doc = {}
    if args.file:
        with open(args.file) as fh:
            doc = yaml.safe_load(fh) or {}
    vehicle = doc.get("vehicle", {})
    req = {
        "body": body_by_name(args.body or doc.get("body", "earth")),
        "epoch": args.epoch or doc.get("epoch", "2026-01-01T00:00:00Z"),
        "mass": args.mass if args.mass is not None else vehicle.get("mass"),
        "isp": args.isp if args.isp is not None else vehicle.get("isp"),
        "from": _orbit(args.orbit_from or doc.get("from"), "from"),
        "to": _orbit(args.orbit_to or doc.get("to"), "to"),
        "samples": args.samples or int(doc.get("samples", 20000)),
        "seed": args.seed if args.seed is not None else int(doc.get("seed", 0)),
        "bounds": doc.get("bounds", {}) or {},
        "r_min": doc.get("r_min"),
    }
    for key in ("mass", "isp"):
        if req[key] is None or not float(req[key]) > 0:
            raise ValueError(f"vehicle.{key}: a positive value is needed (--{key})")
    return req


def run_study(req):
    b = req["bounds"]
    tof_max = b.get("tof_max_days")
    return study(req["body"], req["from"], req["to"], float(req["mass"]), float(req["isp"]),
                 iso_to_jd(req["epoch"]), samples=req["samples"], seed=req["seed"],
                 r_min=req["r_min"], a_d_bounds_du=tuple(b["a_d"]) if "a_d" in b else None,
                 i_d_bounds_deg=tuple(b["i_d"]) if "i_d" in b else None,
                 tof_max_s=None if tof_max is None else float(tof_max) * 86400.0)


def _rows(fronts):
    rows = []
    for fr in fronts:
        picks = fr.picks()
        if not picks:
            rows.append([fr.strategy, "-", "infeasible", "", "", f"0/{fr.evaluated} feasible"])
            continue
        for label in ("cheapest", "knee", "fastest"):
            j = picks[label]
            vars_ = ", ".join(f"{n}={v:.4g}" for n, v in zip(fr.variable_names, fr.variables[j]))
            rows.append([fr.strategy, label, f"{fr.propellant[j]:.3f}",
                         f"{1000.0 * fr.legs.dv[j].sum():.1f}", f"{fr.duration_days[j]:.4f}",
                         vars_])
    return rows


def to_json(fronts) -> str:
    out = []
    for fr in fronts:
        out.append({
            "strategy": fr.strategy, "evaluated": fr.evaluated, "feasible": fr.feasible,
            "notes": fr.notes, "variable_names": list(fr.variable_names),
            "front": [{"variables": [float(v) for v in fr.variables[j]],
                       "propellant_kg": float(fr.propellant[j]),
                       "dv_km_s": [float(v) for v in fr.legs.dv[j]],
                       "durations_days": dict(zip(fr.legs.part_names,
                                                  (float(t) / 86400.0 for t in fr.legs.durations[j])))}
                      for j in range(fr.legs.n)],
        })
    return json.dumps(out, indent=2)


def main(args) -> int:
    req = load_request(args)
    fronts = run_study(req)
    if args.json:
        print(to_json(fronts))
        return 0
    print(f"transfer from {req['from']} to {req['to']}")
    print(f"vehicle {req['mass']} kg, Isp {req['isp']} s, departure {req['epoch']}, "
          f"{req['samples']} samples per strategy, seed {req['seed']}")
    print(table(["strategy", "point", "propellant [kg]", "dv [m/s]", "duration [d]", "variables"],
                _rows(fronts)))
    for fr in fronts:
        for note in fr.notes:
            print(f"note ({fr.strategy}): {note}")
        print(f"{fr.strategy}: {fr.feasible}/{fr.evaluated} feasible samples, "
              f"{fr.legs.n} on the front")
    return 0
