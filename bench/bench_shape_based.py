"""Speed of the shape-based multi-revolution model (one core), beside a baseline
measured in the same run.

Multi-revolution LEO (a 1.3136 DU, e 0.1, i 30 deg) -> GEO (6.6108 DU) at 0.5 N,
100 kg, Isp 3500 s, 50 nodes per revolution, with and without eclipses (and
without eclipses with the secular J2 correction).
Figures: transfer revolutions per second (revolutions of the solution / wall
time of the whole multi_rev call, best of the repeats) and single-arc
evaluations per second (each a 50-node one-revolution shape, including those
spent by the eta solve).

The baseline is the package as it was at git revision BASELINE_REV (before the
speed work of docs/shape_based.md, "Speed"), extracted with ``git archive`` into
a temporary folder and measured in a subprocess with its own numba cache (its
first run compiles it). Baseline and current runs alternate, ROUNDS times each,
so that both see the same machine load.

Run: NUMBA_CACHE_DIR=.numba_cache .venv/bin/python bench/bench_shape_based.py
     [--baseline REV | --no-baseline] [--repeats N]
"""
import argparse
import json
import math
import os
import subprocess
import sys
import tempfile
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
BASELINE_REV = "e95c1d8"  # last revision with the shape-based kernels as validated (49,000 rev/s)
GOAL_REV_PER_S = 300000.0  # no-eclipse case
ROUNDS = 3
D = math.pi / 180.0
JD0 = 2459050.5
CASES = (("no_eclipse", False, False), ("eclipse", True, False), ("no_eclipse_j2", False, True))


def _case(eclipse, repeats, j2=False):
    from deploy_planner.astro.constants import MU_EARTH, R_EARTH
    from deploy_planner.astro.elements import kep_to_mee
    from deploy_planner.transfers.shape_based import multi_rev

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


def measure(repeats=5) -> dict:
    """{case name: figures} of the package on sys.path."""
    return {name: _case(ecl, repeats, j2) for name, ecl, j2 in CASES}


def _best(runs):
    """Per case, the run with the shortest time."""
    return {name: min((r[name] for r in runs), key=lambda r: r["seconds"]) for name, _, _ in CASES}


def _extract(rev, dest):
    """The package at git revision rev into dest; False if git cannot."""
    try:
        arch = subprocess.run(["git", "-C", ROOT, "archive", rev, "deploy_planner"], capture_output=True,
                              check=True).stdout
        subprocess.run(["tar", "-x", "-C", dest], input=arch, check=True)
        return True
    except (OSError, subprocess.CalledProcessError) as exc:
        print(f"baseline {rev} unavailable: {exc}")
        return False


def _measure_in(path, repeats):
    env = dict(os.environ)
    env["PYTHONPATH"] = path
    env["NUMBA_CACHE_DIR"] = os.path.join(path, ".numba_cache")
    code = (f"import sys, json; sys.path.insert(0, {HERE!r}); import bench_shape_based as b; "
            f"print(json.dumps(b.measure({repeats})))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env, cwd=path,
                         check=True)
    return json.loads(out.stdout.strip().splitlines()[-1])


def _line(name, r):
    return (f"{name:13s}: {r['revolutions']} rev, {r['arc_evaluations']} arc evaluations in "
            f"{r['seconds'] * 1e3:.2f} ms -> {r['rev_per_s']:,.0f} rev/s, "
            f"{r['arc_evals_per_s']:,.0f} arc evaluations/s "
            f"({r['propellant_kg']:.4f} kg, {r['tof_days']:.3f} d)")


def run(repeats=5, baseline=BASELINE_REV) -> dict:
    """Measure and print; returns {"current": {case: figures}, "baseline": {...} or None}.

    Cases: "no_eclipse", "eclipse", "no_eclipse_j2" (the last with the secular J2
    correction, seed 000 4.1.3).
    """
    cur_runs = []
    base_runs = []
    with tempfile.TemporaryDirectory() as tmp:
        have_base = baseline is not None and _extract(baseline, tmp)
        if have_base:
            _measure_in(tmp, 1)  # compile the baseline into its cache
        for _ in range(ROUNDS):
            cur_runs.append(measure(repeats))
            if have_base:
                base_runs.append(_measure_in(tmp, repeats))
    cur = _best(cur_runs)
    base = _best(base_runs) if base_runs else None
    print(f"current (best of {ROUNDS} x {repeats}):")
    for name, r in cur.items():
        print("  " + _line(name, r))
    if base is not None:
        print(f"baseline {baseline} (same run, alternating):")
        for name, r in base.items():
            print("  " + _line(name, r))
        print("speed-up (rev/s): " + ", ".join(
            f"{name} {cur[name]['rev_per_s'] / base[name]['rev_per_s']:.2f}x" for name in cur))
    met = "met" if cur["no_eclipse"]["rev_per_s"] >= GOAL_REV_PER_S else "NOT met"
    print(f"goal >= {GOAL_REV_PER_S:,.0f} rev/s (no eclipse): {met}")
    return {"current": cur, "baseline": base}


if __name__ == "__main__":
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--baseline", default=BASELINE_REV, help="git revision of the baseline")
    ap.add_argument("--no-baseline", action="store_true")
    ap.add_argument("--repeats", type=int, default=5)
    a = ap.parse_args()
    run(a.repeats, None if a.no_baseline else a.baseline)
