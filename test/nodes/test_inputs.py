"""Hostile documents and bursts of manifests through the live planner (the killed recorder is in
test_recorder.py)."""
import json

import pytest

import msg_adapters
from msg_adapters import topics as T
from msg_adapters import typed

from .helpers import scenario, texts


def _set(path, value):
    """An edit of a typed message: ``path`` of attributes and indices, the last one set."""
    def edit(msg):
        owner = msg
        for p in path[:-1]:
            owner = owner[p] if isinstance(p, int) else getattr(owner, p)
        if isinstance(path[-1], int):
            owner[path[-1]] = value
        else:
            setattr(owner, path[-1], value)
    return edit


def _append_first_satellite(msg):
    msg.satellites = list(msg.satellites) + [msg.satellites[0]]


def _bogus_setting(msg):
    from rcl_interfaces.msg import Parameter, ParameterValue

    msg.optimiser = list(msg.optimiser) + [Parameter(name="bogus", value=ParameterValue(type=1, bool_value=True))]


#: (topic, edit of the scenario's message, the path of the field the adapters name)
EDITS = [
    (T.MANIFEST, _set(["start_epoch", "nanosec"], 2_000_000_000), "$.start_epoch"),
    (T.MANIFEST, _set(["vehicle", "isp_s"], -1.0), "$.vehicle.isp_s"),
    (T.MANIFEST, _set(["satellites", 0, "orbit", "e"], 1.5), "$.satellites[0].orbit.e"),
    (T.MANIFEST, _set(["satellites", 1, "mass_kg"], float("nan")), "$.satellites[1].mass_kg"),
    (T.MANIFEST, _set(["vehicle", "propulsion"], 9), "$.vehicle.propulsion"),
    (T.MANIFEST, _set(["start_orbit", "a_du"], 0.5), "$.start_orbit.a_du"),
    (T.MANIFEST, _append_first_satellite, None),
    (T.MANIFEST, _set(["body"], "moon"), "$.body"),
    (T.CONSTRAINTS, _set(["penalty_factor"], 0.0), "$.penalty_factor"),
    (T.CONSTRAINTS, _set(["max_mission_days"], [-1.0]), "$.max_mission_days"),
    (T.CONSTRAINTS, _bogus_setting, "$.optimiser.bogus"),
]


def hostile(n):
    """n rejected (topic, message, expected path) of the scenario's typed messages, one hostile
    field each (the paths name the messages' fields: units in their names), or a message
    left at its defaults."""
    from msg_adapters import typed

    from ..msg_adapters.typed_mutants import copy, rejection

    m, c = scenario(4, 1)
    base = {T.MANIFEST.name: typed.to_msg(m), T.CONSTRAINTS.name: typed.to_msg(c)}
    out = []
    for k in range(n):
        if k % 6 == 5:
            topic, msg, path = T.MANIFEST, T.MANIFEST.msg_class(), "$.satellites"
        else:
            topic, edit, path = EDITS[k % len(EDITS)]
            msg = copy(base[topic.name])
            edit(msg)
            if topic is T.MANIFEST:
                msg.id = f"hostile-{k}"
            path = path or f"$.satellites[{len(msg.satellites) - 1}].id"
        exc = rejection(msg, topic.schema)
        assert exc is not None and exc.path == path, (k, path, exc)
        out.append((topic, msg, path))
    return out


def _start_planner(nodes, probe, **params):
    nodes.start("planner", params=params)
    probe.wait_readers(T.MANIFEST, ["planner"], 60)
    probe.wait_readers(T.CONSTRAINTS, ["planner"], 60)


