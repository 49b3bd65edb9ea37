"""Time and mass integration: fourth-order convergence, at least as accurate as the seed's scheme."""
import numpy as np
import pytest

from deploy_planner.transfers.shape_based import single_arc
from deploy_planner.transfers.shape_based._arc import arc_nodes, arc_setup
from deploy_planner.transfers.shape_based._quadrature import hermite_cumulative

from .cases import TABLE_3_2, earth_case, rv


def errors(mu, rv1, rv2, ns, n_ref=4001):
    ref = single_arc(mu, rv1, rv2, 3800.0, 1000.0, n_nodes=n_ref)
    out = []
    for n in ns:
        leg = single_arc(mu, rv1, rv2, 3800.0, 1000.0, n_nodes=n)
        out.append((abs(leg.extras["tof"][0] / ref.extras["tof"][0] - 1.0),
                    abs(leg.propellant[0] / ref.propellant[0] - 1.0)))
    return np.array(out)


@pytest.mark.parametrize("case", ["table_3_2", "leo_raise"])
def test_fourth_order_convergence(case):
    mu, k1, k2 = TABLE_3_2 if case == "table_3_2" else earth_case(case)
    e = errors(mu, rv(mu, k1), rv(mu, k2), [50, 100, 200])
    tof_rate = e[:-1, 0] / e[1:, 0]
    assert np.all(tof_rate > 12.0), tof_rate  # 2^4 = 16 for a fourth-order rule
    assert e[1, 1] < 1e-4 and e[2, 1] < e[1, 1]


def test_time_quadrature_beats_adams_moulton_on_the_grid():
    """The seed integrates eq. 2.22 with AB3-AM4; for dt/dx = f(x) the corrector is the
    3-step Adams-Moulton rule (started here with the same one-sided cubic)."""
    mu, k1, k2 = TABLE_3_2
    frame, psi, o1, o2, st = arc_setup(mu, rv(mu, k1), rv(mu, k2))
    ref = None
    errs = {}
    for n in (100, 4001):
        w = np.empty((7, n))
        arc_nodes(mu, psi, o1, o2, 0.0, w[0], w[1], w[2], w[3], w[4])
        h = 1.0 / (n - 1)
        f = w[0]
        am = h / 24 * (9 * f[0] + 19 * f[1] - 5 * f[2] + f[3])  # start
        am += sum(h / 24 * (9 * f[k + 1] + 19 * f[k] - 5 * f[k - 1] + f[k - 2]) for k in range(1, n - 1))
        herm = hermite_cumulative(h, w[0], w[1], w[5])
        if ref is None:
            errs = {"am4": am, "hermite": herm}
            ref = 0
        else:
            ref = herm
    e_am = abs(errs["am4"] / ref - 1)
    e_h = abs(errs["hermite"] / ref - 1)
    assert e_h < e_am, (e_h, e_am)


def test_kink_sub_quadrature_buffered_matches_the_plain_sum():
    """_sub_quadrature_buf (vectorised samples, four partial sums) is the same
    32-point rule as _sub_quadrature, to round-off."""
    from deploy_planner.transfers.shape_based._quadrature import _sub_quadrature, _sub_quadrature_buf

    rng = np.random.default_rng(7)
    n = 50
    h = 1.0 / (n - 1)
    buf = np.empty(n)
    for _ in range(20):
        a_in = rng.normal(size=n)
        a_out = rng.normal(size=n)
        inv_xd = 1.0 + rng.random(n)
        for k in range(n - 1):
            ref = _sub_quadrature(h, k, a_in, a_out, inv_xd)
            got = _sub_quadrature_buf(h, k, a_in, a_out, inv_xd, buf)
            assert abs(got - ref) <= 1e-14 * abs(ref)
