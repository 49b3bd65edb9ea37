"""Typed messages of the samples, and hostile mutants of them, for the tests of the nodes.

Over a typed topic a document's structure is fixed (no missing, extra or mistyped field, no
text to parse); what a hostile writer controls is every field's value and every array's
length. :func:`mutate` sets one random field (at any depth) to a value chosen for its type:
non-finite, negative, huge or zero numbers, out-of-range enums and integers, empty, long,
control-character or repeated strings, and arrays emptied, repeated or grown.
"""
import math
import random

from rclpy.serialization import deserialize_message, serialize_message

import msg_adapters
from msg_adapters import typed

from .samples import sample

#: document name -> the sample that holds its current version
CURRENT = {"eval_request": "eval_request@2", "select": "select@2"}

_DOUBLES = [math.nan, math.inf, -math.inf, -1.0, 0.0, 1e308, -1e308, 1e-308]
_STRINGS = ["", "\x01", "a\nb", "x" * 200, "é" * 129, "..", "a..b", " ", "\x7f"]


def valid_message(document: str):
    """The typed message of the sample of ``document`` (its current version)."""
    if document == "eval_problem":  # the sample's texts are not documents a run is made of
        texts = [typed.document_text(valid_message(d)) for d in ("manifest", "constraints")]
        return typed.to_msg(msg_adapters.EvalProblem(sample("eval_problem")["run_id"], *texts))
    obj = msg_adapters.decode_tree(sample(CURRENT.get(document, document)))
    return typed.to_msg(obj)


def copy(msg):
    return deserialize_message(serialize_message(msg), type(msg))


def _fields(msg):
    return list(msg.get_fields_and_field_types().items())


def _slots(msg, rng):
    """(owner, field, type) of every field at any depth, each message's fields once per
    element it is reached through (the first few elements of an array)."""
    out = []
    for name, kind in _fields(msg):
        out.append((msg, name, kind))
        value = getattr(msg, name)
        if hasattr(value, "get_fields_and_field_types"):
            out += _slots(value, rng)
        elif kind.startswith("sequence<") and "/" in kind:
            for item in list(value)[:3]:
                out += _slots(item, rng)
    return out


def _hostile(rng, kind, current):
    if kind in ("double", "float"):
        return rng.choice(_DOUBLES)
    if kind == "string":
        return rng.choice(_STRINGS)
    if kind == "boolean":
        return not current
    if kind.startswith("uint"):
        bits = int(kind[4:])
        return rng.choice([0, 2 ** bits - 1, 2 ** (bits - 1), 7])
    if kind.startswith("int"):
        bits = int(kind[3:])
        return rng.choice([-1, 2 ** (bits - 1) - 1, -(2 ** (bits - 1)), 0])
    if kind.startswith("sequence<double"):
        return [rng.choice(_DOUBLES)] if kind.endswith(", 1>") else [rng.choice(_DOUBLES)] * rng.choice([1, 3])
    if kind.startswith("sequence<string"):
        return rng.choice([[], [rng.choice(_STRINGS)], list(current) * 2])
    if kind.startswith("sequence<"):
        items = list(current)
        choice = rng.random()
        if choice < 0.3 or not items:
            return []
        if choice < 0.7:
            return items + items[:1]  # a repeated element: duplicate ids and names
        return items * 3
    return None


def mutate(rng: random.Random, msg):
    """A copy of ``msg`` with one field (chosen at random, at any depth) set to a hostile
    value; the message itself is left as it is."""
    out = copy(msg)
    slots = _slots(out, rng)
    while True:
        owner, name, kind = rng.choice(slots)
        value = _hostile(rng, kind, getattr(owner, name))
        if value is None:
            continue
        old = getattr(owner, name)
        try:
            setattr(owner, name, value)
            # what no publisher can send, or no subscriber take, is no input (an overfull bounded
            # array: rclpy refuses it at the top level; nested, it is sent and dropped by readers)
            deserialize_message(serialize_message(out), type(out))
        except Exception:  # noqa: BLE001 - the setter's or the serialiser's refusal
            setattr(owner, name, old)
            continue
        return out


def rejection(msg, document: str):
    """The DecodeError the adapters raise for ``msg`` (None if they accept it)."""
    try:
        typed.from_msg(msg, document)
    except msg_adapters.DecodeError as exc:
        return exc
    return None


def rejected_mutants(rng: random.Random, msg, document: str, n: int, max_edits: int = 3):
    """``n`` mutants of ``msg`` (1 to ``max_edits`` hostile fields each) that the adapters
    reject: (message, DecodeError)."""
    out = []
    while len(out) < n:
        m = msg
        for _ in range(rng.randint(1, max_edits)):
            m = mutate(rng, m)
        exc = rejection(m, document)
        if exc is not None:
            out.append((m, exc))
    return out
