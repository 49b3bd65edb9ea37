"""Lambert solver: boundary conditions on random geometries, textbook cases,
independent integration, multi-revolution branches, pykep cross-check."""
import json
import math
import subprocess
import sys

import numpy as np
import pytest
from numba import njit

from deploy_planner.astro import _izzo
from deploy_planner.astro import kepler
from deploy_planner.astro import lambert as L

MU_E = 398600.4418
MU_S = 1.32712440018e11
AU = 149597870.7
TOL = 1e-8


def _unit(v):
    return v / np.linalg.norm(v, axis=-1, keepdims=True)


def _random_dirs(rng, n):
    return _unit(rng.normal(size=(n, 3)))


def _rotate_by(rng, u, ang):
    """r2 directions at exactly `ang` from u (rows), about random normals."""
    w = _unit(np.cross(u, rng.normal(size=u.shape)))
    return u * np.cos(ang)[:, None] + np.cross(w, u) * np.sin(ang)[:, None]


def _period(mu, r):
    return 2.0 * math.pi * np.sqrt(r ** 3 / mu)


def _make_cases(seed=20240611):
    """Seeded geometries: (label, mu, r1s, r2s, tofs, revs)."""
    rng = np.random.default_rng(seed)
    groups = []
    # LEO-to-GEO radius ratios, single revolution, tof 0.2 % .. 30 circular periods
    n = 4000
    r1 = _random_dirs(rng, n) * rng.uniform(6600.0, 8000.0, n)[:, None]
    r2 = _random_dirs(rng, n) * rng.uniform(6600.0, 42164.0, n)[:, None]
    tof = _period(MU_E, np.linalg.norm(r1, axis=1)) * 10.0 ** rng.uniform(np.log10(0.002), np.log10(30.0), n)
    groups.append(("leo-geo 0rev", MU_E, r1, r2, tof, np.zeros(n, np.int64)))
    # transfer angles 1e-6 .. 1e-2 rad from 0 and from 180 deg
    for label, base in (("near 0 deg", 0.0), ("near 180 deg", math.pi)):
        n = 1500
        u = _random_dirs(rng, n)
        d = 10.0 ** rng.uniform(-6.0, -2.0, n) * rng.choice([-1.0, 1.0], n)
        r1 = u * rng.uniform(6600.0, 8000.0, n)[:, None]
        r2 = _rotate_by(rng, u, base + d) * (np.linalg.norm(r1, axis=1) * rng.uniform(0.5, 6.0, n))[:, None]
        tof = _period(MU_E, np.linalg.norm(r1, axis=1)) * 10.0 ** rng.uniform(np.log10(0.003), np.log10(20.0), n)
        groups.append((label + " 0rev", MU_E, r1, r2, tof, np.zeros(n, np.int64)))
        m = rng.integers(1, 4, n)
        tof = _period(MU_E, np.linalg.norm(r2, axis=1)) * (m + rng.uniform(0.3, 3.0, n))
        groups.append((label + " multirev", MU_E, r1, r2, tof, m))
    # multi-revolution M = 1..5, tof from below to well above T_min
    n = 3000
    r1 = _random_dirs(rng, n) * rng.uniform(6600.0, 8000.0, n)[:, None]
    r2 = _random_dirs(rng, n) * rng.uniform(6600.0, 42164.0, n)[:, None]
    m = rng.integers(1, 6, n)
    rmax = np.maximum(np.linalg.norm(r1, axis=1), np.linalg.norm(r2, axis=1))
    tof = _period(MU_E, rmax) * m * rng.uniform(0.3, 3.0, n)
    groups.append(("leo-geo multirev", MU_E, r1, r2, tof, m))
    # heliocentric scales, 0..3 revolutions
    n = 1500
    r1 = _random_dirs(rng, n) * (AU * rng.uniform(0.3, 5.0, n))[:, None]
    r2 = _random_dirs(rng, n) * (AU * rng.uniform(0.3, 30.0, n))[:, None]
    m = rng.integers(0, 4, n)
    tof = _period(MU_S, np.linalg.norm(r1, axis=1)) * 10.0 ** rng.uniform(-2.5, 1.3, n)
    groups.append(("heliocentric", MU_S, r1, r2, tof, m))
    # non-dimensional mu = 1
    n = 1000
    r1 = _random_dirs(rng, n) * rng.uniform(0.5, 2.0, n)[:, None]
    r2 = _random_dirs(rng, n) * rng.uniform(0.5, 10.0, n)[:, None]
    m = rng.integers(0, 3, n)
    tof = 2.0 * math.pi * 10.0 ** rng.uniform(-2.5, 1.3, n)
    groups.append(("mu=1", 1.0, r1, r2, tof, m))
    return groups


