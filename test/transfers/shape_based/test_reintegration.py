"""Re-integration of the recovered control law (seed 002 section 3.1.1 check, with scipy)."""
import numpy as np
import pytest

from deploy_planner.transfers.shape_based import single_arc

from .cases import LEO_CASES, TABLE_3_2, earth_case, rv
from .reintegrate import reintegrate

CASES = ["table_3_2"] + [c[0] for c in LEO_CASES]


def load(name):
    if name == "table_3_2":
        return TABLE_3_2
    return earth_case(name)


@pytest.mark.parametrize("name", CASES)
def test_reintegrated_arc_matches_shape(name):
    mu, k1, k2 = load(name)
    rv1, rv2 = rv(mu, k1), rv(mu, k2)
    isp, m0 = 3800.0, 1000.0
    leg = single_arc(mu, rv1, rv2, isp, m0, n_nodes=100)
    assert leg.feasible[0]
    ref = reintegrate(mu, rv1, rv2, isp, m0)
    r_err = np.linalg.norm(ref["rv"][:3] - rv2[:3]) / np.linalg.norm(rv2[:3])
    v_err = np.linalg.norm(ref["rv"][3:] - rv2[3:]) / np.linalg.norm(rv2[3:])
    prop_ref = m0 - ref["m"]
    prop_err = abs(leg.propellant[0] - prop_ref) / prop_ref
    tof_err = abs(leg.extras["tof"][0] - ref["t"]) / ref["t"]
    print(f"{name}: |dr|/r={r_err:.1e} |dv|/v={v_err:.1e} prop={prop_err:.1e} tof={tof_err:.1e}")
    assert r_err < 1e-8 and v_err < 1e-8
    assert prop_err < 1e-4
    assert tof_err < 1e-4
