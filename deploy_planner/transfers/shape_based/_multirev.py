"""Multi-revolution transfer through intermediate orbits (seed 002 section 4.1.1).

Forward (imposed wet mass): from the current orbit (MEE_1, at the point L_1 where
thrusting starts), the k-th intermediate orbit is MEE_k = MEE_1 + eta_k (MEE_2 -
MEE_1) on p, f, g, h, k (eq. 4.4), reached at its eclipse entry; eta_k makes the
arc's peak thrust equal the available thrust (eq. 4.5), solved by a secant /
bisection hybrid on the bracket [0, 1] (accepting max T in
[T (1 - eta_rtol), T]) with the inequality (eq. 4.6) as fallback.
The spacecraft coasts (Kepler) through the eclipse and the next arc starts at the
eclipse exit (eq. 4.8). Without eclipse the entry/exit point is the fictitious
one L_k = L_1 (zero-length eclipse). Backward (imposed dry mass) mirrors this from
the target (eqs. 4.9-4.10): the arc leaves MEE_k at its eclipse exit and arrives
on the current orbit at its eclipse entry.

Arc records (rows of ``arcs``), all in km, rad, s, kg, N:
    0-5 departure MEE, 6-11 arrival MEE, 12 eta, 13 arc time, 14 coast time after
    (forward) / before (backward) the arc, 15 mass at departure, 16 mass at
    arrival, 17 peak thrust, 18 arc start time from the leg start (backward: < 0).
"""
import math

import numpy as np
from numba import njit

from ...astro.constants import DAY, G0_KM
from ...astro.eclipse import eclipse_entry_exit_mee
from ...astro.elements import mean_motion, mee_to_cart, mee_to_kep, true_to_mean, wrap_2pi
from ...astro.sun import sun_direction
from ..leg import NOT_CONVERGED, OK, PROPELLANT_EXHAUSTED, THRUST_LIMIT
from ._arc import arc_peak_chi7, arc_setup, padded_nodes
from ._j2 import raan_gap, raan_rate_mee, rotate_raan_mee
from ._shadow import shadow_points_near

N_REC = 19
ETA_RTOL = 1e-4  # default |peak - T| / T accepted by the eta solve [-]
ETA_MAX_ITER = 40
RAAN_TOL = 1e-4  # default RAAN gap [rad] (0.0057 deg) at which a J2-drifting target counts as reached
N_J2_OUT = 4  # j2_out: vehicle RAAN drift, far-orbit RAAN drift, final RAAN gap [rad], correction arcs


@njit(cache=True, nogil=True)
def coast_time(mu, mee, l_from, l_to):
    """Kepler time [s] from true longitude l_from to l_to (forward, < one period) on mee."""
    if l_to == l_from:  # (the no-eclipse point: what the lines below give, without their calls)
        return 0.0
    e = math.sqrt(mee[1] * mee[1] + mee[2] * mee[2])
    lp = math.atan2(mee[2], mee[1])
    nu0 = wrap_2pi(l_from - lp)
    dl = wrap_2pi(l_to - l_from)
    m0 = true_to_mean(nu0, e)
    m1 = true_to_mean(nu0 + dl, e)
    a = mee[0] / ((1.0 - e) * (1.0 + e))
    return wrap_2pi(m1 - m0) / mean_motion(mu, a)


@njit(cache=True, nogil=True)
def shadow_points(mee, sun, radius, use_eclipse, l_default):
    """(entry L, exit L, has eclipse) on mee; the fictitious point l_default if none."""
    if use_eclipse:
        has, l_in, l_out = eclipse_entry_exit_mee(mee, sun, radius)
        if has:
            return l_in, l_out, True
    return l_default, l_default, False


@njit(cache=True, nogil=True)
def _arc_peak(mu, rv_a, rv_b, isp, mass, backward, w, n):
    """Arc between the Cartesian states rv_a, rv_b on n nodes: (status, tof, m0, m1, peak);
    w the work array of arc_peak_chi7."""
    frame, psi, o1, o2, st = arc_setup(mu, rv_a, rv_b)
    if st != OK:
        return st, np.nan, np.nan, np.nan, np.nan
    st, tof, dv, m0, m1, peak = arc_peak_chi7(psi, o1, o2, mu, isp, mass, backward, w, n)
    return st, tof, m0, m1, peak


