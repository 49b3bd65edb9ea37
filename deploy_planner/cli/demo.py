"""The bundled example: seed 000 §3.2, the impulsive J2-exploiting transfer
(Tables 3.2-3.3, 100 kg, Isp 350 s), its Pareto front printed and plotted.

Replaced by the full planning demo once the routing optimiser exists.
"""
import os

from ..plots import plot_strategy_fronts
from ._format import table
from .transfer import _rows, load_request, run_study

HELP = "run the bundled example and show its result"
SCENARIO = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "data",
                        "seed000_3_2_j2_drift.yaml")


def add_arguments(parser):
    parser.add_argument("--out", default="out/demo", help="directory for the plots")
    parser.add_argument("--samples", type=int, default=None)
    parser.add_argument("--seed", type=int, default=None)


def main(args) -> int:
    class _A:  # the transfer verb's arguments, from the bundled scenario
        file = SCENARIO
        orbit_from = orbit_to = mass = isp = body = epoch = None
        samples, seed = args.samples, args.seed

    req = load_request(_A)
    print(__doc__.strip().splitlines()[0])
    fronts = run_study(req)
    print(table(["strategy", "point", "propellant [kg]", "dv [m/s]", "duration [d]", "variables"],
                _rows(fronts)))
    os.makedirs(args.out, exist_ok=True)
    path = os.path.join(args.out, "j2_drift_front.png")
    plot_strategy_fronts(fronts, path, title="Seed 000 §3.2: J2-exploiting impulsive transfer "
                         "(M0 = 100 kg, Isp = 350 s)")
    print(f"front plot written to {path}")
    return 0
