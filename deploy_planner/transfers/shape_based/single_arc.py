"""Single-arc shape-based transfer (TOF-free, seed 002 section 2.3.1), LegBatch interface."""
import numpy as np

from ...astro.constants import DAY
from ...astro.elements import cart_to_kep_batch
from ..leg import OK, LegBatch
from ._arc import arc_batch, arc_integrate, arc_setup, arc_states

PART_NAMES = ("transfer",)


def arc_profile(mu, rv1, rv2, isp, mass, n_nodes=100, backward=False, a_s=0.0):
    """Node-grid history of one arc: dict of arrays.

    Keys: x [-], theta [rad], t [s], mass [kg], thrust, thrust_in, thrust_out [N],
    position (n, 3) [km], velocity (n, 3) [km/s], accel (n, 3) [km/s^2] inertial,
    psi [rad], frame (3, 3). Units and conventions as :func:`single_arc`.
    """
    rv1 = np.asarray(rv1, dtype=float)
    rv2 = np.asarray(rv2, dtype=float)
    frame, psi, o1, o2, st = arc_setup(mu, rv1, rv2)
    if st != OK:
        raise ValueError("arc not linkable (an orbit moves clockwise about the reference normal)")
    w = np.empty((7, n_nodes))
    st, tof, dv, m0, m1, peak = arc_integrate(psi, o1, o2, a_s, mu, isp, mass, backward, w)
    if st != OK:
        raise ValueError("shape not flyable: xdot^2 <= 0 on the arc")
    x = np.linspace(0.0, 1.0, n_nodes)
    pos = np.empty((n_nodes, 3))
    vel = np.empty((n_nodes, 3))
    acc = np.empty((n_nodes, 3))
    arc_states(mu, frame, psi, o1, o2, a_s, x, pos, vel, acc)
    m = w[6].copy()
    return {
        "x": x, "theta": psi * x, "t": w[5].copy(), "mass": m,
        "thrust": w[2].copy(), "thrust_in": w[3] * m * 1e3, "thrust_out": w[4] * m * 1e3,
        "position": pos, "velocity": vel, "accel": acc, "psi": psi, "frame": frame,
    }


def single_arc(mu, rv1, rv2, isp, mass, n_nodes=100, backward=False, jd0=0.0, a_s=0.0, profile=False):
    """Shape-based arc from state rv1 to state rv2 for one or many candidates.

    mu [km^3/s^2]; rv1, rv2 Cartesian states (6,) or (m, 6) [km, km/s]; isp [s];
    mass [kg] (scalar or (m,)): wet mass at departure (forward) or dry mass at
    arrival (backward=True); n_nodes >= 4 grid nodes; jd0 departure epoch [JD];
    a_s chi8 coefficient (0: TOF-free chi7; see tof_imposed for solving it).
    Returns a LegBatch; extras: peak_thrust [N], psi [rad], mass_before [kg], tof [s].
    profile=True adds arc_profile of the first candidate.
    """
    rv1 = np.atleast_2d(np.asarray(rv1, dtype=float))
    rv2 = np.atleast_2d(np.asarray(rv2, dtype=float))
    m = max(rv1.shape[0], rv2.shape[0])
    rv1 = np.broadcast_to(rv1, (m, 6)).copy()
    rv2 = np.broadcast_to(rv2, (m, 6)).copy()
    masses = np.broadcast_to(np.asarray(mass, dtype=float), (m,)).copy()
    a_arr = np.broadcast_to(np.asarray(a_s, dtype=float), (m,)).copy()
    out = np.empty((m, 7))
    arc_batch(mu, rv1, rv2, a_arr, int(n_nodes), float(isp), masses, bool(backward), out)
    status = out[:, 0].astype(np.int64)
    tof = out[:, 2]
    leg = LegBatch(
        propellant=out[:, 4] - out[:, 5],
        dv=out[:, 3:4].copy(),
        durations=tof[:, None].copy(),
        part_names=PART_NAMES,
        arrival_kep=cart_to_kep_batch(mu, rv2),
        arrival_jd=jd0 + tof / DAY,
        mass_after=out[:, 5].copy(),
        status=status,
        extras={"peak_thrust": out[:, 6].copy(), "psi": out[:, 1].copy(),
                "mass_before": out[:, 4].copy(), "tof": tof.copy()},
    )
    if profile and status[0] == OK:
        leg.profile = arc_profile(mu, rv1[0], rv2[0], isp, masses[0], n_nodes, backward, a_arr[0])
    return leg
