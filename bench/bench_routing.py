"""Speed of planning runs with shape-based low-thrust legs (docs/routing.md, "Speed").

1. Seed 000 §4.4.1 (``scenarios/seed000_4_4_1_leo6.yaml``) with the §4.4.3 hybrid
   settings (Table 4.17: r = 3, iteration 1 N_p = 10 M_gen = 20, iteration 2 N_p = 5
   M_gen = 10), shape-based legs, at 1 thread and at ``os.cpu_count()`` threads; wall
   time beside the seed's 225.5 s (mean of its 10 hybrid runs, MATLAB, its machine).
   Goal: <= 5 s on the 2-core machine.
2. A 30-satellite synthetic run (LEO, random RAANs, shape-based legs, pure MOPSO
   20 x 10 over the 30 digit variables and 60 leg variables): wall time and peak
   memory (tracemalloc peak of Python/numpy allocations, and the growth of the
   process's peak RSS, ``resource.getrusage``).

Each timing is the best of ``repeats`` (after one warm-up run that also compiles or
loads the numba cache). Run: ``NUMBA_CACHE_DIR=.numba_cache .venv/bin/python
bench/bench_routing.py`` (or ``run()``).
"""
import dataclasses
import os
import resource
import sys
import time
import tracemalloc
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

from deploy_planner.model import Constraints, Manifest, Orbit, Satellite, Vehicle  # noqa: E402
from deploy_planner.planning import load_scenario, plan  # noqa: E402

SEED_HYBRID_S = 225.5  # seed 000 §4.4.3: mean duration of the 10 hybrid runs
GOAL_S = 5.0
TABLE_4_17 = {"r": 3, "n_particles": [10, 5], "n_generations": [20, 10]}


def _timed(man, cons, seed, repeats):
    best, out = float("inf"), None
    for _ in range(repeats):
        t0 = time.perf_counter()
        plans, info = plan(man, cons, seed=seed)
        best = min(best, time.perf_counter() - t0)
        out = (plans, info)
    return best, out


def hybrid_leo6(workers: int, repeats: int = 3, seed: int = 0) -> dict:
    """§4.4.1 scenario, Table 4.17 hybrid, shape-based legs, ``workers`` threads."""
    man, cons = load_scenario(ROOT / "scenarios" / "seed000_4_4_1_leo6.yaml")
    opt = dict(cons.optimiser, algorithm="hybrid", hybrid=TABLE_4_17, workers=workers,
               low_thrust={"fidelity": "shape_based"})
    cons = dataclasses.replace(cons, optimiser=opt)
    plan(man, cons, seed=seed)  # warm-up (numba cache load / compile)
    wall, (plans, info) = _timed(man, cons, seed, repeats)
    fastest = min(plans, key=lambda p: p.duration)
    return {"workers": workers, "wall_s": wall, "evaluations": info.n_evaluations,
            "front": len(plans), "fastest": (fastest.order, fastest.propellant, fastest.duration)}


def synthetic_manifest(n: int = 30, seed: int = 7) -> Manifest:
    """n nanosatellites (5 kg) on circular LEO orbits a 1.06-1.12 DU, i 66-68 deg, random
    RAANs; vehicle 100 kg dry + 60 kg propellant, 0.5 N, Isp 3500 s."""
    rng = np.random.default_rng(seed)
    sats = [Satellite(id=str(k + 1), mass=5.0,
                      orbit=Orbit(a=float(rng.uniform(1.06, 1.12)), e=0.0, i=float(rng.uniform(66.0, 68.0)),
                                  raan=float(rng.uniform(0.0, 360.0))))
            for k in range(n)]
    v = Vehicle(dry_mass=100.0, propellant=60.0, isp=3500.0, thrust=0.5, propulsion="low_thrust")
    return Manifest(id=f"synthetic{n}", vehicle=v, start_orbit=Orbit(a=1.05, e=0.0, i=66.0, raan=0.0),
                    start_epoch="2025-01-01T00:00:00Z", satellites=sats)


def synthetic30(repeats: int = 1, seed: int = 0, workers: int = None) -> dict:
    """30-satellite synthetic run: wall time and peak memory (module doc)."""
    man = synthetic_manifest(30)
    opt = {"algorithm": "mopso", "mopso": {"n_particles": 20, "n_generations": 10},
           "leg_variables": {"a_d": [1.0314, 1.3], "i_d": [66.0, 68.0]},
           "low_thrust": {"fidelity": "shape_based"}}
    if workers is not None:
        opt["workers"] = workers
    cons = Constraints(optimiser=opt, penalty_factor=1000.0)
    plan(man, Constraints(optimiser={**opt, "mopso": {"n_particles": 2, "n_generations": 0}}), seed=seed)
    rss0 = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    tracemalloc.start()
    wall, (plans, info) = _timed(man, cons, seed, repeats)
    _, peak = tracemalloc.get_traced_memory()
    tracemalloc.stop()
    rss1 = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    return {"wall_s": wall, "evaluations": info.n_evaluations, "legs": info.n_evaluations * 30,
            "front": len(plans), "tracemalloc_peak_mb": peak / 2**20,
            "rss_peak_mb": rss1 / 1024.0, "rss_growth_mb": (rss1 - rss0) / 1024.0}


def run(repeats: int = 3) -> dict:
    """Measure and print the figures (module doc); returns them as a dict."""
    cores = os.cpu_count() or 1
    out = {"cores": cores, "load_avg_1min": os.getloadavg()[0]}
    print(f"machine: {cores} cores, 1-min load average {out['load_avg_1min']:.2f} before the runs")
    for w in sorted({1, cores}):
        r = hybrid_leo6(w, repeats)
        out[f"hybrid_leo6_w{w}"] = r
        order, prop, dur = r["fastest"]
        verdict = "meets" if r["wall_s"] <= GOAL_S else "misses"
        print(f"seed000 4.4.1, hybrid Table 4.17, shape-based, {w} thread(s): {r['wall_s']:.2f} s "
              f"(seed {SEED_HYBRID_S} s; goal <= {GOAL_S} s: {verdict}); {r['evaluations']} route "
              f"evaluations, front {r['front']}, fastest {order} {prop:.2f} kg {dur:.1f} d")
    s = synthetic30(1)
    out["synthetic30"] = s
    print(f"synthetic 30 satellites, MOPSO 20 x 10, shape-based: {s['wall_s']:.2f} s for "
          f"{s['evaluations']} routes ({s['legs']} legs, {s['wall_s'] / s['legs'] * 1e3:.2f} ms/leg), "
          f"tracemalloc peak {s['tracemalloc_peak_mb']:.1f} MB, process peak RSS "
          f"{s['rss_peak_mb']:.0f} MB (+{s['rss_growth_mb']:.0f} MB during the run)")
    return out


if __name__ == "__main__":
    run()
