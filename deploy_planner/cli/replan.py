"""Replan from a recording's inputs (offline: no node set needed).

``deploy-ops replan BAG [--run RUN] [--constraints FILE] [--from-release K] [--out FILE] [--check]``

The recorded plan of run ``RUN`` (default: the last plan in the bag) names, in
its run id, the manifest and constraints it was planned from (their digests)
and the seed; those documents are taken from the bag and planned again with
:func:`deploy_planner.planning.plan`. With unchanged inputs the front equals the
recorded one exactly (``--check`` exits 1 if not). ``--constraints FILE``
replaces the constraints. ``--from-release K`` replans the rest of the mission
from the vehicle state after release K of the scheduled plan (the recorded
timeline's plan, else plan 0): start orbit and epoch of that release, the
remaining propellant, the remaining satellites with their targets drifted by
the secular J2 rates to that epoch; release deadlines and the mission limit
are shifted by the elapsed time. Slot references of orbits already served are
not carried over (the first release after K sets them again).

A run bounded by wall time (the portfolio's default budget, or ``budget.wall_s``)
evaluates as many routes as the machine managed then, so its front cannot be
reproduced exactly: the replan says so and compares the hypervolumes of the two
fronts' feasible plans at one reference point instead; ``--check`` then exits 3
(not checkable exactly).
"""
import json
import sys
from dataclasses import replace

HELP = "replan from a recording's inputs, optionally after release K"


def add_arguments(parser):
    parser.add_argument("bag", help="MCAP bag written by the recorder")
    parser.add_argument("--run", default=None, help="run id of the recorded plan (default: the last)")
    parser.add_argument("--constraints", default=None, help="constraints@1 YAML replacing the recorded ones")
    parser.add_argument("--from-release", type=int, default=None, metavar="K",
                        help="replan after release K (1-based) of the scheduled plan")
    parser.add_argument("--seed", type=int, default=None, help="seed (default: the recorded run's)")
    parser.add_argument("--out", default=None, help="write the new front (plan@2 JSON) here")
    parser.add_argument("--check", action="store_true",
                        help="exit 1 unless the new front equals the recorded one (3: the run was "
                             "bounded by wall time, not reproducible exactly)")


def recorded_inputs(messages, run_id=None):
    """(plan doc, manifest text, constraints text, seed, timeline doc or None) of a recorded run."""
    from ..nodes._common import digest, parse_run_id, run_seed

    plans = [json.loads(m.text) for m in messages if m.topic == "/deploy/plan"]
    if run_id is not None:
        plans = [p for p in plans if p.get("run_id") == run_id]
    if not plans:
        raise ValueError("the bag holds no recorded plan" + (f" of run {run_id!r}" if run_id else ""))
    plan_doc = plans[-1]
    key = parse_run_id(plan_doc["run_id"])
    if key is None:
        raise ValueError(f"run id {plan_doc['run_id']!r} was not made by the planner node")
    manifests = {digest(m.text): m.text for m in messages if m.topic == "/deploy/manifest"}
    constraints = {digest(m.text): m.text for m in messages if m.topic == "/deploy/constraints"}
    constraints[digest("")] = ""
    for m in messages:  # the planner's copy for the evaluators: the inputs of the run then running,
        if m.topic != "/deploy/eval/problem":  # in the bag of a recorder restarted after the
            continue                           # console that published them had exited
        try:
            doc = json.loads(m.text)
            manifests.setdefault(digest(doc["manifest"]), doc["manifest"])
            constraints.setdefault(digest(doc["constraints"]), doc["constraints"])
        except (ValueError, KeyError, TypeError):
            continue
    if key[0] not in manifests or key[1] not in constraints:
        raise ValueError(f"the inputs of run {plan_doc['run_id']!r} are not in the bag")
    timelines = [json.loads(m.text) for m in messages if m.topic == "/deploy/timeline"]
    timelines = [t for t in timelines if t.get("run_id") == plan_doc["run_id"]]
    return (plan_doc, manifests[key[0]], constraints[key[1]], run_seed(plan_doc["run_id"]),
            timelines[-1] if timelines else None)


