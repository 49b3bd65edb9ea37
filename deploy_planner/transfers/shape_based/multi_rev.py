"""Multi-revolution shape-based transfer (seed 002 section 4.1.1), LegBatch interface."""
import math

import numpy as np

from ...astro.constants import DAY, G0_KM, R_EARTH
from ...astro.elements import mee_to_cart, mee_to_kep
from ..leg import OK, LegBatch
from ._multirev import ETA_RTOL, N_REC, multi_rev_kernel
from .single_arc import arc_profile

PART_NAMES = ("thrust_arcs", "eclipse_coasts")


def multi_rev(mu, mee_dep, mee_arr, isp, mass, thrust, jd0, backward=False, eclipse=True,
              n_nodes=50, radius=R_EARTH, free_end=True, max_arcs=20000, profile=False,
              profile_nodes=100, eta_rtol=ETA_RTOL):
    """Multi-revolution transfer from the orbit mee_dep to the orbit mee_arr (MEE (6,) km, rad).

    Forward (backward=False): departure at the point mee_dep[5] at epoch jd0 [JD]
    with wet mass ``mass`` [kg]; the arrival point on mee_arr is its eclipse entry
    (free_end=True) or mee_arr[5]. Backward: arrival at the point mee_arr[5] at
    epoch jd0 with dry mass ``mass``; the departure point on mee_dep is its eclipse
    exit (free_end=True) or mee_dep[5]. thrust: available thrust [N]; isp [s];
    eclipse: thrust in sunlight only (cylindrical shadow of ``radius`` [km], Sun
    of astro.sun); n_nodes per arc; eta_rtol: each saturated arc's peak thrust
    is in [thrust (1 - eta_rtol), thrust].
    Returns a LegBatch of one candidate; durations (thrust time, coast time) [s];
    extras: n_rev (arcs), mass_before [kg], peak_thrust [N], eta_fallbacks,
    arc_evaluations (single-arc shape evaluations made by the eta solve), arcs
    (records, see _multirev), departure_jd. profile=True adds the concatenated
    arc profiles (keys of arc_profile plus "arc", t from the leg start).
    """
    mee_dep = np.asarray(mee_dep, dtype=float)
    mee_arr = np.asarray(mee_arr, dtype=float)
    start, far = (mee_arr, mee_dep) if backward else (mee_dep, mee_arr)
    end_l = math.nan if free_end else float(far[5])
    arcs = np.zeros((max_arcs, N_REC))
    st, n, m_far, dur, t_thr, fb, n_eval = multi_rev_kernel(
        mu, start.copy(), far.copy(), end_l, float(isp), float(mass), float(thrust), float(jd0),
        int(n_nodes), bool(eclipse), float(radius), bool(backward), int(max_arcs), float(eta_rtol), arcs)
    arcs = arcs[:n].copy()
    m_dep, m_arr = (m_far, mass) if backward else (mass, m_far)
    duration = abs(dur)
    if backward:
        arrival_mee = mee_arr.copy()
        dep_jd = jd0 - duration / DAY
        arr_jd = jd0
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
                "eta_fallbacks": np.array([fb]), "arc_evaluations": np.array([n_eval]), "arcs": arcs, "departure_jd": np.array([dep_jd])},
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
