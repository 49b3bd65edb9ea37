"""The registry states the public surface: every law resolves, its kernels are compiled numba
dispatchers with docstrings, and unknown names fail loudly."""
import pytest

from deploy_planner.transfers import analytical as an


def test_every_law_has_documented_kernels():
    assert an.FIDELITY == "analytical"
    assert len(an.LAWS) == 16
    for name, law in an.LAWS.items():
        assert an.law(name) is law
        for k in (law.transfer, law.history, law.direction):
            if k is not None:
                assert hasattr(k, "py_func"), f"{name}: {k} is not a numba kernel"
                assert k.__doc__ and "[" in k.__doc__, f"{name}: {k.__name__} docstring lacks units"
    for name in an.LAW_ID:
        assert name in an.LAWS


def test_unknown_law_lists_known_names():
    with pytest.raises(KeyError, match="edelbaum_a_i"):
        an.law("hohmann")
