"""Impulsive J2-exploiting two-leg transfer through a drift orbit (seed 000 §3.2).

The RAAN gap between the vehicle's orbit and the target plane is closed by
the differential secular J2 drift instead of a plane change: a Lambert leg to
a circular drift orbit KP_d (Table 3.1: a_d and i_d variables, e_d = 0,
Omega_d = Omega_1, omega_d = (omega_1 + omega_2)/2, theta_d = theta_1 + pi),
a wait until both nodes coincide (eqs. 3.2a-c), a Lambert leg to the target.
Variables per candidate: a_d, i_d, TOF_1, TOF_2.

Choices (docs/validation.md, "J2 drift"):
- the target plane keeps drifting during the second leg; with
  ``correct_leg2`` the wait makes the nodes coincide at the *arrival* epoch,
  Omega_d(t_w) = Omega_2(t_w + TOF_2), the impulsive form of seed 000
  eqs. 4.1a-b. Without it the wait follows eq. 3.2c literally.
- the second leg arrives half a revolution (argument of latitude + pi) after
  its departure point, the Hohmann-like choice of Table 3.1 applied again.
  Between planes of different inclination a half-revolution Lambert arc is
  ill-conditioned (its plane is fixed by two nearly opposite vectors), so
  :func:`j2_drift_swept_kernel` makes both sweeps (argument-of-latitude
  advance of each leg) variables, as seed 001 does for its Lambert legs;
  :func:`j2_drift_kernel` is the Table 3.1 form, sweeps = pi.
- a drift in the wrong direction waits for 2 pi minus the gap.
- anomalies follow :func:`deploy_planner.astro.elements.normalize_kep`.
"""
import math

import numpy as np
from numba import njit

from ..astro.elements import normalize_kep, wrap_2pi
from ..astro.j2 import drift_elements, relative_raan_drift_wait, secular_rates
from ..astro.rocket import propellant_for_dv
from . import leg as _leg
from .lambert_leg import lambert_between_states, states_for_leg

PART_NAMES = ("transfer_1", "drift_wait", "transfer_2")

# A wait longer than this [s] (100 years) means the planes do not drift
# together (e.g. both near-polar): reported as NO_RAAN_DRIFT.
MAX_DRIFT_WAIT = 100.0 * 365.25 * 86400.0


@njit(cache=True, nogil=True)
def j2_drift_kernel(mu, radius, j2, kep1, kep2_ref, dt_ref, a_d, i_d, tof1, tof2, m0, isp,
                    r_min, correct_leg2):
    """Seed 000 Table 3.1 form of :func:`j2_drift_swept_kernel` (both sweeps pi)."""
    return j2_drift_swept_kernel(mu, radius, j2, kep1, kep2_ref, dt_ref, a_d, i_d, tof1, tof2,
                                 math.pi, math.pi, m0, isp, r_min, correct_leg2)


