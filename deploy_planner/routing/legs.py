"""Per-row leg kernels used by the route model: one leg per population row.

The transfer kernels in :mod:`deploy_planner.transfers` evaluate many candidates
of *one* departure (one orbit, epoch and mass). Along a route every row of the
population departs from its own orbit, epoch and mass, so the functions here
loop over rows inside numba and call the same single-leg kernels
(:func:`~deploy_planner.transfers.j2_drift.j2_drift_kernel`,
:func:`~deploy_planner.transfers.lambert_leg.lambert_between_states`,
:func:`~deploy_planner.transfers.phasing.phasing_kernel`) with per-row inputs.

Units: km, s, rad, kg, km/s (docs/conventions.md). Every kernel returns per-row
arrays and a status code from :mod:`deploy_planner.transfers.leg` (0 = OK).

Leg kinds (seed 001 §3.3, docs/routing.md "Leg type"):

========== ===============================================================
NONE       same orbit, no slot to reach: release at once
PHASING    same orbit, slot to reach: phasing manoeuvre only
DIRECT     different orbit, same plane node: one transfer (Lambert /
           low-thrust Edelbaum)
J2_DRIFT   RAAN differs: two-leg J2-exploiting transfer (seed 000 §3.2/§4.2)
RENDEZVOUS Lambert arriving at the target body itself (heliocentric GTOC5)
========== ===============================================================

The low-thrust kernels are the *analytical* fidelity (seed 000 §4.2 strategy
with Edelbaum a+i legs and Pollard's eccentricity term instead of the
shape-based arcs), see docs/routing.md "Low-thrust legs".
"""
import math

import numpy as np
from numba import njit

from ..astro.constants import G0_KM
from ..astro.elements import mean_to_true, true_to_mean, wrap_2pi
from ..astro.j2 import drift_elements, relative_raan_drift_wait, secular_rates
from ..astro.rocket import propellant_for_dv
from ..transfers import leg as _leg
from ..transfers.analytical.edelbaum import edelbaum_dv
from ..transfers.j2_drift import MAX_DRIFT_WAIT, j2_drift_kernel
from ..transfers.lambert_leg import lambert_between_states, states_for_leg
from ..transfers.phasing import phasing_kernel

NONE = 0
PHASING = 1
DIRECT = 2
J2_DRIFT = 3
RENDEZVOUS = 4

KIND_NAMES = {NONE: "none", PHASING: "phasing", DIRECT: "direct", J2_DRIFT: "j2_drift",
              RENDEZVOUS: "rendezvous"}


@njit(cache=True, nogil=True)
def period(mu, a):
    """Keplerian period [s] of semi-major axis a [km]."""
    return 2.0 * math.pi * math.sqrt(a * a * a / mu)


@njit(cache=True, nogil=True)
def drift_rows(mu, radius, j2, kep, dt):
    """Row j of kep (n, 6) drifted by dt[j] [s] (secular J2) -> (n, 6)."""
    out = np.empty_like(kep)
    for j in range(kep.shape[0]):
        out[j] = drift_elements(mu, radius, j2, kep[j], dt[j])
    return out


@njit(cache=True, nogil=True)
def mean_latitude_rows(kep):
    """Mean argument of latitude M + argp [rad] of each row of kep (n, 6)."""
    out = np.empty(kep.shape[0])
    for j in range(kep.shape[0]):
        out[j] = wrap_2pi(true_to_mean(kep[j, 5], kep[j, 1]) + kep[j, 4])
    return out


@njit(cache=True, nogil=True)
def slot_true_anomaly_rows(mu, radius, j2, kep_t, ref_lat, ref_dt):
    """True anomaly [rad] of a slot on each row's orbit kep_t (n, 6) at time t.

    The slot's mean argument of latitude was ``ref_lat`` (n,) [rad] ``ref_dt``
    (n,) [s] before t and advances at the secular rate argp_dot + M_dot.
    """
    n = kep_t.shape[0]
    out = np.empty(n)
    for j in range(n):
        _, w_dot, m_dot = secular_rates(mu, radius, j2, kep_t[j, 0], kep_t[j, 1], kep_t[j, 2])
        lat = ref_lat[j] + (w_dot + m_dot) * ref_dt[j]
        out[j] = mean_to_true(wrap_2pi(lat - kep_t[j, 4]), kep_t[j, 1])
    return out


