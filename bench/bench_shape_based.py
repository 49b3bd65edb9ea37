"""Speed of the shape-based multi-revolution model (one core).

Multi-revolution LEO (a 1.3136 DU, e 0.1, i 30 deg) -> GEO (6.6108 DU) at 0.5 N,
100 kg, Isp 3500 s, 50 nodes per revolution, with and without eclipses.
Figures: transfer revolutions per second (revolutions of the solution / wall
time of the whole multi-rev solve) and single-arc evaluations per second (each
a 50-node one-revolution shape, including those spent by the eta solve).
Run: NUMBA_CACHE_DIR=.numba_cache .venv/bin/python bench/bench_shape_based.py
"""
import math
import time

import numpy as np

from deploy_planner.astro.constants import MU_EARTH, R_EARTH
from deploy_planner.astro.elements import kep_to_mee
from deploy_planner.transfers.shape_based import multi_rev

D = math.pi / 180.0
JD0 = 2459050.5


def _case(eclipse, repeats, j2=False):
    leo = kep_to_mee(np.array([1.3136 * R_EARTH, 0.1, 30 * D, 0.0, 0.0, 0.0]))
    geo = kep_to_mee(np.array([6.6108 * R_EARTH, 0.0, 0.0, 0.0, 0.0, 0.0]))
    kw = {"eclipse": eclipse, "n_nodes": 50, "j2_secular": j2}
    multi_rev(MU_EARTH, leo, geo, 3500.0, 100.0, 0.5, JD0, **kw)  # compile
    best = math.inf
    for _ in range(repeats):
        t0 = time.perf_counter()
        leg = multi_rev(MU_EARTH, leo, geo, 3500.0, 100.0, 0.5, JD0, **kw)
        best = min(best, time.perf_counter() - t0)
    n_rev = int(leg.extras["n_rev"][0])
    n_eval = int(leg.extras["arc_evaluations"][0])
    return {"revolutions": n_rev, "arc_evaluations": n_eval, "seconds": best,
            "rev_per_s": n_rev / best, "arc_evals_per_s": n_eval / best,
            "propellant_kg": float(leg.propellant[0]), "tof_days": float(leg.duration[0] / 86400.0)}


def run(repeats=5) -> dict:
    """Measure and print the figures; returns {"no_eclipse": {...}, "eclipse": {...},
    "no_eclipse_j2": {...}} (the last with the secular J2 correction, seed 000 4.1.3)."""
    out = {"no_eclipse": _case(False, repeats), "eclipse": _case(True, repeats),
           "no_eclipse_j2": _case(False, repeats, j2=True)}
    for name, r in out.items():
        print(f"{name:13s}: {r['revolutions']} rev, {r['arc_evaluations']} arc evaluations in "
              f"{r['seconds'] * 1e3:.1f} ms -> {r['rev_per_s']:,.0f} rev/s, "
              f"{r['arc_evals_per_s']:,.0f} arc evaluations/s "
              f"({r['propellant_kg']:.2f} kg, {r['tof_days']:.1f} d)")
    return out


if __name__ == "__main__":
    run()
