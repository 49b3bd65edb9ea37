"""Plan a deployment: optimise the release order and legs of a scenario, write the front.

``deploy-ops plan SCENARIO.yaml [--seed N] [--out DIR] [--fidelity shape_based|analytical]
[--workers N]`` reads a scenario (a
``manifest`` and a ``constraints`` document, see :mod:`deploy_planner.planning`),
runs the optimiser its constraints name, and writes

* ``DIR/plan.json``: the front as a plan@1 document (docs/plan_json.md),
* ``DIR/front.png``: propellant against duration, feasible and infeasible plans,
* ``DIR/timeline.png``: the events of the fastest and of the cheapest plan,

then prints, for the fastest and the cheapest plan, a per-release table like
seed 000 Table 4.14. A progress line is written to stderr.
"""
import json
import sys
import time
from pathlib import Path

from ..planning import load_scenario, plan
from ._format import table

HELP = "optimise a scenario's release order and legs; write plan.json and figures"


def add_arguments(parser):
    parser.add_argument("scenario", help="scenario YAML (manifest + constraints)")
    parser.add_argument("--seed", type=int, default=0, help="random seed (default 0)")
    parser.add_argument("--out", default=None, help="output directory (default: plan_<scenario>)")
    parser.add_argument("--quiet", action="store_true", help="no progress line")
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


def write_outputs(out: Path, manifest, plans, info, run_id: str):
    from msg_adapters import PlanSet, encode

    out.mkdir(parents=True, exist_ok=True)
    doc = json.loads(encode(PlanSet(run_id=run_id, manifest_id=manifest.id, plans=plans, body=manifest.body)))
    (out / "plan.json").write_text(json.dumps(doc, indent=1) + "\n", encoding="utf-8")
    _figures(out, manifest, plans)


def _figures(out: Path, manifest, plans):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from ..astro.epochs import iso_to_jd
    from ..schedule import timeline

    fig, ax = plt.subplots(figsize=(6, 4))
    for feas, mk, lab in ((True, "o", "feasible"), (False, "x", "infeasible")):
        pts = [(p.duration, p.propellant) for p in plans if p.feasible == feas]
        if pts:
            ax.plot(*zip(*pts), mk, label=lab)
    ax.set_xlabel("duration [d]")
    ax.set_ylabel("propellant [kg]")
    ax.set_title(f"{manifest.id}: front of {len(plans)} plans")
    ax.grid(True, alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(out / "front.png", dpi=110)
    plt.close(fig)

    picks = {"fastest": min(plans, key=lambda p: p.duration), "cheapest": plans[0]}
    colours = {"coast": "0.8", "burn": "tab:red", "drift_wait": "tab:blue", "phasing": "tab:orange",
               "disposal": "tab:gray"}
    fig, ax = plt.subplots(figsize=(9, 2.8))
    jd0 = manifest.start_jd
    for y, (name, p) in enumerate(picks.items()):
        for e in timeline(p, manifest.start_epoch).events:
            s, t = iso_to_jd(e.start) - jd0, iso_to_jd(e.end) - jd0
            if e.kind == "release":
                ax.plot([s, s], [y - 0.4, y + 0.4], "k-", lw=1)
                ax.text(s, y + 0.42, e.satellite_id, fontsize=7, ha="center")
            else:
                ax.barh(y, max(t - s, 1e-6), left=s, height=0.5, color=colours.get(e.kind, "k"))
    ax.set_yticks(range(len(picks)), list(picks))
    ax.set_xlabel("days since start")
    handles = [plt.Rectangle((0, 0), 1, 1, color=c) for c in colours.values()]
    ax.legend(handles, list(colours), fontsize=7, ncol=5, loc="lower right")
    fig.tight_layout()
    fig.savefig(out / "timeline.png", dpi=110)
    plt.close(fig)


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
    fastest = min(plans, key=lambda p: p.duration)
    for label, p in (("fastest", fastest), ("cheapest", plans[0])):
        flag = "" if p.feasible else "  INFEASIBLE: " + "; ".join(p.violations)
        dv = info.total_dv[plans.index(p)]
        print(f"\n{label}: order {p.order}, propellant {p.propellant:.2f} kg, duration {p.duration:.4f} d, "
              f"total dv {dv:.4f} km/s{flag}")
        print(release_table(p))
        if p.disposal is not None:
            print(f"disposal: {p.disposal.kind}, {p.disposal.propellant:.2f} kg, {p.disposal.duration:.4f} d")
    print(f"\nwrote {out / 'plan.json'}, {out / 'front.png'}, {out / 'timeline.png'}")
    return 0
