"""The bundled demo: the seed 000 §4.4.1 low-thrust LEO deployment (6 satellites) planned by
the live node set.

``deploy-ops demo [--out DIR] [--particles N] [--generations G]`` starts the node set as
processes (planner, two evaluators, scheduler, recorder) on a loopback DDS domain
(``ROS_DOMAIN_ID`` if set, else 42; ``ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST``),
publishes the scenario ``scenarios/seed000_4_4_1_leo6.yaml``, shows the planner's
progress, prints the scheduled timeline (the knee plan of the front), writes
``DIR/plan.json``, ``DIR/front.png`` and ``DIR/timeline.png``, records the session to
``DIR/<manifest id>.mcap`` and stops every node (SIGINT, then SIGKILL after a grace
period).

``deploy-ops demo --transfer-example`` runs the earlier example instead, offline: seed
000 §3.2, the impulsive J2-exploiting transfer (Tables 3.2-3.3, 100 kg, Isp 350 s), its
Pareto front printed and plotted to ``DIR/j2_drift_front.png``.
"""
import json
import os
import sys
import time
from pathlib import Path
from types import SimpleNamespace

HELP = "run the bundled example (the node set plans seed 000 §4.4.1) and show its result"
PACKAGE = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SCENARIO_32 = os.path.join(PACKAGE, "data", "seed000_3_2_j2_drift.yaml")
SCENARIO = os.path.join(os.path.dirname(PACKAGE), "scenarios", "seed000_4_4_1_leo6.yaml")
DEFAULT_DOMAIN = 42
EVALUATORS = 2


def add_arguments(parser):
    parser.add_argument("--out", default="out/demo", help="directory for the plots, plan.json and the bag")
    parser.add_argument("--transfer-example", action="store_true",
                        help="the offline seed 000 §3.2 impulsive transfer example instead")
    parser.add_argument("--scenario", default=SCENARIO, help="scenario YAML (default: seed 000 §4.4.1)")
    parser.add_argument("--particles", type=int, default=None, help="MOPSO particles (default: the scenario's)")
    parser.add_argument("--generations", type=int, default=None,
                        help="MOPSO generations (default: the scenario's)")
    parser.add_argument("--fidelity", choices=("shape_based", "analytical"), default=None,
                        help="low-thrust leg model (default: the scenario's, shape_based)")
    parser.add_argument("--timeout", type=float, default=180.0,
                        help="give up S seconds after publishing the manifest (default 180)")
    parser.add_argument("--ready-timeout", type=float, default=900.0,
                        help="wait up to S seconds for the evaluators' kernels (default 900: a first "
                             "run on an empty cache compiles them)")
    parser.add_argument("--samples", type=int, default=None, help="--transfer-example: samples per strategy")
    parser.add_argument("--seed", type=int, default=None, help="--transfer-example: random seed")


# -- the earlier offline example ------------------------------------------------------------

def transfer_example(args) -> int:
    from ..plots import plot_strategy_fronts
    from ._format import table
    from .transfer import _rows, load_request, run_study

    class _A:  # the transfer verb's arguments, from the bundled scenario
        file = SCENARIO_32
        orbit_from = orbit_to = mass = isp = body = epoch = None
        samples, seed = args.samples, args.seed

    req = load_request(_A)
    print("Seed 000 §3.2: the impulsive J2-exploiting transfer (Tables 3.2-3.3, 100 kg, Isp 350 s)")
    fronts = run_study(req)
    print(table(["strategy", "point", "propellant [kg]", "dv [m/s]", "duration [d]", "variables"],
                _rows(fronts)))
    os.makedirs(args.out, exist_ok=True)
    path = os.path.join(args.out, "j2_drift_front.png")
    plot_strategy_fronts(fronts, path, title="Seed 000 §3.2: J2-exploiting impulsive transfer "
                         "(M0 = 100 kg, Isp = 350 s)")
    print(f"front plot written to {path}")
    return 0


# -- the node set demo ----------------------------------------------------------------------