@njit(cache=True, nogil=True)
def j2_drift_rows(mu, radius, j2, kep1, kep2_ref, dt_ref, a_d, i_d, u1, u2, tof_unit_day,
                  m0, isp, r_min):
    """Impulsive J2-drift two-leg transfers, one per row (seed 000 §3.2).

    kep1 (n, 6): vehicle at departure; kep2_ref (n, 6): target at the route's
    start epoch, dt_ref (n,) [s] = departure minus start. a_d [km], i_d [rad];
    u1, u2: leg times of flight, in days if ``tof_unit_day`` else in fractions
    of the larger period of the leg's two orbits (seed 000 Table 3.3); m0 (n,).

    Returns dv (n, 4), prop (n, 2), dur (n, 3) [s] (transfer_1, drift_wait,
    transfer_2), arrival (n, 6), status (n,).
    """
    n = kep1.shape[0]
    dv = np.zeros((n, 4))
    prop = np.zeros((n, 2))
    dur = np.zeros((n, 3))
    arrival = np.zeros((n, 6))
    status = np.zeros(n, dtype=np.int64)
    for j in range(n):
        if tof_unit_day:
            t1 = u1[j] * 86400.0
            t2 = u2[j] * 86400.0
        else:
            td = period(mu, a_d[j])
            t1 = u1[j] * max(period(mu, kep1[j, 0]), td)
            t2 = u2[j] * max(td, period(mu, kep2_ref[j, 0]))
        d, p1, p2, tw, arr, st = j2_drift_kernel(mu, radius, j2, kep1[j], kep2_ref[j], dt_ref[j],
                                                 a_d[j], i_d[j], t1, t2, m0[j], isp, r_min, True)
        dv[j] = d
        prop[j, 0] = p1
        prop[j, 1] = p2
        dur[j, 0] = t1
        dur[j, 1] = tw
        dur[j, 2] = t2
        arrival[j] = arr
        status[j] = st
    return dv, prop, dur, arrival, status


@njit(cache=True, nogil=True)
def lambert_rows(mu, radius, j2, kep1, kep2_ref, dt_ref, u, sweep, tof_unit_day, m0, isp, r_min,
                 rendezvous):
    """One Lambert leg per row (seed 000 §3.1, seed 001 §3.1).

    Departure at the vehicle's anomaly kep1[j, 5]; arrival ``sweep`` [rad]
    later in argument of latitude on the target orbit drifted to the arrival
    epoch (pi: the Hohmann-like choice of seed 000 Table 3.1; seed 001 makes
    the arrival anomaly a variable), or at the target body itself when
    ``rendezvous``. u: time of flight (days, or fraction of
    the larger period). Returns dv (n, 2), prop (n,), tof (n,) [s],
    arrival (n, 6), status (n,).
    """
    n = kep1.shape[0]
    dv = np.zeros((n, 2))
    prop = np.zeros(n)
    tof = np.zeros(n)
    arrival = np.zeros((n, 6))
    status = np.zeros(n, dtype=np.int64)
    for j in range(n):
        if tof_unit_day:
            t = u[j] * 86400.0
        else:
            t = u[j] * max(period(mu, kep1[j, 0]), period(mu, kep2_ref[j, 0]))
        tof[j] = t
        k2 = drift_elements(mu, radius, j2, kep2_ref[j], dt_ref[j] + t)
        if rendezvous:
            nu_arr = k2[5]
        else:
            nu_arr = wrap_2pi(kep1[j, 4] + kep1[j, 5] + sweep[j] - k2[4])
        if not t > 0.0:
            status[j] = _leg.BAD_INPUT
            arrival[j] = k2
            continue
        rv1, rv2 = states_for_leg(mu, kep1[j], k2, kep1[j, 5], nu_arr)
        d1, d2, _, st = lambert_between_states(mu, rv1, rv2, t, r_min)
        dv[j, 0] = d1
        dv[j, 1] = d2
        prop[j] = propellant_for_dv(m0[j], d1 + d2, isp)
        k2[5] = nu_arr
        arrival[j] = k2
        status[j] = st
    return dv, prop, tof, arrival, status


@njit(cache=True, nogil=True)
def phasing_rows(mu, a1, e1, nu_vehicle, nu_slot, m0, isp, f_bound, r_min, model):
    """Phasing on each row's orbit (seed 000 §3.3, seed 001 eqs. 6-7).

    Returns dv (n, 2), prop (n,), duration (n,) [s] (all parts), n_rev (n,), status (n,).
    """
    n = a1.shape[0]
    dv = np.zeros((n, 2))
    prop = np.zeros(n)
    dur = np.zeros(n)
    n_rev = np.zeros(n)
    status = np.zeros(n, dtype=np.int64)
    for j in range(n):
        r = phasing_kernel(mu, a1[j], e1[j], nu_vehicle[j], nu_slot[j], m0[j], isp, f_bound,
                           r_min, model, 0)
        dv[j, 0] = r[0]
        dv[j, 1] = r[1]
        prop[j] = r[2]
        dur[j] = r[3] + r[4] + r[5] + r[6]
        n_rev[j] = r[7]
        status[j] = r[9]
    return dv, prop, dur, n_rev, status