def _check_hostile(nodes, probe, n):
    _start_planner(nodes, probe, remote_evaluation=False)
    cases = hostile(n)
    for topic, msg, _ in cases:
        probe.publish(topic, msg)
    probe.spin_until(lambda: len(probe.got[T.ERRORS.name]) >= len(cases), 60, "one error per document")
    probe.spin_for(0.5)
    errors = probe.docs(T.ERRORS.name)
    assert len(errors) == len(cases)
    # one error per document, naming its field (order across topics is not guaranteed)
    from collections import Counter
    assert Counter((e["topic"], e["path"], e["raw"]) for e in errors) == \
        Counter((t.name, path, typed.document_text(msg)[:1024]) for t, msg, path in cases)
    assert {e["node"] for e in errors} == {"planner"}
    _still_plans(probe, "after-hostile")


def _still_plans(probe, manifest_id, timeout_s=60):
    """The planner still serves: a valid scenario published now is planned."""
    mt, ct = texts(*scenario(4, 2, manifest_id=manifest_id))
    probe.publish(T.CONSTRAINTS, ct)
    probe.publish(T.MANIFEST, mt)
    probe.spin_until(lambda: any(d["manifest_id"] == manifest_id for d in probe.docs(T.PLAN.name)),
                     timeout_s, f"a plan of {manifest_id}")


def _unchecked_constraints(tree):
    """The Constraints message of a constraints tree, without the checks (a bad setting)."""
    from msg_adapters.typed.documents import constraints_msg

    return constraints_msg(tree)


@pytest.mark.timeout(120)
def test_bad_optimiser_settings_are_errors_of_the_constraints(nodes, probe):
    """Issue 13: a bad optimiser setting comes back on /deploy/errors as an error of
    /deploy/constraints naming the field, in words, when the document arrives; a setting valid
    alone but wrong for the manifest (a_d bounds below the Earth's surface; was '$: planning
    failed: cannot reshape array of size 0 ...') when the run starts; the planner keeps planning."""
    _start_planner(nodes, probe, remote_evaluation=False)
    errors = lambda: probe.docs(T.ERRORS.name)  # noqa: E731
    m, c = scenario(4, 1, manifest_id="bad-optimiser")
    cdoc = json.loads(msg_adapters.encode(c))
    for value, got in ((-5, "-5"), (2.5, "2.5"), ("abc", "'abc'")):  # integer, double, string parameters
        cdoc["optimiser"]["mopso"]["n_particles"] = value
        probe.publish(T.CONSTRAINTS, _unchecked_constraints(cdoc))
    probe.spin_until(lambda: len(errors()) >= 3, 30, "three errors of the constraints")
    assert [(e["topic"], e["path"], e["reason"]) for e in errors()] == [
        (T.CONSTRAINTS.name, "$.optimiser.mopso.n_particles", f"must be an integer from 1 to 10000, got {got}")
        for got in ("-5", "2.5", "'abc'")]
    cdoc["optimiser"]["mopso"]["n_particles"] = 4
    cdoc["optimiser"]["leg_variables"]["a_d"] = [0.5, 0.9]
    ctext = json.dumps(cdoc)
    probe.publish(T.CONSTRAINTS, ctext)
    probe.publish(T.MANIFEST, msg_adapters.encode(m))
    probe.spin_until(lambda: len(errors()) >= 4, 60, "the error of the run")
    e = errors()[3]
    sent = typed.document_text(typed.to_msg(msg_adapters.decode(ctext)))
    assert (e["topic"], e["path"], e["raw"]) == (T.CONSTRAINTS.name, "$.optimiser.leg_variables.a_d", sent)
    assert e["reason"].startswith("lower bound 0.5 DU (3189.1 km) is not above the earth's surface")
    probe.spin_until(lambda: any(d["state"] == "aborted" for d in probe.docs(T.STATUS.name)), 30,
                     "the run aborted")
    assert not any(d["manifest_id"] == "bad-optimiser" for d in probe.docs(T.PLAN.name))
    _still_plans(probe, "after-bad-optimiser")
    assert len(errors()) == 4


@pytest.mark.timeout(120)
def test_hostile_documents_each_get_one_error(nodes, probe):
    _check_hostile(nodes, probe, 200)


@pytest.mark.validate
@pytest.mark.timeout(900)
def test_hostile_documents_large(nodes, probe):
    _check_hostile(nodes, probe, 5000)