@njit(cache=True)
def _min_tof_grid(lam, m):
    best = np.inf
    for k in range(20001):
        best = min(best, _izzo.tof(math.tanh(-6.0 + 12.0 * k / 20000.0), lam, m))
    return best


def _tmin_scan(mu, r1, r2, tof, m):
    """Brute-force min over x of Izzo's T(x; M) on a dense grid, and T."""
    r1n, r2n, c, s, lam = _izzo.geometry(r1, r2, True)[:5]
    t = math.sqrt(2.0 * mu / s ** 3) * tof
    return _min_tof_grid(lam, m), t


def _periapsis_ratio(mu, r1, v1, r2):
    """Periapsis radius of the transfer conic over min(|r1|, |r2|)."""
    h = np.cross(r1, v1)
    rn = np.linalg.norm(r1, axis=1)
    e = np.linalg.norm(np.cross(v1, h) / mu - r1 / rn[:, None], axis=1)
    rp = np.einsum("ij,ij->i", h, h) / mu / (1.0 + e)
    return rp / np.minimum(rn, np.linalg.norm(r2, axis=1))


def _check_group(mu, r1, r2, tof, revs, low_path, prograde=True):
    """Solve a batch and check the boundary conditions with kepler.propagate.

    Near-collision conics (periapsis below 1e-3 min(|r1|, |r2|): hyperbolic
    arcs whipping round the centre, near-rectilinear ellipses) exceed the
    double-precision propagator's accuracy (up to ~1e-4 relative; its f, g
    coefficients cancel). For those only, when propagation misses TOL, the
    check is instead that Izzo's x equals the one found by the independent
    universal-variable solver to 1e-8 (its F(psi) cancels there too); they are counted in ``rechecked``.
    """
    from deploy_planner.astro import _lambert_fallback as fb
    v1, v2, st, meth = L.lambert_batch_info(mu, r1, r2, tof, revs, low_path, prograde)
    ok = st <= L.STATUS_DEGENERATE_PLANE
    rp, vp = kepler.propagate_batch(mu, r1[ok], v1[ok], tof[ok])
    er = np.linalg.norm(rp - r2[ok], axis=1) / np.linalg.norm(r2[ok], axis=1)
    ev = np.linalg.norm(vp - v2[ok], axis=1) / np.linalg.norm(v2[ok], axis=1)
    near_collision = _periapsis_ratio(mu, r1[ok], v1[ok], r2[ok]) < 1e-3
    idx = np.flatnonzero(ok)
    rechecked = 0
    for k in np.flatnonzero(((er > TOL) | (ev > TOL)) & near_collision):
        j = idx[k]
        assert revs[j] == 0
        r1n, r2n, c, s, lam = _izzo.geometry(r1[j], r2[j], prograde)[:5]
        t = math.sqrt(2.0 * mu / s ** 3) * tof[j]
        x = L.lambert_branch_kernel(mu, r1[j], r2[j], tof[j], 0, True, prograde)[4]
        xf, stf = fb.solve_x(r1n / s, r2n / s, lam, t, 0, True)
        assert stf == fb.OK and abs(xf - x) <= 1e-8 * abs(x), (j, x, xf)
        er[k] = ev[k] = 0.0
        rechecked += 1
    return st, meth, ok, er, ev, v1, rechecked


STATS = {}


@pytest.fixture(scope="module")
def cases():
    return _make_cases()


