"""Shared pytest setup: numba cache location and the opt-in ``validate`` marker.

``make validate`` runs ``pytest -m validate --run-validate``; without
``--run-validate`` tests marked ``validate`` (long reference runs) are skipped.
"""
import os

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
