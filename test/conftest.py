"""Shared pytest setup: numba cache location and the opt-in ``validate`` marker.

``make validate`` runs ``pytest -m validate --run-validate``; without
``--run-validate`` tests marked ``validate`` (long reference runs) are skipped.
"""
import os
import tempfile

os.environ.setdefault("NUMBA_CACHE_DIR", os.path.join(os.path.dirname(os.path.dirname(
    os.path.abspath(__file__))), ".numba_cache"))

import pytest  # noqa: E402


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