def after_release(manifest, constraints, plan, k: int):
    """(manifest, constraints) of the rest of the mission after release ``k`` of ``plan``."""
    from ..astro.bodies import body_by_name
    from ..astro.epochs import iso_to_jd
    from ..astro.j2 import drift_elements
    from ..model import Orbit

    if not 1 <= k < len(plan.releases):
        raise ValueError(f"--from-release must be in 1..{len(plan.releases) - 1}, got {k}")
    body = body_by_name(manifest.body)
    rel = plan.releases[k - 1]
    jd0, jd = manifest.start_jd, iso_to_jd(rel.epoch)
    dt_s, dt_d = (jd - jd0) * 86400.0, jd - jd0
    done = set(plan.order[:k])
    sats = []
    for s in manifest.satellites:
        if s.id in done:
            continue
        kep = drift_elements(body.mu, body.radius, body.j2, s.orbit.to_kep(body, jd0), dt_s)
        sats.append(replace(s, orbit=Orbit.from_kep(kep, body)))
    payload = sum(s.mass for s in sats)
    vehicle = replace(manifest.vehicle, propellant=max(0.0, rel.mass_after - manifest.vehicle.dry_mass - payload))
    new_manifest = replace(manifest, id=f"{manifest.id}-after{k}", start_epoch=rel.epoch,
                           start_orbit=rel.arrival, satellites=tuple(sats))
    new_manifest = replace(new_manifest, vehicle=vehicle)
    left = {sid: d - dt_d for sid, d in constraints.max_release_days.items() if sid not in done}
    late = [sid for sid, d in left.items() if d <= 0]
    if late:
        raise ValueError(f"release deadline of {late} has passed at release {k}")
    mission = None if constraints.max_mission_days is None else constraints.max_mission_days - dt_d
    if mission is not None and mission <= 0:
        raise ValueError(f"the mission duration limit has passed at release {k}")
    budget = constraints.propellant_budget
    if budget is not None:
        used = manifest.vehicle.propellant + sum(s.mass for s in manifest.satellites) \
            - (rel.mass_after - manifest.vehicle.dry_mass)
        budget = max(1e-9, budget - used)
    new_constraints = replace(constraints, max_release_days=left, max_mission_days=mission,
                              propellant_budget=budget)
    return new_manifest, new_constraints


def _wall_bounded_words(wall_s: float, recorded: list, replanned: list) -> str:
    """Why a wall-bounded run's front differs, and the two fronts' hypervolumes (feasible
    plans, [kg d], at 1.1 x the nadir of both)."""
    import numpy as np

    from ..routing.pareto import hypervolume_2d

    def F(plans):
        return np.array([[p["propellant"], p["duration"]] for p in plans if p.get("feasible", True)],
                        float).reshape(-1, 2)
    a, b = F(recorded), F(replanned)
    words = (f"the run was bounded by wall time ({wall_s:g} s): its front depends on how many routes "
             "the machine evaluated in it and is not reproduced exactly")
    if len(a) and len(b):
        ref = np.vstack([a, b]).max(axis=0) * 1.1
        ha, hb = hypervolume_2d(a, ref), hypervolume_2d(b, ref)
        words += (f"; hypervolume of the feasible plans at ({ref[0]:.4g} kg, {ref[1]:.4g} d): recorded "
                  f"{ha:.6g}, replanned {hb:.6g} (ratio {hb / ha if ha else float('inf'):.3f})")
    return words


def _without_finders(plans: list) -> list:
    return [{k: v for k, v in p.items() if k != "found_by"} for p in plans]


def main(args) -> int:
    import msg_adapters

    from ..planning import plan
    from .replay import read_messages

    messages = read_messages(args.bag)
    plan_doc, mtext, ctext, seed, timeline = recorded_inputs(messages, args.run)
    manifest = msg_adapters.decode_manifest(mtext)
    constraints = msg_adapters.decode_constraints(ctext) if ctext else msg_adapters.decode_constraints(
        '{"schema": "constraints@1"}')
    if args.constraints:
        constraints = msg_adapters.load_constraints_yaml(args.constraints)
    seed = args.seed if args.seed is not None else (seed or 0)
    same_inputs = not args.constraints and args.from_release is None
    if args.from_release is not None:
        recorded = msg_adapters.decode_plan(json.dumps(plan_doc))
        index = timeline["plan_index"] if timeline else 0
        manifest, constraints = after_release(manifest, constraints, recorded.plans[index], args.from_release)
        # through the wire checks, as the planner would see them
        manifest = msg_adapters.decode_manifest(msg_adapters.encode(manifest))
    plans, info = plan(manifest, constraints, seed=seed)
    run_id = plan_doc["run_id"] if same_inputs else f"{plan_doc['run_id']}-replan"
    doc = json.loads(msg_adapters.encode(msg_adapters.PlanSet(run_id=run_id, manifest_id=manifest.id,
                                                              plans=plans, body=manifest.body)))
    print(f"replanned {manifest.id} (seed {seed}): {len(plans)} plans, {info.n_evaluations} evaluations "
          f"in {info.wall_time_s:.2f} s")
    for k, p in enumerate(plans):
        print(f"  {k:3d}  propellant {p.propellant:10.4f} kg  duration {p.duration:10.4f} d  "
              f"order {' '.join(p.order)}{'' if p.feasible else '  infeasible'}")
    if args.out:
        with open(args.out, "w", encoding="utf-8") as fh:
            json.dump(doc, fh, indent=1)
    if same_inputs:
        # plan@1 recordings name no finder (plan@2's found_by): the plans themselves must agree
        equal = _without_finders(doc["plans"]) == _without_finders(plan_doc["plans"])
        print("front identical to the recorded one" if equal else "front DIFFERS from the recorded one")
        if not equal and info.budget.get("wall_s") is not None:
            print(_wall_bounded_words(info.budget["wall_s"], plan_doc["plans"], doc["plans"]))
            return 3 if args.check else 0
        if args.check and not equal:
            return 1
    elif args.check:
        print("--check needs unchanged inputs", file=sys.stderr)
        return 2
    return 0
