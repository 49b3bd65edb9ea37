"""Hostile documents and bursts of manifests through the live planner (the killed recorder is in
test_recorder.py)."""
import json

import pytest

import msg_adapters
from msg_adapters import topics as T

from .helpers import scenario, texts


def hostile(n):
    """n rejected (topic, text) pairs derived from valid documents, and their expected paths."""
    m, c = scenario(4, 1)
    mdoc, cdoc = json.loads(msg_adapters.encode(m)), json.loads(msg_adapters.encode(c))
    edits = [
        lambda d: d.pop("start_epoch"), lambda d: d.update(extra=1),
        lambda d: d["vehicle"].update(isp=-1), lambda d: d["satellites"][0]["orbit"].update(e=1.5),
        lambda d: d["satellites"][1].update(mass="5"), lambda d: d.update(schema="manifest@9"),
        lambda d: d["start_orbit"].update(a=0.5), lambda d: d["satellites"].append(d["satellites"][0]),
    ]
    cedits = [lambda d: d.update(penalty_factor=0), lambda d: d.update(max_mission_days="x"),
              lambda d: d.update(bogus=True)]
    out = []
    for k in range(n):
        if k % 5 == 4:
            topic, text = T.MANIFEST, "{not json" + str(k)
        elif k % 5 == 3:
            d = json.loads(json.dumps(cdoc))
            cedits[k % len(cedits)](d)
            topic, text = T.CONSTRAINTS, json.dumps(d)
        else:
            d = json.loads(json.dumps(mdoc))
            edits[k % len(edits)](d)
            d["id"] = f"hostile-{k}"
            topic, text = T.MANIFEST, json.dumps(d)
        try:
            msg_adapters.decode(text, expected=topic.schema)
        except msg_adapters.DecodeError as exc:
            out.append((topic, text, exc.path))
            continue
        raise AssertionError(f"edit {k} left a valid document")
    return out


def _start_planner(nodes, probe, **params):
    nodes.start("planner", params=params)
    probe.wait_readers(T.MANIFEST, ["planner"], 60)
    probe.wait_readers(T.CONSTRAINTS, ["planner"], 60)


def _check_hostile(nodes, probe, n):
    _start_planner(nodes, probe, remote_evaluation=False)
    cases = hostile(n)
    for topic, text, _ in cases:
        probe.publish(topic, text)
    probe.spin_until(lambda: len(probe.got[T.ERRORS.name]) >= len(cases), 60, "one error per document")
    probe.spin_for(0.5)
    errors = probe.docs(T.ERRORS.name)
    assert len(errors) == len(cases)
    # one error per document, naming its field (order across topics is not guaranteed)
    from collections import Counter
    assert Counter((e["topic"], e["path"], e["raw"]) for e in errors) == \
        Counter((t.name, path, text[:1024]) for t, text, path in cases)
    assert {e["node"] for e in errors} == {"planner"}
    _still_plans(probe, "after-hostile")


def _still_plans(probe, manifest_id, timeout_s=60):
    """The planner still serves: a valid scenario published now is planned."""
    mt, ct = texts(*scenario(4, 2, manifest_id=manifest_id))
    probe.publish(T.CONSTRAINTS, ct)
    probe.publish(T.MANIFEST, mt)
    probe.spin_until(lambda: any(d["manifest_id"] == manifest_id for d in probe.docs(T.PLAN.name)),
                     timeout_s, f"a plan of {manifest_id}")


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
    for value, got in ((-5, "-5"), (2.5, "2.5"), ("abc", "'abc'")):
        cdoc["optimiser"]["mopso"]["n_particles"] = value
        probe.publish(T.CONSTRAINTS, json.dumps(cdoc))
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
    assert (e["topic"], e["path"], e["raw"]) == (T.CONSTRAINTS.name, "$.optimiser.leg_variables.a_d", ctext)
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
    """n fuzzed manifest/constraints texts that the adapters reject: (topic, text, path).

    The mutators of test/msg_adapters/test_fuzz.py applied to the scenario's documents;
    accepted mutants (valid documents) and byte strings (not a std_msgs/String) are skipped."""
    import random

    from ..msg_adapters.test_fuzz import mutate_text, mutate_tree

    rng = random.Random(seed)
    m, c = scenario(4, 1)
    base = {T.MANIFEST.name: json.loads(msg_adapters.encode(m)),
            T.CONSTRAINTS.name: json.loads(msg_adapters.encode(c))}
    out = []
    while len(out) < n:
        topic = T.MANIFEST if rng.random() < 0.7 else T.CONSTRAINTS
        doc = json.loads(json.dumps(base[topic.name]))
        for _ in range(rng.choice([1, 1, 2, 3])):
            doc = mutate_tree(rng, doc)
        text = json.dumps(doc, allow_nan=True)
        if rng.random() < 0.25:
            text = mutate_text(rng, text)
        if not isinstance(text, str):  # json.dumps escapes the rest to ASCII
            continue
        try:
            msg_adapters.decode(text, expected=topic.schema)
        except msg_adapters.DecodeError as exc:
            out.append((topic, text, exc.path))
    return out


@pytest.mark.timeout(600)
@pytest.mark.parametrize("n_docs", [2_000, pytest.param(10_000, marks=pytest.mark.validate)])
def test_fuzzed_documents_each_get_one_error(nodes, probe, n_docs):
    """Fuzzed inputs through the live planner (2,000 in make test, 10,000 in make validate): one
    error@1 each, naming the field the adapters name, and the planner still plans a valid
    manifest afterwards."""
    _start_planner(nodes, probe, remote_evaluation=False)
    cases = fuzzed(n_docs)
    for k, (topic, text, _) in enumerate(cases):
        # at most 250 unanswered (the planner's input queues hold 1000): a test of answers,
        # not of throughput
        probe.spin_until(lambda: k - len(probe.got[T.ERRORS.name]) < 250, 60, "the planner to keep up")
        probe.publish(topic, text)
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
