"""Load (or compile, once per machine) the route kernels before the first real batch.

A process that evaluates routes needs every leg family's numba kernels. With a warm
cache (:mod:`deploy_planner._kernel_cache`) loading them takes about 1-2 s; with an empty
cache compiling them took 114 s on this project's 2-core machine. :func:`compile_kernels`
plans tiny routes of each leg family (impulsive, low thrust with analytical and with
shape-based legs) inside :func:`compile_lock`, an exclusive file lock in the cache
directory: when several processes start on an empty cache (a node set's first run), one
compiles and the others wait, then load what it wrote, instead of all compiling the same
kernels at once on the same cores. ``make`` runs ``deploy-ops compile`` at install time.
"""
from __future__ import annotations

import contextlib
import fcntl
import os
import time
from typing import Callable, Iterator, Optional

LOCK_NAME = ".deploy_planner_compile.lock"
#: Longest wait for another process's compile [s] (an empty cache took 114-379 s here).
LOCK_WAIT_S = float(os.environ.get("DEPLOY_PLANNER_LOCK_WAIT_S", "900"))


@contextlib.contextmanager
def compile_lock(log: Optional[Callable[[str], None]] = None) -> Iterator[float]:
    """Hold the cache directory's compile lock; yields the seconds spent waiting for it.
    ``log`` is told once when another process holds it."""
    directory = os.environ.get("NUMBA_CACHE_DIR") or "."
    os.makedirs(directory, exist_ok=True)
    t0 = time.perf_counter()
    with open(os.path.join(directory, LOCK_NAME), "a+") as handle:
        held = _try_lock(handle)
        if not held:
            if log is not None:
                log("waiting for another process that is compiling or loading the kernels")
            deadline = time.monotonic() + LOCK_WAIT_S
            while not held and time.monotonic() < deadline:
                time.sleep(0.2)
                held = _try_lock(handle)
            if not held and log is not None:  # a hung holder must not stop this process
                log(f"the kernel lock was not released within {LOCK_WAIT_S:g} s; going on without it")
        try:
            yield time.perf_counter() - t0
        finally:
            if held:
                fcntl.flock(handle, fcntl.LOCK_UN)


def _try_lock(handle) -> bool:
    try:
        fcntl.flock(handle, fcntl.LOCK_EX | fcntl.LOCK_NB)
        return True
    except BlockingIOError:
        return False


def compile_kernels(log: Optional[Callable[[str], None]] = None) -> float:
    """Plan a tiny route of each leg family under :func:`compile_lock`; seconds spent
    (waiting included)."""
    from .model import Constraints, Manifest, Orbit, Satellite, Vehicle
    from .planning import plan

    t0 = time.perf_counter()
    # satellite 3 shares the start orbit's plane: its legs are direct (no J2 drift), a leg
    # family of its own that the first demo run compiled lazily, in every process at once
    sats = (Satellite("1", 5.0, Orbit(a=1.06, e=0.01, i=67.0, raan=10.0, argp=5.0)),
            Satellite("2", 5.0, Orbit(a=1.07, e=0.02, i=66.0, raan=8.0)),
            Satellite("3", 5.0, Orbit(a=1.08, e=0.01, i=66.0, raan=0.0)))
    with compile_lock(log):
        for propulsion, fidelity in (("impulsive", None), ("low_thrust", "analytical"),
                                     ("low_thrust", "shape_based")):
            low = propulsion == "low_thrust"
            vehicle = Vehicle(dry_mass=50.0, propellant=20.0, isp=3500.0 if low else 320.0,
                              thrust=0.5 if low else 0.0, propulsion=propulsion)
            manifest = Manifest(id="warm_up", vehicle=vehicle, start_orbit=Orbit(a=1.05, e=0.02, i=66.0),
                                start_epoch="2025-01-01T00:00:00Z", satellites=sats)
            opt = {"algorithm": "mopso", "mopso": {"n_particles": 4, "n_generations": 1}, "workers": 1}
            if fidelity:
                opt["low_thrust"] = {"fidelity": fidelity}
            plan(manifest, Constraints(optimiser=opt), seed=0)
    return time.perf_counter() - t0
