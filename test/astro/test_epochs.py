"""UTC ISO-8601 <-> Julian date, MJD, GMST."""
import math

import numpy as np
import pytest

from deploy_planner.astro import epochs


@pytest.mark.parametrize("iso, jd", [
    ("2000-01-01T12:00:00Z", 2451545.0),          # J2000
    ("2026-01-01T00:00:00Z", 2461041.5),
    ("1858-11-17T00:00:00Z", 2400000.5),          # MJD zero
    ("1970-01-01T00:00:00Z", 2440587.5),
    ("1992-08-20T12:14:00Z", 2448855.009722222),  # Vallado Example 3-5
])
def test_known_julian_dates(iso, jd):
    assert epochs.iso_to_jd(iso) == pytest.approx(jd, abs=1e-9)


def test_parsing_variants():
    ref = epochs.iso_to_jd("2026-03-20T14:46:30Z")
    assert epochs.iso_to_jd("2026-03-20T14:46:30+00:00") == ref
    assert epochs.iso_to_jd("2026-03-20T16:46:30+02:00") == ref
    assert epochs.iso_to_jd("2026-03-20T14:46:30") == ref
    assert epochs.iso_to_jd("2026-03-20") == epochs.iso_to_jd("2026-03-20T00:00:00Z")
    assert epochs.iso_to_jd("2026-03-20T14:46:30.250Z") - ref == pytest.approx(0.25 / 86400, abs=1e-9)
    for bad in ("yesterday", "2026-13-01T00:00:00Z", "2026-12-31T23:59:60Z"):
        with pytest.raises(ValueError):
            epochs.iso_to_jd(bad)
    with pytest.raises(ValueError):
        epochs.jd_to_iso(float("nan"))


def test_iso_round_trip_at_millisecond_resolution():
    rng = np.random.default_rng(4)
    for jd in rng.uniform(2440000.0, 2480000.0, 2000):
        iso = epochs.jd_to_iso(jd)
        assert iso.endswith("Z") and len(iso) == 24
        back = epochs.iso_to_jd(iso)
        assert abs(back - jd) * 86400.0 <= 0.0005 + 1e-4
        assert epochs.jd_to_iso(back) == iso
    assert epochs.jd_to_iso(2451545.0) == "2000-01-01T12:00:00.000Z"
    # rounding carries into the next day
    assert epochs.jd_to_iso(epochs.iso_to_jd("2025-12-31T23:59:59.9999Z")) == "2026-01-01T00:00:00.000Z"
    assert epochs.jd_to_iso(epochs.iso_to_jd("1960-02-29T06:07:08.123Z")) == "1960-02-29T06:07:08.123Z"


def test_mjd():
    assert epochs.jd_to_mjd(2451545.0) == 51544.5
    assert epochs.mjd_to_jd(epochs.jd_to_mjd(2461041.5)) == 2461041.5


def test_gmst_vallado_example_3_5():
    jd = epochs.iso_to_jd("1992-08-20T12:14:00Z")
    assert math.degrees(epochs.gmst(jd)) == pytest.approx(152.578787810, abs=1e-6)


def test_gmst_rates_and_range():
    jd = 2461041.5
    # one solar day advances GMST by 360.9856 deg (mod 360: 0.9856 deg)
    d = (epochs.gmst(jd + 1.0) - epochs.gmst(jd)) % (2 * math.pi)
    assert math.degrees(d) == pytest.approx(0.98564736, abs=1e-6)
    # one sidereal day brings it back
    assert (epochs.gmst(jd + 0.99726958) - epochs.gmst(jd) + math.pi) % (2 * math.pi) - math.pi == pytest.approx(0.0, abs=1e-6)
    for x in np.linspace(2440000.0, 2480000.0, 101):
        assert 0.0 <= epochs.gmst(x) < 2 * math.pi
    # J2000.0: GMST = 280.46061837 deg
    assert math.degrees(epochs.gmst(2451545.0)) == pytest.approx(280.46061837, abs=1e-7)
