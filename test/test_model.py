import math

import numpy as np
import pytest

from deploy_planner.astro.bodies import EARTH
from deploy_planner.model import (Constraints, Manifest, ModelError, Orbit, Satellite, Vehicle,
                                  adapter_sized_dry_mass)


def manifest(**kw):
    args = dict(id="m1", vehicle=Vehicle(50.0, 20.0, 3500.0, 0.5, 1, "low_thrust"),
                start_orbit=Orbit(1.05, 0.02, 66.0), start_epoch="2026-01-01T00:00:00Z",
                satellites=[Satellite("s1", 5.0, Orbit(1.06, 0.01, 67.0, 10.0)),
                            Satellite("s2", 5.0, Orbit(1.07, 0.02, 66.0, 8.0))])
    args.update(kw)
    return Manifest(**args)


@pytest.mark.parametrize("kwargs, field", [
    (dict(a=-1.0), "a"), (dict(a=1.1, e=1.0), "e"), (dict(a=1.1, e=-0.1), "e"),
    (dict(a=1.1, i=181.0), "i"), (dict(a=float("nan")), "a"), (dict(a=1.1, raan=float("inf")), "raan"),
    (dict(a="x"), "a"), (dict(a=1.1, ltan_h=24.0), "ltan_h"),
])
def test_orbit_rejects_bad_fields_by_name(kwargs, field):
    with pytest.raises(ModelError) as exc:
        Orbit(**kwargs)
    assert exc.value.field == field


def test_orbit_kernel_units_round_trip():
    o = Orbit(1.3136, 0.1, 30.0, 370.0, -10.0, 45.0)
    assert o.raan == 10.0 and o.argp == 350.0
    kep = o.to_kep(EARTH)
    assert kep[0] == pytest.approx(1.3136 * 6378.137)
    assert kep[2] == pytest.approx(math.radians(30.0))
    back = Orbit.from_kep(kep, EARTH)
    assert (back.a, back.e, back.i, back.raan, back.argp, back.nu) == pytest.approx(
        (o.a, o.e, o.i, o.raan, o.argp, o.nu))


def test_sun_synchronous_orbit_by_ltan_gets_its_raan_at_the_epoch():
    from deploy_planner.astro.epochs import iso_to_jd
    from deploy_planner.astro.sun import raan_to_ltan
    o = Orbit(1.1, 0.0, 98.2, ltan_h=22.5)
    jd = iso_to_jd("2026-03-20T12:00:00Z")
    raan = o.raan_at(jd)
    assert raan_to_ltan(math.radians(raan), jd) == pytest.approx(22.5, abs=1e-9)
    # a day later the Sun has moved ~0.986 deg east, and so has the node
    assert (o.raan_at(jd + 1.0) - raan) % 360.0 == pytest.approx(0.9856, abs=0.01)


def test_manifest_checks_ids_surface_and_epoch():
    m = manifest()
    assert m.payload_mass == 10.0 and m.initial_mass == 80.0
    with pytest.raises(ModelError) as exc:
        manifest(satellites=[Satellite("s1", 1.0, Orbit(1.1)), Satellite("s1", 1.0, Orbit(1.2))])
    assert exc.value.field == "satellites[1].id"
    with pytest.raises(ModelError) as exc:
        manifest(satellites=[Satellite("s1", 1.0, Orbit(1.1, 0.2))])
    assert exc.value.field == "satellites[0].orbit.a" and "surface" in exc.value.reason
    with pytest.raises(ModelError) as exc:
        manifest(start_epoch="yesterday")
    assert exc.value.field == "start_epoch"
    with pytest.raises(ModelError) as exc:
        manifest(body="pluto")
    assert exc.value.field == "body"


def test_vehicle_checks():
    with pytest.raises(ModelError) as exc:
        Vehicle(50.0, 10.0, 300.0, propulsion="warp")
    assert exc.value.field == "propulsion"
    with pytest.raises(ModelError) as exc:
        Vehicle(50.0, 10.0, 3500.0, thrust=0.0, propulsion="low_thrust")
    assert exc.value.field == "thrust"
    assert Vehicle(50.0, 10.0, 3500.0, 0.171, 3, "low_thrust").total_thrust == pytest.approx(0.513)


def test_constraints_checks():
    c = Constraints(max_mission_days=730, max_release_days={5: 90})
    assert c.max_release_days == {"5": 90.0}
    with pytest.raises(ModelError) as exc:
        Constraints(max_release_days={"5": -1})
    assert exc.value.field == "max_release_days.5"


def test_adapter_sizing_eq_5_1():
    assert adapter_sized_dry_mass(0.0) == pytest.approx(50.252)
    assert adapter_sized_dry_mass(1000.0) == pytest.approx(0.0755 * 1000 + 50.252 + 1000)


def test_payload_capacity_is_checked():
    v = Vehicle(50.0, 20.0, 3500.0, 0.5, 1, "low_thrust", payload_capacity=8.0)
    with pytest.raises(ModelError) as exc:
        manifest(vehicle=v)
    assert exc.value.field == "vehicle.payload_capacity"
    assert manifest(vehicle=Vehicle(50.0, 20.0, 3500.0, 0.5, 1, "low_thrust",
                                    payload_capacity=10.0)).payload_mass == 10.0


def test_overflowing_numbers_are_model_errors():
    with pytest.raises(ModelError) as exc:
        Orbit(10 ** 400)
    assert exc.value.field == "a"


def test_tiny_negative_angles_wrap_into_the_circle():
    """-1e-300 % 360 is 360.0 in floating point: a fuzzed raan decoded as 360 and re-encoded as 0."""
    from deploy_planner.model import Orbit, wrap_deg
    assert wrap_deg(-1e-300) == 0.0 and wrap_deg(-1e-14) < 360.0 and wrap_deg(720.5) == 0.5
    assert Orbit(a=1.1, raan=-1e-300, argp=-5e-324).raan == 0.0