def scenario_documents(path, particles=None, generations=None, fidelity=None):
    """(manifest JSON text, constraints JSON text) of a scenario, with an optional MOPSO budget
    and low-thrust fidelity: the texts of their typed messages (what the run id digests)."""
    from dataclasses import replace

    from ..planning import load_scenario

    manifest, constraints = load_scenario(path)
    if fidelity:
        opt = dict(constraints.optimiser)
        opt["low_thrust"] = {**dict(opt.get("low_thrust") or {}), "fidelity": fidelity}
        constraints = replace(constraints, optimiser=opt)
    if particles or generations:
        opt = dict(constraints.optimiser)
        mopso = dict(opt.get("mopso") or {})
        if particles:
            mopso["n_particles"] = int(particles)
        if generations:
            mopso["n_generations"] = int(generations)
        opt["mopso"] = mopso
        constraints = replace(constraints, optimiser=opt)
    from msg_adapters import typed

    return tuple(typed.document_text(typed.to_msg(x)) for x in (manifest, constraints))


def start_node_set(out: Path, bag: Path, env: dict, log_dir: Path):
    """The node set's processes (``deploy-ops up`` command lines) under a supervisor that
    restarts a node that dies (each child in its own session, logging to ``log_dir``)."""
    from . import up

    args = SimpleNamespace(evaluators=EVALUATORS, bag_dir=str(out), no_recorder=False, composed=False,
                           evaluator_workers=None, no_respawn=False, respawn_delay=1.0, max_restarts=5,
                           param=["planner:evaluator_wait_s:=20.0", f"recorder:bag_path:={bag}",
                                  "recorder:flush_period_s:=0.2"])
    sup = up.supervisor(args, on_event=lambda line: print(f"  {line}", flush=True), env=env,
                        log_dir=str(log_dir), popen_kwargs={"start_new_session": True})
    sup.start()
    return sup


def wait_until_ready(s, sup, names, timeout_s: float) -> bool:
    """Wait for the evaluators' ``ready`` (their kernels are loaded), telling the user every
    15 s while the first run compiles the kernels; the supervisor is polled meanwhile."""
    from ._ros import wait_for_evaluators

    t0 = time.monotonic()
    while time.monotonic() - t0 < timeout_s:
        sup.poll()
        if wait_for_evaluators(s, names, min(15.0, timeout_s - (time.monotonic() - t0))):
            return True
        print(f"  waiting for the evaluators' kernels ({time.monotonic() - t0:.0f} s; an empty kernel "
              "cache is compiled once, by one process, in about 2 min on 2 cores)", flush=True)
    return False


