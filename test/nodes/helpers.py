"""Scenario documents for the node tests (small optimiser budgets)."""
import json
from dataclasses import replace

import msg_adapters
from deploy_planner.planning import load_scenario, plan

SCENARIO = "scenarios/seed000_4_4_1_leo6.yaml"


def scenario(n_particles=20, n_generations=30, manifest_id=None, seed=None):
    """(manifest, constraints) of the demo scenario with the given MOPSO budget."""
    m, c = load_scenario(SCENARIO)
    opt = dict(c.optimiser, mopso={"n_particles": n_particles, "n_generations": n_generations})
    if seed is not None:
        opt["seed"] = seed
    c = replace(c, optimiser=opt)
    if manifest_id:
        m = replace(m, id=manifest_id)
    return m, c


def texts(manifest, constraints):
    return msg_adapters.encode(manifest), msg_adapters.encode(constraints)


def local_front(manifest, constraints, seed=0):
    """The plans' JSON of an in-process run (what the node set must reproduce)."""
    plans, _ = plan(manifest, constraints, seed=seed)
    doc = json.loads(msg_adapters.encode(msg_adapters.PlanSet("x", manifest.id, plans, manifest.body)))
    return doc["plans"]