@njit(cache=True, nogil=True)
def _candidate(mu, cur, rv_cur, far, eta, sun, radius, use_eclipse, end_l, backward, isp, mass, w, n_nodes,
               mee_k, has_guess, g_in, g_out):
    """Arc between the current orbit and the intermediate orbit at eta.

    cur: current MEE (its L is where the arc starts, forward, or ends, backward), rv_cur
    its Cartesian state (mee_to_cart);
    far: MEE of the far end of the whole transfer. end_l: L imposed on the far
    orbit when eta = 1 (nan: free, eclipse point). Fills mee_k (L included).
    has_guess, g_in, g_out: eclipse entry and exit [rad] of a nearby orbit (the
    last one evaluated), the start of their Newton refinement (_shadow).
    Returns (status, tof, m0, m1, peak, l_exit, l_in, l_out, has): l_exit the
    eclipse exit (forward) / entry (backward) on mee_k, where the next arc begins;
    l_in, l_out, has the eclipse entry, exit and whether there is one.
    """
    for j in range(5):
        mee_k[j] = cur[j] + eta * (far[j] - cur[j])
    # L before the eclipse search: astro.eclipse reads it (its offset L - nu cancels it
    # only up to round-off, and not at all when it is not finite); mee_k is a work array
    # (np.empty on the first call), so without this the first search of a transfer read
    # uninitialised memory (NaN there: NOT_CONVERGED at the first arc)
    mee_k[5] = cur[5]
    l_in, l_out, has = shadow_points_near(mee_k, sun, radius, use_eclipse, cur[5], has_guess, g_in, g_out)
    if backward:
        mee_k[5] = l_out
        nxt = l_in
    else:
        mee_k[5] = l_in
        nxt = l_out
    if eta >= 1.0 and not math.isnan(end_l):
        mee_k[5] = end_l
        nxt = end_l
    if backward:
        st, tof, m0, m1, peak = _arc_peak(mu, mee_to_cart(mu, mee_k), rv_cur, isp, mass, True, w, n_nodes)
    else:
        st, tof, m0, m1, peak = _arc_peak(mu, rv_cur, mee_to_cart(mu, mee_k), isp, mass, False, w, n_nodes)
    return st, tof, m0, m1, peak, nxt, l_in, l_out, has


@njit(cache=True, nogil=True)
def _drift_both(mu, j2_radius, j2, cur, far, d_veh, d_far, j2_out):
    """Rotate cur by d_veh and far by d_far [rad] (RAAN), accumulate them and the gap in j2_out."""
    rotate_raan_mee(cur, d_veh)
    rotate_raan_mee(far, d_far)
    j2_out[0] += d_veh
    j2_out[1] += d_far
    j2_out[2] = raan_gap(cur, far)


