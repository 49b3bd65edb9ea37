"""LEO -> GEO multi-revolution shape-based transfer figures (like seed 000 figs. 4.3-4.4).

Writes docs/leo_geo_trajectory.png (3D trajectory, arcs coloured: first,
intermediate, last revolution) and docs/leo_geo_control.png (|T|, T_in, T_out
against time). Case: seed 000 Table 4.1 (a 1.3136 DU, e 0.1, i 30 deg -> a 5.6108
DU as printed, see docs/shape_based.md D11), 100 kg, Isp 3500 s, 10 N, no eclipses.

Usage: NUMBA_CACHE_DIR=.numba_cache .venv/bin/python tools/plot_leo_geo.py
       [--thrust N] [--a-du A] [--eclipse] [--out-dir DIR]
"""
import argparse
import math
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from deploy_planner.astro.constants import MU_EARTH, R_EARTH  # noqa: E402
from deploy_planner.astro.elements import kep_to_mee  # noqa: E402
from deploy_planner.transfers.shape_based import multi_rev  # noqa: E402

D = math.pi / 180.0
JD0 = 2459050.5


def compute(thrust=10.0, a_du=5.6108, eclipse=False):
    leo = kep_to_mee(np.array([1.3136 * R_EARTH, 0.1, 30 * D, 0.0, 0.0, 0.0]))
    geo = kep_to_mee(np.array([a_du * R_EARTH, 0.0, 0.0, 0.0, 0.0, 0.0]))
    return multi_rev(MU_EARTH, leo, geo, 3500.0, 100.0, thrust, JD0, eclipse=eclipse,
                     n_nodes=50, profile=True, profile_nodes=150)


def _labels(arc, n):
    return np.where(arc == 0, "Rev_1", np.where(arc == n - 1, "Rev_last", "Rev_int"))


def plot(leg, thrust, out_dir):
    p = leg.profile
    n = int(leg.extras["n_rev"][0])
    colours = {"Rev_1": "tab:blue", "Rev_int": "tab:gray", "Rev_last": "tab:red"}
    lab = _labels(p["arc"], n)
    pos = p["position"] / R_EARTH
    fig = plt.figure(figsize=(7, 6))
    ax = fig.add_subplot(projection="3d")
    for j in range(n):
        sel = p["arc"] == j
        name = lab[sel][0]
        ax.plot(pos[sel, 0], pos[sel, 1], pos[sel, 2], color=colours[name], lw=1.2,
                label=name if j in (0, 1, n - 1) else None)
    u, v = np.mgrid[0:2 * np.pi:24j, 0:np.pi:12j]
    ax.plot_wireframe(np.cos(u) * np.sin(v), np.sin(u) * np.sin(v), np.cos(v), color="k", lw=0.3)
    lim = np.abs(pos).max()
    ax.set_xlim(-lim, lim)
    ax.set_ylim(-lim, lim)
    ax.set_zlim(-lim, lim)
    ax.set_xlabel("x [DU]")
    ax.set_ylabel("y [DU]")
    ax.set_zlabel("z [DU]")
    ax.set_title(f"LEO-GEO shape-based transfer, T = {thrust:g} N, {n} revolutions")
    ax.legend()
    fig.tight_layout()
    traj = os.path.join(out_dir, "leo_geo_trajectory.png")
    fig.savefig(traj, dpi=130)
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(8, 4.5))
    t = p["t"] / 86400.0
    for j in range(n):
        sel = p["arc"] == j
        ax.plot(t[sel], p["thrust"][sel], color="k", lw=1.2, label="|T|" if j == 0 else None)
        ax.plot(t[sel], p["thrust_in"][sel], color="tab:blue", lw=1.0, label="T_in" if j == 0 else None)
        ax.plot(t[sel], p["thrust_out"][sel], color="tab:orange", lw=1.0, label="T_out" if j == 0 else None)
    ax.axhline(thrust, color="tab:red", ls="--", lw=0.8, label="T available")
    ax.set_xlabel("time from departure [d]")
    ax.set_ylabel("thrust [N]")
    ax.set_title(f"Control law: propellant {leg.propellant[0]:.2f} kg, TOF {leg.duration[0] / 86400:.3f} d")
    ax.grid(alpha=0.3)
    ax.legend(loc="lower right")
    fig.tight_layout()
    ctrl = os.path.join(out_dir, "leo_geo_control.png")
    fig.savefig(ctrl, dpi=130)
    plt.close(fig)
    return traj, ctrl


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--thrust", type=float, default=10.0, help="available thrust [N]")
    ap.add_argument("--a-du", type=float, default=5.6108, help="target semi-major axis [DU]")
    ap.add_argument("--eclipse", action="store_true", help="thrust in sunlight only")
    ap.add_argument("--out-dir", default=os.path.join(os.path.dirname(__file__), "..", "docs"))
    args = ap.parse_args(argv)
    leg = compute(args.thrust, args.a_du, args.eclipse)
    for path in plot(leg, args.thrust, args.out_dir):
        print("wrote", os.path.normpath(path))


if __name__ == "__main__":
    main()
