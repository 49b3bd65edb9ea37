"""How a route evaluation and a planning run grow with the number of satellites N
(issue 14 item 6; docs/scaling.md).

Two families of manifests, both subsets of the rideshare scenarios (same vehicle, epoch,
start orbit and constraints as the full scenario; only the satellite list shrinks):

* ``walker_lt``: ``scenarios/walker96_low_thrust.yaml`` (8 planes x 12, shape-based low
  thrust). N = 6, 12, 24, 48, 96 as planes x satellites 2 x 3, 4 x 3, 8 x 3, 8 x 6, 8 x 12:
  the planes evenly spread over the 8 (every 8/P-th), the satellites every 12/S-th of a plane
  (slots then 360/S deg apart, as in the full pattern).
* ``sso_imp``: ``scenarios/rideshare48_sso_impulsive.yaml`` (12 SSO planes, 2-6 a plane,
  impulsive J2 drift). N = 6, 12, 24, 48: satellites taken round-robin over the planes in
  manifest order (1st of every plane, then 2nd, ...), planes in LTAN order; N = 6 takes the
  first satellite of planes 1-6. There is no 96-satellite SSO case.

For every (family, N) a child process (so that peak memory is that case's alone):

1. route evaluation: ``batch`` random routes (uniform random orders, leg variables uniform in
   the scenario's bounds) through ``DeploymentProblem.evaluate``; one warm-up batch of 10
   routes first (numba compile / cache load excluded), then ``repeats`` timed batches with
   fresh random routes; reported: per-route time [ms] = median batch time / batch;
2. one planning run (``planning.plan``, seed 0) at fixed small settings, the same for all N:
   hybrid r = 6, n_particles [10, 8], n_generations [10, 5], max_branches 4 (ceil(N/6) levels);
   reported: wall time [s], route evaluations, front size, feasible plans;
3. peak memory: the child's ``resource.getrusage(RUSAGE_SELF).ru_maxrss`` [MB] (peak resident
   set of the whole process: interpreter, numba, LLVM, arrays).

With ``--scenarios`` (default on) both full scenarios are also planned at their own settings
(one child each): wall time, evaluations, front, feasible plans, peak RSS.

Leg kernels run on the model's default thread pool (``optimiser.workers``: the machine's
cores). Run: ``NUMBA_CACHE_DIR=.numba_cache .venv/bin/python bench/bench_scaling.py``
(``--no-scenarios``, ``--no-scaling``, ``--batch``, ``--repeats``, ``--plot PATH``).
"""
import argparse
import dataclasses
import json
import math
import os
import resource
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

from deploy_planner.planning import load_scenario, plan  # noqa: E402
from deploy_planner.routing.problem import DeploymentProblem  # noqa: E402

SCENARIOS = {"walker_lt": ROOT / "scenarios" / "walker96_low_thrust.yaml",
             "sso_imp": ROOT / "scenarios" / "rideshare48_sso_impulsive.yaml"}
SIZES = {"walker_lt": (6, 12, 24, 48, 96), "sso_imp": (6, 12, 24, 48)}
WALKER_SHAPE = {6: (2, 3), 12: (4, 3), 24: (8, 3), 48: (8, 6), 96: (8, 12)}
SMALL_HYBRID = {"r": 6, "n_particles": [10, 8], "n_generations": [10, 5], "max_branches": 4}
WARMUP = 10


def _plane_key(sat):
    o = sat.orbit
    return (round(o.a, 9), round(o.i, 9), o.ltan_h if o.ltan_h is not None else round(o.raan, 9))


def _planes(manifest):
    """Satellites grouped by plane, planes and satellites in manifest order."""
    groups = {}
    for s in manifest.satellites:
        groups.setdefault(_plane_key(s), []).append(s)
    return list(groups.values())


