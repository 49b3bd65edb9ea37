"""Laws that change the semi-major axis of an elliptic orbit (seed 003 sections 2.2.1, 2.2.4).

* max-rate law (eq. 2.6): thrust along the velocity (alpha = flight-path angle, beta = 0);
* Burt constant-e law (eqs. 2.53-2.54): constant tangential part plus a radial part of constant
  magnitude whose sign follows sin E, so that the orbit-averaged eccentricity rate vanishes.

All kernels: km, s, rad, km/s^2 (``eps`` is the thrust acceleration magnitude). Secular rates
assume the elements change little over one revolution. Corrections to the printed seed are
listed in docs/analytical_laws.md.
"""
import math

from numba import njit

from ._elliptic import ellipe, ellipk

_N_QUAD = 256  # trapezoid nodes for smooth periodic orbit integrals (spectral convergence)


@njit(cache=True, nogil=True)
def max_a_f(e):
    """f(e) = int_0^2pi sqrt(1+e^2+2e cos th)/(1+e cos th)^2 d th (eq. 2.13), 0 <= e < 1 [-].

    Closed form: 2/(1-e) E(m) + 2/(1+e) K(m), m = 4e/(1+e)^2 (parameter convention); f(0) = 2 pi.
    """
    m = 4.0 * e / ((1.0 + e) * (1.0 + e))
    return 2.0 / (1.0 - e) * ellipe(m) + 2.0 / (1.0 + e) * ellipk(m)


@njit(cache=True, nogil=True)
def max_a_g(e):
    """g(e) = int_0^2pi (e + cos th)/((1+e cos th)^2 sqrt(1+e^2+2e cos th)) d th [-].

    The seed states that this integral vanishes (no secular change of e); it does not: it is
    negative for 0 < e < 1 (tangential thrust that raises a also circularises). Evaluated by the
    trapezoid rule on a periodic smooth integrand (error < 1e-12 for e <= 0.9).
    """
    if e == 0.0:
        return 0.0
    s = 0.0
    h = 2.0 * math.pi / _N_QUAD
    for k in range(_N_QUAD):
        c = math.cos(k * h)
        q = 1.0 + e * c
        s += (e + c) / (q * q * math.sqrt(1.0 + e * e + 2.0 * e * c))
    return s * h


@njit(cache=True, nogil=True)
def max_a_angles(e, nu, raising):
    """Thrust angles of the max-rate law (eq. 2.6): (alpha, beta) [rad].

    e [-], nu true anomaly [rad], raising True to increase a. alpha = gamma (flight-path angle)
    when raising, pi + gamma when lowering; beta = 0.
    """
    gamma = math.atan2(e * math.sin(nu), 1.0 + e * math.cos(nu))
    if raising:
        return gamma, 0.0
    return gamma + math.pi, 0.0


@njit(cache=True, nogil=True)
def max_a_rates(mu, a, e, eps):
    """Secular (da/dt [km/s], de/dt [1/s]) of the max-rate law while raising a (eq. 2.15 and g(e)).

    Lowering a reverses both signs. mu [km^3/s^2], a [km], e [-], eps [km/s^2].
    """
    k = eps * math.sqrt(a / mu) / math.pi
    da = k * a * (1.0 - e * e) * max_a_f(e)
    de = k * (1.0 - e * e) ** 2 * max_a_g(e)
    return da, de


@njit(cache=True, nogil=True)
def max_a_transfer(mu, a0, af, e, eps):
    """Delta-v [km/s] and time of flight [s] of the max-rate law from a0 to af [km] (eq. 2.17).

    Assumes e frozen (it is not: see max_a_g; the error grows with e and |af - a0|).
    delta-v = eps * ToF = 2 pi |sqrt(mu/a0) - sqrt(mu/af)| / ((1 - e^2) f(e)).
    """
    dv = 2.0 * math.pi * abs(math.sqrt(mu / a0) - math.sqrt(mu / af)) / ((1.0 - e * e) * max_a_f(e))
    return dv, dv / eps


