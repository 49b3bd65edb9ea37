"""Impulsive strategies as :class:`LegBatch` results (thin layer over the kernels).

Each function takes a central body, kernel-unit arrays (km, rad, s, kg) for a
whole population of candidates, and the departure epoch (Julian date), and
returns one :class:`LegBatch`.
"""
import numpy as np

from ..astro.bodies import CentralBody
from ..astro.constants import DAY
from ..astro.j2 import drift_elements_batch
from . import j2_drift as _j2
from . import lambert_leg as _lam
from . import phasing as _ph
from .leg import LegBatch


def _arr(x, n=None):
    a = np.atleast_1d(np.asarray(x, dtype=float))
    if n is not None and a.shape[0] == 1 and n > 1:
        a = np.full(n, a[0])
    return a


def _r_min(body: CentralBody, r_min):
    return body.radius if r_min is None else float(r_min)


def phasing(body: CentralBody, kep, nu_slot, m0, isp, jd0, f_bound=0.9, r_min=None,
            model="tangent_ellipse", direction=0) -> LegBatch:
    """Phasing on the orbit ``kep`` (6,) from the vehicle's anomaly kep[5] to the
    slot at true anomaly ``nu_slot`` (n,) [rad] (both at jd0). ``model``:
    "tangent_ellipse" (seed 001) or "circular_hohmann" (seed 000 Table 4.9)."""
    kep = np.asarray(kep, dtype=float)
    nu_slot = _arr(nu_slot)
    n = nu_slot.shape[0]
    m0 = _arr(m0, n)
    dv, prop, dur, n_rev, a_wait, status = _ph.phasing_batch(
        body.mu, _arr(kep[0], n), _arr(kep[1], n), _arr(kep[5], n), nu_slot, m0, float(isp),
        float(f_bound), _r_min(body, r_min), _ph.MODELS[model], int(direction))
    total = dur.sum(axis=1)
    # the slot moves with the orbit: the vehicle arrives where the slot is then
    slot_kep = np.repeat(kep[None, :], n, axis=0)
    slot_kep[:, 5] = nu_slot
    arrival = drift_elements_batch(body.mu, body.radius, body.j2, slot_kep, total)
    return LegBatch(prop, dv, dur, _ph.PART_NAMES, arrival, jd0 + total / DAY, m0 - prop, status,
                    extras={"n_rev": n_rev, "a_wait": a_wait})


def lambert(body: CentralBody, kep1, kep2_ref, dt_ref, nu1, nu2, tof, m0, isp, jd0, r_min=None,
            rendezvous=False) -> LegBatch:
    """Lambert legs from orbit ``kep1`` at anomaly nu1 (n,) to orbit ``kep2_ref``
    (drifted from its reference epoch, dt_ref [s] before departure) at nu2 (n,)
    after tof (n,) [s]; ``rendezvous``: arrive at the target body itself."""
    tof = _arr(tof)
    n = tof.shape[0]
    dv, prop, arrival, status = _lam.lambert_leg_batch(
        body.mu, body.radius, body.j2, np.asarray(kep1, float), np.asarray(kep2_ref, float),
        float(dt_ref), _arr(nu1, n), _arr(nu2, n), tof, float(m0), float(isp),
        _r_min(body, r_min), bool(rendezvous))
    return LegBatch(prop, dv, tof[:, None].copy(), ("transfer",), arrival, jd0 + tof / DAY,
                    m0 - prop, status)


def j2_drift(body: CentralBody, kep1, kep2_ref, dt_ref, a_d, i_d, tof1, tof2, m0, isp, jd0,
             r_min=None, correct_leg2=True, sweep1=np.pi, sweep2=np.pi) -> LegBatch:
    """J2-drift two-leg transfers for candidates a_d [km], i_d [rad], tof1, tof2 [s]
    and the legs' argument-of-latitude sweeps [rad] (n,); sweeps default to pi
    (seed 000 Table 3.1)."""
    a_d = _arr(a_d)
    n = a_d.shape[0]
    dv, prop, dur, arrival, status = _j2.j2_drift_batch(
        body.mu, body.radius, body.j2, np.asarray(kep1, float), np.asarray(kep2_ref, float),
        float(dt_ref), a_d, _arr(i_d, n), _arr(tof1, n), _arr(tof2, n), _arr(sweep1, n),
        _arr(sweep2, n), float(m0), float(isp), _r_min(body, r_min), bool(correct_leg2))
    total_prop = prop.sum(axis=1)
    return LegBatch(total_prop, dv, dur, _j2.PART_NAMES, arrival, jd0 + dur.sum(axis=1) / DAY,
                    m0 - total_prop, status, extras={"propellant_per_leg": prop, "a_d": a_d,
                                                     "i_d": _arr(i_d, n)})
