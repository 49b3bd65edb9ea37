"""Low-thrust J2-exploiting two-leg transfer through a drift orbit (seed 000 section 4.2).

The low-thrust counterpart of :mod:`.j2_drift`. The drift orbit (Table 4.5) has
a_d and i_d as variables, e_d = 0, omega_d = (omega_1 + omega_2)/2, and its RAAN
and anomaly free. Both legs are shape-based multi-revolution transfers with the
secular J2 correction (seed 000 section 4.1.3) and the RAAN left free
(``free_raan``): no thrust goes into the node, which moves by J2 alone.

Per candidate (docs/low_thrust_strategies.md, section "J2 drift"):

1. leg 1, KP_1 -> (a_d, 0, i_d): TOF_1, propellant, and the node on arrival,
   Omega_d(t_1) = Omega_1 + (J2 drift during leg 1);
2. leg 2 to the *fictitious* target (KP_2 with its RAAN free) from the drift
   orbit, with the mass left after leg 1: TOF_2 and the vehicle's node shift
   during it, dOmega_t1; the target's node shifts by dOmega_t2 = Omegadot_2 TOF_2
   (eq. 4.1a: dOmega_t = dOmega_t1 - dOmega_t2);
3. the wait on the drift orbit closes the gap corrected by that relative shift
   (eq. 4.1b): Omega_d(t_1) + Omegadot_d t_w + dOmega_t1 =
   Omega_2(t_1) + Omegadot_2 t_w + dOmega_t2 (mod 2 pi), solved by
   :func:`deploy_planner.astro.j2.relative_raan_drift_wait` (eq. 3.2c; a drift in
   the wrong direction waits for 2 pi minus the gap).

Without eclipses neither leg depends on the node or the epoch, so the leg 2
computed in step 2 *is* the flown one, rotated about the pole by Omegadot_d t_w,
and it arrives on the target plane at the arrival epoch. Eclipses are not
offered here (decision L5).
"""
import math
from concurrent.futures import ThreadPoolExecutor

import numpy as np
from numba import njit

from ..astro.bodies import CentralBody
from ..astro.constants import DAY, G0_KM
from ..astro.elements import kep_to_mee, mee_to_kep, normalize_kep
from ..astro.j2 import drift_elements, relative_raan_drift_wait, secular_rates
from . import leg as _leg
from .j2_drift import MAX_DRIFT_WAIT
from .leg import LegBatch
from .shape_based._j2 import rotate_raan_mee
from .shape_based._multirev import ETA_RTOL, N_J2_OUT, N_REC, RAAN_TOL, multi_rev_kernel

PART_NAMES = ("transfer_1", "drift_wait", "transfer_2")
N_OUT = 14  # columns of the batch output, see lt_j2_drift_batch

_NO_END_L = math.nan  # both legs end at the free (eclipse / fictitious) point


@njit(cache=True, nogil=True)
def _leg_free_raan(mu, radius, j2, mee_a, mee_b, isp, mass, thrust, jd0, n_nodes, max_arcs,
                   eta_rtol, arcs, j2_out, mee_end):
    """Forward multi-rev leg mee_a -> orbit mee_b with the node free and secular J2.

    Returns (status, n_rev, mass at arrival [kg], duration [s]); mee_end (6,) gets
    the arrival orbit and point, j2_out the RAAN drifts (see multi_rev_kernel).
    """
    st, n, m_arr, dur, t_thr, fb, n_eval = multi_rev_kernel(
        mu, mee_a.copy(), mee_b, _NO_END_L, isp, mass, thrust, jd0, n_nodes, False, radius,
        False, max_arcs, eta_rtol, arcs, True, j2, radius, RAAN_TOL, True, j2_out, mee_end)
    return st, n, m_arr, dur


