"""Multi-revolution shape-based transfer (seed 002 section 4.1.1), LegBatch interface."""
import math

import numpy as np

from ...astro.constants import DAY, G0_KM, J2_EARTH, R_EARTH
from ...astro.elements import mee_to_cart, mee_to_kep
from ..leg import OK, LegBatch
from ._multirev import ETA_RTOL, N_J2_OUT, N_REC, RAAN_TOL, multi_rev_kernel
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
    mee_dep = np.asarray(mee_dep, dtype=float)
    mee_arr = np.asarray(mee_arr, dtype=float)
    start, far = (mee_arr, mee_dep) if backward else (mee_dep, mee_arr)
    end_l = math.nan if free_end else float(far[5])
    arcs = np.empty((max_arcs, N_REC))  # the kernel fills every field of the rows it returns
    j2_out = np.zeros(N_J2_OUT)
    mee_end = np.full(6, np.nan)
    st, n, m_far, dur, t_thr, fb, n_eval = multi_rev_kernel(
        mu, start.copy(), far.copy(), end_l, float(isp), float(mass), float(thrust), float(jd0),
        int(n_nodes), bool(eclipse), float(radius), bool(backward), int(max_arcs), float(eta_rtol), arcs,
        bool(j2_secular), float(j2), float(radius if j2_radius is None else j2_radius), float(raan_tol),
        bool(free_raan), j2_out, mee_end)
    arcs = arcs[:n].copy()
    m_dep, m_arr = (m_far, mass) if backward else (mass, m_far)
    duration = abs(dur)
    if backward:
        arrival_mee = mee_arr.copy()
        dep_jd = jd0 - duration / DAY
        arr_jd = jd0
    else:
        if j2_secular:
            arrival_mee = mee_end.copy() if st == OK else mee_dep.copy()
        else:
            arrival_mee = arcs[-1, 6:12].copy() if n else mee_dep.copy()
        dep_jd = jd0
        arr_jd = jd0 + duration / DAY
    dv = isp * G0_KM * math.log(m_dep / m_arr) if m_arr > 0 else math.nan
    leg = LegBatch(
        propellant=np.array([m_dep - m_arr]),
        dv=np.array([[dv]]),
        durations=np.array([[t_thr, duration - t_thr]]),
        part_names=PART_NAMES,
        arrival_kep=mee_to_kep(arrival_mee)[None, :],
        arrival_jd=np.array([arr_jd]),
        mass_after=np.array([m_arr]),
        status=np.array([st], dtype=np.int64),
        extras={"n_rev": np.array([n]), "mass_before": np.array([m_dep]),
                "peak_thrust": np.array([arcs[:, 17].max() if n else 0.0]),
                "eta_fallbacks": np.array([fb]), "arc_evaluations": np.array([n_eval]), "arcs": arcs, "departure_jd": np.array([dep_jd]),
                "raan_drift": j2_out[0:1].copy(), "target_raan_drift": j2_out[1:2].copy(),
                "raan_gap": j2_out[2:3].copy(), "raan_corrections": j2_out[3:4].astype(np.int64),
                "departure_mee": (mee_end if backward else mee_dep).copy()[None, :]},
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
