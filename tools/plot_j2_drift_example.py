"""Write docs/seed000_3_2_front.png: the seed 000 §3.2 impulsive J2-drift example.

Dense seeded sampling of (a_d, TOF_1, TOF_2) within Table 3.3's bounds, the
non-dominated points kept, and the direct Lambert transfer beside it.
Run: .venv/bin/python tools/plot_j2_drift_example.py [--samples N]
"""
import argparse
import os
import sys

from deploy_planner.cli.transfer import load_request, run_study
from deploy_planner.cli.demo import SCENARIO_32 as SCENARIO
from deploy_planner.plots import plot_strategy_fronts

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def main(argv=None):
    ap = argparse.ArgumentParser()
    ap.add_argument("--samples", type=int, default=400000)
    ap.add_argument("--out", default=os.path.join(ROOT, "docs", "seed000_3_2_front.png"))
    a = ap.parse_args(argv)

    class _A:
        file = SCENARIO
        orbit_from = orbit_to = mass = isp = body = epoch = None
        samples, seed = a.samples, 1

    fronts = run_study(load_request(_A))
    plot_strategy_fronts(fronts, a.out, title="Seed 000 §3.2: J2-exploiting impulsive transfer, "
                         f"{a.samples} samples (M0 = 100 kg, Isp = 350 s)")
    for fr in fronts:
        p = fr.picks()
        print(fr.strategy, fr.feasible, "/", fr.evaluated, "feasible;",
              {k: (round(float(fr.propellant[j]), 3), round(float(fr.duration_days[j]), 3))
               for k, j in p.items()})
    print("wrote", a.out)


if __name__ == "__main__":
    sys.exit(main())