def subset(family: str, n: int):
    """(Manifest, Constraints) of the ``family`` scenario reduced to n satellites (module doc)."""
    man, cons = load_scenario(SCENARIOS[family])
    planes = _planes(man)
    if family == "walker_lt":
        p, s = WALKER_SHAPE[n]
        sats = [sat for pl in planes[::len(planes) // p] for sat in pl[::len(pl) // s]]
    else:
        sats, depth = [], 0
        while len(sats) < n:
            sats += [pl[depth] for pl in planes if depth < len(pl)][:n - len(sats)]
            depth += 1
        order = {s.id: q for q, s in enumerate(man.satellites)}
        sats.sort(key=lambda s: order[s.id])
    if len(sats) != n:
        raise ValueError(f"{family}: subset has {len(sats)} satellites, wanted {n}")
    man = dataclasses.replace(man, id=f"{man.id}_n{n}", satellites=tuple(sats))
    return man, cons


def _random_routes(model, rng, batch):
    n, k = model.N, model.k
    orders = np.array([rng.permutation(n) for _ in range(batch)], dtype=np.int64)
    lo, hi = np.tile(model.leg_lower, n), np.tile(model.leg_upper, n)
    return orders, lo + (hi - lo) * rng.random((batch, n * k))


def _peak_mb():
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0


def child_case(family: str, n: int, batch: int, repeats: int) -> dict:
    """Route-evaluation timing, one small planning run and peak RSS for one (family, N)."""
    man, cons = subset(family, n)
    problem = DeploymentProblem.from_manifest(man, cons)
    model = problem.model
    rng = np.random.default_rng(1000 + n)
    problem.evaluate(*_random_routes(model, rng, WARMUP))
    times, n_inf = [], 0
    for _ in range(repeats):
        orders, legs = _random_routes(model, rng, batch)
        t0 = time.perf_counter()
        F = problem.evaluate(orders, legs)
        times.append(time.perf_counter() - t0)
        n_inf += int((~np.isfinite(F).all(axis=1)).sum())
    small = dataclasses.replace(cons, optimiser={**cons.optimiser, "algorithm": "hybrid",
                                                 "hybrid": dict(SMALL_HYBRID)})
    t0 = time.perf_counter()
    plans, info = plan(man, small, seed=0)
    wall = time.perf_counter() - t0
    return {"family": family, "n": n, "batch": batch, "repeats": repeats,
            "route_ms": float(np.median(times)) / batch * 1e3,
            "route_ms_all": [t / batch * 1e3 for t in times], "failed_rows": n_inf,
            "plan_s": wall, "plan_evals": info.n_evaluations, "front": len(plans),
            "feasible": sum(p.feasible for p in plans), "peak_rss_mb": _peak_mb()}


def child_scenario(family: str) -> dict:
    """The full scenario planned at its own settings (seed 0)."""
    man, cons = load_scenario(SCENARIOS[family])
    t0 = time.perf_counter()
    plans, info = plan(man, cons, seed=0)
    wall = time.perf_counter() - t0
    feas = [p for p in plans if p.feasible]
    return {"family": family, "n": len(man.satellites), "plan_s": wall,
            "plan_evals": info.n_evaluations, "front": len(plans), "feasible": len(feas),
            "cheapest": [feas[0].propellant, feas[0].duration] if feas else None,
            "fastest": ([min(feas, key=lambda p: p.duration).propellant,
                         min(feas, key=lambda p: p.duration).duration] if feas else None),
            "peak_rss_mb": _peak_mb()}


def _run_child(args: list) -> dict:
    env = dict(os.environ)
    env.setdefault("NUMBA_CACHE_DIR", str(ROOT / ".numba_cache"))
    env.setdefault("PYTHONHASHSEED", "0")
    out = subprocess.run([sys.executable, str(Path(__file__).resolve()), "--child", *args],
                         env=env, check=True, capture_output=True, text=True)
    return json.loads(out.stdout.strip().splitlines()[-1])


def slope(ns, ys) -> float:
    """Least-squares exponent b of y = c N^b (log-log fit)."""
    x, y = np.log(np.asarray(ns, float)), np.log(np.asarray(ys, float))
    return float(np.polyfit(x, y, 1)[0])


def table(rows: list, scen: list) -> str:
    lines = ["| family | N | route eval [ms/route] | planning (small hybrid) [s] | evaluations | "
             "front / feasible | peak RSS [MB] |", "| --- | --- | --- | --- | --- | --- | --- |"]
    for r in rows:
        lines.append(f"| {r['family']} | {r['n']} | {r['route_ms']:.3f} | {r['plan_s']:.2f} | "
                     f"{r['plan_evals']} | {r['front']} / {r['feasible']} | {r['peak_rss_mb']:.0f} |")
    fam = sorted({r["family"] for r in rows})
    fits = []
    for f in fam:
        rr = [r for r in rows if r["family"] == f]
        ns = [r["n"] for r in rr]
        fits.append(f"{f}: route time ~ N^{slope(ns, [r['route_ms'] for r in rr]):.2f}, "
                    f"planning wall ~ N^{slope(ns, [r['plan_s'] for r in rr]):.2f}")
    out = "\n".join(lines) + "\n\nlog-log fits: " + "; ".join(fits)
    if scen:
        out += ("\n\n| scenario | N | wall [s] | evaluations | front / feasible | cheapest feasible "
                "[kg, d] | fastest feasible [kg, d] | peak RSS [MB] |\n| --- | --- | --- | --- | --- "
                "| --- | --- | --- |\n")
        for s in scen:
            c = "-" if s["cheapest"] is None else f"{s['cheapest'][0]:.1f}, {s['cheapest'][1]:.1f}"
            q = "-" if s["fastest"] is None else f"{s['fastest'][0]:.1f}, {s['fastest'][1]:.1f}"
            out += (f"| {SCENARIOS[s['family']].name} | {s['n']} | {s['plan_s']:.1f} | {s['plan_evals']} "
                    f"| {s['front']} / {s['feasible']} | {c} | {q} | {s['peak_rss_mb']:.0f} |\n")
    return out


def plot(rows: list, path: Path) -> None:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 2, figsize=(10, 4))
    labels = {"walker_lt": "Walker subsets, low thrust (shape-based)",
              "sso_imp": "SSO rideshare subsets, impulsive"}
    for f, mk in (("walker_lt", "o-"), ("sso_imp", "s-")):
        rr = [r for r in rows if r["family"] == f]
        if not rr:
            continue
        ns = [r["n"] for r in rr]
        axes[0].loglog(ns, [r["route_ms"] for r in rr], mk, label=labels[f])
        axes[1].loglog(ns, [r["plan_s"] for r in rr], mk, label=labels[f])
    for ax, ylab in ((axes[0], "route evaluation [ms per route]"),
                     (axes[1], "planning run, fixed small hybrid [s]")):
        lo, hi = ax.get_ylim()
        ref = np.array([6.0, 96.0])
        y0 = math.sqrt(lo * hi) / 4
        ax.loglog(ref, y0 * ref / 6.0, "k:", label="slope 1 (reference)")
        ax.set_xlabel("satellites N")
        ax.set_ylabel(ylab)
        ax.set_xticks([6, 12, 24, 48, 96])
        ax.set_xticklabels(["6", "12", "24", "48", "96"])
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=7)
    fig.suptitle("deploy_planner scaling (bench/bench_scaling.py, 2-core machine)")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--child", nargs="+", help=argparse.SUPPRESS)
    ap.add_argument("--batch", type=int, default=200)
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--no-scenarios", dest="scenarios", action="store_false")
    ap.add_argument("--no-scaling", dest="scaling", action="store_false",
                    help="only plan the full scenarios (no table over N, no plot)")
    ap.add_argument("--families", default="walker_lt,sso_imp")
    ap.add_argument("--plot", default=str(ROOT / "docs" / "scaling.png"))
    ap.add_argument("--json", default=None, help="also write the results to this file")
    a = ap.parse_args(argv)
    if a.child:
        if a.child[0] == "scenario":
            res = child_scenario(a.child[1])
        else:
            res = child_case(a.child[0], int(a.child[1]), int(a.child[2]), int(a.child[3]))
        print(json.dumps(res))
        return 0
    print(f"load average at start: {os.getloadavg()}, cores: {os.cpu_count()}", flush=True)
    rows = []
    for fam in (a.families.split(",") if a.scaling else []):
        for n in SIZES[fam]:
            r = _run_child([fam, str(n), str(a.batch), str(a.repeats)])
            rows.append(r)
            print(f"{fam:9s} N={n:3d}  {r['route_ms']:8.3f} ms/route  plan {r['plan_s']:7.2f} s "
                  f"({r['plan_evals']} evals, front {r['front']}, feasible {r['feasible']})  "
                  f"peak RSS {r['peak_rss_mb']:.0f} MB", flush=True)
    scen = []
    if a.scenarios:
        for fam in a.families.split(","):
            s = _run_child(["scenario", fam])
            scen.append(s)
            print(f"scenario {SCENARIOS[fam].name}: {s['plan_s']:.1f} s, feasible {s['feasible']} of "
                  f"{s['front']}, peak RSS {s['peak_rss_mb']:.0f} MB", flush=True)
    print(f"load average at end: {os.getloadavg()}")
    print()
    print(table(rows, scen))
    if a.plot and rows:
        plot(rows, Path(a.plot))
        print(f"\nwrote {a.plot}")
    if a.json:
        Path(a.json).write_text(json.dumps({"rows": rows, "scenarios": scen}, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
