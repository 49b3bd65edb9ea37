"""Plan quality within a wall time: the default (portfolio) against the seeds' settings
(issue 14, "Benchmark" and the last two acceptance bullets).

Three modes, each printing the load average (``os.getloadavg``) beside its table:

* default (``make bench``): per case (seed 000 §4.4.1 LEO6, §5.2.1 Starlink, §3.4 GTOC5
  case 2), in this one process: the default (``planning.operational``: the portfolio at the
  default budget, or ``--budget S`` seconds) and then the Table 4.17 hybrid (r = 3,
  n_particles [10, 5], n_generations [20, 10]) restarted with seeds 1, 2, ... for the same
  wall time, its fronts merged (the last restart gets only the time left, as
  ``optimiser.budget.wall_s``). Printed: wall time, restarts, feasible front points and the
  hypervolume of each at one reference point, 1.1 x the nadir of the non-dominated union of
  both fronts' feasible points (propellant [kg], duration [d]; with ``objective: delta_v``
  the total delta-v [km/s] in both columns, so the hypervolume is (ref - best)^2, the reference
  1.1 x the larger of the two best delta-v values, and the best delta-v is printed too), and
  their ratio. Then ``bench/bench_scaling.py --no-scaling``
  (child processes): the 48- and 96-satellite scenarios' wall times and peak memory
  (``--no-scaling-bench`` skips it).
* ``--hv-time``: hypervolume against wall time of each optimiser (mopso, hybrid, paco, beam,
  auto) on LEO6, Starlink and seed 001 case 1, each run given ``--wall`` seconds
  (``optimiser.budget.wall_s``; MOPSO 40 particles and P-ACO 10 ants with 100000 generations
  so that they run to the budget; the hybrid (Table 4.17) and the beam (its defaults,
  deterministic then stochastic) restarted with new seeds until the budget is spent, fronts
  merged). The progress callback copies the current front (``Progress.front``) at most every
  ``--period`` s; after the run (outside the timing) every copy is evaluated again and the
  hypervolume of its feasible points taken at one reference point per case: 1.1 x the nadir
  of the non-dominated union of every optimiser's final feasible points. The beam holds no
  front until it ends, so its curve has one point per restart. Plots
  ``docs/optimiser_hv_<case>.png`` and prints the final hypervolumes.
* ``--cases``: every other seed case study (seed 000 chapter 5, seed 001 cases): per
  scenario one run as written (the seed settings; the hybrid capped at the validation tables'
  branches per level, ``CAPS``) and one at the default (``operational``), seed 0; wall times,
  feasible front points and hypervolumes at 1.1 x the nadir of the union of both fronts'
  feasible points.

Run (from the project root)::

    NUMBA_CACHE_DIR=.numba_cache PYTHONHASHSEED=0 .venv/bin/python bench/bench_quality.py [--budget S]
    ... bench/bench_quality.py --budget 0        # the full default budgets (10 s / 60 s)
    ... bench/bench_quality.py --hv-time [--wall 15]
    ... bench/bench_quality.py --cases
"""
import argparse
import dataclasses
import json
import os
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

from deploy_planner.optimise.encoding import BlockEncoding  # noqa: E402
from deploy_planner.planning import SEARCH_KEYS, load_scenario, operational, plan  # noqa: E402
from deploy_planner.routing.pareto import hypervolume_2d, non_dominated  # noqa: E402
from deploy_planner.routing.problem import DeploymentProblem  # noqa: E402
from deploy_planner.routing.route import RouteModel  # noqa: E402

SCEN = ROOT / "scenarios"
BENCH_CASES = {"leo6": "seed000_4_4_1_leo6.yaml", "starlink": "seed000_5_2_1_starlink.yaml",
               "gtoc5_case2": "seed000_3_4_gtoc5_case2.yaml"}
HV_CASES = {"leo6": "seed000_4_4_1_leo6.yaml", "starlink": "seed000_5_2_1_starlink.yaml",
            "seed001_case1": "seed001_case1_constellation.yaml"}
OTHER_CASES = ("seed000_5_2_2_walker8.yaml", "seed000_5_2_2_walker16.yaml",
               "seed000_5_2_2_walker8x5.yaml", "seed000_5_3_1_sso9.yaml",
               "seed000_5_3_2_cluster9c6.yaml", "seed001_case1_constellation.yaml",
               "seed001_case2_differentiated.yaml")
