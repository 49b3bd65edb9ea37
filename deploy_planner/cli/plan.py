"""Plan a deployment: optimise the release order and legs of a scenario, write the front.

``deploy-ops plan SCENARIO.yaml [--seed N] [--out DIR] [--fidelity shape_based|analytical]
[--workers N]`` reads a scenario (a
``manifest`` and a ``constraints`` document, see :mod:`deploy_planner.planning`),
runs the optimiser its constraints name, and writes

* ``DIR/plan.json``: the front as a plan@2 document (docs/plan_json.md),
* ``DIR/front.png``: propellant against duration, feasible and infeasible plans, with the
  cheapest, fastest and knee plans and the scheduled one (the knee) marked,
* ``DIR/timeline.png``: the dated events of the scheduled plan, then of the cheapest and the
  fastest (one panel each, UTC dates),

then prints, for the fastest and the cheapest plan, a per-release table like
seed 000 Table 4.14. A progress line is written to stderr.
"""
import dataclasses
import json
import sys
import time
from pathlib import Path
from typing import Optional

from ..planning import load_scenario, operational, plan
from ._format import table

HELP = "optimise a scenario's release order and legs; write plan.json and figures"


def add_arguments(parser):
    parser.add_argument("scenario", help="scenario YAML (manifest + constraints)")
    parser.add_argument("--seed", type=int, default=0, help="random seed (default 0)")
    parser.add_argument("--out", default=None, help="output directory (default: plan_<scenario>)")
    parser.add_argument("--quiet", action="store_true", help="no progress line")
    parser.add_argument("--mode", choices=("seed", "operational"), default=None,
                        help="seed (default without --budget): the scenario's optimiser settings as "
                             "written, the seeds' budgets, reproducible; operational (default with "
                             "--budget): the default portfolio (algorithm auto) within the default "
                             "budget or --budget")
    parser.add_argument("--budget", type=float, default=None, metavar="SECONDS",
                        help="wall-time budget of the run")
    parser.add_argument("--fidelity", choices=("shape_based", "analytical"), default=None,
                        help="low-thrust leg model for this run (overrides optimiser.low_thrust.fidelity)")
    parser.add_argument("--workers", type=int, default=None,
                        help="threads for a population's shape-based legs (overrides optimiser.workers)")


class ProgressLine:
    """A one-line progress display on stderr (generation, evaluations, front, hypervolume)."""

    def __init__(self, stream=None, enabled=True):
        self.stream = sys.stderr if stream is None else stream
        self.enabled, self.t0, self.n = enabled, time.perf_counter(), 0

    def __call__(self, p):
        self.n += 1
        if self.enabled:
            hv = "-" if p.hypervolume != p.hypervolume else f"{p.hypervolume:.4g}"
            spin = "|/-\\"[self.n % 4]
            self.stream.write(f"\r{spin} {p.stage:<12} gen {p.generation:4d}  evals {p.n_evaluations:7d}  "
                              f"front {p.front_size:4d}  HV {hv:>10}  {time.perf_counter() - self.t0:7.1f} s")
            self.stream.flush()
        return None

    def close(self):
        if self.enabled:
            self.stream.write("\n")
            self.stream.flush()


def release_table(p) -> str:
    """Seed 000 Table 4.14 layout: one column per release R1..Rn."""
    heads = ["", *[f"R{k + 1} ({r.satellite_id})" for k, r in enumerate(p.releases)]]

    def row(name, fn):
        return [name, *[fn(r.leg) for r in p.releases]]

    def f(x, fmt):
        return "-" if x is None else format(x, fmt)
    rows = [
        row("kind", lambda lg: lg.kind),
        row("a_d [DU]", lambda lg: f(lg.variables.get("a_d"), ".4f")),
        row("i_d [deg]", lambda lg: f(lg.variables.get("i_d"), ".2f")),
        row("M_prop,1 [kg]", lambda lg: f(lg.variables.get("prop_1"), ".2f")),
        row("TOF_1 [d]", lambda lg: f(lg.durations.get("transfer_1"), ".4f")),
        row("t_wait [d]", lambda lg: f(lg.durations.get("drift_wait", 0.0) + lg.durations.get("coast", 0.0), ".4f")),
        row("M_prop,2 [kg]", lambda lg: f(lg.variables.get("prop_2"), ".2f")),
        row("TOF_2 [d]", lambda lg: f(lg.durations.get("transfer_2"), ".4f")),
        row("rev 1 / 2", lambda lg: ("-" if "n_rev_1" not in lg.variables else
                                     f"{lg.variables['n_rev_1']} / {lg.variables.get('n_rev_2', '-')}")),
        row("phasing [d]", lambda lg: f(lg.durations.get("phasing"), ".4f")),
        row("M_prop,ph [kg]", lambda lg: f(lg.variables.get("prop_phasing"), ".2f")),
    ]
    rows.append(["release", *[r.epoch for r in p.releases]])
    return table(heads, rows)


def picks(plans) -> dict:
    """Indices of the cheapest, fastest and knee plans, by the scheduler's rule
    (:func:`deploy_planner.nodes.scheduler.choose`: among the feasible plans when there are any)."""
    from ..nodes.scheduler import choose

    return {name: choose(plans, name) for name in ("cheapest", "fastest", "knee")}


def _order_text(order, max_chars: int = 48) -> str:
    """The release order as ``a-b-c``; a long one shortened to its ends and its length."""
    text = "-".join(map(str, order))
    if len(text) <= max_chars:
        return text

    def shortened(n):
        return (f"{'-'.join(map(str, order[:n]))}-...-{'-'.join(map(str, order[len(order) - n:]))} "
                f"({len(order)} releases)")
    n = 1
    while n + 1 < len(order) // 2 and len(shortened(n + 1)) <= max_chars:
        n += 1
    return shortened(n)


