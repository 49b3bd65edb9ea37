"""Independent re-integration of a shape-based arc with scipy (test helper).

The control is open loop: x(t) is integrated from dx/dt = xdot(x) of the shape
(analytical, eq. 2.15) beside the spacecraft state, and the thrust acceleration
vector a_T(x(t)) is evaluated analytically; r, v, m follow Newton's and
Tsiolkovsky's equations. The run stops at the event x = 1.
"""
import math

import numpy as np
from scipy.integrate import solve_ivp

from deploy_planner.astro.constants import G0_KM
from deploy_planner.transfers.shape_based._arc import arc_setup, arc_states
from deploy_planner.transfers.shape_based._shape import shape_point


def reintegrate(mu, rv1, rv2, isp, m0, a_s=0.0, rtol=1e-12):
    """Integrate forward from rv1 with mass m0 [kg]; returns dict (t, rv, m at x = 1)."""
    frame, psi, o1, o2, st = arc_setup(mu, rv1, rv2)
    c = isp * G0_KM
    pos = np.empty((1, 3))
    vel = np.empty((1, 3))
    acc = np.empty((1, 3))
    xv = np.empty(1)

    def rhs(t, y):
        x = min(max(y[7], 0.0), 1.0)
        xv[0] = x
        arc_states(mu, frame, psi, o1, o2, a_s, xv, pos, vel, acc)
        xd = math.sqrt(shape_point(mu, x, psi, o1, o2, a_s)[0])
        r = y[:3]
        rn = math.sqrt(r @ r)
        a = acc[0]
        an = math.sqrt(a @ a)
        d = np.empty(8)
        d[:3] = y[3:6]
        d[3:6] = -mu * r / rn**3 + a
        d[6] = -an * y[6] / c
        d[7] = xd
        return d

    def done(t, y):
        return y[7] - 1.0

    done.terminal = True
    done.direction = 1
    y0 = np.concatenate([rv1, [m0, 0.0]])
    xd0 = math.sqrt(shape_point(mu, 0.0, psi, o1, o2, a_s)[0])
    t_max = 50.0 * psi / xd0
    sol = solve_ivp(rhs, (0.0, t_max), y0, method="DOP853", rtol=rtol, atol=1e-12,
                    events=done, dense_output=False)
    assert sol.status == 1, sol.message
    y = sol.y_events[0][0]
    return {"t": sol.t_events[0][0], "rv": y[:6], "m": y[6]}
