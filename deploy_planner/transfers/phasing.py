"""Impulsive phasing on one orbit (seed 000 §3.3 eq. 3.3; seed 001 eqs. 6-7).

The vehicle, after releasing one satellite, must reach another anomaly slot of
the same orbit. The period of the waiting orbit is T2 = T1 - t_AB / N_rev
(target ahead) or T2 = T1 + t_BA / N_rev (target behind), with N_rev the
smallest number of revolutions, counted from 1, whose waiting orbit respects
the semi-major-axis bound a2 > f a1 (a2 < a1 / f when raising) and keeps its
periapsis above the minimum radius.

Two readings of the manoeuvre are provided (docs/validation.md, "Phasing"):

- ``TANGENT_ELLIPSE`` (seed 001, textbook): one impulse at periapsis onto a
  phasing ellipse tangent to the orbit there, N_rev revolutions, one impulse
  back. Closes the phase exactly.
- ``CIRCULAR_HOHMANN`` (seed 000 Table 4.9): a Hohmann transfer to the
  circular orbit of semi-major axis a2, N_rev revolutions on it, a Hohmann
  transfer back; duration N_rev T2 plus the two half-ellipses. This is the
  reading that reproduces the table's durations.
"""
import math

import numpy as np
from numba import njit

from ..astro.rocket import propellant_for_dv
from . import leg as _leg

TANGENT_ELLIPSE = 0
CIRCULAR_HOHMANN = 1

MODELS = {"tangent_ellipse": TANGENT_ELLIPSE, "circular_hohmann": CIRCULAR_HOHMANN}

PART_NAMES = ("coast_to_periapsis", "transfer_out", "phasing_wait", "transfer_back")

MAX_REVS = 100000


@njit(cache=True, nogil=True)
def _wrap_2pi(x):
    return x - 2.0 * math.pi * math.floor(x / (2.0 * math.pi))


@njit(cache=True, nogil=True)
def _time_from_periapsis(n, e, nu):
    """Time [s] since periapsis passage at true anomaly nu [rad], mean motion n [rad/s]."""
    ecc_anom = 2.0 * math.atan2(math.sqrt(1.0 - e) * math.sin(0.5 * nu),
                                math.sqrt(1.0 + e) * math.cos(0.5 * nu))
    m = ecc_anom - e * math.sin(ecc_anom)
    return _wrap_2pi(m) / n


@njit(cache=True, nogil=True)
def _vis_viva(mu, r, a):
    return math.sqrt(mu * (2.0 / r - 1.0 / a))


