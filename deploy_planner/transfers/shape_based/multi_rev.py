"""Multi-revolution shape-based transfer (seed 002 section 4.1.1), LegBatch interface."""

import numpy as np

from ...astro.constants import J2_EARTH, R_EARTH
from ...astro.elements import mee_to_cart
from ..leg import LegBatch
from ._multirev import ETA_RTOL, N_LEG_F, N_LEG_I, RAAN_TOL, multi_rev_leg_kernel
from .single_arc import arc_profile

PART_NAMES = ("thrust_arcs", "eclipse_coasts")


def multi_rev(mu, mee_dep, mee_arr, isp, mass, thrust, jd0, backward=False, eclipse=True,
              n_nodes=50, radius=R_EARTH, free_end=True, max_arcs=20000, profile=False,
              profile_nodes=100, eta_rtol=ETA_RTOL, j2_secular=False, j2=J2_EARTH, j2_radius=None,
              raan_tol=RAAN_TOL, free_raan=False):
    """Multi-revolution transfer from the orbit mee_dep to the orbit mee_arr (MEE (6,) km, rad).

    Forward (backward=False): departure at the point mee_dep[5] at epoch jd0 [JD]
    with wet mass ``mass`` [kg]; the arrival point on mee_arr is its eclipse entry
    (free_end=True) or mee_arr[5]. Backward: arrival at the point mee_arr[5] at
    epoch jd0 with dry mass ``mass``; the departure point on mee_dep is its eclipse
    exit (free_end=True) or mee_dep[5]. thrust: available thrust [N]; isp [s];
    eclipse: thrust in sunlight only (cylindrical shadow of ``radius`` [km], Sun
    of astro.sun); n_nodes per arc; eta_rtol: each saturated arc's peak thrust
    is in [thrust (1 - eta_rtol), thrust].
    j2_secular: secular J2 RAAN correction after each revolution (seed 000 section
    4.1.3; off by default, which keeps the validated Keplerian numbers): the
    vehicle's and the target's RAAN drift, and the target counts as reached when
    the RAAN gap is below raan_tol [rad] (default RAAN_TOL = 1e-4 rad). With
    backward=True, mee_dep is then the departure orbit as it is at jd0. j2 [-],
    j2_radius [km] (default: radius). free_raan: the target's RAAN is left free
    (it follows the vehicle's), so no thrust goes into the RAAN and the vehicle's
    RAAN moves by J2 alone (the drift-orbit legs of seed 000 section 4.2).
    Returns a LegBatch of one candidate; durations (thrust time, coast time) [s];
    extras: n_rev (arcs), mass_before [kg], peak_thrust [N], eta_fallbacks,
    arc_evaluations (single-arc shape evaluations made by the eta solve), arcs
    (records, see _multirev), departure_jd, raan_drift (the vehicle's J2 RAAN change,
    rad), target_raan_drift (the far orbit's), raan_gap (far minus vehicle at the
    end, rad), raan_corrections (extra eta = 1 arcs). profile=True adds the concatenated
    arc profiles (keys of arc_profile plus "arc", t from the leg start).
    """
    mee_dep = np.ascontiguousarray(mee_dep, dtype=float)
    mee_arr = np.ascontiguousarray(mee_arr, dtype=float)
    # the kernel does the post-processing too; every field below is a view of one
    # slice of fo or io (fewer small allocations: the wrapper cost ~50 us a call)
    fo = np.empty((1, N_LEG_F))
    io = np.empty((1, N_LEG_I), dtype=np.int64)
    arcs = multi_rev_leg_kernel(
        mu, mee_dep, mee_arr, bool(free_end), float(isp), float(mass), float(thrust), float(jd0), int(n_nodes),
        bool(eclipse), float(radius), bool(backward), int(max_arcs), float(eta_rtol), bool(j2_secular), float(j2),
        float(radius if j2_radius is None else j2_radius), float(raan_tol), bool(free_raan), fo, io)
    n = arcs.shape[0]
    leg = LegBatch(
        propellant=fo[:, 0],
        dv=fo[:, 1:2],
        durations=fo[:, 2:4],
        part_names=PART_NAMES,
        arrival_kep=fo[:, 4:10],
        arrival_jd=fo[:, 10],
        mass_after=fo[:, 11],
        status=io[:, 0],
        extras={"n_rev": io[:, 1], "mass_before": fo[:, 12], "peak_thrust": fo[:, 13],
                "eta_fallbacks": io[:, 2], "arc_evaluations": io[:, 3], "arcs": arcs, "departure_jd": fo[:, 14],
                "raan_drift": fo[:, 15], "target_raan_drift": fo[:, 16], "raan_gap": fo[:, 17],
                "raan_corrections": io[:, 4], "departure_mee": fo[:, 18:24]},
    )
    if profile and n:
        leg.profile = transfer_profile(mu, arcs, isp, backward, profile_nodes)
    return leg


def transfer_profile(mu, arcs, isp, backward, n_nodes=100):
    """Concatenated arc profiles (arc_profile keys plus "arc") from multi_rev arc records.

    Times are from the leg start (departure) [s]; coasts appear as gaps.
    """
    parts = []
    order = range(arcs.shape[0] - 1, -1, -1) if backward else range(arcs.shape[0])
    t_first = arcs[:, 18].min() if arcs.shape[0] else 0.0
    for j in order:
        rec = arcs[j]
        rv1 = mee_to_cart(mu, rec[0:6])
        rv2 = mee_to_cart(mu, rec[6:12])
        p = arc_profile(mu, rv1, rv2, isp, rec[15], n_nodes, False)
        p["t"] = p["t"] + rec[18] - t_first
        p["arc"] = np.full(n_nodes, j)
        parts.append(p)
    keys = ["x", "theta", "t", "mass", "thrust", "thrust_in", "thrust_out", "position",
            "velocity", "accel", "arc"]
    return {k: np.concatenate([p[k] for p in parts]) for k in keys}
