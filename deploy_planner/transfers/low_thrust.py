"""Low-thrust leg populations at a chosen fidelity, and a routing-heuristic estimate.

Fidelity switch (chosen per run, in Python, once per batch; never inside kernels):

- ``"analytical"``: the analytical laws of :mod:`.analytical` — Edelbaum's
  circular transfer with the whole plane angle between the two orbits
  (combined i and RAAN change) plus Pollard's eccentricity law
  (:func:`.analytical.estimate.estimate_dv_one` with no wait); J2 is ignored.
  Time of flight: continuous thrust at the full level, t = m_prop Isp g0 / T
  (exact for constant thrust and Isp).
- ``"shape_based"``: the multi-revolution shape-based model
  (:func:`.shape_based.multi_rev`, forward, free end), optionally with eclipses
  and the secular J2 correction.

:func:`evaluate_low_thrust` returns one :class:`LegBatch` (part "transfer") for
n candidate (departure, target) pairs, whatever the fidelity;
:func:`estimate_low_thrust` is the analytical branch as a bare kernel (a few
hundred ns per pair) for routing heuristics. Measured cross-fidelity spread:
docs/low_thrust_strategies.md.
"""
import math
from concurrent.futures import ThreadPoolExecutor

import numpy as np
from numba import njit

from ..astro.bodies import CentralBody
from ..astro.constants import DAY, G0_KM
from ..astro.elements import kep_to_mee, mee_to_kep
from . import leg as _leg
from .analytical import FIDELITY as ANALYTICAL
from .analytical.estimate import estimate_dv_one
from .leg import LegBatch
from .shape_based._multirev import ETA_RTOL, N_J2_OUT, N_REC, RAAN_TOL, multi_rev_kernel

SHAPE_BASED = "shape_based"
FIDELITIES = (ANALYTICAL, SHAPE_BASED)
PART_NAMES = ("transfer",)
N_OUT = 6  # status, dv [km/s], propellant [kg], tof [s], n_rev, thrust time [s]


@njit(cache=True, nogil=True)
def estimate_low_thrust_one(mu, radius, j2, kep1, kep2, m0, isp, thrust):
    """Analytical low-thrust leg: (dv [km/s], propellant [kg], tof [s]).

    kep1, kep2 (6,) [km, rad]; m0 [kg]; isp [s]; thrust [N]. Edelbaum with the full
    plane angle plus Pollard for e (no J2 wait); tof at full thrust.
    """
    dv = estimate_dv_one(mu, radius, j2, kep1[0], kep1[1], kep1[2], kep1[3],
                         kep2[0], kep2[1], kep2[2], kep2[3], 0.0)
    c = isp * G0_KM  # km/s
    prop = m0 * (1.0 - math.exp(-dv / c))
    return dv, prop, prop * c * 1e3 / thrust


@njit(cache=True, nogil=True)
def estimate_low_thrust(mu, radius, j2, kep1, kep2, m0, isp, thrust):
    """Batch :func:`estimate_low_thrust_one`: kep1, kep2 (n, 6) or (1, 6), m0 (n,) or (1,).

    Returns (dv, propellant, tof) arrays (n,) [km/s, kg, s]. Cheap enough for a
    routing heuristic (a few hundred ns per pair).
    """
    n = max(kep1.shape[0], max(kep2.shape[0], m0.shape[0]))
    dv = np.empty(n)
    prop = np.empty(n)
    tof = np.empty(n)
    for j in range(n):
        p = kep1[j if kep1.shape[0] > 1 else 0]
        q = kep2[j if kep2.shape[0] > 1 else 0]
        m = m0[j if m0.shape[0] > 1 else 0]
        dv[j], prop[j], tof[j] = estimate_low_thrust_one(mu, radius, j2, p, q, m, isp, thrust)
    return dv, prop, tof