def test_random_geometries_boundary_conditions(cases):
    total = 0
    worst_r = worst_v = 0.0
    fallbacks = no_solution = degenerate = rechecked = 0
    for label, mu, r1, r2, tof, revs in cases:
        for low in (True, False):
            if low is False and not np.any(revs > 0):
                continue
            lp = np.full(len(tof), low)
            st, meth, ok, er, ev, v1, rech = _check_group(mu, r1, r2, tof, revs, lp)
            rechecked += rech
            total += len(tof)
            assert not np.any(st == L.STATUS_NOT_CONVERGED), label
            assert not np.any(st == L.STATUS_INVALID_INPUT), label
            bad = np.flatnonzero(er > TOL)
            assert bad.size == 0, (label, er.max(), bad[:5])
            assert ev.max() <= TOL, (label, ev.max())
            worst_r = max(worst_r, er.max())
            worst_v = max(worst_v, ev.max())
            fallbacks += int(np.sum(meth[st <= 1] == L.METHOD_FALLBACK))
            degenerate += int(np.sum(st == L.STATUS_DEGENERATE_PLANE))
            # prograde: angular momentum along +z
            h = np.cross(r1[ok], v1[ok])
            assert np.all(h[:, 2] >= -1e-9 * np.linalg.norm(h, axis=1)), label
            # non-existence must be genuine: tof < T_min(M)
            for j in np.flatnonzero(st == L.STATUS_NO_SOLUTION):
                assert revs[j] > 0, label
                tmin, t = _tmin_scan(mu, r1[j], r2[j], tof[j], revs[j])
                assert t < tmin * (1.0 + 1e-9), (label, j, t, tmin)
            no_solution += int(np.sum(st == L.STATUS_NO_SOLUTION))
    STATS.update(cases=total, worst_r=worst_r, worst_v=worst_v, fallbacks=fallbacks,
                 no_solution=no_solution, degenerate=degenerate, rechecked=rechecked)
    print(f"\nlambert random: {total} solves, {no_solution} tof<T_min, {fallbacks} fallback, "
          f"{degenerate} degenerate-plane, {rechecked} near-collision checked against the fallback, "
          f"max |dr|/|r2| {worst_r:.2e}, max |dv|/|v2| {worst_v:.2e}")
    assert total >= 10000


def test_retrograde_flag(cases):
    label, mu, r1, r2, tof, revs = cases[0]
    st, meth, ok, er, ev, v1, rech = _check_group(mu, r1[:1000], r2[:1000], tof[:1000], revs[:1000],
                                                  np.ones(1000, bool), prograde=False)
    assert np.all(st <= 1) and er.max() <= TOL and ev.max() <= TOL
    h = np.cross(r1[:1000][ok], v1[ok])
    assert np.all(h[:, 2] <= 1e-9 * np.linalg.norm(h, axis=1))


def test_fallback_alone_matches_izzo(cases):
    """The universal-variable fallback, run on its own, reproduces Izzo's x."""
    from deploy_planner.astro import _lambert_fallback as fb
    label, mu, r1, r2, tof, revs = cases[5]  # leo-geo multirev
    checked = 0
    for j in range(300):
        for left in (True, False):
            v1, v2, st, meth, x = L.lambert_branch_kernel(mu, r1[j], r2[j], tof[j], int(revs[j]), left, True)
            r1n, r2n, c, s, lam = _izzo.geometry(r1[j], r2[j], True)[:5]
            t = math.sqrt(2.0 * mu / s ** 3) * tof[j]
            xf, stf = fb.solve_x(r1n / s, r2n / s, lam, t, int(revs[j]), left)
            if st == L.STATUS_NO_SOLUTION:
                assert stf == fb.NO_SOLUTION
                continue
            assert stf == fb.OK and abs(xf - x) < 1e-9, (j, left, x, xf)
            checked += 1
    assert checked > 200


def test_exact_parallel_and_antiparallel():
    r1 = np.array([7000.0, 0.0, 0.0])
    for r2, revs in ((np.array([-9000.0, 0.0, 0.0]), 0), (np.array([-9000.0, 0.0, 0.0]), 1),
                     (np.array([9000.0, 0.0, 0.0]), 0), (np.array([9000.0, 0.0, 0.0]), 2),
                     (np.array([0.0, 0.0, 7000.0]) * -1.3, 0)):
        r1x = r1 if r2[2] == 0.0 else np.array([0.0, 0.0, 7000.0])
        tof = 4.0 * 3600.0 * (revs + 1)
        v1, v2, st = L.lambert_kernel(MU_E, r1x, r2, tof, revs, True, True)
        assert st == L.STATUS_DEGENERATE_PLANE
        rp, vp = kepler.propagate(MU_E, r1x, v1, tof)
        assert np.linalg.norm(rp - r2) <= TOL * np.linalg.norm(r2)
        assert np.linalg.norm(vp - v2) <= TOL * np.linalg.norm(v2)