@njit(cache=True, nogil=True)
def lt_leg_dv(mu, a0, e0, i0, af, ef, i_f):
    """Low-thrust delta-v [km/s] of an (a, i) change (Edelbaum) plus Pollard's e change.

    The eccentricity term is (2/3) sqrt(mu / max(a0, af)) |asin ef - asin e0|, as in
    :func:`deploy_planner.transfers.analytical.estimate.estimate_dv_one`.
    """
    dv = edelbaum_dv(math.sqrt(mu / a0), math.sqrt(mu / af), i_f - i0)
    if e0 != ef:
        dv += 2.0 / 3.0 * math.sqrt(mu / max(a0, af)) * abs(math.asin(ef) - math.asin(e0))
    return dv


@njit(cache=True, nogil=True)
def lt_burn(m0, dv, isp, thrust):
    """(propellant [kg], burn time [s]) of a constant-thrust burn: t = m_p Isp g0 / T."""
    p = propellant_for_dv(m0, dv, isp)
    return p, p * isp * G0_KM * 1000.0 / thrust


@njit(cache=True, nogil=True)
def lt_j2_drift_rows(mu, radius, j2, kep1, kep2_ref, dt_ref, a_d, i_d, m0, isp, thrust, r_min):
    """Low-thrust J2-drift two-leg transfers (seed 000 §4.2), analytical fidelity.

    Leg 1 from the vehicle orbit to the circular drift orbit (a_d, i_d), a
    wait, leg 2 to the target; each leg an Edelbaum a+i transfer (+ Pollard e)
    flown at constant thrust, its time of flight the burn time. During a leg
    the vehicle's node drifts at the mean of the end orbits' rates; the wait
    includes the relative shift expected during leg 2 (eqs. 4.1a-b).

    Returns dv (n, 2), prop (n, 2), dur (n, 3) [s], arrival (n, 6), status (n,).
    """
    n = kep1.shape[0]
    dv = np.zeros((n, 2))
    prop = np.zeros((n, 2))
    dur = np.zeros((n, 3))
    arrival = np.zeros((n, 6))
    status = np.zeros(n, dtype=np.int64)
    for j in range(n):
        k1 = kep1[j]
        k2r = kep2_ref[j]
        if a_d[j] < r_min:
            status[j] = _leg.PERIGEE_TOO_LOW
            arrival[j] = k2r
            continue
        d1 = lt_leg_dv(mu, k1[0], k1[1], k1[2], a_d[j], 0.0, i_d[j])
        p1, t1 = lt_burn(m0[j], d1, isp, thrust)
        d2 = lt_leg_dv(mu, a_d[j], 0.0, i_d[j], k2r[0], k2r[1], k2r[2])
        p2, t2 = lt_burn(m0[j] - p1, d2, isp, thrust)
        r1 = secular_rates(mu, radius, j2, k1[0], k1[1], k1[2])[0]
        rd = secular_rates(mu, radius, j2, a_d[j], 0.0, i_d[j])[0]
        r2 = secular_rates(mu, radius, j2, k2r[0], k2r[1], k2r[2])[0]
        raan_v = k1[3] + 0.5 * (r1 + rd) * t1  # vehicle node at the end of leg 1
        shift_v = 0.5 * (rd + r2) * t2  # Delta Omega_t,1 of eq. 4.1a
        k2_at_1 = drift_elements(mu, radius, j2, k2r, dt_ref[j] + t1)
        tw = relative_raan_drift_wait(raan_v + shift_v, k2_at_1[3] + r2 * t2, rd, r2)
        dv[j, 0] = d1
        dv[j, 1] = d2
        prop[j, 0] = p1
        prop[j, 1] = p2
        dur[j, 0] = t1
        dur[j, 2] = t2
        if not tw <= MAX_DRIFT_WAIT:
            status[j] = _leg.NO_RAAN_DRIFT
            arrival[j] = k2r
            continue
        dur[j, 1] = tw
        arrival[j] = drift_elements(mu, radius, j2, k2r, dt_ref[j] + t1 + tw + t2)
    return dv, prop, dur, arrival, status


@njit(cache=True, nogil=True)
def lt_direct_rows(mu, radius, j2, kep1, kep2_ref, dt_ref, m0, isp, thrust):
    """One low-thrust Edelbaum (+ Pollard e) transfer per row, target drifted to arrival.

    Returns dv (n,), prop (n,), tof (n,) [s], arrival (n, 6), status (n,).
    """
    n = kep1.shape[0]
    dv = np.zeros(n)
    prop = np.zeros(n)
    tof = np.zeros(n)
    arrival = np.zeros((n, 6))
    status = np.zeros(n, dtype=np.int64)
    for j in range(n):
        k1 = kep1[j]
        k2r = kep2_ref[j]
        d = lt_leg_dv(mu, k1[0], k1[1], k1[2], k2r[0], k2r[1], k2r[2])
        p, t = lt_burn(m0[j], d, isp, thrust)
        dv[j] = d
        prop[j] = p
        tof[j] = t
        arrival[j] = drift_elements(mu, radius, j2, k2r, dt_ref[j] + t)
    return dv, prop, tof, arrival, status