#: hybrid branches per level of the seed-settings runs, as in docs/routing_validation.md
#: (chapter 5 table, marked there by a dagger; run time): the seed sets no cap.
CAPS = {"seed000_5_2_2_walker16.yaml": 16, "seed000_5_2_2_walker8x5.yaml": 8,
        "seed000_5_3_1_sso9.yaml": 16}
TABLE_4_17 = {"r": 3, "n_particles": [10, 5], "n_generations": [20, 10]}
ALGORITHMS = ("mopso", "hybrid", "paco", "beam", "auto")


def load():
    return "load average %.2f %.2f %.2f" % os.getloadavg()


def warm(man, cons) -> RouteModel:
    """The route model of a scenario, after one evaluation (numba cache load, not timed)."""
    model = RouteModel(man, cons)
    DeploymentProblem(model).evaluate(
        np.arange(model.N)[None, :], np.tile(0.5 * (model.leg_lower + model.leg_upper), model.N)[None, :])
    return model


def with_search(cons, algorithm: str, wall_s=None, **settings):
    """``cons`` with its search settings replaced (route-model settings kept)."""
    opt = {k: v for k, v in cons.optimiser.items() if k not in SEARCH_KEYS}
    opt["algorithm"] = algorithm
    opt.update(settings)
    if wall_s is not None:
        opt["budget"] = {"wall_s": float(wall_s)}
    return dataclasses.replace(cons, optimiser=opt)


def delta_v_case(cons) -> bool:
    return cons.optimiser.get("objective") == "delta_v"


def plan_points(plans, info, dv: bool) -> np.ndarray:
    """Feasible plans' objectives (n, 2): (propellant kg, duration d) or (delta-v km/s) twice."""
    if dv:
        pts = [(x, x) for p, x in zip(plans, info.total_dv) if p.feasible]
    else:
        pts = [(p.propellant, p.duration) for p in plans if p.feasible]
    return np.asarray(pts, float).reshape(-1, 2)


def route_points(model: RouteModel, orders, legs) -> np.ndarray:
    """Feasible routes' objectives (as :func:`plan_points`) by a fresh evaluation."""
    if not len(orders):
        return np.zeros((0, 2))
    S, _ = model.advance(model.initial_state(), np.asarray(orders, np.int64), np.asarray(legs, float))
    V, _ = model.violations(S)
    ly = model.layout
    ok = (S[:, ly.STATUS] == 0) & (S[:, ly.STOP] == 0) & (V <= 1e-9).all(axis=1)
    if model.settings.objective == "delta_v":
        return np.repeat(S[ok, ly.DV][:, None], 2, axis=1)
    return model.totals(S[ok])


def reference(*point_sets) -> np.ndarray:
    """1.1 x the nadir of the non-dominated union of the point sets."""
    u = np.vstack([np.zeros((0, 2))] + [p for p in point_sets if len(p)])
    if not len(u):
        return np.array([np.nan, np.nan])
    return 1.1 * u[non_dominated(u)].max(axis=0)


def hv(points, ref) -> float:
    return hypervolume_2d(points, ref) if len(points) and np.isfinite(ref).all() else 0.0


def hybrid_restarts(man, cons, wall_s: float, first_seed: int = 1, settings=TABLE_4_17,
                    algorithm="hybrid", alternate=None, progress=None, on_restart=None):
    """Restart ``algorithm`` with seeds first_seed, first_seed + 1, ... until ``wall_s`` is
    spent (the last restart bounded by the time left); (plans of every restart, n restarts,
    wall s). ``alternate(q) -> settings dict`` varies the settings by restart index."""
    t0 = time.perf_counter()
    out, q = [], 0
    while True:
        left = wall_s - (time.perf_counter() - t0)
        if left <= 0.02 * wall_s:
            break
        s = alternate(q) if alternate is not None else settings
        c = with_search(cons, algorithm, wall_s=left, **{algorithm: s})
        plans, info = plan(man, c, seed=first_seed + q, progress=progress)
        out.append((plans, info))
        q += 1
        if on_restart is not None:
            on_restart(q, plans, info)
    return out, q, time.perf_counter() - t0


