"""constraints@1: the optimiser settings are checked when the document is decoded (field path,
plain words), integers are integers, unknown keys are rejected, budgets are capped; the
scenarios and the recorded bags still decode."""
import json
from pathlib import Path

import pytest

import msg_adapters as ma
from deploy_planner import planning
from deploy_planner.recording import BagReader
from msg_adapters import topics as T
from msg_adapters._common import epoch_jd

from .samples import sample

ROOT = Path(__file__).resolve().parents[2]
SCENARIOS = sorted((ROOT / "scenarios").glob("*.yaml"))
BAGS = sorted((ROOT / "bags").glob("*.mcap"))


def _doc(**optimiser):
    doc = sample("constraints")
    doc["optimiser"] = {"algorithm": "mopso", "mopso": {"n_particles": 20, "n_generations": 30},
                        **optimiser}
    return doc


def _rejects(doc, path, reason_part):
    with pytest.raises(ma.DecodeError) as err:
        ma.decode_constraints(json.dumps(doc))
    assert (err.value.path, reason_part in err.value.reason) == (path, True), err.value.reason
    assert err.value.schema == "constraints@1"
    return err.value.reason


INTEGER_1 = "must be an integer from 1 to 10000"


@pytest.mark.parametrize("value, got", [(-5, "-5"), (0, "0"), ("abc", "'abc'"), (2.5, "2.5"),
                                        (3.0, "3.0"), (True, "true"), (None, "null"), ([4], "a list")])
def test_particles_must_be_an_integer_of_the_range(value, got):
    reason = _rejects(_doc(mopso={"n_particles": value}), "$.optimiser.mopso.n_particles", INTEGER_1)
    assert reason.endswith(f"got {got}")


@pytest.mark.parametrize("section, key, value, path, words", [
    ("mopso", "n_generations", 2.5, "$.optimiser.mopso.n_generations", "must be an integer from 0 to 100000"),
    ("mopso", "n_generations", 10 ** 9, "$.optimiser.mopso.n_generations", "from 0 to 100000"),
    ("mopso", "n_div", 0, "$.optimiser.mopso.n_div", "must be an integer from 1 to 1000"),
    ("mopso", "inertia", "x", "$.optimiser.mopso.inertia", "must be a number >= 0 and <= 10"),
    ("mopso", "mutation_rate", 2, "$.optimiser.mopso.mutation_rate", "<= 1"),
    ("mopso", "max_velocity", -1, "$.optimiser.mopso.max_velocity", "must be a number > 0"),
    ("hybrid", "n_particles", [10, 0], "$.optimiser.hybrid.n_particles[1]", INTEGER_1),
    ("hybrid", "n_particles", 5, "$.optimiser.hybrid.n_particles", "must be a list of 1 to 1000 items"),
    ("hybrid", "n_generations", [], "$.optimiser.hybrid.n_generations", "must hold 1 to 1000 items"),
    ("hybrid", "max_branches", "x", "$.optimiser.hybrid.max_branches", "integer from 1 to 10000"),
    ("hybrid", "r", 0, "$.optimiser.hybrid.r", "integer from 1 to 1000"),
    ("paco", "n_ants", 0, "$.optimiser.paco.n_ants", INTEGER_1),
    ("paco", "limits", [1.0], "$.optimiser.paco.limits", "must hold 2 items"),
    ("paco", "start_node", -1, "$.optimiser.paco.start_node", "integer from 0 to 999"),
    ("paco", "inner", {"n_particles": 2.0}, "$.optimiser.paco.inner.n_particles", INTEGER_1),
    ("leg_variables", "a_d", [1.3, 1.1], "$.optimiser.leg_variables.a_d",
     "lower bound 1.3 is above the upper bound 1.1"),
    ("leg_variables", "a_d", [1.1], "$.optimiser.leg_variables.a_d", "[lower, upper] or one number"),
    ("leg_variables", "coast", [0.0, 1e7], "$.optimiser.leg_variables.coast[1]", "<= 36525"),
    ("low_thrust", "fidelity", "exact", "$.optimiser.low_thrust.fidelity", "must be one of"),
    ("low_thrust", "n_nodes", 4, "$.optimiser.low_thrust.n_nodes", "integer from 8 to 10000"),
    ("phasing", "f_bound", 0.0, "$.optimiser.phasing.f_bound", "must be a number > 0 and <= 1"),
])
def test_section_values(section, key, value, path, words):
    doc = _doc()
    doc["optimiser"].setdefault(section, {})[key] = value
    reason = _rejects(doc, path, words)
    assert "array" not in reason and "Error" not in reason  # plain words, no library text


@pytest.mark.parametrize("key, value, path, words", [
    ("algorithm", "annealing", "$.optimiser.algorithm", "must be one of auto, mopso, hybrid, paco, beam"),
    ("seed", -1, "$.optimiser.seed", "must be an integer from 0"),
    ("seed", 1.5, "$.optimiser.seed", "must be an integer"),
    ("workers", 0, "$.optimiser.workers", "integer from 1 to 256"),
    ("exploit_j2", "no", "$.optimiser.exploit_j2", "must be true or false"),
    ("lambert_max_revs", 10 ** 6, "$.optimiser.lambert_max_revs", "integer from 0 to 20"),
    ("mopso", 5, "$.optimiser.mopso", "must be an object, got 5"),
    ("leg_variables", [1, 2], "$.optimiser.leg_variables", "must be an object, got a list"),
    ("objective", "delta_v", None, None),  # valid with MOPSO ...
])
def test_top_level_values(key, value, path, words):
    doc = _doc(**{key: value})
    if path is None:
        ma.decode_constraints(json.dumps(doc))
        doc["optimiser"]["algorithm"] = "paco"  # ... not with P-ACO (route model's own check)
        _rejects(doc, "$.optimiser.objective", "not available with P-ACO")
        return
    _rejects(doc, path, words)


