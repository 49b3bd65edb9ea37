"""Beam search over release orders (deploy_planner.optimise.beam) on seed cases.

Runs :func:`beam_search` on a scenario's RouteModel/DeploymentProblem (the scenario's
manifest and constraints; its optimiser settings other than the algorithm's are used:
objective, leg variables, fidelity, n_release), builds the plans with
``routing.problem.build_plans_and_states`` and prints per seed: wall time, evaluations,
front size, and

* with ``objective: delta_v`` (GTOC5): the least total delta-v of a feasible plan [km/s];
* otherwise: the fastest feasible plans (propellant [kg], duration [d]) of the front.

Then best and mean over the seeds. Run::

    NUMBA_CACHE_DIR=.numba_cache PYTHONHASHSEED=0 .venv/bin/python bench/bench_beam.py \
        scenarios/seed000_4_4_1_leo6.yaml --seeds 0 1 2 [--width 16 --leg-samples 24 ...]

A warm-up evaluation (numba cache load) is made before the timed runs.

``bench/bench_beam.py synthetic`` instead runs the default settings (deterministic and
stochastic, with and without the polish) on the brute-forced synthetic problems of
``test/optimise/conftest.py`` (N = 5, 3 levels per leg; N = 6, 2 levels) for seeds 0-3
and prints the hypervolume ratio to the brute-force front.
"""
import argparse
import dataclasses
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

from deploy_planner.optimise import BeamSettings, beam_evaluation_bound, beam_search  # noqa: E402
from deploy_planner.planning import load_scenario  # noqa: E402
from deploy_planner.routing.pareto import hypervolume_2d  # noqa: E402
from deploy_planner.routing.problem import DeploymentProblem, build_plans_and_states  # noqa: E402
from deploy_planner.routing.route import RouteModel  # noqa: E402

FIELDS = ("width", "leg_samples", "refine_rounds", "refine_samples", "children_per_leg",
          "polish_orders", "archive_size")


def settings_from(args) -> BeamSettings:
    kw = {f: getattr(args, f) for f in FIELDS if getattr(args, f) is not None}
    base = BeamSettings()
    pol = base.polish
    if args.polish_particles is not None:
        pol = dataclasses.replace(pol, n_particles=args.polish_particles)
    if args.polish_generations is not None:
        pol = dataclasses.replace(pol, n_generations=args.polish_generations)
    return dataclasses.replace(base, stochastic=args.stochastic, polish=pol, **kw)


def one_run(model: RouteModel, settings: BeamSettings, seed: int):
    problem = DeploymentProblem(model)
    t0, c0 = time.perf_counter(), time.process_time()
    res = beam_search(problem, settings, seed=seed)
    wall = time.perf_counter() - t0
    res.extra["cpu_s"] = time.process_time() - c0
    plans, S = build_plans_and_states(model, res.orders, res.leg_vars)
    return res, plans, S, wall


def synthetic():
    from test.optimise.conftest import Truth
    from test.optimise.synthetic import SyntheticRoute
    for n, pseed, levels in ((5, 1, 3), (6, 2, 2)):
        truth = Truth(SyntheticRoute(n, seed=pseed, levels=levels))
        for stochastic in (False, True):
            for polish in (BeamSettings().polish_orders, 0):
                s = dataclasses.replace(BeamSettings(), stochastic=stochastic, polish_orders=polish)
                runs = [beam_search(truth.problem, s, seed=q, ref_point=truth.ref) for q in range(4)]
                hv = [truth.ratio(r.F) for r in runs]
                ev = [r.n_evaluations for r in runs]
                print(f"synthetic N={n} ({truth.F.shape[0]} front points), stochastic={stochastic}, "
                      f"polish_orders={polish}: {min(ev)}-{max(ev)} evaluations, HV ratio "
                      f"{min(hv):.3f}-{max(hv):.3f} (mean {np.mean(hv):.3f})")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("scenario")
    ap.add_argument("--seeds", type=int, nargs="+", default=[0, 1, 2])
    ap.add_argument("--stochastic", action="store_true")
    for f in FIELDS:
        ap.add_argument("--" + f.replace("_", "-"), dest=f, type=int)
    ap.add_argument("--target", type=float, nargs=2, metavar=("KG", "DAYS"),
                    help="also print the least propellant of a feasible plan within DAYS "
                         "and whether one weakly dominates (KG, DAYS)")
    ap.add_argument("--ref", type=float, nargs=2, metavar=("KG", "DAYS"),
                    help="also print the hypervolume of the feasible plans' (propellant, duration)")
    ap.add_argument("--polish-particles", type=int)
    ap.add_argument("--polish-generations", type=int)
    args = ap.parse_args(argv)
    if args.scenario == "synthetic":
        return synthetic()
    man, cons = load_scenario(args.scenario)
    model = RouteModel(man, cons)
    settings = settings_from(args)
    delta_v = model.settings.objective == "delta_v"
    DeploymentProblem(model).evaluate(np.arange(model.N)[None, :],
                                      np.tile(0.5 * (model.leg_lower + model.leg_upper), model.N)[None, :])
    print(f"{Path(args.scenario).name}: N={model.N}, n_release={model.n_release}, k={model.k}, "
          f"settings {settings}")
    print(f"evaluation bound {beam_evaluation_bound(settings, model.N, model.n_release)}")
    best, walls, hits, hvs = [], [], [], []
    for seed in args.seeds:
        res, plans, S, wall = one_run(model, settings, seed)
        walls.append(wall)
        feas = [q for q, p in enumerate(plans) if p.feasible]
        src = res.extra["source"]
        line = (f"seed {seed}: {wall:6.1f} s (cpu {res.extra['cpu_s']:.1f} s), {res.n_evaluations} evaluations, front {len(plans)} "
                f"({len(feas)} feasible, {src.count('polish')} from the polish)")
        if delta_v:
            dv = min((float(S[q, model.layout.DV]) for q in feas), default=float("nan"))
            best.append(dv)
            q = min(feas, key=lambda q: S[q, model.layout.DV]) if feas else None
            line += f", best delta-v {dv:.3f} km/s"
            if q is not None:
                line += f" (order {plans[q].order})"
        else:
            fast = sorted(feas, key=lambda q: plans[q].duration)[:3]
            line += ", fastest: " + "; ".join(f"{plans[q].propellant:.2f} kg / {plans[q].duration:.1f} d"
                                              for q in fast)
            best.append(plans[fast[0]].duration if fast else float("nan"))
            if args.ref is not None:
                pts = np.array([[plans[q].propellant, plans[q].duration] for q in feas]).reshape(-1, 2)
                hv = hypervolume_2d(pts, np.array(args.ref)) if len(pts) else 0.0
                hvs.append(hv)
                line += f"; hypervolume {hv:.1f} kg d"
            if args.target is not None:
                kg, days = args.target
                within = [plans[q].propellant for q in feas if plans[q].duration <= days]
                least = min(within, default=float("nan"))
                hits.append(least <= kg)
                line += f"; least propellant within {days:g} d: {least:.2f} kg"
        print(line, flush=True)
    what = "delta-v [km/s]" if delta_v else "fastest feasible duration [d]"
    if hvs:
        print(f"hypervolume at {tuple(args.ref)}: mean {np.mean(hvs):.1f}, min {np.min(hvs):.1f}")
    if hits:
        print(f"runs with a plan weakly dominating {tuple(args.target)}: {sum(hits)}/{len(hits)}")
    print(f"{what}: best {np.nanmin(best):.3f}, mean {np.nanmean(best):.3f}; wall mean "
          f"{np.mean(walls):.1f} s")


if __name__ == "__main__":
    main()