@njit(cache=True, nogil=True)
def multi_rev_kernel(mu, mee_start, mee_far, end_l, isp, mass, thrust, jd0, n_nodes,
                     use_eclipse, radius, backward, max_arcs, eta_rtol, arcs,
                     use_j2, j2, j2_radius, raan_tol, free_raan, j2_out, mee_end):
    """Multi-revolution shape-based transfer.

    Forward: mee_start the departure MEE (6,) (L = departure point), mass the
    wet mass [kg], mee_far the target orbit (its L used only if end_l is not nan).
    Backward: mee_start the arrival MEE (L = arrival point), mass the dry mass,
    mee_far the departure orbit. end_l: L [rad] imposed at the far end, nan for
    free (eclipse point). thrust available [N]; jd0 epoch of mee_start [JD];
    radius of the shadowing body [km]; eta_rtol the accepted |peak - T| / T [-];
    arcs (max_arcs, N_REC) output records.

    J2 (seed 000 section 4.1.3), active when use_j2: after each arc and its coast
    the current orbit's RAAN advances by its secular drift (trapezoid of the rates
    of the arc's two orbits over the arc, the rate of the reached orbit over the
    coast) and mee_far's by its own rate (both with the signed time, so backward
    runs drift back in time; mee_far is then given at the epoch jd0 too). The
    transfer ends after an eta = 1 arc whose post-drift RAAN gap to mee_far is
    within raan_tol [rad]; otherwise further eta = 1 arcs follow ("correction
    arcs"). free_raan: the far orbit's RAAN is set to the vehicle's before each
    arc, so the transfer never changes the RAAN by thrust and the vehicle's RAAN
    moves by J2 alone (seed 000 section 4.2, "Omega_d free"). j2 [-] and j2_radius
    [km] the J2 coefficient and reference radius. j2_out (N_J2_OUT,) output:
    vehicle RAAN drift [rad], far-orbit RAAN drift [rad], final RAAN gap
    (far minus vehicle) [rad], number of correction arcs; zeros without J2.
    mee_end (6,) output: the vehicle's orbit and point where the transfer ends
    (forward: arrival, backward: departure), J2-corrected; written on success.
    Returns (status, n_arcs, mass_far [kg], duration [s], thrust_time [s], eta_fallbacks,
    arc_evaluations).
    """
    w = np.empty((7, padded_nodes(n_nodes)))
    cur = mee_start.copy()
    mee_k = np.empty(6)
    best = np.empty(6)
    m = mass
    t = 0.0
    t_thrust = 0.0
    fallbacks = 0
    gap = 1.0  # remaining fraction of the initial element gap
    # logs of the previous four steps (root estimates, fractions of the initial gap), newest first
    l1 = 0.0
    l2 = 0.0
    l3 = 0.0
    l4 = 0.0
    n_hist = 0
    # eclipse entry and exit of the last orbit evaluated: the next one's first guess
    sh_has = False
    sh_in = 0.0
    sh_out = 0.0
    n_eval = 0
    # aim at the middle of the accepted band [T (1 - eta_rtol), T]
    target = thrust * (1.0 - 0.5 * eta_rtol)
    far = mee_far.copy()
    j2_out[:] = 0.0
    d_veh = 0.0
    no_sun = np.zeros(3)
    for k in range(max_arcs):
        if use_j2 and free_raan:
            rotate_raan_mee(far, -raan_gap(cur, far))
        sun = sun_direction(jd0 + t / DAY) if use_eclipse else no_sun  # (used only with eclipses)
        rv_cur = mee_to_cart(mu, cur)
        # first guess: the log of the previous steps extrapolated by a polynomial in k
        # (cubic from four, quadratic from three, linear from two, constant from one)
        if n_hist == 0 or gap <= 0.0:  # (gap 0: a J2 correction arc)
            eta = 1.0
        else:
            if n_hist >= 4:
                ls = 4.0 * l1 - 6.0 * l2 + 4.0 * l3 - l4
            elif n_hist == 3:
                ls = 3.0 * l1 - 3.0 * l2 + l3
            elif n_hist == 2:
                ls = 2.0 * l1 - l2
            else:
                ls = l1
            eta = min(1.0, math.exp(ls) / gap)
        lo = 0.0
        hi = 1.0
        has_hi = False
        e_old = 0.0
        g_old = -target
        done = False
        found = False
        for it in range(ETA_MAX_ITER):
            st, tof, m0, m1, peak, nxt, l_in, l_out, has = _candidate(
                mu, cur, rv_cur, far, eta, sun, radius, use_eclipse, end_l, backward, isp, m, w, n_nodes, mee_k,
                sh_has, sh_in, sh_out)
            n_eval += 1
            if has:
                sh_has = True
                sh_in = l_in
                sh_out = l_out
            g = peak - target if st == OK else np.inf
            if st == OK and peak <= thrust:
                lo = eta
                found = True
                best[:] = mee_k
                b_tof, b_m0, b_m1, b_peak, b_nxt = tof, m0, m1, peak, nxt
                if eta >= 1.0:
                    done = True
                    break
                if peak >= thrust * (1.0 - eta_rtol):
                    break
            else:
                hi = eta
                has_hi = True
            if math.isfinite(g) and g != g_old:
                prop = eta - g * (eta - e_old) / (g - g_old)  # secant (first: line through 0)
            else:
                prop = 0.5 * (lo + hi)
            if not has_hi and prop >= 1.0:
                prop = 1.0
            elif not (lo < prop < hi):
                prop = 0.5 * (lo + hi)
            if hi - lo < 1e-13:
                break
            e_old = eta
            g_old = g
            eta = prop
        if not found:
            return NOT_CONVERGED, k, m, t, t_thrust, fallbacks, n_eval
        if lo < 1.0 and (hi - lo) >= 1e-13 and abs(b_peak - thrust) > eta_rtol * thrust:
            fallbacks += 1  # eq. 4.6: largest eta found with peak < T
        if lo <= 0.0:
            return THRUST_LIMIT, k, m, t, t_thrust, fallbacks, n_eval
        eta = lo
        # history: the step whose peak would be the aim exactly, by the line through
        # (0, 0) and the accepted arc (the peak is nearly proportional to eta)
        if eta < 1.0 and b_peak > 0.0:
            l4 = l3
            l3 = l2
            l2 = l1
            l1 = math.log(eta * gap * target / b_peak)
            n_hist += 1
        gap *= 1.0 - eta
        # coast through the eclipse of the intermediate orbit
        if done:
            dt_c = 0.0
        elif backward:
            dt_c = coast_time(mu, best, b_nxt, best[5])
        else:
            dt_c = coast_time(mu, best, best[5], b_nxt)
        rec = arcs[k]
        if backward:
            rec[0:6] = best
            rec[6:12] = cur
            rec[18] = t - b_tof
        else:
            rec[0:6] = cur
            rec[6:12] = best
            rec[18] = t
        rec[12] = eta
        rec[13] = b_tof
        rec[14] = dt_c
        rec[15] = b_m0
        rec[16] = b_m1
        rec[17] = b_peak
        t_thrust += b_tof
        if backward:
            t -= b_tof + dt_c
            m = b_m0
        else:
            t += b_tof + dt_c
            m = b_m1
        if use_j2:
            dt_arc = -b_tof if backward else b_tof
            dt_coast = -dt_c if backward else dt_c
            rate_k = raan_rate_mee(mu, j2_radius, j2, best)
            d_veh = 0.5 * (raan_rate_mee(mu, j2_radius, j2, cur) + rate_k) * dt_arc + rate_k * dt_coast
            d_far = raan_rate_mee(mu, j2_radius, j2, far) * (dt_arc + dt_coast)
        cur[:] = best
        cur[5] = b_nxt
        if use_j2:
            _drift_both(mu, j2_radius, j2, cur, far, d_veh, d_far, j2_out)
            if done and not free_raan and abs(j2_out[2]) > raan_tol:
                done = False  # the target moved on: one more eta = 1 arc
                j2_out[3] += 1.0
                if math.isnan(end_l):  # coast through the eclipse of the reached orbit first
                    l_in, l_out, has = shadow_points(cur, sun, radius, use_eclipse, cur[5])
                    if has:
                        if backward:
                            dt_c = coast_time(mu, cur, l_in, cur[5])
                            cur[5] = l_in
                        else:
                            dt_c = coast_time(mu, cur, cur[5], l_out)
                            cur[5] = l_out
                        rec[14] = dt_c
                        dt_coast = -dt_c if backward else dt_c
                        t += dt_coast
                        _drift_both(mu, j2_radius, j2, cur, far,
                                    raan_rate_mee(mu, j2_radius, j2, cur) * dt_coast,
                                    raan_rate_mee(mu, j2_radius, j2, far) * dt_coast, j2_out)
        if done:
            mee_end[:] = cur
            mee_end[5] = best[5] + d_veh  # the transfer ends where the last arc does
            return OK, k + 1, m, t, t_thrust, fallbacks, n_eval
        if not backward and m <= 0.0:
            return PROPELLANT_EXHAUSTED, k + 1, m, t, t_thrust, fallbacks, n_eval
    return NOT_CONVERGED, max_arcs, m, t, t_thrust, fallbacks, n_eval