@njit(cache=True, nogil=True)
def lt_j2_drift_kernel(mu, radius, j2, kep1, kep2, a_d, i_d, m0, isp, thrust, jd0, n_nodes,
                       max_arcs, eta_rtol, arcs, out):
    """One low-thrust J2-drift transfer (module doc).

    mu [km^3/s^2], radius [km] (J2 reference radius), j2 [-]; kep1 (6,) the
    vehicle's orbit and point, kep2 (6,) the target orbit, both at the departure
    epoch jd0 [JD] [km, rad]; a_d [km], i_d [rad] the drift orbit; m0 wet mass
    [kg]; isp [s]; thrust available [N]; n_nodes per revolution; max_arcs the
    length of the work array arcs (max_arcs, N_REC). Writes out (N_OUT,):
    status, tof1, t_wait, tof2 [s], prop1, prop2 [kg], dv1, dv2 [km/s],
    n_rev1, n_rev2, dOmega during leg 1, dOmega_t1, dOmega_t2 [rad], and the
    arrival node minus the target's node at arrival [rad] (closure check, ~0).
    Returns the arrival Keplerian elements (6,).
    """
    out[:] = 0.0
    kep1 = normalize_kep(kep1)
    kep2 = normalize_kep(kep2)
    arrival = kep2.copy()
    if not (a_d > radius and 0.0 <= i_d < math.pi and m0 > 0.0 and thrust > 0.0):
        out[0] = _leg.BAD_INPUT
        return arrival
    j2_out = np.zeros(N_J2_OUT)
    mee_end = np.empty(6)
    kep_d = np.empty(6)
    kep_d[0] = a_d
    kep_d[1] = 0.0
    kep_d[2] = i_d
    kep_d[3] = kep1[3]  # free: replaced by the vehicle's node (free_raan)
    kep_d[4] = 0.5 * (kep1[4] + kep2[4])
    kep_d[5] = 0.0  # free: the leg ends at the fictitious point
    mee_d = kep_to_mee(kep_d)
    # leg 1
    st, n1, m1, tof1 = _leg_free_raan(mu, radius, j2, kep_to_mee(kep1), mee_d, isp, m0, thrust,
                                      jd0, n_nodes, max_arcs, eta_rtol, arcs, j2_out, mee_end)
    out[9] = n1
    if st != _leg.OK:
        out[0] = st
        return arrival
    d_leg1 = j2_out[0]
    raan_d1 = kep1[3] + d_leg1  # the drift orbit's node when the vehicle arrives
    mee_start2 = mee_end.copy()
    # leg 2 to the fictitious target (node free), from the drift orbit
    st, n2, m2, tof2 = _leg_free_raan(mu, radius, j2, mee_start2, kep_to_mee(kep2), isp, m1,
                                      thrust, jd0 + tof1 / DAY, n_nodes, max_arcs, eta_rtol,
                                      arcs, j2_out, mee_end)
    out[10] = n2
    if st != _leg.OK:
        out[0] = st
        return arrival
    d_t1 = j2_out[0]
    rate_d = secular_rates(mu, radius, j2, a_d, 0.0, i_d)[0]
    rate_2 = secular_rates(mu, radius, j2, kep2[0], kep2[1], kep2[2])[0]
    d_t2 = rate_2 * tof2
    raan2_1 = kep2[3] + rate_2 * tof1  # target node when the vehicle reaches the drift orbit
    # eqs. 4.1a-b with 3.2c: nodes equal at the end of leg 2
    t_wait = relative_raan_drift_wait(raan_d1 + d_t1, raan2_1 + d_t2, rate_d, rate_2)
    if not t_wait <= MAX_DRIFT_WAIT:
        out[0] = _leg.NO_RAAN_DRIFT
        return arrival
    # the flown leg 2 is the fictitious one rotated by the node's drift during the wait
    rotate_raan_mee(mee_end, rate_d * t_wait)
    arrival = mee_to_kep(mee_end)
    t_total = tof1 + t_wait + tof2
    target_end = drift_elements(mu, radius, j2, kep2, t_total)
    out[0] = _leg.OK
    out[1] = tof1
    out[2] = t_wait
    out[3] = tof2
    out[4] = m0 - m1
    out[5] = m1 - m2
    out[6] = isp * G0_KM * math.log(m0 / m1)
    out[7] = isp * G0_KM * math.log(m1 / m2)
    out[11] = d_leg1
    out[12] = d_t1
    out[13] = d_t2
    gap = arrival[3] - target_end[3]
    out[8] = gap - 2.0 * math.pi * math.floor(gap / (2.0 * math.pi) + 0.5)
    return arrival