@njit(cache=True, nogil=True)
def j2_drift_swept_kernel(mu, radius, j2, kep1, kep2_ref, dt_ref, a_d, i_d, tof1, tof2, sweep1,
                          sweep2, m0, isp, r_min, correct_leg2):
    """One J2-drift two-leg transfer.

    kep1 (6,): vehicle elements at departure [km, rad]; kep2_ref (6,): target
    orbit at its reference epoch, dt_ref [s] = departure epoch minus that
    epoch; a_d [km], i_d [rad]: drift orbit; tof1, tof2 [s]; sweep1, sweep2
    [rad]: argument-of-latitude advance of leg 1 (from theta_1 + omega_d) and of
    leg 2; m0 [kg]; isp [s]; r_min [km]: minimum periapsis of the transfer arcs.

    Returns (dv (4,) [km/s], prop1, prop2 [kg], t_wait [s], arrival_kep (6,),
    status).
    """
    dv = np.zeros(4)
    kep1 = normalize_kep(kep1)
    kep2_ref = normalize_kep(kep2_ref)
    arrival = kep2_ref.copy()
    if not (tof1 > 0.0 and tof2 > 0.0 and a_d > 0.0):
        return dv, 0.0, 0.0, 0.0, arrival, _leg.BAD_INPUT
    if a_d < r_min:
        return dv, 0.0, 0.0, 0.0, arrival, _leg.PERIGEE_TOO_LOW
    argp_d = 0.5 * (kep1[4] + kep2_ref[4])
    kep_d = np.empty(6)
    kep_d[0] = a_d
    kep_d[1] = 0.0
    kep_d[2] = i_d
    kep_d[3] = kep1[3]
    kep_d[4] = 0.0  # circular: the argument of latitude lives in nu
    nu_d = wrap_2pi(argp_d + kep1[5] + sweep1)
    kep_d[5] = nu_d
    # leg 1: Lambert from the vehicle's position to the drift orbit
    rv1, rv_d = states_for_leg(mu, kep1, kep_d, kep1[5], nu_d)
    d1a, d1b, _, st = lambert_between_states(mu, rv1, rv_d, tof1, r_min)
    if st != _leg.OK:
        return dv, 0.0, 0.0, 0.0, arrival, st
    prop1 = propellant_for_dv(m0, d1a + d1b, isp)
    m1 = m0 - prop1
    # drift: nodes at the end of leg 1 and their secular rates
    k2_at_1 = drift_elements(mu, radius, j2, kep2_ref, dt_ref + tof1)
    rate_d, _, _ = secular_rates(mu, radius, j2, a_d, 0.0, i_d)
    rate_2, _, _ = secular_rates(mu, radius, j2, kep2_ref[0], kep2_ref[1], kep2_ref[2])
    raan_target = k2_at_1[3] + rate_2 * tof2 if correct_leg2 else k2_at_1[3]
    t_wait = relative_raan_drift_wait(kep_d[3], raan_target, rate_d, rate_2)
    if not t_wait <= MAX_DRIFT_WAIT:
        return dv, prop1, 0.0, 0.0, arrival, _leg.NO_RAAN_DRIFT
    # leg 2: from the vehicle's place on the drifted drift orbit to the target
    kd_end = drift_elements(mu, radius, j2, kep_d, t_wait)
    k2_end = drift_elements(mu, radius, j2, kep2_ref, dt_ref + tof1 + t_wait + tof2)
    u_dep = kd_end[5]  # circular drift orbit: nu is the argument of latitude
    nu_arr = wrap_2pi(u_dep + sweep2 - k2_end[4])
    rv_dep, rv_arr = states_for_leg(mu, kd_end, k2_end, u_dep, nu_arr)
    d2a, d2b, _, st = lambert_between_states(mu, rv_dep, rv_arr, tof2, r_min)
    if st != _leg.OK:
        return dv, prop1, 0.0, t_wait, arrival, st
    prop2 = propellant_for_dv(m1, d2a + d2b, isp)
    dv[0] = d1a
    dv[1] = d1b
    dv[2] = d2a
    dv[3] = d2b
    arrival = k2_end
    arrival[5] = nu_arr
    return dv, prop1, prop2, t_wait, arrival, _leg.OK


@njit(cache=True, nogil=True)
def j2_drift_batch(mu, radius, j2, kep1, kep2_ref, dt_ref, a_d, i_d, tof1, tof2, sweep1, sweep2,
                   m0, isp, r_min, correct_leg2):
    """:func:`j2_drift_swept_kernel` over candidates a_d, i_d, tof1, tof2, sweep1,
    sweep2 (n,) each.

    Returns dv (n, 4) [km/s], propellant (n, 2) [kg] per leg, durations (n, 3)
    [s] (transfer_1, drift_wait, transfer_2), arrival_kep (n, 6), status (n,).
    """
    n = a_d.shape[0]
    dv = np.zeros((n, 4))
    prop = np.zeros((n, 2))
    dur = np.zeros((n, 3))
    arrival = np.zeros((n, 6))
    status = np.zeros(n, dtype=np.int64)
    for j in range(n):
        d, p1, p2, tw, arr, st = j2_drift_swept_kernel(mu, radius, j2, kep1, kep2_ref, dt_ref,
                                                       a_d[j], i_d[j], tof1[j], tof2[j],
                                                       sweep1[j], sweep2[j], m0, isp, r_min,
                                                       correct_leg2)
        dv[j] = d
        prop[j, 0] = p1
        prop[j, 1] = p2
        dur[j, 0] = tof1[j]
        dur[j, 1] = tw
        dur[j, 2] = tof2[j]
        arrival[j] = arr
        status[j] = st
    return dv, prop, dur, arrival, status
