"""Lambert's problem: the conic from r1 to r2 in a given time of flight.

Primary method: Izzo, "Revisiting Lambert's problem", Celest Mech Dyn Astr
121:1-15 (2015) -- the x variable, Lancaster-Blanchard time of flight with
Battin's hypergeometric series near x = 1 (Lagrange's form in between),
third-order Householder iterations from the paper's initial guesses, and for
M revolutions T_min by Halley iterations on dT/dx = 0 (:mod:`._izzo`).

Fallback: a bracketed universal-variable solver (:mod:`._lambert_fallback`):
Newton steps on the universal Kepler time equation F(psi) = sqrt(mu) tof,
safeguarded by bisection inside a bracket that always holds the root; for M
revolutions the minimum of F on ((2 pi M)^2, (2 pi (M+1))^2) is located first
and splits the interval into the two branches. It runs when Izzo's iteration
does not converge in its iteration budget, leaves x's domain, lands on the
wrong multi-revolution branch (sign of dT/dx), gives non-finite output, or
when T lies within 1e-9 (relative) of T_min, where the two branches merge.
It is chosen over Gooding (1990) because it cannot diverge: every iterate is
bracketed. Both methods share the geometry reduction and the velocity
reconstruction (radial/tangential form, well conditioned at 180 deg).

Conventions
-----------
* Units: any consistent set (km, s, km^3/s^2; or mu = 1). Angles in rad.
* Direction: ``prograde=True`` is motion counter-clockwise about +z: the
  transfer angle is the one in [0, 2 pi) measured counter-clockwise about +z
  from r1 to r2 (so above 180 deg when (r1 x r2)_z < 0). A plane containing
  z ((r1 x r2)_z == 0) counts as the short way. ``prograde=False`` is the
  complementary transfer (opposite sense of motion).
* Degenerate plane: when |r1^ x r2^| < 1e-12 (r1, r2 parallel or
  anti-parallel) the orbit normal is the unit vector normal to r1 closest to
  +z (closest to +x if |r1^_z| > 0.9), negated for retrograde; the transfer
  angle is then 0 (+ 2 pi M) or 180 deg. The status is STATUS_DEGENERATE_PLANE;
  the velocities are a valid solution in that plane.
* Multi-revolution branches: for M >= 1 there are two solutions when
  tof >= T_min(M). "left" is Izzo's x < x(T_min), "right" x > x(T_min). The
  semi-major axis is a = s / (2 (1 - x^2)), s the semi-perimeter, so the
  *lower-energy* branch (``low_path=True``) is the one with the smaller
  semi-major axis, i.e. the smaller |x|; which of left/right that is depends
  on the geometry.

Status codes (int)
------------------
0 STATUS_OK               solution found
1 STATUS_DEGENERATE_PLANE solution found; r1, r2 (anti)parallel, plane by convention
2 STATUS_NO_SOLUTION      no solution for this M (tof < T_min(M)) -- not a failure
3 STATUS_NOT_CONVERGED    neither Izzo nor the fallback converged / finite
4 STATUS_INVALID_INPUT    mu <= 0, tof <= 0, zero radius, non-finite input,
                          revs < 0, or r1 == r2 (no unique transfer)
Velocities are NaN exactly when status >= 2.
"""
import math

import numpy as np
from numba import njit

from . import _izzo
from . import _lambert_fallback as _fb

STATUS_OK = 0
STATUS_DEGENERATE_PLANE = 1
STATUS_NO_SOLUTION = 2
STATUS_NOT_CONVERGED = 3
STATUS_INVALID_INPUT = 4

STATUS_TEXT = {
    STATUS_OK: "ok",
    STATUS_DEGENERATE_PLANE: "ok (r1, r2 parallel: plane chosen by convention)",
    STATUS_NO_SOLUTION: "no solution for this number of revolutions (tof < T_min)",
    STATUS_NOT_CONVERGED: "not converged (Izzo and universal-variable fallback)",
    STATUS_INVALID_INPUT: "invalid input (mu/tof <= 0, zero radius, r1 == r2, non-finite, revs < 0)",
}

METHOD_IZZO = 0
METHOD_FALLBACK = 1

_HH_TOL = 1e-9  # Householder step tolerance on x (cubic convergence)
_HH_MAX_0 = 15
_HH_MAX_M = 25
_TMIN_MARGIN = 1e-9  # relative band around T_min handed to the fallback


class LambertError(ValueError):
    """No Lambert solution, or the solver failed; ``status`` holds the code."""

    def __init__(self, status, message=""):
        self.status = int(status)
        text = STATUS_TEXT.get(self.status, "unknown status")
        super().__init__(f"Lambert status {self.status}: {text}" + (f" ({message})" if message else ""))