def test_invalid_inputs():
    r1 = np.array([7000.0, 0.0, 0.0])
    r2 = np.array([0.0, 8000.0, 0.0])
    for args in ((MU_E, r1, r2, -10.0, 0), (0.0, r1, r2, 100.0, 0), (MU_E, r1, r1.copy(), 100.0, 1),
                 (MU_E, r1, np.array([np.nan, 0.0, 0.0]), 100.0, 0), (MU_E, np.zeros(3), r2, 100.0, 0),
                 (MU_E, r1, r2, 100.0, -1)):
        v1, v2, st = L.lambert_kernel(*args, True, True)
        assert st == L.STATUS_INVALID_INPUT and np.all(np.isnan(v1)) and np.all(np.isnan(v2))
    with pytest.raises(L.LambertError):
        L.solve(MU_E, r1, r2, -10.0)


def test_curtis_example_5_2():
    v1, v2 = L.solve(398600.0, [5000.0, 10000.0, 2100.0], [-14600.0, 2500.0, 7000.0], 3600.0)
    np.testing.assert_allclose(v1, [-5.9925, 1.9254, 3.2456], atol=1e-4)
    np.testing.assert_allclose(v2, [-3.3125, -4.1966, -0.38529], atol=1e-4)


def test_vallado_example_7_5():
    """Vallado (4th ed.) Example 7-5: r0 = [15945.34, 0, 0] km, r = [12214.83899, 10249.46731, 0] km,
    76 min, short way -> v0 = [2.058913, 2.915965, 0] km/s, v = [-3.451565, 0.910315, 0] km/s."""
    v1, v2 = L.solve(398600.4418, [15945.34, 0.0, 0.0], [12214.83899, 10249.46731, 0.0], 76.0 * 60.0)
    np.testing.assert_allclose(v1, [2.058913, 2.915965, 0.0], atol=2e-5)
    np.testing.assert_allclose(v2, [-3.451565, 0.910315, 0.0], atol=2e-5)


def _integrate(mu, r1, v1, tof):
    from scipy.integrate import solve_ivp

    def rhs(t, y):
        r = y[:3]
        return np.concatenate([y[3:], -mu * r / np.linalg.norm(r) ** 3])

    sol = solve_ivp(rhs, (0.0, tof), np.concatenate([r1, v1]), method="DOP853", rtol=1e-11, atol=1e-12 * np.linalg.norm(r1))
    return sol.y[:3, -1], sol.y[3:, -1]


@pytest.mark.parametrize("r1, r2, tof, revs", [
    ([5000.0, 10000.0, 2100.0], [-14600.0, 2500.0, 7000.0], 3600.0, 0),
    ([7000.0, 0.0, 0.0], [-30000.0, 30000.0, 100.0], 5.0 * 3600.0, 0),
    ([7000.0, 100.0, -200.0], [-8000.0, -100.0, 50.0], 3000.0, 0),
    ([7000.0, 0.0, 0.0], [100.0, 9000.0, 3000.0], 8.0 * 3600.0, 2),
    ([6800.0, 1000.0, 0.0], [-42000.0, 3000.0, 500.0], 26.0 * 3600.0, 1),
])
def test_against_scipy_integration(r1, r2, tof, revs):
    r1 = np.array(r1)
    r2 = np.array(r2)
    for m, branch, v1, v2 in L.solve_all(MU_E, r1, r2, tof, max_revs=revs):
        if m != revs:
            continue
        rp, vp = _integrate(MU_E, r1, v1, tof)
        assert np.linalg.norm(rp - r2) <= 1e-7 * np.linalg.norm(r2), (m, branch)
        assert np.linalg.norm(vp - v2) <= 1e-7 * np.linalg.norm(v2), (m, branch)


