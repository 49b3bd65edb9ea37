"""Low-precision Sun ephemeris, equation of time, LTAN <-> RAAN."""
import math

import numpy as np
import pytest

from deploy_planner.astro import sun
from deploy_planner.astro.constants import AU
from deploy_planner.astro.epochs import iso_to_jd


def ecliptic_longitude(r):
    eps = math.radians(23.4393)
    return math.atan2(r[1] * math.cos(eps) + r[2] * math.sin(eps), r[0])


def declination(r):
    return math.degrees(math.asin(r[2] / np.linalg.norm(r)))


def test_vallado_example_5_1():
    r = sun.sun_position(iso_to_jd("2006-04-02T00:00:00Z"))
    ref = np.array([146186212.0, 28788976.0, 12481064.0])
    angle = math.acos(min(1.0, r @ ref / (np.linalg.norm(r) * np.linalg.norm(ref))))
    assert angle < 3e-6  # rad, ~0.6 arcsec
    assert np.linalg.norm(r) == pytest.approx(np.linalg.norm(ref), rel=2e-6)


@pytest.mark.parametrize("iso, lam_deg", [
    ("2026-03-20T14:46:00Z", 0.0),     # March equinox
    ("2026-06-21T08:24:00Z", 90.0),    # June solstice
    ("2026-09-23T00:05:00Z", 180.0),   # September equinox
    ("2026-12-21T20:50:00Z", 270.0),   # December solstice
])
def test_equinoxes_and_solstices(iso, lam_deg):
    r = sun.sun_position(iso_to_jd(iso))
    d = (math.degrees(ecliptic_longitude(r)) - lam_deg + 180.0) % 360.0 - 180.0
    assert abs(d) < 0.015


def test_distance_extremes_and_annual_motion():
    jd0 = iso_to_jd("2026-01-01T00:00:00Z")
    days = np.arange(0.0, 365.0, 0.25)
    dist = np.array([np.linalg.norm(sun.sun_position(jd0 + d)) for d in days]) / AU
    assert dist.min() == pytest.approx(0.98330, abs=1.5e-4)   # perihelion, early January
    assert dist.max() == pytest.approx(1.01665, abs=1.5e-4)   # aphelion, early July
    assert 0.0 <= days[dist.argmin()] <= 6.0
    assert 181.0 <= days[dist.argmax()] <= 189.0
    # one tropical year later the Sun is back within 0.01 deg
    u0 = sun.sun_direction(jd0)
    u1 = sun.sun_direction(jd0 + 365.2421897)
    assert math.degrees(math.acos(min(1.0, u0 @ u1))) < 0.01
    # mean motion along the ecliptic ~0.9856 deg/day; faster at perihelion than aphelion
    lam = np.unwrap([ecliptic_longitude(sun.sun_position(jd0 + d)) for d in (0.0, 1.0, 182.0, 183.0)])
    assert math.degrees(lam[1] - lam[0]) == pytest.approx(1.019, abs=0.002)
    assert math.degrees(lam[3] - lam[2]) == pytest.approx(0.953, abs=0.002)


def test_direction_is_unit_position():
    for jd in np.linspace(2451545.0, 2470000.0, 37):
        r = sun.sun_position(jd)
        np.testing.assert_allclose(sun.sun_direction(jd), r / np.linalg.norm(r), rtol=0, atol=1e-15)
        ra = sun.sun_right_ascension(jd)
        assert 0.0 <= ra < 2 * math.pi
        assert ra == pytest.approx(math.atan2(r[1], r[0]) % (2 * math.pi), abs=1e-13)
        assert abs(declination(r)) < 23.45


@pytest.mark.parametrize("iso, eot_min", [
    ("2026-02-11T12:00:00Z", -14.2),
    ("2026-05-14T12:00:00Z", 3.7),
    ("2026-07-26T12:00:00Z", -6.5),
    ("2026-11-03T12:00:00Z", 16.4),
])
def test_equation_of_time(iso, eot_min):
    assert sun.equation_of_time(iso_to_jd(iso)) == pytest.approx(eot_min, abs=0.3)


def test_ltan_raan_round_trip_and_sanity():
    rng = np.random.default_rng(9)
    for _ in range(300):
        jd = rng.uniform(2451545.0, 2470000.0)
        ltan = rng.uniform(0.0, 24.0)
        raan = sun.ltan_to_raan(ltan, jd)
        assert 0.0 <= raan < 2 * math.pi
        assert sun.raan_to_ltan(raan, jd) == pytest.approx(ltan, abs=1e-9)
        # noon LTAN: node towards the mean Sun, within the equation of time of the true Sun
        noon = sun.ltan_to_raan(12.0, jd)
        assert noon == pytest.approx(sun.mean_sun_right_ascension(jd), abs=1e-12)
        gap = (noon - sun.sun_right_ascension(jd) + math.pi) % (2 * math.pi) - math.pi
        assert abs(math.degrees(gap)) < 4.2
        assert math.degrees(gap) * 4.0 == pytest.approx(sun.equation_of_time(jd), abs=1e-8)
        # dawn-dusk: LTAN 18h puts the node 90 deg east of the mean Sun
        dd = (sun.ltan_to_raan(18.0, jd) - noon) % (2 * math.pi)
        assert dd == pytest.approx(math.pi / 2, abs=1e-12)


def test_ltan_is_local_mean_time_at_node():
    # at 06:00 UT the 10:30 LTAN node is at longitude (10.5 - 6) * 15 = 67.5 deg east
    from deploy_planner.astro.epochs import gmst
    jd = iso_to_jd("2026-06-01T06:00:00Z")
    raan = sun.ltan_to_raan(10.5, jd)
    assert (raan - gmst(jd)) % (2 * math.pi) == pytest.approx(math.radians(67.5), abs=1e-9)