def fuzzed(n, seed=20261213):
    """n fuzzed Manifest/Constraints messages that the adapters reject: (topic, message, path).

    The mutators of test/msg_adapters/typed_mutants.py (1 to 3 hostile fields each) applied
    to the scenario's messages; accepted mutants are skipped."""
    import random

    from ..msg_adapters.typed_mutants import rejected_mutants

    rng = random.Random(seed)
    m, c = scenario(4, 1)
    n_manifests = sum(rng.random() < 0.7 for _ in range(n))
    out = [(T.MANIFEST, msg, exc.path) for msg, exc in rejected_mutants(rng, typed.to_msg(m), "manifest", n_manifests)]
    out += [(T.CONSTRAINTS, msg, exc.path)
            for msg, exc in rejected_mutants(rng, typed.to_msg(c), "constraints", n - n_manifests)]
    rng.shuffle(out)
    return out


@pytest.mark.timeout(600)
@pytest.mark.parametrize("n_docs", [2_000, pytest.param(10_000, marks=pytest.mark.validate)])
def test_fuzzed_documents_each_get_one_error(nodes, probe, n_docs):
    """Fuzzed typed inputs through the live planner (2,000 in make test, 10,000 in make validate):
    one ErrorReport each, naming the field the adapters name, and the planner still plans a valid
    manifest afterwards."""
    _start_planner(nodes, probe, remote_evaluation=False)
    cases = fuzzed(n_docs)
    for k, (topic, msg, _) in enumerate(cases):
        # at most 250 unanswered (the planner's input queues hold 1000): a test of answers,
        # not of throughput
        probe.spin_until(lambda: k - len(probe.got[T.ERRORS.name]) < 250, 60, "the planner to keep up")
        probe.publish(topic, msg)
    probe.spin_until(lambda: len(probe.got[T.ERRORS.name]) >= len(cases), 120, "one error per document")
    probe.spin_for(0.5)
    errors = probe.docs(T.ERRORS.name)
    assert len(errors) == len(cases)
    from collections import Counter
    assert Counter((e["topic"], e["path"]) for e in errors) == Counter((t.name, path) for t, _, path in cases)
    _still_plans(probe, "after-fuzz")


def _burst(nodes, probe, n, policy):
    _start_planner(nodes, probe, remote_evaluation=False, on_new_manifest=policy, settle_s=0.0)
    m, c = scenario(4, 1)
    probe.publish(T.CONSTRAINTS, msg_adapters.encode(c))
    ids = [f"burst-{k}" for k in range(n)]
    from dataclasses import replace
    for mid in ids:
        probe.publish(T.MANIFEST, msg_adapters.encode(replace(m, id=mid)))

    def terminal():
        return {d["run_id"].split(".")[0]: d["state"] for d in probe.docs(T.STATUS.name)
                if d["state"] in ("finished", "aborted")}
    probe.spin_until(lambda: len(terminal()) >= n, 60 + n * 0.5, "a terminal status per manifest")
    probe.spin_for(0.3)
    states = terminal()
    assert sorted(states) == sorted(i.replace("-", "_") for i in ids) or sorted(states) == sorted(ids)
    planned = {d["manifest_id"] for d in probe.docs(T.PLAN.name)}
    finished = {k for k, s in states.items() if s == "finished"}
    assert planned == finished
    return states


@pytest.mark.timeout(150)
def test_burst_of_manifests_cancel_running(nodes, probe):
    states = _burst(nodes, probe, 12, "cancel_running")
    assert states["burst-11"] == "finished"


@pytest.mark.timeout(900)
@pytest.mark.parametrize("n_manifests", [250, pytest.param(1000, marks=pytest.mark.validate)])
def test_burst_of_manifests_queue_policy(nodes, probe, n_manifests):
    """Manifests back to back, queue policy (250 in make test, 1000 in make validate: about
    2 min): every one planned, none lost."""
    states = _burst(nodes, probe, n_manifests, "queue")
    assert set(states.values()) == {"finished"}
