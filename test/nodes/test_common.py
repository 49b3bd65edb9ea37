"""nodes._common.warm_up: what a node loads before its first request."""
from msg_adapters import schemas


def test_warm_up_builds_every_wire_validator():
    from deploy_planner.nodes._common import warm_up

    schemas.validator.cache_clear()
    assert warm_up() > 0.0
    assert schemas.validator.cache_info().currsize == len(schemas.SCHEMAS)