# -- default mode -------------------------------------------------------------------------------

def bench_default(budget, scaling: bool) -> int:
    print(f"default against the Table 4.17 hybrid at equal wall time; {load()}", flush=True)
    rows = []
    for name, fname in BENCH_CASES.items():
        man, cons = load_scenario(SCEN / fname)
        dv = delta_v_case(cons)
        warm(man, cons)
        t0 = time.perf_counter()
        plans, info = plan(man, operational(cons, wall_s=budget or None), seed=0)
        t_def = time.perf_counter() - t0
        p_def = plan_points(plans, info, dv)
        runs, n_restarts, t_hyb = hybrid_restarts(man, cons, t_def)
        p_hyb = np.vstack([np.zeros((0, 2))] + [plan_points(p, i, dv) for p, i in runs])
        ref = reference(p_def, p_hyb)
        if dv and len(p_def) and len(p_hyb):  # one point each: both must lie below the reference
            ref = np.full(2, 1.1 * max(p_def[:, 0].min(), p_hyb[:, 0].min()))
        h_def, h_hyb = hv(p_def, ref), hv(p_hyb, ref)
        row = dict(case=name, t_def=t_def, t_hyb=t_hyb, n=n_restarts, f_def=len(p_def),
                   f_hyb=len(p_hyb), ref=ref, h_def=h_def, h_hyb=h_hyb, dv=dv,
                   best_def=p_def[:, 0].min() if len(p_def) else np.nan,
                   best_hyb=p_hyb[:, 0].min() if len(p_hyb) else np.nan)
        rows.append(row)
        ratio = h_def / h_hyb if h_hyb > 0 else float("inf")
        extra = f"; best delta-v {row['best_def']:.2f} / {row['best_hyb']:.2f} km/s" if dv else ""
        print(f"{name}: default {t_def:.1f} s, {len(p_def)} feasible, HV {h_def:.6g} | hybrid "
              f"{n_restarts} restarts {t_hyb:.1f} s, {len(p_hyb)} feasible, HV {h_hyb:.6g} | ref "
              f"({ref[0]:.4g}, {ref[1]:.4g}) | ratio {ratio:.3f}{extra}", flush=True)
    print(f"{load()}\n")
    print("| case | default wall [s] | hybrid restarts, wall [s] | feasible points (default / hybrid) "
          "| reference | HV default | HV hybrid | ratio |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- |")
    for r in rows:
        ratio = r["h_def"] / r["h_hyb"] if r["h_hyb"] > 0 else float("inf")
        best = f" (best {r['best_def']:.2f} / {r['best_hyb']:.2f} km/s)" if r["dv"] else ""
        print(f"| {r['case']} | {r['t_def']:.1f} | {r['n']}, {r['t_hyb']:.1f} | {r['f_def']} / {r['f_hyb']} "
              f"| ({r['ref'][0]:.4g}, {r['ref'][1]:.4g}) | {r['h_def']:.6g} | {r['h_hyb']:.6g}{best} "
              f"| {ratio:.3f} |")
    if scaling:
        print("\n48- and 96-satellite scenarios (bench/bench_scaling.py --no-scaling):", flush=True)
        return subprocess.call([sys.executable, str(ROOT / "bench" / "bench_scaling.py"), "--no-scaling"])
    return 0


# -- hypervolume against wall time --------------------------------------------------------------

class Recorder:
    """Progress callback keeping (t [s], orders, legs) copies of the current front, at most one
    per ``period`` s (the evaluation is left for after the run)."""

    def __init__(self, model: RouteModel, mopso: bool, period: float):
        self.model, self.period = model, period
        self.enc = BlockEncoding(np.arange(model.N), model.N, model.leg_lower, model.leg_upper,
                                 model.leg_integer) if mopso else None
        self.t0 = time.perf_counter()
        self.last = -np.inf
        self.snaps = []  # (t, restart index, orders, legs)
        self.restart = 0

    def __call__(self, p):
        now = time.perf_counter()
        if p.front is None or now - self.last < self.period:
            return None
        self.last = now
        rows = p.front()
        orders, legs = self.enc.decode(rows[0]) if self.enc is not None else (rows[0], rows[1])
        self.snaps.append((now - self.t0, self.restart, np.array(orders), np.array(legs)))
        return None