@njit(cache=True, nogil=True)
def phasing_kernel(mu, a1, e1, nu_vehicle, nu_slot, m0, isp, f_bound, r_min, model,
                   direction):
    """One phasing manoeuvre on the orbit (a1 [km], e1 [-]).

    nu_vehicle, nu_slot: true anomalies [rad] of the vehicle and of the slot it
    must reach (both move on the same orbit). m0 [kg], isp [s].
    f_bound: the fraction f of a1 bounding the waiting orbit (0 < f < 1).
    r_min: minimum periapsis radius of any waiting or transfer orbit [km].
    model: TANGENT_ELLIPSE or CIRCULAR_HOHMANN. direction: +1 wait on a
    smaller orbit (slot ahead), -1 on a larger one (slot behind), 0 by the seed
    rule (slot ahead by at most half a period -> smaller orbit).

    Returns (dv_out [km/s], dv_back [km/s], propellant [kg], t_coast [s],
    t_out [s], t_wait [s], t_back [s], n_rev, a_wait [km], status).
    """
    n1 = math.sqrt(mu / a1 ** 3)
    t1 = 2.0 * math.pi / n1
    t_vehicle = _time_from_periapsis(n1, e1, nu_vehicle)
    t_slot = _time_from_periapsis(n1, e1, nu_slot)
    # time by which the slot leads the vehicle along the orbit, in [0, T1)
    lead = t_slot - t_vehicle
    lead -= t1 * math.floor(lead / t1)
    if lead < 1e-9 * t1 or t1 - lead < 1e-9 * t1:
        return 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0, a1, _leg.OK
    if direction == 0:
        direction = 1 if lead <= 0.5 * t1 else -1
    # circular orbits can start anywhere; elliptic ones wait for periapsis
    t_coast = 0.0 if e1 < 1e-9 else (t1 - t_vehicle) % t1
    r_p1 = a1 * (1.0 - e1)
    if r_p1 < r_min:
        return 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0, a1, _leg.PERIGEE_TOO_LOW
    n_rev = 0
    a2 = a1
    t2 = t1
    status = _leg.NOT_CONVERGED
    for k in range(1, MAX_REVS + 1):
        if direction > 0:
            t2 = t1 - lead / k
        else:
            t2 = t1 + (t1 - lead) / k
        a2 = (mu * (t2 / (2.0 * math.pi)) ** 2) ** (1.0 / 3.0)
        if direction > 0 and a2 <= f_bound * a1:
            continue
        if direction < 0 and a2 >= a1 / f_bound:
            continue
        if model == TANGENT_ELLIPSE:
            r_other = 2.0 * a2 - r_p1  # the waiting ellipse is tangent at periapsis
            if min(r_other, r_p1) < r_min:
                continue
        else:
            if a2 < r_min:
                continue
        n_rev = k
        status = _leg.OK
        break
    if status != _leg.OK:
        return 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0, a1, status
    if model == TANGENT_ELLIPSE:
        dv_out = abs(_vis_viva(mu, r_p1, a2) - _vis_viva(mu, r_p1, a1))
        dv_back = dv_out
        t_out = 0.0
        t_back = 0.0
        t_wait = n_rev * t2
    else:
        # Hohmann between circular radii a1 and a2 (seed 000 Table 4.9 reading)
        a_t = 0.5 * (a1 + a2)
        dv_h = (abs(_vis_viva(mu, a1, a_t) - math.sqrt(mu / a1))
                + abs(math.sqrt(mu / a2) - _vis_viva(mu, a2, a_t)))
        dv_out = dv_h
        dv_back = dv_h
        t_out = math.pi * math.sqrt(a_t ** 3 / mu)
        t_back = t_out
        t_wait = n_rev * t2
    prop = propellant_for_dv(m0, dv_out + dv_back, isp)
    return dv_out, dv_back, prop, t_coast, t_out, t_wait, t_back, n_rev, a2, status


@njit(cache=True, nogil=True)
def phasing_batch(mu, a1, e1, nu_vehicle, nu_slot, m0, isp, f_bound, r_min, model,
                  direction):
    """Batch of :func:`phasing_kernel`; all candidate arrays are (n,).

    Returns dv (n, 2) [km/s], propellant (n,) [kg], durations (n, 4) [s]
    (coast to periapsis, transfer out, wait, transfer back), n_rev (n,),
    a_wait (n,) [km], status (n,).
    """
    n = a1.shape[0]
    dv = np.zeros((n, 2))
    prop = np.zeros(n)
    dur = np.zeros((n, 4))
    n_rev = np.zeros(n, dtype=np.int64)
    a_wait = np.zeros(n)
    status = np.zeros(n, dtype=np.int64)
    for j in range(n):
        r = phasing_kernel(mu, a1[j], e1[j], nu_vehicle[j], nu_slot[j], m0[j], isp,
                           f_bound, r_min, model, direction)
        dv[j, 0] = r[0]
        dv[j, 1] = r[1]
        prop[j] = r[2]
        dur[j, 0] = r[3]
        dur[j, 1] = r[4]
        dur[j, 2] = r[5]
        dur[j, 3] = r[6]
        n_rev[j] = r[7]
        a_wait[j] = r[8]
        status[j] = r[9]
    return dv, prop, dur, n_rev, a_wait, status
