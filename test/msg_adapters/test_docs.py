"""Every JSON/YAML example in docs/wire_formats.md decodes, and the doc covers every schema."""
import re
from pathlib import Path

import pytest

import msg_adapters as ma
from msg_adapters.codec import DOCUMENTS
from msg_adapters.topics import TOPICS

DOC = Path(__file__).resolve().parents[2] / "docs" / "wire_formats.md"
BLOCKS = re.findall(r"```(json|yaml)\n(.*?)```", DOC.read_text(encoding="utf-8"), re.S)


def test_doc_has_examples_of_every_schema():
    seen = {re.search(r'"schema": "([a-z_]+@[0-9]+)"', body).group(1)
            for kind, body in BLOCKS if kind == "json"}
    assert seen == {f"{d.name}@{v}" for d in DOCUMENTS.values() for v in d.versions}


@pytest.mark.parametrize("kind,body", BLOCKS, ids=[f"{k}{i}" for i, (k, _) in enumerate(BLOCKS)])
def test_example_decodes(kind, body):
    obj = ma.decode(body) if kind == "json" else ma.decode_tree(ma.parse_yaml(body))
    assert ma.decode(ma.encode(obj)) == obj


def test_topic_table_matches_doc():
    text = DOC.read_text(encoding="utf-8")
    for t in TOPICS.values():
        q = t.qos
        d = DOCUMENTS[t.schema]
        read = "" if len(d.versions) == 1 else f" ({', '.join(f'@{v}' for v in d.versions[:-1])} read)"
        row = (f"| `{t.name}` | {d.schema}{read} | {q['history']} {q['depth']}, {q['reliability']}, "
               f"{q['durability']} |")
        assert row in text, row
