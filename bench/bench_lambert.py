"""Lambert solver benchmark: batch kernel, per-case Python calls, pykep, cold start.

Run: ``NUMBA_CACHE_DIR=.numba_cache .venv/bin/python bench/bench_lambert.py``
(or import and call :func:`run`). Uses NUMBA_CACHE_DIR from the environment.
Goals: batch time per solve <= 0.7 x pykep's per-case time; first call in a
fresh process with a warm numba cache < 1 s.
"""
import math
import os
import subprocess
import sys
import time
import types

import numpy as np

N_CASES = 20000
SEED = 12345
MU = 398600.4418
RATIO_GOAL = 0.7
FIRST_CALL_GOAL = 1.0


def import_pykep():
    """pykep 3.0.1's wheel lacks pykep/trajopt/gym/tops/*.json, and
    ``import pykep`` fails in ``trajopt.gym``. The Lambert solver lives in the
    compiled core, so a stub for that one submodule makes the import work."""
    sys.modules.setdefault("pykep.trajopt.gym", types.ModuleType("pykep.trajopt.gym"))
    try:
        import pykep
        return pykep
    except Exception as exc:  # noqa: BLE001
        print(f"pykep unavailable: {type(exc).__name__}: {exc}")
        return None


def make_cases(n=N_CASES, seed=SEED):
    """LEO-ish single-revolution geometries: radii 6600-8000 km, tof 0.1-0.9 of
    the circular period at r1."""
    rng = np.random.default_rng(seed)
    d1 = rng.normal(size=(n, 3))
    d2 = rng.normal(size=(n, 3))
    r1 = d1 / np.linalg.norm(d1, axis=1)[:, None] * rng.uniform(6600.0, 8000.0, n)[:, None]
    r2 = d2 / np.linalg.norm(d2, axis=1)[:, None] * rng.uniform(6600.0, 8000.0, n)[:, None]
    period = 2.0 * math.pi * np.sqrt(np.linalg.norm(r1, axis=1) ** 3 / MU)
    tof = period * rng.uniform(0.1, 0.9, n)
    return r1, r2, tof


def _best_of(fn, repeats):
    best = math.inf
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t0)
    return best


LAMBERT_FIRST_CALL = ("import time; t=time.perf_counter(); from deploy_planner.astro.lambert import solve; "
                      "solve(398600.4418, [7000.0, 0.0, 0.0], [0.0, 7500.0, 100.0], 2000.0); "
                      "print(time.perf_counter()-t)")
# numba's fixed start-up cost: import + first call of a trivial cached kernel
NUMBA_BASELINE = ("import time; t=time.perf_counter(); from deploy_planner.astro.kepler import stumpff_c2; "
                  "stumpff_c2(0.5); print(time.perf_counter()-t)")


def first_call_seconds(code=LAMBERT_FIRST_CALL):
    env = dict(os.environ)
    times = []
    for _ in range(3):
        out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env, check=True)
        times.append(float(out.stdout.strip().splitlines()[-1]))
    return min(times), times


def run():
    """Measure and print; return the figures as a dict (times in microseconds per solve)."""
    from deploy_planner.astro.lambert import lambert_batch, solve

    r1, r2, tof = make_cases()
    n = len(tof)
    revs = np.zeros(n, np.int64)
    low = np.ones(n, bool)
    v1s, v2s, status = lambert_batch(MU, r1, r2, tof, revs, low, True)  # compile / load
    assert np.all(status == 0)
    t_batch = _best_of(lambda: lambert_batch(MU, r1, r2, tof, revs, low, True), 5) / n * 1e6

    m = 5000
    solve(MU, r1[0], r2[0], tof[0])

    def per_case():
        for j in range(m):
            solve(MU, r1[j], r2[j], tof[j])
    t_solve = _best_of(per_case, 3) / m * 1e6

    res = {"n_cases": n, "batch_us": t_batch, "solve_us": t_solve, "pykep_us": None, "ratio": None,
           "pykep_max_dv": None}
    pk = import_pykep()
    if pk is not None:
        r1l = r1.tolist()
        r2l = r2.tolist()
        tl = tof.tolist()

        def pykep_all():
            for j in range(n):
                pk.lambert_problem(r1l[j], r2l[j], tl[j], MU, False, 0)
        res["pykep_us"] = _best_of(pykep_all, 3) / n * 1e6
        res["ratio"] = res["batch_us"] / res["pykep_us"]
        dv = 0.0
        for j in range(0, n, 20):
            lp = pk.lambert_problem(r1l[j], r2l[j], tl[j], MU, False, 0)
            dv = max(dv, np.linalg.norm(np.array(lp.v0[0]) - v1s[j]) / np.linalg.norm(v1s[j]))
        res["pykep_max_dv"] = dv

    fc, fcs = first_call_seconds()
    res["first_call_s"] = fc
    res["first_call_runs_s"] = fcs
    res["numba_baseline_s"] = first_call_seconds(NUMBA_BASELINE)[0]

    print(f"Lambert benchmark: {n} single-revolution LEO geometries (seed {SEED})")
    print(f"  (a) lambert_batch (jitted loop)   {t_batch:8.3f} us/solve")
    print(f"  (b) solve() per case from Python  {t_solve:8.3f} us/solve")
    if res["pykep_us"] is not None:
        print(f"  (c) pykep.lambert_problem         {res['pykep_us']:8.3f} us/solve "
              f"(max |dv1|/|v1| vs ours {res['pykep_max_dv']:.1e})")
        met = "met" if res["ratio"] <= RATIO_GOAL else "NOT met"
        print(f"  (a)/(c) = {res['ratio']:.3f}  goal <= {RATIO_GOAL}: {met}")
    else:
        print("  (c) pykep not importable: ratio goal not evaluated")
    met = "met" if fc < FIRST_CALL_GOAL else "NOT met"
    print(f"  first call, fresh process, warm cache: {fc:.3f} s (runs: "
          + ", ".join(f"{t:.3f}" for t in fcs) + f")  goal < {FIRST_CALL_GOAL} s: {met}")
    print(f"  of which numba's fixed start-up (import + first cached trivial kernel): "
          f"{res['numba_baseline_s']:.3f} s")
    return res


if __name__ == "__main__":
    run()
    sys.stdout.flush()
    # pykep's extension can abort during interpreter teardown; skip it.
    os._exit(0)