@njit(cache=True, nogil=True)
def _branch_x(lam, t, r1s, r2s, m, left):
    """x for one branch, Izzo first then the fallback. Returns (x, status, method)."""
    if m == 0:
        x, dt, conv = _izzo.householder(t, _izzo.initial_guess_0(t, lam), lam, 0, _HH_TOL, _HH_MAX_0)
        if conv and x > -1.0 and math.isfinite(x):
            return x, STATUS_OK, METHOD_IZZO
    else:
        if t < m * math.pi:
            return math.nan, STATUS_NO_SOLUTION, METHOD_IZZO
        izzo = True
        t00 = math.acos(lam) + lam * math.sqrt(max(0.0, 1.0 - lam * lam))
        if t < t00 + m * math.pi:
            xm, tm, ok = _izzo.t_min(lam, m)
            if ok and t < tm * (1.0 - _TMIN_MARGIN):
                return math.nan, STATUS_NO_SOLUTION, METHOD_IZZO
            if not ok or t < tm * (1.0 + _TMIN_MARGIN):
                izzo = False
        if izzo:
            x0 = _izzo.initial_guess_m(t, m, left)
            x, dt, conv = _izzo.householder(t, x0, lam, m, _HH_TOL, _HH_MAX_M)
            if conv and -1.0 < x < 1.0 and ((dt < 0.0) if left else (dt > 0.0)):
                return x, STATUS_OK, METHOD_IZZO
    x, st = _fb.solve_x(r1s, r2s, lam, t, m, left)
    if st == _fb.OK:
        return x, STATUS_OK, METHOD_FALLBACK
    if st == _fb.NO_SOLUTION:
        return math.nan, STATUS_NO_SOLUTION, METHOD_FALLBACK
    return math.nan, STATUS_NOT_CONVERGED, METHOD_FALLBACK


@njit(cache=True, nogil=True)
def _valid_input(mu, r1, r2, tof, revs):
    if not (mu > 0.0 and tof > 0.0 and revs >= 0):
        return False
    if not (math.isfinite(mu) and math.isfinite(tof)):
        return False
    for k in range(3):
        if not (math.isfinite(r1[k]) and math.isfinite(r2[k])):
            return False
    n1 = r1[0] * r1[0] + r1[1] * r1[1] + r1[2] * r1[2]
    n2 = r2[0] * r2[0] + r2[1] * r2[1] + r2[2] * r2[2]
    return n1 > 0.0 and n2 > 0.0


@njit(cache=True, nogil=True)
def _solve_into(mu, r1, r2, tof, revs, mode, prograde, v1, v2):
    """Core: write the solution into v1, v2; return (status, method, x).

    mode: 0 left branch, 1 right branch, 2 lower energy, 3 higher energy
    (ignored for revs == 0).
    """
    for k in range(3):
        v1[k] = math.nan
        v2[k] = math.nan
    if not _valid_input(mu, r1, r2, tof, revs):
        return STATUS_INVALID_INPUT, METHOD_IZZO, math.nan
    r1n, r2n, c, s, lam, rho, sigma, ir1, ir2, it1, it2, degen = _izzo.geometry(r1, r2, prograde)
    if not (r1n > 0.0 and r2n > 0.0 and c > 1e-14 * s):
        return STATUS_INVALID_INPUT, METHOD_IZZO, math.nan
    t = math.sqrt(2.0 * mu / (s * s * s)) * tof
    r1s = r1n / s
    r2s = r2n / s
    if revs == 0 or mode < 2:
        x, st, meth = _branch_x(lam, t, r1s, r2s, revs, mode == 0)
    else:
        xl, stl, ml = _branch_x(lam, t, r1s, r2s, revs, True)
        xr, str_, mr = _branch_x(lam, t, r1s, r2s, revs, False)
        if stl != STATUS_OK or str_ != STATUS_OK:
            st = max(stl, str_)
            return st, max(ml, mr), math.nan
        meth = max(ml, mr)
        st = STATUS_OK
        if (abs(xl) <= abs(xr)) == (mode == 2):
            x = xl
        else:
            x = xr
    if st != STATUS_OK:
        return st, meth, math.nan
    _izzo.velocities(mu, x, r1n, r2n, c, s, lam, rho, sigma, ir1, ir2, it1, it2, v1, v2)
    for k in range(3):
        if not (math.isfinite(v1[k]) and math.isfinite(v2[k])):
            for j in range(3):
                v1[j] = math.nan
                v2[j] = math.nan
            return STATUS_NOT_CONVERGED, meth, math.nan
    if degen:
        return STATUS_DEGENERATE_PLANE, meth, x
    return STATUS_OK, meth, x


@njit(cache=True, nogil=True)
def lambert_kernel(mu, r1, r2, tof, revs, low_path, prograde):
    """Solve one Lambert problem.

    mu [L^3/T^2] gravitational parameter; r1, r2 [L] float64 (3,) positions at
    departure and arrival; tof [T] > 0; revs (int >= 0) complete revolutions;
    low_path (bool) for revs > 0 the lower-energy (smaller semi-major axis)
    branch if True, the higher-energy one if False; prograde (bool) motion
    counter-clockwise about +z if True.

    Returns (v1 [L/T] (3,), v2 [L/T] (3,), status int); see the module
    docstring for status codes. v1, v2 are NaN when status >= 2.
    """
    v1 = np.empty(3)
    v2 = np.empty(3)
    st, meth, x = _solve_into(mu, r1, r2, tof, revs, 2 if low_path else 3, prograde, v1, v2)
    return v1, v2, st