def hv_run(man, cons, model, algo: str, wall: float, period: float):
    """One budgeted run of ``algo``: (curve points [(t, restart, feasible points)], final points,
    wall s). Restarted optimisers: each snapshot joins the final points of earlier restarts."""
    rec = Recorder(model, algo == "mopso", period)
    finals = []  # (t, points) per restart
    if algo in ("hybrid", "beam"):
        alternate = None
        if algo == "beam":
            def alternate(q):
                return {"stochastic": bool(q % 2)}

        def on_restart(q, plans, info):
            finals.append((time.perf_counter() - rec.t0, plan_points(plans, info, False)))
            rec.restart = q

        _, n, t = hybrid_restarts(man, cons, wall, first_seed=0, algorithm=algo, alternate=alternate,
                                  settings=TABLE_4_17 if algo == "hybrid" else {}, progress=rec,
                                  on_restart=on_restart)
    else:
        extra = {"mopso": {"mopso": {"n_particles": 40, "n_generations": 100000}},
                 "paco": {"paco": {"n_ants": 10, "n_generations": 100000, "k": 5,
                                   "inner": {"n_particles": 20, "n_generations": 20}}},
                 "auto": {}}[algo]
        plans, info = plan(man, with_search(cons, algo, wall_s=wall, **extra), seed=0, progress=rec)
        t = time.perf_counter() - rec.t0
        finals.append((t, plan_points(plans, info, False)))
        n = 1
    curve = []
    for ts, q, orders, legs in rec.snaps:
        earlier = [pts for _, pts in finals[:q]]
        curve.append((ts, np.vstack([np.zeros((0, 2)), route_points(model, orders, legs)] + earlier)))
    for q, (ts, _) in enumerate(finals):
        curve.append((ts, np.vstack([np.zeros((0, 2))] + [pts for _, pts in finals[:q + 1]])))
    curve.sort(key=lambda c: c[0])
    return curve, curve[-1][1], t, n


def bench_hv_time(wall: float, period: float, out_dir: Path, json_path=None) -> int:
    print(f"hypervolume against wall time, {wall:g} s a run; {load()}", flush=True)
    table, dump = [], {}
    for name, fname in HV_CASES.items():
        man, cons = load_scenario(SCEN / fname)
        model = warm(man, cons)
        runs = {}
        for algo in ALGORITHMS:
            curve, final, t, n = hv_run(man, cons, model, algo, wall, period)
            runs[algo] = (curve, final, t, n)
            print(f"  {name} {algo}: {t:.1f} s, {n} run(s), {len(curve)} front copies, "
                  f"{len(final)} feasible points at the end (restarts: all of them)", flush=True)
        ref = reference(*[r[1] for r in runs.values()])
        curves = {}
        for algo, (curve, final, t, n) in runs.items():
            curves[algo] = ([c[0] for c in curve], [hv(c[1], ref) for c in curve])
            nd = len(non_dominated(final)) if len(final) else 0
            table.append((name, algo, t, n, nd, hv(final, ref), ref))
        dump[name] = {"scenario": fname, "ref": list(map(float, ref)), "load": load(),
                      "curves": {a: {"t": c[0], "hv": c[1]} for a, c in curves.items()}}
        path = out_dir / f"optimiser_hv_{name}.png"
        plot_curves(curves, ref, f"{fname}: feasible front, wall budget {wall:g} s, {load()}", path)
        print(f"  wrote {path}; {load()}", flush=True)
    print(f"\n{load()}\n")
    print("| case | optimiser | wall [s] | runs | feasible non-dominated points | final HV | reference (kg, d) |")
    print("| --- | --- | --- | --- | --- | --- | --- |")
    for name, algo, t, n, f, h, ref in table:
        print(f"| {name} | {algo} | {t:.1f} | {n} | {f} | {h:.6g} | ({ref[0]:.4g}, {ref[1]:.4g}) |")
    if json_path:
        Path(json_path).write_text(json.dumps(dump, indent=1))
    return 0


