"""Edelbaum-type minimum-time transfers between circular orbits (seed 003 sections 2.2.2-2.2.3).

Constant acceleration eps, tangential plus out-of-plane thrust (alpha = 0) whose yaw magnitude
|beta| is constant over a revolution and changes with time (eq. 2.27); the sign of beta switches
at u = pi/2, 3 pi/2 (a + i law) or at u = 0, pi (a + raan law). Averaged dynamics (eqs. 2.21,
2.25, 2.44): dv/dt = -eps cos(beta), di/dt = 2 eps sin(beta)/(pi v),
draan/dt = 2 eps sin(beta)/(pi v sin i).

The common core works with a "plane angle" phi: phi = i_f - i0 for the a + i law and
phi = sin(i) (raan_f - raan0) for the a + raan law (i constant). The pair (v, phi) obeys the
classic Edelbaum solution:

    tan beta0 = sin(pi phi / 2) / (v0/vf - cos(pi phi / 2))                      (2.28)
    tan beta(t) = v0 sin beta0 / (v0 cos beta0 - eps t)    (beta in [0, pi])       (2.27)
    v(t) = sqrt(v0^2 + eps^2 t^2 - 2 eps t v0 cos beta0)                          (2.29)
    phi(t) = (2/pi) (beta(t) - beta0)                                            (2.30)
    delta-v = eps ToF = sqrt(v0^2 + vf^2 - 2 v0 vf cos(pi phi / 2))              (2.31)

Valid for |phi| < 2 (rad), i.e. pi |phi| / 2 < pi (about 114.6 deg of plane change).
Units: km, s, rad, km/s, km/s^2.
"""
import math

from numba import njit


@njit(cache=True, nogil=True)
def edelbaum_dv(v0, vf, phi):
    """Edelbaum delta-v [km/s] between circular speeds v0, vf [km/s] and plane angle phi [rad].

    Evaluated as sqrt((v0 - vf)^2 + 4 v0 vf sin^2(pi phi / 4)), free of cancellation for small phi.
    """
    s = math.sin(0.25 * math.pi * abs(phi))
    return math.sqrt((v0 - vf) * (v0 - vf) + 4.0 * v0 * vf * s * s)


@njit(cache=True, nogil=True)
def edelbaum_beta0(v0, vf, phi):
    """Initial yaw magnitude beta0 [rad] in [0, pi] (eq. 2.28, quadrant from atan2).

    The yaw sign is sgn(phi), applied with the orbit-wise switching of the law.
    """
    x = 0.5 * math.pi * abs(phi)
    return math.atan2(math.sin(x), v0 / vf - math.cos(x))


@njit(cache=True, nogil=True)
def edelbaum_core_state(v0, vf, phi, eps, t):
    """(v(t) [km/s], phi(t) [rad], beta(t) [rad]) of the Edelbaum solution at time t [s].

    beta(t) is the yaw magnitude in [0, pi], carried with sign sgn(phi); t is clipped to
    [0, ToF]. phi(t) = sgn(phi) (2/pi)(|beta(t)| - beta0) (eq. 2.30 simplified: the arctan
    there equals beta(t) - pi/2).
    """
    dv = edelbaum_dv(v0, vf, phi)
    tt = min(max(t, 0.0), dv / eps) if eps > 0.0 else 0.0
    b0 = edelbaum_beta0(v0, vf, phi)
    s = 1.0 if phi >= 0.0 else -1.0
    vs = v0 * math.sin(b0)
    vc = v0 * math.cos(b0) - eps * tt
    v = math.sqrt(vs * vs + vc * vc)
    b = math.atan2(vs, vc)
    return v, s * (2.0 / math.pi) * (b - b0), s * b


@njit(cache=True, nogil=True)
def edelbaum_ai_transfer(mu, a0, af, i0, i_f, eps):
    """Edelbaum a + i transfer between circular orbits: (delta-v [km/s], ToF [s], beta0 [rad]).

    mu [km^3/s^2], a0, af [km], i0, i_f [rad], eps [km/s^2]. beta0 carries sgn(i_f - i0).
    """
    v0 = math.sqrt(mu / a0)
    vf = math.sqrt(mu / af)
    phi = i_f - i0
    dv = edelbaum_dv(v0, vf, phi)
    s = 1.0 if phi >= 0.0 else -1.0
    return dv, dv / eps, s * edelbaum_beta0(v0, vf, phi)


@njit(cache=True, nogil=True)
def edelbaum_ai_state(mu, a0, af, i0, i_f, eps, t):
    """(a(t) [km], i(t) [rad], beta(t) [rad]) along the Edelbaum a + i transfer at t [s].

    beta(t) is the yaw on the half orbit -pi/2 < u < pi/2; it is -beta(t) on the other half.
    """
    v, phi, b = edelbaum_core_state(math.sqrt(mu / a0), math.sqrt(mu / af), i_f - i0, eps, t)
    return mu / (v * v), i0 + phi, b


@njit(cache=True, nogil=True)
def edelbaum_ai_yaw(beta_t, u):
    """Instantaneous yaw [rad] of the a + i law at argument of latitude u [rad] (sign of cos u)."""
    return beta_t if math.cos(u) >= 0.0 else -beta_t