@njit(cache=True, nogil=True)
def shape_based_batch(mu, radius, j2, kep1, kep2, m0, isp, thrust, jd0, n_nodes, eclipse,
                      use_j2, max_arcs, eta_rtol):
    """Forward multi-rev shape-based legs kep1[j] -> orbit kep2[j] ((n, 6) each), m0 (n,).

    Returns out (n, N_OUT): status, dv [km/s], propellant [kg], tof [s], n_rev,
    thrust time [s]; and arrival_kep (n, 6).
    """
    n = kep1.shape[0]
    out = np.zeros((n, N_OUT))
    arrival = np.zeros((n, 6))
    arcs = np.empty((max_arcs, N_REC))
    j2_out = np.zeros(N_J2_OUT)
    mee_end = np.empty(6)
    for j in range(n):
        st, nr, m1, dur, t_thr, fb, n_eval = multi_rev_kernel(
            mu, kep_to_mee(kep1[j]), kep_to_mee(kep2[j]), math.nan, isp, m0[j], thrust, jd0,
            n_nodes, eclipse, radius, False, max_arcs, eta_rtol, arcs, use_j2, j2, radius,
            RAAN_TOL, False, j2_out, mee_end)
        out[j, 0] = st
        out[j, 4] = nr
        if st == _leg.OK:
            out[j, 1] = isp * G0_KM * math.log(m0[j] / m1)
            out[j, 2] = m0[j] - m1
            out[j, 3] = dur
            out[j, 5] = t_thr
            arrival[j] = mee_to_kep(mee_end)
        else:
            arrival[j] = kep2[j]
    return out, arrival


def _rows(x, n):
    x = np.atleast_2d(np.asarray(x, dtype=float))
    return np.broadcast_to(x, (n, 6)).copy()


def evaluate_low_thrust(body: CentralBody, kep1, kep2, m0, isp, thrust, jd0,
                        fidelity=SHAPE_BASED, eclipse=False, j2_secular=False, n_nodes=50,
                        workers=1, max_arcs=20000, eta_rtol=ETA_RTOL) -> LegBatch:
    """Low-thrust legs from kep1 to the orbits kep2 ((6,) or (n, 6) each, km and rad,
    departure point kep1[:, 5]) for wet masses m0 [kg] (scalar or (n,)), isp [s],
    thrust [N], departure epoch jd0 [JD], at ``fidelity`` ("analytical" or
    "shape_based"). eclipse, j2_secular, n_nodes, max_arcs, eta_rtol: shape-based
    options (ignored by the analytical laws). workers > 1 splits a shape-based
    population over threads.

    Returns a LegBatch, part "transfer"; extras: fidelity, n_rev (shape-based;
    0 for analytical), thrust_time [s].
    """
    if fidelity not in FIDELITIES:
        raise ValueError(f"unknown fidelity {fidelity!r}; choose one of {FIDELITIES}")
    k1 = np.atleast_2d(np.asarray(kep1, dtype=float))
    k2 = np.atleast_2d(np.asarray(kep2, dtype=float))
    n = max(k1.shape[0], k2.shape[0], np.size(m0))
    k1, k2 = _rows(k1, n), _rows(k2, n)
    m = np.broadcast_to(np.asarray(m0, dtype=float), (n,)).copy()
    if fidelity == ANALYTICAL:
        dv, prop, tof = estimate_low_thrust(body.mu, body.radius, body.j2, k1, k2, m, float(isp),
                                            float(thrust))
        status = np.where(np.isfinite(dv), _leg.OK, _leg.BAD_INPUT).astype(np.int64)
        arrival = k2.copy()
        n_rev = np.zeros(n, dtype=np.int64)
        t_thr = tof.copy()
    else:
        args = (body.mu, body.radius, body.j2)
        tail = (float(isp), float(thrust), float(jd0), int(n_nodes), bool(eclipse),
                bool(j2_secular), int(max_arcs), float(eta_rtol))
        if workers > 1 and n > 1:
            chunks = np.array_split(np.arange(n), workers)
            with ThreadPoolExecutor(workers) as pool:
                parts = list(pool.map(lambda c: shape_based_batch(*args, k1[c], k2[c], m[c], *tail),
                                      chunks))
            out = np.concatenate([p[0] for p in parts])
            arrival = np.concatenate([p[1] for p in parts])
        else:
            out, arrival = shape_based_batch(*args, k1, k2, m, *tail)
        status = out[:, 0].astype(np.int64)
        dv, prop, tof = out[:, 1], out[:, 2], out[:, 3]
        n_rev = out[:, 4].astype(np.int64)
        t_thr = out[:, 5].copy()
    return LegBatch(propellant=prop.copy(), dv=dv[:, None].copy(), durations=tof[:, None].copy(),
                    part_names=PART_NAMES, arrival_kep=arrival, arrival_jd=jd0 + tof / DAY,
                    mass_after=m - prop, status=status,
                    extras={"fidelity": np.full(n, fidelity), "n_rev": n_rev, "thrust_time": t_thr})
