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
           low thrust at the run's fidelity)
J2_DRIFT   RAAN differs: two-leg J2-exploiting transfer (seed 000 §3.2/§4.2)
RENDEZVOUS Lambert arriving at the target body itself (heliocentric GTOC5)
SKIPPED    n of N: a satellite after the n-th of an order, not carried (no leg)
NOT_FLOWN  plan-only kind: the route stopped for lack of propellant at this leg or
           before (laid out as planned, no burn, no release; RouteModel)
========== ===============================================================

The low-thrust kernels call :mod:`deploy_planner.transfers.low_thrust`,
:mod:`~deploy_planner.transfers.low_thrust_j2_drift` and
:mod:`~deploy_planner.transfers.low_thrust_phasing` at the run's fidelity
(``LT_SHAPE_BASED`` or ``LT_ANALYTICAL``, chosen once per run), one call per leg
position for all rows of that leg type; :func:`run_rows` splits such a call over
threads (the kernels release the GIL). See docs/routing.md "Low-thrust legs".
"""
import math
import threading
from concurrent.futures import ThreadPoolExecutor

import numpy as np
from numba import njit

from ..astro.constants import DAY
from ..astro.elements import mean_to_true, true_to_mean, wrap_2pi
from ..astro.j2 import drift_elements, relative_raan_drift_wait, secular_rates
from ..astro.lambert import lambert_kernel
from ..astro.rocket import propellant_for_dv
from ..transfers import leg as _leg
from ..transfers.j2_drift import MAX_DRIFT_WAIT, j2_drift_kernel
from ..transfers.lambert_leg import lambert_between_states, states_for_leg
from ..transfers.low_thrust import estimate_low_thrust, estimate_low_thrust_one, shape_based_batch
from ..transfers.low_thrust_j2_drift import N_OUT as N_OUT_J2D
from ..transfers.low_thrust_j2_drift import lt_j2_drift_kernel
from ..transfers.low_thrust_phasing import lt_phasing_batch
from ..transfers.phasing import phasing_kernel
from ..transfers.shape_based._multirev import N_REC

_POOLS: dict = {}
_POOL_LOCK = threading.Lock()

NONE = 0
PHASING = 1
DIRECT = 2
J2_DRIFT = 3
RENDEZVOUS = 4
SKIPPED = -1  # n of N: a satellite after the n-th of an order is not carried (no leg)
NOT_FLOWN = -2  # the route stopped for lack of propellant (docs/routing.md "Propellant shortfall")

KIND_NAMES = {NONE: "none", PHASING: "phasing", DIRECT: "direct", J2_DRIFT: "j2_drift",
              RENDEZVOUS: "rendezvous", SKIPPED: "skipped", NOT_FLOWN: "not_flown"}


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
def hyperbolic_arc_status(mu, rv1, v1, rv2, r_min):
    """Status of a hyperbolic (or parabolic) transfer arc leaving rv1[:3] with velocity v1 and
    reaching rv2[:3]: PERIGEE_TOO_LOW when the arc passes its periapsis (inbound at departure,
    outbound at arrival: one open branch has a single periapsis) below r_min [km], else OK."""
    r1 = rv1[:3]
    r2 = rv2[:3]
    h = np.array([r1[1] * v1[2] - r1[2] * v1[1], r1[2] * v1[0] - r1[0] * v1[2],
                  r1[0] * v1[1] - r1[1] * v1[0]])
    h2 = h[0] * h[0] + h[1] * h[1] + h[2] * h[2]
    rn = math.sqrt(r1[0] * r1[0] + r1[1] * r1[1] + r1[2] * r1[2])
    vv = v1[0] * v1[0] + v1[1] * v1[1] + v1[2] * v1[2]
    rv = r1[0] * v1[0] + r1[1] * v1[1] + r1[2] * v1[2]
    # eccentricity vector e = ((v^2 - mu/r) r - (r.v) v) / mu and periapsis p / (1 + e)
    ev = ((vv - mu / rn) * r1 - rv * v1) / mu
    e = math.sqrt(ev[0] * ev[0] + ev[1] * ev[1] + ev[2] * ev[2])
    rp = (h2 / mu) / (1.0 + e)
    if rp >= r_min:
        return _leg.OK
    # outbound at r2 <=> sin(true anomaly of r2) > 0 <=> (e x r2) . h > 0
    c = np.array([ev[1] * r2[2] - ev[2] * r2[1], ev[2] * r2[0] - ev[0] * r2[2],
                  ev[0] * r2[1] - ev[1] * r2[0]])
    outbound = c[0] * h[0] + c[1] * h[1] + c[2] * h[2] > 0.0
    if rv < 0.0 and outbound:
        return _leg.PERIGEE_TOO_LOW
    return _leg.OK


@njit(cache=True, nogil=True)
def multirev_lambert_between_states(mu, rv1, rv2, tof, r_min, max_revs, allow_hyperbolic):
    """Least-delta-v two-impulse transfer rv1 -> rv2 (6,) [km, km/s] in tof [s] over the
    zero-revolution arc and both branches of every 1..max_revs revolution arc, all turning
    like orbit 1 (the sense :func:`~deploy_planner.transfers.lambert_leg.lambert_between_states`
    uses). A revolution arc is valid when its periapsis is above r_min [km] (it passes it).

    Returns (dv1, dv2 [km/s], status, revolutions used, Lambert solves made); the status is
    that of the zero-revolution arc when no arc is valid.
    """
    d1, d2, v1, st = lambert_between_states(mu, rv1, rv2, tof, r_min)
    if st == _leg.HYPERBOLIC_TRANSFER and allow_hyperbolic:
        st = hyperbolic_arc_status(mu, rv1, v1, rv2, r_min)
    best1, best2, best_st, best_m = d1, d2, st, 0
    solves = 1
    if max_revs < 1 or not tof > 0.0:
        return best1, best2, best_st, best_m, solves
    r1 = rv1[:3].copy()
    r2 = rv2[:3].copy()
    n_short = np.array([r1[1] * r2[2] - r1[2] * r2[1], r1[2] * r2[0] - r1[0] * r2[2],
                        r1[0] * r2[1] - r1[1] * r2[0]])
    h1 = np.array([r1[1] * rv1[5] - r1[2] * rv1[4], r1[2] * rv1[3] - r1[0] * rv1[5],
                   r1[0] * rv1[4] - r1[1] * rv1[3]])
    want_short = n_short[0] * h1[0] + n_short[1] * h1[1] + n_short[2] * h1[2] >= 0.0
    prograde = (n_short[2] >= 0.0) if want_short else (n_short[2] < 0.0)
    rn = math.sqrt(r1[0] * r1[0] + r1[1] * r1[1] + r1[2] * r1[2])
    for m in range(1, max_revs + 1):
        for low in (True, False):
            w1, w2, lst = lambert_kernel(mu, r1, r2, tof, m, low, prograde)
            solves += 1
            if lst >= 2:  # no arc with m revolutions (tof < T_min) or not converged
                continue
            vv = w1[0] * w1[0] + w1[1] * w1[1] + w1[2] * w1[2]
            energy = 0.5 * vv - mu / rn
            if energy >= 0.0:
                continue
            a = -mu / (2.0 * energy)
            hx = r1[1] * w1[2] - r1[2] * w1[1]
            hy = r1[2] * w1[0] - r1[0] * w1[2]
            hz = r1[0] * w1[1] - r1[1] * w1[0]
            e = math.sqrt(max(0.0, 1.0 - (hx * hx + hy * hy + hz * hz) / (mu * a)))
            if a * (1.0 - e) < r_min:  # a full revolution passes the periapsis
                continue
            c1 = math.sqrt((w1[0] - rv1[3]) ** 2 + (w1[1] - rv1[4]) ** 2 + (w1[2] - rv1[5]) ** 2)
            c2 = math.sqrt((rv2[3] - w2[0]) ** 2 + (rv2[4] - w2[1]) ** 2 + (rv2[5] - w2[2]) ** 2)
            if best_st != _leg.OK or c1 + c2 < best1 + best2:
                best1, best2, best_st, best_m = c1, c2, _leg.OK, m
    return best1, best2, best_st, best_m, solves


@njit(cache=True, nogil=True)
def lambert_rows(mu, radius, j2, kep1, kep2_ref, dt_ref, u, sweep, tof_unit_day, m0, isp, r_min,
                 rendezvous, free_dv1, allow_hyperbolic, max_revs):
    """One Lambert leg per row (seed 000 §3.1, seed 001 §3.1).

    Departure at the vehicle's anomaly kep1[j, 5]; arrival ``sweep`` [rad]
    later in argument of latitude on the target orbit drifted to the arrival
    epoch (pi: the Hohmann-like choice of seed 000 Table 3.1; seed 001 makes
    the arrival anomaly a variable), or at the target body itself when
    ``rendezvous``. u: time of flight (days, or fraction of
    the larger period). free_dv1 (n,) [km/s]: the part of the departure
    impulse not paid by the vehicle (a launcher's hyperbolic excess speed,
    GTOC5: the first leg leaves Earth with up to 5 km/s for free); the
    departure impulse counted is max(0, |dv1| - free_dv1) (0: all of it).
    allow_hyperbolic: a hyperbolic transfer arc is a valid (expensive) leg instead of
    a HYPERBOLIC_TRANSFER failure (heliocentric rendezvous: nothing escapes; its
    periapsis is still checked against r_min). max_revs: also try the arcs of 1..max_revs
    complete revolutions (both branches) and keep the cheapest valid one
    (:func:`multirev_lambert_between_states`; 0: the zero-revolution arc only).
    Returns dv (n, 2) (counted departure, arrival), prop (n,), tof (n,) [s],
    arrival (n, 6), status (n,), revolutions (n,), Lambert solves (n,).
    """
    n = kep1.shape[0]
    dv = np.zeros((n, 2))
    prop = np.zeros(n)
    tof = np.zeros(n)
    arrival = np.zeros((n, 6))
    status = np.zeros(n, dtype=np.int64)
    revs = np.zeros(n)
    solves = np.zeros(n, dtype=np.int64)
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
        d1, d2, st, m_used, ns = multirev_lambert_between_states(mu, rv1, rv2, t, r_min, max_revs,
                                                                 allow_hyperbolic)
        revs[j] = m_used
        solves[j] = ns
        d1 = max(0.0, d1 - free_dv1[j])
        dv[j, 0] = d1
        dv[j, 1] = d2
        prop[j] = propellant_for_dv(m0[j], d1 + d2, isp)
        k2[5] = nu_arr
        arrival[j] = k2
        status[j] = st
    return dv, prop, tof, arrival, status, revs, solves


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


#: Low-thrust fidelity codes of the route kernels (docs/routing.md, "Low-thrust legs").
LT_ANALYTICAL = 0
LT_SHAPE_BASED = 1
LT_FIDELITIES = {"analytical": LT_ANALYTICAL, "shape_based": LT_SHAPE_BASED}


@njit(cache=True, nogil=True)
def _lt_analytical_leg(mu, radius, j2, a0, e0, i0, raan, af, ef, i_f, m0, isp, thrust):
    """Analytical low-thrust leg between two orbits sharing the node ``raan``:
    :func:`~deploy_planner.transfers.low_thrust.estimate_low_thrust_one` (Edelbaum a+i
    plus Pollard e, full thrust). Returns (dv [km/s], propellant [kg], tof [s])."""
    k1 = np.array([a0, e0, i0, raan, 0.0, 0.0])
    k2 = np.array([af, ef, i_f, raan, 0.0, 0.0])
    return estimate_low_thrust_one(mu, radius, j2, k1, k2, m0, isp, thrust)


@njit(cache=True, nogil=True)
def _snap_arrival(mu, radius, j2, kep2_ref, dt_end, kep_reached):
    """Target elements drifted by dt_end [s] from the reference, with the reached point's
    argument of latitude (argp + nu of kep_reached) as its anomaly."""
    arr = drift_elements(mu, radius, j2, kep2_ref, dt_end)
    arr[5] = wrap_2pi(kep_reached[4] + kep_reached[5] - arr[4])
    return arr


@njit(cache=True, nogil=True)
def lt_j2_drift_rows(mu, radius, j2, kep1, kep2_ref, dt_ref, a_d, i_d, m0, isp, thrust, jd_start,
                     r_min, fidelity, n_nodes, max_arcs, eta_rtol):
    """Low-thrust J2-drift two-leg transfers (seed 000 §4.2), one per row.

    kep1 (n, 6): vehicle at departure; kep2_ref (n, 6): target at the route's start
    epoch jd_start [JD], dt_ref (n,) [s] = departure minus start; a_d [km], i_d [rad]
    (n,); m0 (n,) [kg]; isp [s]; thrust [N]; r_min [km] (lowest drift orbit).

    ``fidelity`` LT_SHAPE_BASED: :func:`~deploy_planner.transfers.low_thrust_j2_drift.
    lt_j2_drift_kernel` (two free-node shape-based multi-rev legs with secular J2, wait
    corrected by eqs. 4.1a-b; ``n_nodes`` per revolution, ``max_arcs``, ``eta_rtol``).
    LT_ANALYTICAL: each leg :func:`~deploy_planner.transfers.low_thrust.estimate_low_thrust_one`
    between orbits of equal node, flown at full thrust; the vehicle's node drifts at the
    mean of the end orbits' rates during a leg and the wait includes the relative shift
    expected during leg 2 (eqs. 4.1a-b).

    The release elements are the target's drifted to the arrival epoch (the shape-based
    closure is ~1e-13 rad, docs/low_thrust_strategies.md), with the reached anomaly.
    Returns dv (n, 2) [km/s], prop (n, 2) [kg], dur (n, 3) [s] (transfer_1, drift_wait,
    transfer_2), arrival (n, 6), status (n,), n_rev (n, 2) (0 for analytical).
    """
    n = kep1.shape[0]
    dv = np.zeros((n, 2))
    prop = np.zeros((n, 2))
    dur = np.zeros((n, 3))
    arrival = np.zeros((n, 6))
    status = np.zeros(n, dtype=np.int64)
    n_rev = np.zeros((n, 2))
    arcs = np.empty((max_arcs if fidelity == LT_SHAPE_BASED else 1, N_REC))
    out = np.zeros(N_OUT_J2D)
    for j in range(n):
        k1 = kep1[j]
        k2 = drift_elements(mu, radius, j2, kep2_ref[j], dt_ref[j])  # target at departure
        arrival[j] = k2
        if a_d[j] < r_min:
            status[j] = _leg.PERIGEE_TOO_LOW
            continue
        if fidelity == LT_SHAPE_BASED:
            arr = lt_j2_drift_kernel(mu, radius, j2, k1, k2, a_d[j], i_d[j], m0[j], isp, thrust,
                                     jd_start + dt_ref[j] / DAY, n_nodes, max_arcs, eta_rtol,
                                     arcs, out)
            status[j] = int(out[0])
            n_rev[j, 0] = out[9]
            n_rev[j, 1] = out[10]
            if status[j] != _leg.OK:
                continue
            dur[j, 0] = out[1]
            dur[j, 1] = out[2]
            dur[j, 2] = out[3]
            prop[j, 0] = out[4]
            prop[j, 1] = out[5]
            dv[j, 0] = out[6]
            dv[j, 1] = out[7]
            arrival[j] = _snap_arrival(mu, radius, j2, kep2_ref[j],
                                       dt_ref[j] + out[1] + out[2] + out[3], arr)
            continue
        d1, p1, t1 = _lt_analytical_leg(mu, radius, j2, k1[0], k1[1], k1[2], k1[3], a_d[j], 0.0,
                                        i_d[j], m0[j], isp, thrust)
        d2, p2, t2 = _lt_analytical_leg(mu, radius, j2, a_d[j], 0.0, i_d[j], k1[3], k2[0], k2[1],
                                        k2[2], m0[j] - p1, isp, thrust)
        r1 = secular_rates(mu, radius, j2, k1[0], k1[1], k1[2])[0]
        rd = secular_rates(mu, radius, j2, a_d[j], 0.0, i_d[j])[0]
        r2 = secular_rates(mu, radius, j2, k2[0], k2[1], k2[2])[0]
        raan_v = k1[3] + 0.5 * (r1 + rd) * t1  # vehicle node at the end of leg 1
        shift_v = 0.5 * (rd + r2) * t2  # Delta Omega_t,1 of eq. 4.1a
        tw = relative_raan_drift_wait(raan_v + shift_v, k2[3] + r2 * (t1 + t2), rd, r2)
        dv[j, 0] = d1
        dv[j, 1] = d2
        prop[j, 0] = p1
        prop[j, 1] = p2
        dur[j, 0] = t1
        dur[j, 2] = t2
        if not tw <= MAX_DRIFT_WAIT:
            status[j] = _leg.NO_RAAN_DRIFT
            continue
        dur[j, 1] = tw
        arrival[j] = drift_elements(mu, radius, j2, kep2_ref[j], dt_ref[j] + t1 + tw + t2)
    return dv, prop, dur, arrival, status, n_rev


@njit(cache=True, nogil=True)
def lt_direct_rows(mu, radius, j2, kep1, kep2_ref, dt_ref, m0, isp, thrust, jd_start, fidelity,
                   n_nodes, max_arcs, eta_rtol):
    """One low-thrust transfer per row onto the target (same node within the RAAN tolerance).

    Shape-based: :func:`~deploy_planner.transfers.low_thrust.shape_based_batch` (forward
    multi-rev, free end, secular J2 on, so the node gap left is closed against the drifting
    target). Analytical: :func:`~deploy_planner.transfers.low_thrust.estimate_low_thrust`
    (Edelbaum with the whole plane angle + Pollard, full thrust). The release elements
    are the target's drifted to the arrival epoch with the reached anomaly.
    Returns dv (n,), prop (n,), tof (n,) [s], arrival (n, 6), status (n,), n_rev (n,).
    """
    n = kep1.shape[0]
    k2 = np.empty((n, 6))
    for j in range(n):
        k2[j] = drift_elements(mu, radius, j2, kep2_ref[j], dt_ref[j])
    arrival = np.zeros((n, 6))
    n_rev = np.zeros(n)
    status = np.zeros(n, dtype=np.int64)
    if fidelity == LT_SHAPE_BASED:
        out, reached = shape_based_batch(mu, radius, j2, kep1, k2, m0, isp, thrust, jd_start,
                                         n_nodes, False, j2 > 0.0, max_arcs, eta_rtol)
        dv = out[:, 1].copy()
        prop = out[:, 2].copy()
        tof = out[:, 3].copy()
        for j in range(n):
            status[j] = int(out[j, 0])
            n_rev[j] = out[j, 4]
            if status[j] == _leg.OK:
                arrival[j] = _snap_arrival(mu, radius, j2, kep2_ref[j], dt_ref[j] + tof[j],
                                           reached[j])
            else:
                arrival[j] = k2[j]
        return dv, prop, tof, arrival, status, n_rev
    dv, prop, tof = estimate_low_thrust(mu, radius, j2, kep1, k2, m0, isp, thrust)
    for j in range(n):
        arrival[j] = drift_elements(mu, radius, j2, kep2_ref[j], dt_ref[j] + tof[j])
        if not np.isfinite(dv[j]):
            status[j] = _leg.BAD_INPUT
    return dv, prop, tof, arrival, status, n_rev


@njit(cache=True, nogil=True)
def lt_phasing_rows(mu, a1, e1, nu_vehicle, nu_slot, m0, isp, f_bound, r_min, model, gl):
    """Low-thrust phasing per row (seed 000 §4.3): :func:`~deploy_planner.transfers.
    low_thrust_phasing.lt_phasing_batch` with gravity loss ``gl`` [%] (nan: measured per
    manoeuvre by the shape-based arc, eq. 4.2; 0: the impulsive manoeuvre).
    Returns as :func:`phasing_rows`: dv (n, 2), prop (n,), duration (n,) [s], n_rev (n,),
    status (n,)."""
    dv, prop, dur, n_rev, _, _, _, status = lt_phasing_batch(mu, a1, e1, nu_vehicle, nu_slot, m0,
                                                             isp, f_bound, r_min, model, 0, gl,
                                                             0.0)
    total = np.empty(a1.shape[0])
    for j in range(a1.shape[0]):
        total[j] = dur[j, 0] + dur[j, 1] + dur[j, 2] + dur[j, 3]
    return dv, prop, total, n_rev.astype(np.float64), status


def _pool(workers: int) -> ThreadPoolExecutor:
    with _POOL_LOCK:
        pool = _POOLS.get(workers)
        if pool is None:
            pool = _POOLS[workers] = ThreadPoolExecutor(workers, thread_name_prefix="route-legs")
        return pool


def run_rows(fn, row_args, scalar_args, workers: int = 1, min_rows: int = 2):
    """``fn(*head, *arrays, *scalar_args)`` for a population, split over ``workers`` threads.

    ``fn`` is a nogil numba rows kernel; ``row_args = (head, arrays)``: ``head`` the
    leading scalar arguments (body constants), ``arrays`` the per-row arrays (rows
    along axis 0), then ``scalar_args``. With ``workers > 1`` and at least
    ``min_rows`` rows the rows are cut into ``workers`` contiguous chunks run on a
    shared thread pool, and every output is concatenated along axis 0: rows are
    independent, so the result is bit-identical to one call (tested).
    """
    head, arrays = row_args
    n = arrays[0].shape[0] if arrays else 0
    if workers <= 1 or n < max(2, min_rows):
        return fn(*head, *arrays, *scalar_args)
    chunks = [c for c in np.array_split(np.arange(n), min(workers, n)) if c.size]
    pool = _pool(workers)
    futs = [pool.submit(fn, *head, *[np.ascontiguousarray(a[c]) for a in arrays], *scalar_args)
            for c in chunks]
    parts = [f.result() for f in futs]
    return tuple(np.concatenate([p[q] for p in parts], axis=0) for q in range(len(parts[0])))
