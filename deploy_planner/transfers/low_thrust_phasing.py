"""Low-thrust phasing on one orbit by the impulsive approximation (seed 000 section 4.3).

The impulsive phasing manoeuvre of :mod:`.phasing` (eq. 3.3, waiting orbit chosen
by N_rev and the bound a_wait > f a1) gives dv_H; the low-thrust delta-v is
dv_LT = dv_H (1 + GL/100), GL the gravity loss of eq. 4.2. GL is either given
or measured for this manoeuvre: a one-revolution shape-based arc from the orbit
(a1, e1) to the waiting orbit's semi-major axis against the coaxial Hohmann
(:mod:`.shape_based.gravity_loss`). Durations are the impulsive ones (the seed's
approximation, which underestimates them, Table 4.9); with a thrust level the
burn time dv-equivalent at full thrust is reported as well (extras).
"""
import math

import numpy as np
from numba import njit

from ..astro.bodies import CentralBody
from ..astro.constants import DAY, G0_KM
from ..astro.j2 import drift_elements_batch
from ..astro.rocket import propellant_for_dv
from . import leg as _leg
from .phasing import MODELS, phasing_kernel
from .phasing import PART_NAMES as _PHASING_PARTS
from .leg import LegBatch
from .shape_based.gravity_loss import gravity_loss

PART_NAMES = _PHASING_PARTS
GL_NODES = 100  # shape nodes of the gravity-loss arc


@njit(cache=True, nogil=True)
def lt_phasing_kernel(mu, a1, e1, nu_vehicle, nu_slot, m0, isp, f_bound, r_min, model,
                      direction, gl, thrust):
    """One low-thrust phasing manoeuvre (module doc).

    Arguments as :func:`deploy_planner.transfers.phasing.phasing_kernel` (km, rad, kg, s), plus gl the
    gravity loss [%] (nan: measured for this manoeuvre by the shape-based model)
    and thrust [N] (<= 0: no burn time). Returns (dv_out, dv_back [km/s] low
    thrust, propellant [kg], t_coast, t_out, t_wait, t_back [s], n_rev,
    a_wait [km], gl [%], burn time [s] (nan without thrust), status).
    """
    r = phasing_kernel(mu, a1, e1, nu_vehicle, nu_slot, m0, isp, f_bound, r_min, model,
                           direction)
    st = r[9]
    if st != _leg.OK or r[7] == 0:
        return r[0], r[1], r[2], r[3], r[4], r[5], r[6], r[7], r[8], 0.0, 0.0, st
    if math.isnan(gl):
        gl = gravity_loss(mu, a1, e1, r[8] / a1 - 1.0, GL_NODES)
        if math.isnan(gl):
            return 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0, a1, gl, 0.0, _leg.BAD_INPUT
    f = 1.0 + 0.01 * gl
    dv_out = r[0] * f
    dv_back = r[1] * f
    prop = propellant_for_dv(m0, dv_out + dv_back, isp)
    burn = prop * isp * G0_KM * 1e3 / thrust if thrust > 0.0 else math.nan
    return dv_out, dv_back, prop, r[3], r[4], r[5], r[6], r[7], r[8], gl, burn, st


@njit(cache=True, nogil=True)
def lt_phasing_batch(mu, a1, e1, nu_vehicle, nu_slot, m0, isp, f_bound, r_min, model,
                     direction, gl, thrust):
    """Batch of :func:`lt_phasing_kernel` over (n,) arrays a1, e1, nu_vehicle, nu_slot, m0.

    Returns dv (n, 2) [km/s], propellant (n,) [kg], durations (n, 4) [s],
    n_rev (n,), a_wait (n,) [km], gl (n,) [%], burn time (n,) [s], status (n,).
    """
    n = a1.shape[0]
    dv = np.zeros((n, 2))
    prop = np.zeros(n)
    dur = np.zeros((n, 4))
    n_rev = np.zeros(n, dtype=np.int64)
    a_wait = np.zeros(n)
    gls = np.zeros(n)
    burn = np.zeros(n)
    status = np.zeros(n, dtype=np.int64)
    for j in range(n):
        r = lt_phasing_kernel(mu, a1[j], e1[j], nu_vehicle[j], nu_slot[j], m0[j], isp, f_bound,
                              r_min, model, direction, gl, thrust)
        dv[j, 0] = r[0]
        dv[j, 1] = r[1]
        prop[j] = r[2]
        dur[j, 0] = r[3]
        dur[j, 1] = r[4]
        dur[j, 2] = r[5]
        dur[j, 3] = r[6]
        n_rev[j] = r[7]
        a_wait[j] = r[8]
        gls[j] = r[9]
        burn[j] = r[10]
        status[j] = r[11]
    return dv, prop, dur, n_rev, a_wait, gls, burn, status


def low_thrust_phasing(body: CentralBody, kep, nu_slot, m0, isp, jd0, f_bound=0.9, r_min=None,
                       model="circular_hohmann", direction=0, gravity_loss_pct=None,
                       thrust=0.0) -> LegBatch:
    """Low-thrust phasing on the orbit ``kep`` (6,) from the vehicle's anomaly kep[5]
    to slots nu_slot (n,) [rad] at jd0 [JD]. ``model`` as :func:`.impulsive.phasing`
    (default: seed 000 Table 4.9 reading); gravity_loss_pct [%]: None to measure it
    per manoeuvre; thrust [N] for the burn-time extra. Extras: n_rev, a_wait [km],
    gravity_loss [%], burn_time [s]."""
    kep = np.asarray(kep, dtype=float)
    nu_slot = np.atleast_1d(np.asarray(nu_slot, dtype=float))
    n = nu_slot.shape[0]
    m0 = np.broadcast_to(np.asarray(m0, dtype=float), (n,)).copy()
    full = lambda x: np.full(n, float(x))  # noqa: E731
    gl = math.nan if gravity_loss_pct is None else float(gravity_loss_pct)
    dv, prop, dur, n_rev, a_wait, gls, burn, status = lt_phasing_batch(
        body.mu, full(kep[0]), full(kep[1]), full(kep[5]), nu_slot, m0, float(isp),
        float(f_bound), body.radius if r_min is None else float(r_min), MODELS[model],
        int(direction), gl, float(thrust))
    total = dur.sum(axis=1)
    slot_kep = np.repeat(kep[None, :], n, axis=0)
    slot_kep[:, 5] = nu_slot
    arrival = drift_elements_batch(body.mu, body.radius, body.j2, slot_kep, total)
    return LegBatch(prop, dv, dur, PART_NAMES, arrival, jd0 + total / DAY, m0 - prop, status,
                    extras={"n_rev": n_rev, "a_wait": a_wait, "gravity_loss": gls,
                            "burn_time": burn})
