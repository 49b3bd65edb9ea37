"""encode -> decode -> equal, for every schema, on hypothesis-generated valid objects."""
import pytest
from hypothesis import HealthCheck, given, settings

import msg_adapters as ma
from msg_adapters.codec import DOCUMENTS

from .samples import sample
from .strategies import BY_SCHEMA

SETTINGS = settings(max_examples=50, deadline=None, suppress_health_check=[HealthCheck.too_slow])


def test_every_schema_has_a_strategy():
    assert set(BY_SCHEMA) == set(DOCUMENTS)


@pytest.mark.parametrize("name", sorted(BY_SCHEMA))
def test_round_trip(name):
    @SETTINGS
    @given(BY_SCHEMA[name])
    def check(obj):
        text = ma.encode(obj)
        assert f'"schema":"{DOCUMENTS[name].schema}"' in text
        back = ma.decode(text)
        assert back == obj
        assert type(back) is type(obj)
        # The per-schema decoder accepts it, and the text is stable under a second round.
        assert getattr(ma, f"decode_{name}")(text) == obj
        assert ma.encode(back) == text

    check()


@pytest.mark.parametrize("name", sorted(BY_SCHEMA))
def test_round_trip_via_yaml(name, tmp_path_factory):
    @settings(max_examples=15, deadline=None, suppress_health_check=[HealthCheck.too_slow])
    @given(BY_SCHEMA[name])
    def check(obj):
        assert ma.decode_tree(ma.parse_yaml(ma.dump_yaml(obj))) == obj

    check()


@pytest.mark.parametrize("name", sorted(BY_SCHEMA))
def test_other_decoders_refuse(name):
    text = ma.encode(ma.decode_tree(sample(name)))
    other = next(n for n in sorted(DOCUMENTS) if n != name)
    with pytest.raises(ma.DecodeError) as err:
        getattr(ma, f"decode_{other}")(text)
    assert err.value.path == "$.schema"


@SETTINGS
@given(BY_SCHEMA["eval_request"])
def test_eval_request_version_1_decodes_to_the_same_request(obj):
    """Recorded bags hold eval_request@1: both versions carry the same float64 values."""
    from msg_adapters._tree import dumps
    from msg_adapters.evaluation import encode_request_v1

    text = dumps(encode_request_v1(obj))
    assert '"schema":"eval_request@1"' in text
    assert ma.decode_eval_request(text) == obj == ma.decode_eval_request(ma.encode(obj))