def plot_curves(curves: dict, ref, title: str, path: Path) -> None:
    """Step curves of hypervolume against wall time: the whole range (left) and the top of it
    (right: from 0.8 x the smallest final hypervolume)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 2, figsize=(10, 4.2))
    finals = [c[1][-1] for c in curves.values() if c[1]]
    for k, ax in enumerate(axes):
        for algo, (ts, hs) in curves.items():
            ax.step(ts, hs, where="post", label=algo, marker="." if algo in ("beam", "paco") else None)
        ax.set_xlabel("wall time [s]")
        ax.grid(True, alpha=0.3)
        if k == 1 and finals:
            ax.set_ylim(0.8 * min(finals), 1.02 * max(max(c[1]) for c in curves.values() if c[1]))
            ax.set_title("top of the range", fontsize=9)
    axes[0].set_ylabel(f"hypervolume at ({ref[0]:.4g} kg, {ref[1]:.4g} d) [kg d]")
    axes[0].legend()
    fig.suptitle(title, fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


# -- other case studies -------------------------------------------------------------------------

def bench_cases(names, budget) -> int:
    print(f"seed settings against the default, seed 0; {load()}", flush=True)
    rows = []
    for fname in names:
        man, cons = load_scenario(SCEN / fname)
        dv = delta_v_case(cons)
        warm(man, cons)
        seed_cons = cons
        if fname in CAPS:
            opt = dict(cons.optimiser)
            opt["hybrid"] = {**opt["hybrid"], "max_branches": CAPS[fname]}
            seed_cons = dataclasses.replace(cons, optimiser=opt)
        l0 = load()
        t0 = time.perf_counter()
        p1, i1 = plan(man, seed_cons, seed=0)
        t_seed = time.perf_counter() - t0
        t0 = time.perf_counter()
        p2, i2 = plan(man, operational(cons, wall_s=budget or None), seed=0)
        t_def = time.perf_counter() - t0
        a, b = plan_points(p1, i1, dv), plan_points(p2, i2, dv)
        ref = reference(a, b)
        row = (fname, i1.algorithm + (f" (cap {CAPS[fname]})" if fname in CAPS else ""), t_seed,
               i1.n_evaluations, len(a), hv(a, ref), t_def, i2.n_evaluations, len(b), hv(b, ref), ref, l0)
        rows.append(row)
        print(f"{fname}: seed {row[1]} {t_seed:.1f} s, {len(a)} feasible, HV {row[5]:.6g} | default "
              f"{t_def:.1f} s, {len(b)} feasible, HV {row[9]:.6g} | ref ({ref[0]:.4g}, {ref[1]:.4g}) | {l0}",
              flush=True)
    print(f"{load()}\n")
    print("| scenario | seed settings | wall [s] | evaluations | feasible | HV seed | default wall [s] "
          "| evaluations | feasible | HV default | ratio | reference (kg, d) |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    for r in rows:
        ratio = r[9] / r[5] if r[5] > 0 else float("inf")
        print(f"| `{r[0]}` | {r[1]} | {r[2]:.1f} | {r[3]:,} | {r[4]} | {r[5]:.6g} | {r[6]:.1f} | {r[7]:,} "
              f"| {r[8]} | {r[9]:.6g} | {ratio:.3f} | ({r[10][0]:.4g}, {r[10][1]:.4g}) |")
    return 0


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--budget", type=float, default=5.0,
                    help="wall budget of the default [s] (0: the default budget, 10 s / 60 s)")
    ap.add_argument("--no-scaling-bench", dest="scaling", action="store_false")
    ap.add_argument("--hv-time", action="store_true")
    ap.add_argument("--wall", type=float, default=15.0, help="--hv-time: wall budget of a run [s]")
    ap.add_argument("--period", type=float, default=0.25, help="--hv-time: shortest interval between front copies [s]")
    ap.add_argument("--out", default=str(ROOT / "docs"), help="--hv-time: folder of the plots")
    ap.add_argument("--json", default=None, help="--hv-time: also write the curves to this file")
    ap.add_argument("--cases", nargs="*", default=None,
                    help="seed settings against the default on these scenarios (none given: all of OTHER_CASES)")
    a = ap.parse_args(argv)
    if a.hv_time:
        return bench_hv_time(a.wall, a.period, Path(a.out), a.json)
    if a.cases is not None:
        return bench_cases(a.cases or OTHER_CASES, a.budget if "--budget" in (argv or sys.argv) else 0)
    return bench_default(a.budget, a.scaling)


if __name__ == "__main__":
    sys.exit(main())