def write_outputs(out: Path, manifest, plans, info, run_id: str, selected: Optional[int] = None):
    """Write ``plan.json``, ``front.png`` and ``timeline.png`` into ``out``.

    ``selected`` is the index into ``plans`` of the scheduled plan (the timeline draws it first
    and the front rings it); default the knee, which is the scheduler's default policy.
    """
    from msg_adapters import PlanSet, encode

    out.mkdir(parents=True, exist_ok=True)
    doc = json.loads(encode(PlanSet(run_id=run_id, manifest_id=manifest.id, plans=plans, body=manifest.body)))
    (out / "plan.json").write_text(json.dumps(doc, indent=1) + "\n", encoding="utf-8")
    _figures(out, manifest, plans, run_id, selected)


def _figures(out: Path, manifest, plans, run_id: str, selected: Optional[int] = None):
    """front.png (every plan; cheapest, fastest, knee and the scheduled plan marked) and
    timeline.png (the scheduled plan, then the cheapest and the fastest when they differ)."""
    from .. import plots
    from ..schedule import timeline

    chosen = picks(plans)
    if selected is None:
        selected = chosen["knee"]
    if not 0 <= selected < len(plans):
        raise ValueError(f"selected: plan index {selected} outside the front of {len(plans)} plans")
    head = f"{manifest.id}, run {run_id}"
    n_feas = sum(p.feasible for p in plans)
    plots.save(plots.front_figure(plans, chosen, selected, f"{head}: front of {len(plans)} plans ({n_feas} feasible)"),
               out / "front.png")

    rows = {selected: ["scheduled"]}
    for name in ("cheapest", "fastest"):
        rows.setdefault(chosen[name], []).append(name)
    for name in ("knee", "cheapest", "fastest"):
        if chosen[name] == selected and name not in rows[selected]:
            rows[selected].append(name)
    panels = []
    for k, names in rows.items():
        p = plans[k]
        what = names[0] + (f" ({', '.join(names[1:])})" if len(names) > 1 else "")
        flag = "" if p.feasible else ", INFEASIBLE"
        label = (f"{what}: plan #{k}, {p.propellant:.2f} kg, {p.duration:.1f} d, "
                 f"order {_order_text(p.order)}{flag}")
        panels.append((label, timeline(p, manifest.start_epoch, plan_index=k)))
    title = f"{head}: timeline of plan #{selected} (scheduled)"
    plots.save(plots.timeline_figure(panels, title), out / "timeline.png")


def _override(constraints, args):
    """Constraints with the command line's --fidelity / --workers in the optimiser settings."""
    import dataclasses

    opt = dict(constraints.optimiser)
    if getattr(args, "fidelity", None):
        opt["low_thrust"] = {**dict(opt.get("low_thrust") or {}), "fidelity": args.fidelity}
    if getattr(args, "workers", None):
        opt["workers"] = int(args.workers)
    return dataclasses.replace(constraints, optimiser=opt)


def main(args) -> int:
    manifest, constraints = load_scenario(args.scenario)
    budget = getattr(args, "budget", None)
    mode = getattr(args, "mode", None) or ("seed" if budget is None else "operational")
    if mode == "operational":
        constraints = operational(constraints, budget)
    elif budget is not None:
        constraints = dataclasses.replace(constraints, optimiser=dict(constraints.optimiser,
                                                                      budget={"wall_s": budget}))
    constraints = _override(constraints, args)
    bar = ProgressLine(enabled=not args.quiet)
    try:
        plans, info = plan(manifest, constraints, seed=args.seed, progress=bar)
    finally:
        bar.close()
    if not plans:
        print("no plan found (every candidate failed)", file=sys.stderr)
        return 1
    out = Path(args.out or f"plan_{Path(args.scenario).stem}")
    run_id = f"{manifest.id}-seed{args.seed}"
    write_outputs(out, manifest, plans, info, run_id)
    n_feas = sum(p.feasible for p in plans)
    print(f"{manifest.id}: {info.algorithm}, seed {info.seed}, {info.n_evaluations} route evaluations "
          f"in {info.wall_time_s:.1f} s; front of {len(plans)} plans ({n_feas} feasible)")
    if info.stopped_by in ("wall_s", "evaluations"):
        print(f"the run ended with its budget ({info.stopped_by}: {info.budget})")
    finders = sorted({p.found_by for p in plans if p.found_by})
    if len(finders) > 1:
        print("found by: " + ", ".join(f"{f} {sum(p.found_by == f for p in plans)}" for f in finders))
    feasible = [p for p in plans if p.feasible] or plans
    fastest = min(feasible, key=lambda p: p.duration)
    for label, p in (("fastest", fastest), ("cheapest", feasible[0])):
        flag = "" if p.feasible else "  INFEASIBLE: " + "; ".join(p.violations)
        dv = info.total_dv[plans.index(p)]
        print(f"\n{label}: order {p.order}, propellant {p.propellant:.2f} kg, duration {p.duration:.4f} d, "
              f"total dv {dv:.4f} km/s{flag}")
        print(release_table(p))
        if p.disposal is not None:
            print(f"disposal: {p.disposal.kind}, {p.disposal.propellant:.2f} kg, {p.disposal.duration:.4f} d")
    print(f"\nwrote {out / 'plan.json'}, {out / 'front.png'}, {out / 'timeline.png'}")
    return 0
