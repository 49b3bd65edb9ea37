"""Where the compiled numba kernels live, chosen before numba is imported.

numba writes ``@njit(cache=True)`` kernels to ``NUMBA_CACHE_DIR`` when it is set, and
otherwise beside the source files. So that every entry point (make targets, the
``deploy-ops`` verbs, node processes started by hand) finds the kernels another one
compiled, the package sets a default when the variable is unset:

- in a source checkout (the package's parent directory holds ``setup.py`` and is
  writable, as after ``make demo``'s editable install): ``<checkout>/.numba_cache``,
  the directory the Makefile uses;
- otherwise ``$XDG_CACHE_HOME/deploy_planner/numba`` (``~/.cache/deploy_planner/numba``).

An explicit ``NUMBA_CACHE_DIR`` always wins.
"""
from __future__ import annotations

import os
from pathlib import Path

CHECKOUT = Path(__file__).resolve().parent.parent


def default_cache_dir() -> Path:
    """The cache directory used when ``NUMBA_CACHE_DIR`` is unset (module docstring)."""
    if (CHECKOUT / "setup.py").is_file() and os.access(CHECKOUT, os.W_OK):
        return CHECKOUT / ".numba_cache"
    base = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    return Path(base) / "deploy_planner" / "numba"


def configure() -> str:
    """Set ``NUMBA_CACHE_DIR`` to the default unless it is set; the directory in force."""
    if not os.environ.get("NUMBA_CACHE_DIR"):
        os.environ["NUMBA_CACHE_DIR"] = str(default_cache_dir())
    return os.environ["NUMBA_CACHE_DIR"]
