"""Cross-fidelity check: shape-based multi-rev vs Edelbaum on circular transfers.

Grid of circular transfers from a0 [km] at i0 [rad] by da_frac (a_f = a0 (1 +
da_frac)) and small inclination changes di [rad], same RAAN; the shape-based
model (:func:`.low_thrust.evaluate_low_thrust`, no eclipses, no J2) against
Edelbaum's a + i law (:func:`.analytical.edelbaum.edelbaum_ai_transfer`).

Run (prints the table of docs/low_thrust_strategies.md):
    NUMBA_CACHE_DIR=.numba_cache .venv/bin/python -m deploy_planner.transfers.low_thrust_crosscheck
"""
import math
import time

import numpy as np

from ..astro.bodies import EARTH, CentralBody
from .analytical.edelbaum import edelbaum_ai_transfer
from .low_thrust import ANALYTICAL, SHAPE_BASED, estimate_low_thrust, evaluate_low_thrust

DA = (0.05, 0.1, 0.2, 0.5, 1.0)
DI_DEG = (0.0, 1.0, 2.0, 5.0)


def cross_fidelity(body: CentralBody = EARTH, a0=7000.0, i0=math.radians(28.5), da=DA,
                   di_deg=DI_DEG, m0=100.0, isp=3000.0, thrust=0.5, jd0=2459050.5, workers=1):
    """Rows (da_frac, di [deg], dv shape-based, dv Edelbaum [km/s], relative difference,
    tof shape-based, tof analytical [d], n_rev) over the grid da x di_deg."""
    pairs = [(x, y) for x in da for y in di_deg]
    k1 = np.array([[a0, 0.0, i0, 0.0, 0.0, 0.0]] * len(pairs))
    k2 = np.array([[a0 * (1.0 + x), 0.0, i0 + math.radians(y), 0.0, 0.0, 0.0] for x, y in pairs])
    sb = evaluate_low_thrust(body, k1, k2, m0, isp, thrust, jd0, SHAPE_BASED, workers=workers)
    an = evaluate_low_thrust(body, k1, k2, m0, isp, thrust, jd0, ANALYTICAL)
    rows = []
    for j, (x, y) in enumerate(pairs):
        ed = edelbaum_ai_transfer(body.mu, a0, k2[j, 0], i0, k2[j, 2], 1e-7)[0]
        rows.append((x, y, sb.dv[j, 0], ed, sb.dv[j, 0] / ed - 1.0, sb.duration[j] / 86400.0,
                     an.duration[j] / 86400.0, int(sb.extras["n_rev"][j])))
    return rows


def estimate_cost_ns(n=100000, repeats=5):
    """Wall time per pair [ns] of :func:`.low_thrust.estimate_low_thrust` on n random pairs."""
    rng = np.random.default_rng(1)
    k1 = np.c_[rng.uniform(6800, 42000, n), rng.uniform(0, 0.3, n), rng.uniform(0, 1.7, (n, 4))]
    k2 = np.c_[rng.uniform(6800, 42000, n), rng.uniform(0, 0.3, n), rng.uniform(0, 1.7, (n, 4))]
    m0 = np.full(n, 100.0)
    estimate_low_thrust(EARTH.mu, EARTH.radius, EARTH.j2, k1[:2], k2[:2], m0[:2], 3000.0, 0.5)
    best = math.inf
    for _ in range(repeats):
        t0 = time.perf_counter()
        estimate_low_thrust(EARTH.mu, EARTH.radius, EARTH.j2, k1, k2, m0, 3000.0, 0.5)
        best = min(best, time.perf_counter() - t0)
    return best / n * 1e9


def main():
    print("| da/a | di [deg] | dv shape-based [km/s] | dv Edelbaum [km/s] | difference | "
          "TOF shape-based [d] | TOF full thrust [d] | revolutions |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- |")
    rows = cross_fidelity()
    for r in rows:
        print(f"| {r[0]:.2f} | {r[1]:.0f} | {r[2]:.4f} | {r[3]:.4f} | {100 * r[4]:+.2f} % | "
              f"{r[5]:.2f} | {r[6]:.2f} | {r[7]} |")
    d = np.array([r[4] for r in rows])
    print(f"spread: {100 * d.min():+.2f} % to {100 * d.max():+.2f} %, mean |difference| "
          f"{100 * np.abs(d).mean():.2f} %")
    print(f"estimate_low_thrust: {estimate_cost_ns():.0f} ns per pair")


if __name__ == "__main__":
    main()