@njit(cache=True, nogil=True)
def lt_j2_drift_batch(mu, radius, j2, kep1, kep2, a_d, i_d, m0, isp, thrust, jd0, n_nodes,
                      max_arcs, eta_rtol):
    """:func:`lt_j2_drift_kernel` over candidates a_d [km], i_d [rad] (n,) each.

    Returns out (n, N_OUT) (columns as the kernel's out; column 8 there is the
    node closure, see lt_j2_drift_kernel) and arrival_kep (n, 6).
    """
    n = a_d.shape[0]
    out = np.zeros((n, N_OUT))
    arrival = np.zeros((n, 6))
    arcs = np.empty((max_arcs, N_REC))
    for j in range(n):
        arrival[j] = lt_j2_drift_kernel(mu, radius, j2, kep1, kep2, a_d[j], i_d[j], m0, isp,
                                        thrust, jd0, n_nodes, max_arcs, eta_rtol, arcs, out[j])
    return out, arrival


def low_thrust_j2_drift(body: CentralBody, kep1, kep2_ref, dt_ref, a_d, i_d, m0, isp, thrust,
                        jd0, n_nodes=50, max_arcs=20000, eta_rtol=ETA_RTOL, workers=1) -> LegBatch:
    """Low-thrust J2-drift two-leg transfers for candidates a_d [km], i_d [rad] (n,).

    kep1 (6,): the vehicle's orbit and point at the departure epoch jd0 [JD];
    kep2_ref (6,): the target orbit at its reference epoch, dt_ref [s] before
    departure (it is drifted to jd0 by secular J2). m0 [kg], isp [s], thrust [N];
    n_nodes per revolution; workers > 1 splits the population over threads.
    Returns a LegBatch, parts (transfer_1, drift_wait, transfer_2), dv (n, 2) the
    integrated delta-v of each leg; extras: propellant_per_leg (n, 2), n_rev
    (n, 2), a_d, i_d, raan_drift_leg1, raan_shift_vehicle_leg2 (dOmega_t1),
    raan_shift_target_leg2 (dOmega_t2), node_closure [rad] (arrival node minus
    the target's at arrival; ~1e-15).
    """
    a_d = np.atleast_1d(np.asarray(a_d, dtype=float))
    i_d = np.broadcast_to(np.asarray(i_d, dtype=float), a_d.shape).copy()
    kep1 = np.asarray(kep1, dtype=float)
    kep2 = drift_elements(body.mu, body.radius, body.j2, np.asarray(kep2_ref, dtype=float),
                          float(dt_ref))
    args = (body.mu, body.radius, body.j2, kep1, kep2)
    tail = (float(m0), float(isp), float(thrust), float(jd0), int(n_nodes), int(max_arcs),
            float(eta_rtol))
    if workers > 1 and a_d.shape[0] > 1:
        chunks = np.array_split(np.arange(a_d.shape[0]), workers)
        with ThreadPoolExecutor(workers) as pool:
            parts = list(pool.map(lambda c: lt_j2_drift_batch(*args, a_d[c], i_d[c], *tail),
                                  chunks))
        out = np.concatenate([p[0] for p in parts])
        arrival = np.concatenate([p[1] for p in parts])
    else:
        out, arrival = lt_j2_drift_batch(*args, a_d, i_d, *tail)
    status = out[:, 0].astype(np.int64)
    prop = out[:, 4:6].copy()
    durations = out[:, 1:4].copy()
    total_prop = prop.sum(axis=1)
    return LegBatch(
        propellant=total_prop, dv=out[:, 6:8].copy(), durations=durations, part_names=PART_NAMES,
        arrival_kep=arrival, arrival_jd=jd0 + durations.sum(axis=1) / DAY,
        mass_after=m0 - total_prop, status=status,
        extras={"propellant_per_leg": prop, "n_rev": out[:, 9:11].astype(np.int64), "a_d": a_d,
                "i_d": i_d, "raan_drift_leg1": out[:, 11].copy(),
                "raan_shift_vehicle_leg2": out[:, 12].copy(),
                "raan_shift_target_leg2": out[:, 13].copy(), "node_closure": out[:, 8].copy()})
