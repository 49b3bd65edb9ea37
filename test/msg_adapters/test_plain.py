"""The plain-document predicates of msg_adapters.schemas (the evaluation round trip's fast
path) accept only what the JSON Schema accepts, and do accept the documents the nodes send."""
import json
import random

import pytest

import msg_adapters as ma
from msg_adapters._tree import check_tree, parse_json
from msg_adapters.schemas import PLAIN, validator

from .samples import sample
from .test_fuzz import mutate_tree


def _result_without_legs():
    doc = sample("eval_result")
    del doc["legs"]
    return doc


SOURCES = {"eval_request": lambda: sample("eval_request@2"), "eval_result": _result_without_legs}


def test_every_plain_predicate_has_a_source():
    assert set(PLAIN) == set(SOURCES)


@pytest.mark.parametrize("name", sorted(PLAIN))
def test_what_the_nodes_send_takes_the_plain_path(name):
    assert PLAIN[name](SOURCES[name]())


def test_a_planner_request_and_an_evaluator_result_take_the_plain_path():
    req = ma.decode(json.dumps(sample("eval_request@2")))
    assert PLAIN["eval_request"](json.loads(ma.encode(req)))
    res = ma.EvalResult(request_id="run-1/3.0.0@evaluator_1", problem=req.problem,
                        costs=((1.0, 2.0), (3.0, 4.0)), evaluator="evaluator_1")
    assert PLAIN["eval_result"](json.loads(ma.encode(res)))


@pytest.mark.parametrize("name", sorted(PLAIN))
def test_plain_accepts_only_schema_valid_documents(name):
    rng = random.Random(20261217)
    accepted = rejected_by_plain = 0
    for _ in range(3000):
        doc = SOURCES[name]()
        for _ in range(rng.choice([1, 1, 2, 3])):
            doc = mutate_tree(rng, doc)
        try:
            tree = parse_json(json.dumps(doc, allow_nan=True))
            check_tree(tree)
        except ma.DecodeError:
            continue
        if PLAIN[name](tree):
            accepted += 1
            errors = list(validator(name).iter_errors(tree))
            assert not errors, (doc, errors[0].message)
        else:
            rejected_by_plain += 1
    assert accepted > 200 and rejected_by_plain > 1000, (accepted, rejected_by_plain)


@pytest.mark.parametrize("value", ["a\n", "", "x" * 129, "tab\there", 7, None])
def test_identifiers_the_plain_path_leaves_to_the_schema(value):
    doc = sample("eval_request@2")
    doc["request_id"] = value
    assert not PLAIN["eval_request"](doc)