@njit(cache=True, nogil=True)
def lambert_branch_kernel(mu, r1, r2, tof, revs, left, prograde):
    """One explicit branch, with diagnostics.

    Arguments as :func:`lambert_kernel`, except left (bool): for revs > 0
    Izzo's left branch (x < x(T_min)) if True, right branch if False.
    Returns (v1 [L/T] (3,), v2 [L/T] (3,), status, method, x): method 0 Izzo,
    1 universal-variable fallback; x Izzo's variable [-] (a = s/(2(1-x^2))).
    """
    v1 = np.empty(3)
    v2 = np.empty(3)
    st, meth, x = _solve_into(mu, r1, r2, tof, revs, 0 if left else 1, prograde, v1, v2)
    return v1, v2, st, meth, x


@njit(cache=True, nogil=True)
def lambert_batch_info(mu, r1s, r2s, tofs, revs, low_path, prograde):
    """:func:`lambert_batch` plus the method used per case (0 Izzo, 1 fallback)."""
    n = r1s.shape[0]
    v1s = np.empty((n, 3))
    v2s = np.empty((n, 3))
    status = np.empty(n, dtype=np.int64)
    method = np.empty(n, dtype=np.int64)
    for j in range(n):
        st, meth, x = _solve_into(mu, r1s[j], r2s[j], tofs[j], revs[j], 2 if low_path[j] else 3,
                                  prograde, v1s[j], v2s[j])
        status[j] = st
        method[j] = meth
    return v1s, v2s, status, method


@njit(cache=True, nogil=True)
def lambert_batch(mu, r1s, r2s, tofs, revs, low_path, prograde):
    """Solve n Lambert problems in one jitted loop.

    mu [L^3/T^2]; r1s, r2s [L] float64 (n, 3); tofs [T] (n,); revs int (n,);
    low_path bool (n,) (branch choice for revs > 0, see :func:`lambert_kernel`);
    prograde bool, common to all cases.
    Returns (v1s [L/T] (n, 3), v2s [L/T] (n, 3), status int64 (n,)).
    """
    n = r1s.shape[0]
    v1s = np.empty((n, 3))
    v2s = np.empty((n, 3))
    status = np.empty(n, dtype=np.int64)
    for j in range(n):
        st, meth, x = _solve_into(mu, r1s[j], r2s[j], tofs[j], revs[j], 2 if low_path[j] else 3,
                                  prograde, v1s[j], v2s[j])
        status[j] = st
    return v1s, v2s, status


def _vec(r):
    return np.ascontiguousarray(r, dtype=np.float64).reshape(3)


def solve(mu, r1, r2, tof, revs=0):
    """Prograde Lambert solution from r1 to r2 in tof.

    mu [L^3/T^2], r1, r2 [L] (3,), tof [T], revs complete revolutions (int).
    For revs > 0 the lower-energy branch (smaller transfer semi-major axis)
    is returned. Returns (v1, v2) [L/T] numpy (3,) arrays.

    Raises LambertError if no solution exists (tof < T_min(revs)), on invalid
    input, or if the solver fails.
    """
    v1, v2, st = lambert_kernel(float(mu), _vec(r1), _vec(r2), float(tof), int(revs), True, True)
    if st >= STATUS_NO_SOLUTION:
        raise LambertError(st, f"revs={int(revs)}")
    return v1, v2


def max_revolutions(mu, r1, r2, tof):
    """Upper bound on the revolutions worth trying: floor(T / pi), T = sqrt(2 mu/s^3) tof."""
    r1 = _vec(r1)
    r2 = _vec(r2)
    s = 0.5 * (np.linalg.norm(r1) + np.linalg.norm(r2) + np.linalg.norm(r2 - r1))
    return int(math.floor(math.sqrt(2.0 * mu / s ** 3) * tof / math.pi))


def solve_all(mu, r1, r2, tof, max_revs=5, prograde=True):
    """Every Lambert solution with at most max_revs complete revolutions.

    mu [L^3/T^2], r1, r2 [L] (3,), tof [T]. Returns a list of
    (revs, branch, v1 [L/T], v2 [L/T]) with branch "single" for revs == 0 and
    "left" / "right" (Izzo's x below / above x(T_min)) for revs >= 1, in the
    order 0, (1, left), (1, right), (2, left), ... Revolution counts with
    tof < T_min are omitted. Raises LambertError on invalid input or if a
    solution that exists could not be computed.
    """
    r1 = _vec(r1)
    r2 = _vec(r2)
    mu = float(mu)
    tof = float(tof)
    out = []
    top = min(int(max_revs), max_revolutions(mu, r1, r2, tof))
    for m in range(0, top + 1):
        for left in ((True,) if m == 0 else (True, False)):
            v1, v2, st, meth, x = lambert_branch_kernel(mu, r1, r2, tof, m, left, bool(prograde))
            if st == STATUS_NO_SOLUTION:
                continue
            if st >= STATUS_NOT_CONVERGED:
                raise LambertError(st, f"revs={m}")
            out.append((m, "single" if m == 0 else ("left" if left else "right"), v1, v2))
    return out