@njit(cache=True, nogil=True)
def max_a_sma(mu, a0, af, e, eps, t):
    """Semi-major axis a(t) [km] at time t [s] of the max-rate transfer a0 -> af (eq. 2.16).

    1/sqrt(a) changes linearly: 1/sqrt(a(t)) = 1/sqrt(a0) - sgn(af - a0) c t,
    c = eps (1 - e^2) f(e) / (2 pi sqrt(mu)). t is clipped to [0, ToF].
    """
    c = eps * (1.0 - e * e) * max_a_f(e) / (2.0 * math.pi * math.sqrt(mu))
    tof = max_a_transfer(mu, a0, af, e, eps)[1]
    tt = min(max(t, 0.0), tof)
    sgn = 1.0 if af >= a0 else -1.0
    s = 1.0 / math.sqrt(a0) - sgn * c * tt
    return 1.0 / (s * s)


@njit(cache=True, nogil=True)
def burt_a_alpha_magnitude(e):
    """|alpha| of the Burt constant-e law, arctan(3 pi e / (4 sqrt(1 - e^2))) [rad] (eq. 2.53)."""
    return math.atan(0.75 * math.pi * e / math.sqrt(1.0 - e * e))


@njit(cache=True, nogil=True)
def burt_a_angles(e, ecc_anomaly, raising):
    """Thrust angles (alpha, beta) [rad] of the Burt constant-e law (eq. 2.54, corrected).

    Raising a: alpha = sgn(sin E) alpha_m (u_R > 0 where sin E > 0, i.e. outbound), beta = 0.
    Lowering a: the opposite vector, alpha = sgn(sin E) alpha_m + pi.
    """
    am = burt_a_alpha_magnitude(e)
    s = 1.0 if math.sin(ecc_anomaly) >= 0.0 else -1.0
    if raising:
        return s * am, 0.0
    return s * am + math.pi, 0.0


@njit(cache=True, nogil=True)
def burt_a_rate(mu, a, e, eps):
    """Secular da/dt [km/s] of the Burt constant-e law while raising a (eq. 2.55, de/dt = 0).

    da/dt = (2 + e^2)/sqrt(1 - e^2) * a^1.5 / sqrt(mu) * u_T, u_T = eps cos(alpha_m).
    """
    u_t = eps * math.cos(burt_a_alpha_magnitude(e))
    return (2.0 + e * e) / math.sqrt(1.0 - e * e) * a * math.sqrt(a / mu) * u_t


@njit(cache=True, nogil=True)
def burt_a_transfer(mu, a0, af, e, eps):
    """(delta-v, ToF, delta-v_T) of the Burt constant-e law from a0 to af [km/s, s, km/s].

    delta-v_T = 2 |sqrt(mu/a0) - sqrt(mu/af)| sqrt(1 - e^2)/(2 + e^2) is the seed's eq. 2.59
    (the integral of u_T only); the propellant-relevant delta-v = eps ToF =
    delta-v_T / cos(alpha_m) = delta-v_T sqrt(1 + (3 pi e/(4 sqrt(1-e^2)))^2).
    """
    dv_t = 2.0 * abs(math.sqrt(mu / a0) - math.sqrt(mu / af)) * math.sqrt(1.0 - e * e) / (2.0 + e * e)
    dv = dv_t / math.cos(burt_a_alpha_magnitude(e))
    return dv, dv / eps, dv_t


@njit(cache=True, nogil=True)
def burt_a_sma(mu, a0, af, e, eps, t):
    """Semi-major axis a(t) [km] of the Burt constant-e transfer a0 -> af at t [s] (eq. 2.58).

    sqrt(mu/a(t)) = sqrt(mu/a0) - sgn(af - a0) (2 + e^2)/(2 sqrt(1 - e^2)) u_T t; t clipped to [0, ToF].
    """
    u_t = eps * math.cos(burt_a_alpha_magnitude(e))
    tof = burt_a_transfer(mu, a0, af, e, eps)[1]
    tt = min(max(t, 0.0), tof)
    sgn = 1.0 if af >= a0 else -1.0
    v = math.sqrt(mu / a0) - sgn * (2.0 + e * e) / (2.0 * math.sqrt(1.0 - e * e)) * u_t * tt
    return mu / (v * v)
