"""Shared pytest setup: numba cache location, the opt-in ``validate`` marker, DDS domains.

``make validate`` runs ``pytest -m validate --run-validate``; without
``--run-validate`` tests marked ``validate`` (long reference runs) are skipped.

Every test that talks DDS takes the ``domain_id`` fixture: ``ROS_DOMAIN_ID`` when it is set
(the run stops if a process on this machine already uses that domain), else a domain of the
test's own that no socket on this machine uses, reserved until the test ends
(deploy_planner.nodes.dds.free_domains), so that ``make test`` beside a running node set, or
beside another test run, never shares its domain.
"""
import itertools
import os
import tempfile

os.environ.setdefault("NUMBA_CACHE_DIR", os.path.join(os.path.dirname(os.path.dirname(
    os.path.abspath(__file__))), ".numba_cache"))

import pytest  # noqa: E402

from deploy_planner.nodes import dds  # noqa: E402

_DOMAIN_START = itertools.count(os.getpid() * 7)  # where the next test's search for a free domain starts
_CHECKED_FIXED = []


def pytest_addoption(parser):
    parser.addoption("--run-validate", action="store_true", default=False,
                     help="run the long validation tests marked 'validate'")


def pytest_configure(config):
    config.addinivalue_line("markers", "validate: long validation run, needs --run-validate")


def pytest_collection_modifyitems(config, items):
    if config.getoption("--run-validate"):
        return
    skip = pytest.mark.skip(reason="validation test: needs --run-validate")
    for item in items:
        if "validate" in item.keywords:
            item.add_marker(skip)


@pytest.fixture(scope="session")
def compiled_node_kernels():
    """Compile (or load) the kernels the node processes run, once, in the test process.

    Node tests start planner and evaluator processes that warm up their kernels at
    start. On a fresh machine (CI) the numba cache is empty and each of them would
    compile everything at once, under the tests' timeouts, on two cores; compiling
    here first puts the kernels in NUMBA_CACHE_DIR, so the children only load them.
    The recorded test bag's run is replanned too, so its exact kernels are cached.
    """
    from deploy_planner.nodes._common import warm_up

    warm_up()
    bag = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "bags",
                       "seed000_4_4_1_leo6_small_analytical.mcap")
    if os.path.exists(bag):
        from deploy_planner.cli import main as deploy_ops

        with tempfile.TemporaryDirectory() as out:
            deploy_ops(["replan", bag, "--out", os.path.join(out, "plan.json")])


def fixed_domain():
    """``ROS_DOMAIN_ID`` as an int, None when unset or empty."""
    value = os.environ.get("ROS_DOMAIN_ID", "").strip()
    return int(value) if value else None


@pytest.fixture
def domain_id():
    """This test's DDS domain: ``ROS_DOMAIN_ID`` if set, else a free one reserved for the test."""
    fixed = fixed_domain()
    if fixed is not None:
        if not _CHECKED_FIXED:  # before any of this run's own participants exist
            if dds.domain_in_use(fixed):
                pytest.exit(f"ROS_DOMAIN_ID={fixed} is in use on this machine (a UDP port of "
                            f"{dds.domain_ports(fixed)[0]}-{dds.domain_ports(fixed)[-1]} is bound): "
                            "stop that node set, or unset ROS_DOMAIN_ID so that the tests pick free "
                            "domains", returncode=4)
            _CHECKED_FIXED.append(fixed)
        yield fixed
        return
    with dds.free_domains(1, start=next(_DOMAIN_START)) as lease:
        yield lease.ids[0]