# multi_rev_leg_kernel outputs: float row (1, N_LEG_F) and int row (1, N_LEG_I), laid out so
# that each LegBatch field of multi_rev is a view of one slice (no per-field allocation)
LEG_F = {"propellant": 0, "dv": 1, "durations": 2, "arrival_kep": 4, "arrival_jd": 10, "mass_after": 11,
         "mass_before": 12, "peak_thrust": 13, "departure_jd": 14, "raan_drift": 15,
         "target_raan_drift": 16, "raan_gap": 17, "departure_mee": 18}
N_LEG_F = 24
LEG_I = {"status": 0, "n_rev": 1, "eta_fallbacks": 2, "arc_evaluations": 3, "raan_corrections": 4}
N_LEG_I = 5


@njit(cache=True, nogil=True)
def multi_rev_leg_kernel(mu, mee_dep, mee_arr, free_end, isp, mass, thrust, jd0, n_nodes, use_eclipse,
                         radius, backward, max_arcs, eta_rtol, use_j2, j2, j2_radius, raan_tol, free_raan,
                         fo, io):
    """multi_rev_kernel with the LegBatch post-processing of multi_rev (same arithmetic).

    Arguments as multi_rev (mee_dep, mee_arr (6,) contiguous, not modified). Fills
    fo (1, N_LEG_F) and io (1, N_LEG_I) at the offsets of LEG_F, LEG_I; returns the
    arc records (n_arcs, N_REC) (a fresh array).
    """
    if backward:
        start = mee_arr
        far = mee_dep
    else:
        start = mee_dep
        far = mee_arr
    end_l = math.nan if free_end else far[5]
    arcs = np.empty((max_arcs, N_REC))  # the kernel fills every field of the rows it returns
    j2_out = np.zeros(N_J2_OUT)
    mee_end = np.full(6, np.nan)
    st, n, m_far, dur, t_thr, fb, n_eval = multi_rev_kernel(
        mu, start.copy(), far.copy(), end_l, isp, mass, thrust, jd0, n_nodes, use_eclipse, radius, backward,
        max_arcs, eta_rtol, arcs, use_j2, j2, j2_radius, raan_tol, free_raan, j2_out, mee_end)
    if backward:
        m_dep = m_far
        m_arr = mass
    else:
        m_dep = mass
        m_arr = m_far
    duration = abs(dur)
    if backward:
        arrival_mee = mee_arr
        dep_jd = jd0 - duration / DAY
        arr_jd = jd0
    else:
        if use_j2:
            arrival_mee = mee_end if st == OK else mee_dep
        else:
            arrival_mee = arcs[n - 1, 6:12] if n else mee_dep
        dep_jd = jd0
        arr_jd = jd0 + duration / DAY
    f = fo[0]
    f[0] = m_dep - m_arr
    f[1] = isp * G0_KM * math.log(m_dep / m_arr) if m_arr > 0 else math.nan
    f[2] = t_thr
    f[3] = duration - t_thr
    f[4:10] = mee_to_kep(arrival_mee)
    f[10] = arr_jd
    f[11] = m_arr
    f[12] = m_dep
    peak = 0.0
    if n:
        peak = arcs[0, 17]
        for j in range(1, n):
            if arcs[j, 17] > peak:
                peak = arcs[j, 17]
    f[13] = peak
    f[14] = dep_jd
    f[15] = j2_out[0]
    f[16] = j2_out[1]
    f[17] = j2_out[2]
    f[18:24] = mee_end if backward else mee_dep
    i = io[0]
    i[0] = st
    i[1] = n
    i[2] = fb
    i[3] = n_eval
    i[4] = int(j2_out[3])
    return arcs[:n].copy()
