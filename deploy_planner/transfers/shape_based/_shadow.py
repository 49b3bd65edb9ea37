"""Eclipse entry and exit on an orbit near known guesses (warm start of the
multi-revolution solve, docs/shape_based.md "Speed").

Same cylindrical shadow as astro.eclipse (Escobal's shadow function), written in
the true longitude L of the MEE: with the equinoctial unit vectors f^, g^ (those
of elements.mee_to_cart), r = p / w, w = 1 + f cos L + g sin L, and
d = (cos L f^ + sin L g^) . s^ (s^ the unit Sun direction), a point is in shadow iff
d < 0 and

    psi(L) = R^2 w^2 + p^2 (d^2 - 1) > 0.

Consecutive intermediate orbits and Sun directions differ little, so the previous
entry and exit are close to the new ones: Newton's method on psi from them
converges in 2-4 steps, where astro.eclipse samples the night half-arc at 256
points and bisects (about 11 us). A root is accepted only as an entry (psi' > 0)
or exit (psi' < 0) on the night side (d < 0), with the exit less than half a turn
after the entry, i.e. as the one shadow interval of the night half-arc (the
single-interval property of the cylindrical model, astro/eclipse.py); otherwise
(no guess, no convergence, a root of the wrong kind) astro.eclipse decides.
"""
import math

from numba import njit

from ...astro.eclipse import eclipse_entry_exit_mee
from ...astro.elements import wrap_2pi

NEWTON_MAX_ITER = 12
NEWTON_TOL = 1e-14  # [rad] last Newton step
NEWTON_MAX_STEP = 0.5  # [rad] a larger step means the guess is not near this root


@njit(cache=True, nogil=True, error_model="numpy")
def _psi(lon, p, f, g, c1, c2, r2):
    """(psi [km^2], dpsi/dL [km^2], d) at true longitude lon."""
    cl = math.cos(lon)
    sl = math.sin(lon)
    w = 1.0 + f * cl + g * sl
    wp = -f * sl + g * cl
    d = c1 * cl + c2 * sl
    dp = -c1 * sl + c2 * cl
    pp = p * p
    return r2 * w * w + pp * (d * d - 1.0), 2.0 * (r2 * w * wp + pp * d * dp), d


@njit(cache=True, nogil=True, error_model="numpy")
def _newton(lon, p, f, g, c1, c2, r2):
    """Root of psi from lon: (root, dpsi/dL, d) there; root nan without convergence."""
    for _ in range(NEWTON_MAX_ITER):
        psi, dpsi, d = _psi(lon, p, f, g, c1, c2, r2)
        if not (dpsi != 0.0):
            break
        step = psi / dpsi
        if not (abs(step) <= NEWTON_MAX_STEP):
            break
        lon -= step
        if abs(step) <= NEWTON_TOL:
            psi, dpsi, d = _psi(lon, p, f, g, c1, c2, r2)
            return lon, dpsi, d
    return math.nan, 0.0, 0.0


@njit(cache=True, nogil=True, error_model="numpy")
def eclipse_near(mee, sun, radius, l_in, l_out):
    """Entry and exit true longitudes near the guesses l_in, l_out [rad]: (found, entry, exit).

    mee (6,) the orbit (its L unused), sun (3,) towards the Sun, radius [km].
    found False: no such entry/exit pair near the guesses (ask astro.eclipse).
    """
    p = mee[0]
    f = mee[1]
    g = mee[2]
    h = mee[3]
    k = mee[4]
    s2 = 1.0 + h * h + k * k
    sn = math.sqrt(sun[0] * sun[0] + sun[1] * sun[1] + sun[2] * sun[2])
    # f^ = (1 + h^2 - k^2, 2hk, -2k) / s2, g^ = (2hk, 1 - h^2 + k^2, 2h) / s2 (elements.mee_to_cart)
    c1 = ((1.0 + h * h - k * k) * sun[0] + 2.0 * h * k * sun[1] - 2.0 * k * sun[2]) / (s2 * sn)
    c2 = (2.0 * h * k * sun[0] + (1.0 - h * h + k * k) * sun[1] + 2.0 * h * sun[2]) / (s2 * sn)
    r2 = radius * radius
    a, da, d_a = _newton(l_in, p, f, g, c1, c2, r2)
    if not (da > 0.0 and d_a < 0.0):
        return False, 0.0, 0.0
    b, db, d_b = _newton(l_out, p, f, g, c1, c2, r2)
    if not (db < 0.0 and d_b < 0.0):
        return False, 0.0, 0.0
    a = wrap_2pi(a)
    b = wrap_2pi(b)
    if not (wrap_2pi(b - a) < math.pi):
        return False, 0.0, 0.0
    return True, a, b


@njit(cache=True, nogil=True)
def shadow_points_near(mee, sun, radius, use_eclipse, l_default, has_guess, g_in, g_out):
    """(entry L, exit L, has eclipse) on mee, from the guesses (g_in, g_out) when has_guess
    and they lead to an entry/exit pair, else from astro.eclipse; the fictitious point
    l_default (entry = exit) without eclipse."""
    if use_eclipse:
        if has_guess:
            found, l_in, l_out = eclipse_near(mee, sun, radius, g_in, g_out)
            if found:
                return l_in, l_out, True
        has, l_in, l_out = eclipse_entry_exit_mee(mee, sun, radius)
        if has:
            return l_in, l_out, True
    return l_default, l_default, False
