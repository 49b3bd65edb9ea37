"""Profiles: single-arc dict, concatenated multi-revolution profile, the LEO-GEO figure tool."""
import importlib.util
import os

import numpy as np
import pytest

from deploy_planner.astro.constants import MU_EARTH, R_EARTH
from deploy_planner.astro.elements import kep_to_mee
from deploy_planner.transfers.shape_based import arc_profile, multi_rev, single_arc

from .cases import D, TABLE_3_2, rv

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))))


def test_arc_profile_is_consistent_with_the_leg():
    mu, k1, k2 = TABLE_3_2
    leg = single_arc(mu, rv(mu, k1), rv(mu, k2), 3800.0, 1000.0, n_nodes=80, backward=True, profile=True)
    p = leg.profile
    assert p["t"][0] == 0.0 and p["t"][-1] == pytest.approx(leg.extras["tof"][0], rel=1e-14)
    assert p["mass"][-1] == pytest.approx(1000.0) and p["mass"][0] == pytest.approx(leg.extras["mass_before"][0])
    assert np.allclose(np.hypot(p["thrust_in"], p["thrust_out"]), p["thrust"], rtol=1e-12, atol=1e-12)
    # the thrust acceleration vector has the magnitude of the thrust per unit mass
    assert np.allclose(np.linalg.norm(p["accel"], axis=1) * p["mass"] * 1e3, p["thrust"], rtol=1e-10, atol=1e-10)
    # the in-plane part is along the in-plane velocity: no radial-only thrust (eq. 2.13)
    z = p["frame"][2]
    a_in = p["accel"] - np.outer(p["accel"] @ z, z)
    v_in = p["velocity"] - np.outer(p["velocity"] @ z, z)
    cross = np.linalg.norm(np.cross(a_in, v_in), axis=1)
    assert np.all(cross <= 1e-9 * (np.linalg.norm(a_in, axis=1) * np.linalg.norm(v_in, axis=1) + 1e-30))
    assert np.all(np.diff(p["mass"]) <= 0.0)


def test_multi_rev_profile_concatenates_arcs():
    leo = kep_to_mee(np.array([1.3136 * R_EARTH, 0.1, 30 * D, 0.0, 0.0, 0.0]))
    geo = kep_to_mee(np.array([3.0 * R_EARTH, 0.0, 0.0, 0.0, 0.0, 0.0]))
    leg = multi_rev(MU_EARTH, leo, geo, 3500.0, 100.0, 5.0, 2459050.5, profile=True, profile_nodes=40)
    p = leg.profile
    n = leg.extras["n_rev"][0]
    assert p["x"].shape == (40 * n,) and set(np.unique(p["arc"])) == set(range(n))
    assert np.all(np.diff(p["t"]) >= 0.0)
    assert p["thrust"].max() <= 5.0 * (1 + 1e-3)
    assert p["mass"][0] == pytest.approx(100.0) and p["mass"][-1] == pytest.approx(leg.mass_after[0], rel=1e-6)


def test_plot_tool_writes_both_figures(tmp_path):
    spec = importlib.util.spec_from_file_location("plot_leo_geo", os.path.join(ROOT, "tools", "plot_leo_geo.py"))
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    mod.main(["--thrust", "10", "--out-dir", str(tmp_path)])
    for name in ("leo_geo_trajectory.png", "leo_geo_control.png"):
        assert (tmp_path / name).stat().st_size > 10_000