def test_multirev_branches_and_lower_energy():
    rng = np.random.default_rng(7)
    checked = 0
    for _ in range(200):
        r1 = _random_dirs(rng, 1)[0] * rng.uniform(6600.0, 8000.0)
        r2 = _random_dirs(rng, 1)[0] * rng.uniform(6600.0, 30000.0)
        m = int(rng.integers(1, 6))
        tof = _period(MU_E, max(np.linalg.norm(r1), np.linalg.norm(r2))) * m * rng.uniform(0.3, 3.0)
        sols = {(k, b): (v1, v2) for k, b, v1, v2 in L.solve_all(MU_E, r1, r2, tof, max_revs=m)}
        if (m, "left") not in sols:
            assert (m, "right") not in sols
            with pytest.raises(L.LambertError) as err:
                L.solve(MU_E, r1, r2, tof, revs=m)
            assert err.value.status == L.STATUS_NO_SOLUTION
            v1, v2, st = L.lambert_kernel(MU_E, r1, r2, tof, m, True, True)
            assert st == L.STATUS_NO_SOLUTION and np.all(np.isnan(v1))
            continue
        energies = {}
        for b in ("left", "right"):
            v1, v2 = sols[(m, b)]
            rp, vp = kepler.propagate(MU_E, r1, v1, tof)
            assert np.linalg.norm(rp - r2) <= TOL * np.linalg.norm(r2)
            energies[b] = 0.5 * v1 @ v1 - MU_E / np.linalg.norm(r1)
        low = min(energies, key=energies.get)
        v1, v2 = L.solve(MU_E, r1, r2, tof, revs=m)
        np.testing.assert_allclose(v1, sols[(m, low)][0], rtol=0, atol=1e-12 * np.linalg.norm(v1))
        hv1, hv2, st = L.lambert_kernel(MU_E, r1, r2, tof, m, False, True)
        high = "right" if low == "left" else "left"
        np.testing.assert_allclose(hv1, sols[(m, high)][0], rtol=0, atol=1e-12 * np.linalg.norm(v1))
        checked += 1
    assert checked > 50


PYKEP_CHILD = r"""
import os, sys, types, json
import numpy as np
sys.modules.setdefault("pykep.trajopt.gym", types.ModuleType("pykep.trajopt.gym"))
try:
    import pykep as pk
except Exception:
    print(json.dumps(None)); sys.stdout.flush(); os._exit(0)
d = np.load(sys.argv[1])
out = []
for mu, r1, r2, tof, m in zip(d["mu"], d["r1"], d["r2"], d["tof"], d["revs"]):
    lp = pk.lambert_problem(list(r1), list(r2), float(tof), float(mu), False, int(m))
    out.append({"nmax": int(lp.Nmax), "v0": [list(v) for v in lp.v0], "v1": [list(v) for v in lp.v1]})
print(json.dumps(out)); sys.stdout.flush()
os._exit(0)  # pykep's extension can abort during interpreter teardown
"""


def _pykep_solutions(mu, r1, r2, tof, revs, tmp_path):
    """pykep's lambert_problem for each case, run in a child process: pykep
    3.0.1's wheel misses data files (stubbed) and can abort at interpreter exit,
    which must not take the test session down."""
    path = tmp_path / "cases.npz"
    np.savez(path, mu=mu, r1=r1, r2=r2, tof=tof, revs=revs)
    res = subprocess.run([sys.executable, "-c", PYKEP_CHILD, str(path)], capture_output=True,
                         text=True, timeout=300)
    lines = [ln for ln in res.stdout.splitlines() if ln.startswith(("[", "null"))]
    return json.loads(lines[-1]) if lines else None


def test_against_pykep(cases, tmp_path):
    n_cmp = 0
    worst = 0.0
    for label, mu, r1, r2, tof, revs in (cases[0], cases[5]):
        k = 200
        sols = _pykep_solutions(np.full(k, mu), r1[:k], r2[:k], tof[:k], revs[:k], tmp_path)
        if sols is None:
            pytest.skip("pykep not importable (a benchmark-only dependency)")
        for j in range(k):
            m = int(revs[j])
            if sols[j]["nmax"] < m:
                continue
            for idx, left in ((0, True),) if m == 0 else ((2 * m - 1, True), (2 * m, False)):
                v1, v2, st, meth, x = L.lambert_branch_kernel(mu, r1[j], r2[j], tof[j], m, left, True)
                if st == L.STATUS_NO_SOLUTION:
                    continue  # pykep's Nmax test is coarser than ours near T_min
                e1 = np.linalg.norm(v1 - np.array(sols[j]["v0"][idx])) / np.linalg.norm(v1)
                e2 = np.linalg.norm(v2 - np.array(sols[j]["v1"][idx])) / np.linalg.norm(v2)
                worst = max(worst, e1, e2)
                assert max(e1, e2) < 1e-8, (label, j, m, left, e1, e2)
                n_cmp += 1
    print(f"\npykep comparison: {n_cmp} solutions, max relative velocity difference {worst:.2e}")
    assert n_cmp >= 300
