"""Print the measured figures quoted in docs/analytical_laws.md.

Run: NUMBA_CACHE_DIR=.numba_cache .venv/bin/python -m test.transfers.analytical.report [--cartesian]
(--cartesian adds the argp-drift table of the eccentricity laws, about 2 minutes).
"""
import math
import sys

import numpy as np

from deploy_planner.transfers.analytical import j2_strategies as js
from deploy_planner.transfers.analytical import semimajor

MU, R, J2 = 398600.0, 6378.136, 1082.63e-6  # thesis constants
DAY = 86400.0
EX = (MU, R, J2, 10000.0, 24200.0, math.radians(51.0), math.radians(56.0), 0.0, math.radians(150.0), 1.5e-7,
      600 * DAY)


def row(name, got, seed):
    print(f"  {name:<22s} {got:12.5f} {seed:12.5f} {100 * (got - seed) / seed:+8.3f} %")


def main():
    deg = math.degrees
    print("seed 003 ch. 3 example (measured | seed | difference)")
    st, psi, beta, t1, t2, dv, k = js.strategy1(*EX)
    print(f"strategy 1 (status {st}, k = {k:+.0f})")
    row("psi [deg]", deg(psi), 67.02), row("beta [deg]", deg(beta), 14.1)
    row("ToF1 [d]", t1 / DAY, 359.1), row("ToF2 [d]", t2 / DAY, 240.9), row("dv [km/s]", dv, 2.32)
    r = js.strategy2_given_tof1(*EX, 474.07 * DAY)
    print(f"strategy 2 at ToF1 = 474.07 d (status {r[0]}, k = {r[9]:+.0f})")
    row("psi1 [deg]", deg(r[1]), 33.75), row("beta1 [deg]", deg(r[2]), 11.82), row("psi2 [deg]", deg(r[3]), 0.29)
    row("ToF1 [d]", r[4] / DAY, 474.07), row("ToF2 [d]", r[5] / DAY, 125.93), row("dv [km/s]", r[6], 2.31)
    r = js.strategy2_given_tof1(*EX, 505 * DAY)
    print("strategy 2 at ToF1 = 505 d")
    row("psi2 [deg]", deg(r[3]), 61.66)
    r = js.strategy2(*EX)
    print(f"strategy 2, ToF1 minimising dv (status {r[0]})")
    row("psi1 [deg]", deg(r[1]), 33.75), row("beta1 [deg]", deg(r[2]), 11.82)
    print(f"  {'psi2 [deg]':<22s} {deg(r[3]):12.2e} {0.29:12.5f}")
    row("ToF1 [d]", r[4] / DAY, 474.07), row("ToF2 [d]", r[5] / DAY, 125.93), row("dv [km/s]", r[6], 2.31)
    st, p1, p2, t1, t2, dv, dv1, dv2, k = js.strategy3(*EX)
    print(f"strategy 3 (status {st}, k = {k:+.0f})")
    row("psi1 [deg]", deg(p1), 34.21), row("psi2 [deg]", deg(p2), 17.56)
    row("ToF1 [d]", t1 / DAY, 457.7), row("ToF2 [d]", t2 / DAY, 142.3), row("dv [km/s]", dv, 2.6201)
    print("max-rate a law: secular e rate relative to a rate, (de/dt) / (da/dt / a)")
    for e in (0.1, 0.3, 0.5, 0.7):
        da, de = semimajor.max_a_rates(MU, 10000.0, e, 1e-7)
        print(f"  e = {e:.1f}: {de / (da / 10000.0):+.4f}")


def cartesian():
    from deploy_planner.transfers.analytical import eccentricity as ecc

    from . import reference as ref
    from . import test_cartesian_validation as v

    mu, a, e0, ef = v.MU, 12000.0, 0.1, 0.25
    print("eccentricity laws on the Cartesian dynamics, a = 12000 km, e 0.1 -> 0.25, argp0 = 1 rad")
    print("  law      eps [km/s^2]   argp drift [rad]   mean e - e(t)   mean a/a0 - 1")
    for law_id, name in ((ecc.BURT, "Burt"), (ecc.POLLARD, "Pollard")):
        for eps in (4e-6, 2e-6, 1e-6):
            v.EPS = eps
            kep0 = np.array([a, e0, 0.7, 0.3, 1.0, 0.0])
            tof = ecc.ecc_transfer(mu, a, e0, ef, eps, law_id)[1]
            if law_id == ecc.POLLARD:
                law = lambda k: v.rtn(*ecc.pollard_e_angles(k[5], True))  # noqa: E731
            else:
                law = lambda k: v.rtn(*ecc.burt_e_angles(ref.E_from_nu(k[5], k[1]), True))  # noqa: E731
            km, tm = v.fly(kep0, law, tof)
            print(f"  {name:<8s} {eps:10.0e} {km[4] - 1.0:16.4f} {km[1] - ecc.ecc_at(mu, a, e0, ef, eps, law_id, tm):16.1e}"
                  f" {km[0] / a - 1:14.1e}")


if __name__ == "__main__":
    main()
    if "--cartesian" in sys.argv:
        cartesian()