def node_set_demo(args) -> int:
    import msg_adapters
    from msg_adapters import topics as T

    from ._ros import session
    from .plan import write_outputs
    from .watch import bar, timeline_table

    t_start = time.monotonic()
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    log_dir = out / "logs"
    log_dir.mkdir(exist_ok=True)
    mtext, ctext = scenario_documents(args.scenario, args.particles, args.generations, args.fidelity)
    manifest = msg_adapters.decode_manifest(mtext)
    bag = out / f"{manifest.id}.mcap"
    if bag.exists():
        bag.unlink()
    # this process and the nodes: loopback discovery on one domain
    os.environ.setdefault("ROS_DOMAIN_ID", str(DEFAULT_DOMAIN))
    os.environ["ROS_AUTOMATIC_DISCOVERY_RANGE"] = "LOCALHOST"
    os.environ.pop("ROS_STATIC_PEERS", None)
    env = dict(os.environ, PYTHONUNBUFFERED="1",
               PYTHONPATH=os.path.dirname(PACKAGE) + os.pathsep + os.environ.get("PYTHONPATH", ""))
    print(f"seed 000 §4.4.1: {len(manifest.satellites)} satellites, low thrust; node set with "
          f"{EVALUATORS} evaluator processes on ROS_DOMAIN_ID={os.environ['ROS_DOMAIN_ID']} (loopback)",
          flush=True)
    sup = start_node_set(out, bag, env, log_dir)
    rc = 1
    try:
        with session("deploy_ops_demo") as s:
            got = {"status": [], "plan": [], "timeline": [], "errors": []}
            s.subscribe(T.STATUS, got["status"].append)
            s.subscribe(T.PLAN, got["plan"].append)
            s.subscribe(T.TIMELINE, got["timeline"].append)
            s.subscribe(T.ERRORS, got["errors"].append)
            names = [f"evaluator_{k + 1}" for k in range(EVALUATORS)]
            if not s.wait_for_node_set(T.MANIFEST, 120.0, min_readers=3 + EVALUATORS):
                print("deploy-ops demo: the node set did not come up (see " f"{log_dir})", file=sys.stderr)
                return 1
            if not wait_until_ready(s, sup, names, args.ready_timeout):
                print("deploy-ops demo: evaluators not ready; the planner may evaluate in-process",
                      file=sys.stderr)
            s.wait_for_matched(T.CONSTRAINTS, 30.0)
            s.publish(T.CONSTRAINTS, ctext)
            s.publish(T.MANIFEST, mtext)
            print(f"published manifest {manifest.id!r}; planning ...", flush=True)
            t_pub = time.monotonic()
            state = {"run": None, "done": None, "shown": -10}
            tty = sys.stderr.isatty()

            def progress():
                sup.poll()
                for text in got["status"]:
                    st = json.loads(text)
                    if not st["run_id"].startswith(manifest.id + "."):
                        continue
                    state["run"] = st["run_id"]
                    terminal = st["state"] in ("finished", "aborted")
                    if tty:
                        sys.stderr.write("\r" + bar(st))
                    elif terminal or st["generation"] >= state["shown"] + 10:  # a log, not a bar
                        state["shown"] = st["generation"]
                        sys.stderr.write(bar(st) + "\n")
                    if terminal:
                        state["done"] = st
                got["status"].clear()
                sys.stderr.flush()
                if got["errors"]:
                    return True
                run = state["run"]
                return state["done"] is not None and (
                    state["done"]["state"] == "aborted"
                    or any(json.loads(t)["run_id"] == run for t in got["timeline"]))
            s.spin_until(progress, args.timeout)
            if tty:
                sys.stderr.write("\n")
            for text in got["errors"]:
                e = json.loads(text)
                print(f"rejected on {e['topic']}: {e['path']}: {e['reason']}", file=sys.stderr)
            done = state["done"]
            if done is None or done["state"] != "finished":
                print("deploy-ops demo: the run did not finish "
                      f"({'timeout' if done is None else done['state']})", file=sys.stderr)
                return 1
            t_plan = time.monotonic() - t_pub
            plan_doc = next(json.loads(t) for t in reversed(got["plan"])
                            if json.loads(t)["run_id"] == done["run_id"])
            tl = next(json.loads(t) for t in reversed(got["timeline"]) if json.loads(t)["run_id"] == done["run_id"])
            plans = msg_adapters.decode_plan(json.dumps(plan_doc)).plans
            print(f"run {done['run_id']}: {len(plans)} plans on the front, {done['evaluations']} route "
                  f"evaluations, {t_plan:.1f} s from publishing to the timeline")
            print(timeline_table(tl))
            write_outputs(out, manifest, plans, None, done["run_id"], selected=tl["plan_index"])
            print(f"wrote {out / 'plan.json'}, {out / 'front.png'}, {out / 'timeline.png'}")
            s.spin_until(lambda: False, 0.5)  # the recorder takes the last messages
            rc = 0
    finally:
        codes = sup.stop(grace_s=15.0)
        print("stopped the node set (" + ", ".join(f"{k} {v}" for k, v in codes.items()) + ")")
    if bag.exists():
        print(f"recorded the session to {bag} ({bag.stat().st_size // 1024} KiB); "
              f"replay (into a running node set of {3 + EVALUATORS} nodes): deploy-ops replay {bag} --readers {3 + EVALUATORS}; replan: deploy-ops replan {bag} --check")
    else:
        print(f"deploy-ops demo: no bag at {bag}", file=sys.stderr)
        rc = rc or 1
    print(f"demo took {time.monotonic() - t_start:.1f} s")
    return rc


def main(args) -> int:
    if args.transfer_example:
        return transfer_example(args)
    return node_set_demo(args)
