"""The JSON Schemas' string patterns: an identifier or a name ends where the string ends (Python's
re, which jsonschema uses, lets "$" match before a final newline: "demo\\n" passed as an id)."""
import json

import pytest

import msg_adapters as ma

from .samples import sample


@pytest.mark.parametrize("name,keys", [
    ("manifest", ("id",)), ("manifest", ("satellites", 0, "id")), ("manifest", ("strategy",)),
    ("cancel", ("request_id",)), ("cancel", ("run_id",)), ("select@2", ("request_id",)),
    ("plan", ("plans", 0, "releases", 0, "leg", "kind")),
])
@pytest.mark.parametrize("tail", ["\n", "\r\n", "\x00"])
def test_no_trailing_control_character(name, keys, tail):
    doc = sample(name)
    node = doc
    for k in keys[:-1]:
        node = node[k]
    node[keys[-1]] += tail
    with pytest.raises(ma.DecodeError) as err:
        ma.decode(json.dumps(doc))
    assert err.value.path == "$" + "".join(f"[{k}]" if isinstance(k, int) else f".{k}" for k in keys)
    assert "does not match" in err.value.reason


def test_unicode_identifiers_still_pass():
    doc = sample("cancel")
    doc["run_id"] = "\u00e9\u20ac\U0001f680 run"
    assert ma.decode_cancel(json.dumps(doc)).run_id == doc["run_id"]
