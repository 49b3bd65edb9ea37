"""Fuzz: >= 10,000 mutated documents; decode returns a valid object or raises DecodeError.

A seeded mutator starts from the valid samples of every schema and applies
tree mutations (delete, retype, hostile values, unknown keys, sign flips,
swaps) and text mutations (truncation, byte flips, insertions, duplicate
keys, invalid UTF-8). Any exception other than DecodeError fails the test,
and an accepted document must survive a second encode/decode unchanged.
"""
import copy
import json
import math
import random
from collections import Counter

import msg_adapters as ma

from .samples import NAMES, sample

N_DOCUMENTS = 10_000
SEED = 20260101

HOSTILE = [None, True, False, 0, -1, 1, 2 ** 31, 2 ** 64, -2 ** 70, 0.5, -1e-300, 1e308, -1e308,
           float("nan"), float("inf"), float("-inf"), "", "x", "x" * 300, "\u0000", "\ud800",
           "manifest@1", "NaN", "2026-02-30T00:00:00Z", [], [[]], [1, "a", None], {}, {"a": {}},
           {"schema": "manifest@1"}, 360.0, 179.9, 24.0, 0.999999, 1.0, 1e-9]


def _hostile(rng: random.Random):
    """A fresh copy of one HOSTILE value: a mutation must not change the list (a value put
    in one document and then mutated in it would reach later documents and tests, and once
    made a document that contains itself)."""
    return copy.deepcopy(rng.choice(HOSTILE))


def _nodes(tree, path=()):
    yield path, tree
    if isinstance(tree, dict):
        for k, v in tree.items():
            yield from _nodes(v, path + (k,))
    elif isinstance(tree, list):
        for i, v in enumerate(tree):
            yield from _nodes(v, path + (i,))


def _get(tree, path):
    for p in path:
        tree = tree[p]
    return tree


def mutate_tree(rng: random.Random, doc):
    nodes = list(_nodes(doc))
    path, node = rng.choice(nodes)
    op = rng.randrange(8)
    if not path:
        if op < 4:
            doc["extra_field"] = _hostile(rng)
        else:
            doc["schema"] = rng.choice(["manifest@2", "plan@1", "status@1", "nope@1", 1, None])
        return doc
    parent, key = _get(doc, path[:-1]), path[-1]
    if op == 0:
        del parent[key]
    elif op == 1:
        parent[key] = _hostile(rng)
    elif op == 2 and isinstance(node, (int, float)) and not isinstance(node, bool):
        parent[key] = -node if rng.random() < 0.5 else node * rng.choice([0, 2, 10, 1e6, 1e-6])
    elif op == 3 and isinstance(node, dict):
        node[rng.choice(["zz", "schema", "a", "id", ""])] = _hostile(rng)
    elif op == 4 and isinstance(node, list) and node:
        node.append(json.loads(json.dumps(rng.choice(node))))  # repeated element (duplicate ids)
    elif op == 5:
        other_path, other = rng.choice(nodes)
        if other_path and other_path[:len(path)] != path and path[:len(other_path)] != other_path:
            parent[key] = json.loads(json.dumps(other, allow_nan=True))
    elif op == 6 and isinstance(node, str):
        parent[key] = node[: rng.randrange(len(node) + 1)] + rng.choice(["", "Z", "\u0085", "@9", "é"])
    else:
        parent[key] = [node] if rng.random() < 0.5 else {"v": node}
    return doc


def mutate_text(rng: random.Random, text: str):
    op = rng.randrange(7)
    pos = rng.randrange(len(text) + 1)
    if op == 0:
        return text[:pos]
    if op == 1:
        return text[:pos] + rng.choice('{}[]",:0e.-') + text[pos:]
    if op == 2:
        return text[:pos] + text[pos + 1:]
    if op == 3:
        return text.replace('"id":', '"id": "dup", "id":', 1)
    if op == 4:
        return (text[:pos] + "\x00\xff" + text[pos:]).encode("utf-8", "surrogatepass")
    if op == 5:
        return text.encode("utf-8")[:pos] + b"\xc3"  # cut inside a UTF-8 sequence
    return "[" * rng.randrange(1, 3000) + text


def test_fuzz_only_decode_errors():
    rng = random.Random(SEED)
    outcome = Counter()
    for n in range(N_DOCUMENTS):
        name = NAMES[n % len(NAMES)]
        doc = sample(name)
        for _ in range(rng.choice([1, 1, 1, 2, 3])):
            doc = mutate_tree(rng, doc)
        text = json.dumps(doc, allow_nan=True)
        if rng.random() < 0.25:
            text = mutate_text(rng, text)
        try:
            obj = ma.decode(text)
        except ma.DecodeError as exc:
            assert exc.path.startswith("$"), exc
            assert exc.reason
            outcome["rejected"] += 1
            continue
        # accepted: it is a valid object, so it survives another round trip unchanged
        again = ma.decode(ma.encode(obj))
        assert again == obj, (text, obj)
        outcome["accepted"] += 1
    assert sum(outcome.values()) == N_DOCUMENTS
    # the mutator must exercise both outcomes for the test to mean anything
    assert outcome["accepted"] > 0.05 * N_DOCUMENTS, outcome
    assert outcome["rejected"] > 0.5 * N_DOCUMENTS, outcome


def test_fuzz_yaml_front_end():
    """The YAML path of the console under the same mutations (fewer documents)."""
    import yaml

    rng = random.Random(SEED + 1)
    for n in range(1000):
        doc = sample(NAMES[n % len(NAMES)])
        doc = mutate_tree(rng, doc)
        text = yaml.safe_dump(doc, allow_unicode=True)
        if rng.random() < 0.3:
            pos = rng.randrange(len(text) + 1)
            text = text[:pos] + rng.choice([": ", "- ", "&a ", "*a", "\t", "!!python/object:x ", "? "]) + text[pos:]
        try:
            obj = ma.decode_tree(ma.parse_yaml(text))
        except ma.DecodeError:
            continue
        assert ma.decode(ma.encode(obj)) == obj


def test_hostile_values_list_is_hostile():
    assert any(isinstance(v, float) and math.isnan(v) for v in HOSTILE)


def test_mutations_leave_the_hostile_values_unchanged():
    before = json.dumps(HOSTILE, allow_nan=True)
    rng = random.Random(SEED + 2)
    for n in range(2000):
        doc = sample(NAMES[n % len(NAMES)])
        for _ in range(3):
            doc = mutate_tree(rng, doc)
    assert json.dumps(HOSTILE, allow_nan=True) == before