@pytest.mark.parametrize("where, path", [
    ((), "$.optimiser.swarm"),
    (("mopso",), "$.optimiser.mopso.swarm"),
    (("hybrid",), "$.optimiser.hybrid.swarm"),
    (("hybrid", "mopso"), "$.optimiser.hybrid.mopso.swarm"),
    (("paco",), "$.optimiser.paco.swarm"),
    (("paco", "inner"), "$.optimiser.paco.inner.swarm"),
    (("leg_variables",), "$.optimiser.leg_variables.swarm"),
    (("low_thrust",), "$.optimiser.low_thrust.swarm"),
    (("phasing",), "$.optimiser.phasing.swarm"),
])
def test_unknown_keys_are_rejected_in_every_section(where, path):
    doc = _doc()
    node = doc["optimiser"]
    for key in where:
        node = node.setdefault(key, {})
    node["swarm"] = 40
    _rejects(doc, path, "unknown field; known: ")


def test_unknown_key_that_is_not_an_identifier_is_quoted():
    _rejects(_doc(**{"n particles": 3}), '$.optimiser["n particles"]', "unknown field")


def test_mopso_budget_limit():
    """n_particles x (n_generations + 1) <= MAX_EVALUATIONS: the limit itself is accepted."""
    assert planning.MAX_EVALUATIONS == 1_000_000
    ma.decode_constraints(json.dumps(_doc(mopso={"n_particles": 1000, "n_generations": 999})))
    reason = _rejects(_doc(mopso={"n_particles": 1000, "n_generations": 1000}), "$.optimiser.mopso",
                      "the run would make up to 1001000 route evaluations")
    assert "the limit is 1000000" in reason
    # the wedge of issue 13: 20 particles, 10^9 generations
    _rejects(_doc(mopso={"n_particles": 20, "n_generations": 10 ** 9}),
             "$.optimiser.mopso.n_generations", "from 0 to 100000")


def test_paco_and_hybrid_budget_limits():
    paco = {"n_ants": 100, "n_generations": 100, "inner": {"n_particles": 10, "n_generations": 9}}
    ma.decode_constraints(json.dumps(_doc(algorithm="paco", paco=paco)))  # exactly 10^6
    paco["n_ants"] = 101
    _rejects(_doc(algorithm="paco", paco=paco), "$.optimiser.paco", "1010000 route evaluations")
    # branch-and-bound: the first level alone is known without a manifest
    _rejects(_doc(algorithm="hybrid", hybrid={"n_particles": [10000], "n_generations": [100]}),
             "$.optimiser.hybrid", "1010000 route evaluations")


def test_yaml_gives_the_same_errors(tmp_path):
    path = tmp_path / "c.yaml"
    path.write_text("schema: constraints@1\noptimiser:\n  algorithm: mopso\n"
                    "  mopso: {n_particles: 3.0, n_generations: 2}\n")
    with pytest.raises(ma.DecodeError) as err:
        ma.load_constraints_yaml(path)
    assert err.value.path == "$.optimiser.mopso.n_particles"
    assert err.value.reason == "must be an integer from 1 to 10000, got 3.0"
    scenario = (ROOT / "scenarios" / "seed000_4_4_1_leo6.yaml").read_text()
    bad = tmp_path / "scenario.yaml"
    bad.write_text(scenario.replace("n_particles: 20", "n_particles: -5"))
    with pytest.raises(ma.DecodeError) as err:
        planning.load_scenario(bad)
    assert (err.value.path, err.value.reason) == ("$.optimiser.mopso.n_particles",
                                                  "must be an integer from 1 to 10000, got -5")


def test_the_sample_round_trips():
    c = ma.decode_constraints(json.dumps(sample("constraints")))
    assert ma.decode_constraints(ma.encode(c)) == c


@pytest.mark.parametrize("path", SCENARIOS, ids=lambda p: p.stem)
def test_scenarios_decode_and_fit_their_budgets(path):
    manifest, constraints = planning.load_scenario(path)
    planning.check_inputs(manifest, constraints)  # budgets within the limit for their satellites


@pytest.mark.parametrize("path", BAGS, ids=lambda p: p.stem)
def test_recorded_documents_still_decode(path):
    """The recorded bags' inputs and plans decode, and every epoch in them (timelines too)
    meets the epoch rule. (Whole timelines are not decoded here: the demo bag's timeline has
    events out of start order, rejected by the timeline decoder before this change too.)"""
    seen = set()
    with BagReader(path) as bag:
        for msg in bag:
            seen.add(msg.topic)
            if msg.topic != T.TIMELINE.name:
                ma.decode(msg.text)
                continue
            for k, event in enumerate(json.loads(msg.text)["events"]):
                epoch_jd(f"$.events[{k}].start", event["start"])
                epoch_jd(f"$.events[{k}].end", event["end"])
    assert {T.MANIFEST.name, T.CONSTRAINTS.name, T.PLAN.name} <= seen