@njit(cache=True, nogil=True)
def edelbaum_araan_transfer(mu, a0, af, i, raan0, raan_f, eps):
    """Edelbaum a + raan transfer at constant inclination: (delta-v, ToF, beta0) [km/s, s, rad].

    Plane angle phi = sin(i) (raan_f - raan0) (eqs. 2.46, 2.48); raan_f - raan0 is used as given
    (wrap it beforehand if the short way round is wanted). i must not be 0 or pi.
    """
    v0 = math.sqrt(mu / a0)
    vf = math.sqrt(mu / af)
    phi = math.sin(i) * (raan_f - raan0)
    dv = edelbaum_dv(v0, vf, phi)
    s = 1.0 if phi >= 0.0 else -1.0
    return dv, dv / eps, s * edelbaum_beta0(v0, vf, phi)


@njit(cache=True, nogil=True)
def edelbaum_araan_state(mu, a0, af, i, raan0, raan_f, eps, t):
    """(a(t) [km], raan(t) [rad], beta(t) [rad]) along the Edelbaum a + raan transfer (eq. 2.47).

    beta(t) is the yaw on 0 < u < pi; it is -beta(t) on pi < u < 2 pi.
    """
    v, phi, b = edelbaum_core_state(math.sqrt(mu / a0), math.sqrt(mu / af),
                                    math.sin(i) * (raan_f - raan0), eps, t)
    return mu / (v * v), raan0 + phi / math.sin(i), b


@njit(cache=True, nogil=True)
def edelbaum_araan_yaw(beta_t, u):
    """Instantaneous yaw [rad] of the a + raan law at argument of latitude u [rad] (sign of sin u)."""
    return beta_t if math.sin(u) >= 0.0 else -beta_t


# ------------------------------------------------- a + i with a <= a_lim (Kechichian, eqs. 2.32-2.42)

@njit(cache=True, nogil=True)
def edelbaum_ai_lim_transfer(mu, a0, af, i0, i_f, a_lim, eps):
    """Edelbaum a + i transfer constrained to a <= a_lim: (delta-v, ToF, t1, t2) [km/s, s, s, s].

    Unconstrained - constrained - unconstrained arcs (seed 003 eqs. 2.35-2.37, corrected: in 2.35
    "i_f" is the change i_f - i0). With v_lim = sqrt(mu/a_lim) and beta0 = arcsin(v_lim/v0):
        t1 = v0 cos(beta0)/eps, arc 1 ends at v = v_lim, beta = pi/2, having turned the plane
            by (2/pi)(pi/2 - beta0);
        [t1, t2] beta = pi/2 at v = v_lim, di/dt = 2 eps/(pi v_lim);
        [t2, tf] tan(beta) = -v_lim/(eps (t - t2)), beta in (pi/2, pi), tf - t2 = sqrt(vf^2 - v_lim^2)/eps,
            plane turn (2/pi) arctan(sqrt(vf^2 - v_lim^2)/v_lim).
    If the unconstrained transfer never goes above a_lim, returns the unconstrained result with
    t1 = t2 = time of its minimum speed (or ToF if monotonic). ToF = -1 if the plane change
    cannot be completed (a_lim below a0 or af).
    """
    v0 = math.sqrt(mu / a0)
    vf = math.sqrt(mu / af)
    vl = math.sqrt(mu / a_lim)
    di = abs(i_f - i0)
    dv = edelbaum_dv(v0, vf, di)
    b0 = edelbaum_beta0(v0, vf, di)
    vmin = v0 * math.sin(b0) if v0 * math.cos(b0) < dv else vf  # speed at beta = pi/2 if reached
    if vl > min(v0, vf):
        return -1.0, -1.0, -1.0, -1.0
    if vmin >= vl:
        tm = min(v0 * math.cos(b0), dv) / eps
        return dv, dv / eps, tm, tm
    b0 = math.asin(vl / v0)
    t1 = v0 * math.cos(b0) / eps
    w = math.sqrt((vf - vl) * (vf + vl))
    rest = di - 2.0 / math.pi * (0.5 * math.pi - b0) - 2.0 / math.pi * math.atan(w / vl)
    t2 = t1 + 0.5 * math.pi * vl / eps * rest
    tf = t2 + w / eps
    return eps * tf, tf, t1, t2


@njit(cache=True, nogil=True)
def edelbaum_ai_lim_state(mu, a0, af, i0, i_f, a_lim, eps, t):
    """(a(t) [km], i(t) [rad], beta(t) [rad]) of the constrained transfer (eqs. 2.38-2.41, corrected:
    2.38 and 2.41 give tan(beta), 2.40 is i1 = i0 + (2/pi)(pi/2 - beta0)). beta carries sgn(i_f - i0)."""
    dv, tf, t1, t2 = edelbaum_ai_lim_transfer(mu, a0, af, i0, i_f, a_lim, eps)
    if t1 == t2:  # constraint inactive
        return edelbaum_ai_state(mu, a0, af, i0, i_f, eps, t)
    s = 1.0 if i_f >= i0 else -1.0
    v0 = math.sqrt(mu / a0)
    vl = math.sqrt(mu / a_lim)
    b0 = math.asin(vl / v0)
    tt = min(max(t, 0.0), tf)
    if tt <= t1:
        vc = v0 * math.cos(b0) - eps * tt
        b = math.atan2(vl, vc)
        return mu / (vl * vl + vc * vc), i0 + s * 2.0 / math.pi * (b - b0), s * b
    i1 = i0 + s * 2.0 / math.pi * (0.5 * math.pi - b0)
    if tt <= t2:
        return a_lim, i1 + s * 2.0 * eps / (math.pi * vl) * (tt - t1), s * 0.5 * math.pi
    x = eps * (tt - t2)
    i2 = i1 + s * 2.0 * eps / (math.pi * vl) * (t2 - t1)
    b = math.atan2(vl, -x)
    return mu / (vl * vl + x * x), i2 + s * 2.0 / math.pi * math.atan(x / vl), s * b
