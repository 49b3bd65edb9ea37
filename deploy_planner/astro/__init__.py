"""Astrodynamics kernels (numba, km/s/rad inside; layouts in docs/conventions.md).

Public surface: constants, central bodies, Kepler propagation, element sets and
anomalies, secular J2, epochs, Sun and LTAN, cylindrical eclipses. Other
submodules (``lambert``, ``rocket``) are imported by name, e.g.
``from deploy_planner.astro import lambert``; they are not re-exported here.

The names below are loaded lazily (PEP 562), so importing one submodule, e.g.
``deploy_planner.astro.lambert``, does not import and register every kernel.
"""
import importlib

_EXPORTS = {
    "bodies": ("BODIES", "EARTH", "SUN", "CentralBody", "body_by_name"),
    "constants": ("AU", "DAY", "DEG", "G0", "G0_KM", "J2_EARTH", "JD_J2000", "MJD_OFFSET",
                  "MU_EARTH", "MU_SUN", "R_EARTH", "R_SUN", "TWO_PI"),
    "eclipse": ("eclipse_entry_exit", "eclipse_entry_exit_batch", "eclipse_entry_exit_mee",
                "eclipse_exit_entry", "in_shadow_cylindrical"),
    "elements": ("E_TOL", "I_TOL", "cart_to_kep", "cart_to_kep_batch", "cart_to_mee",
                 "cart_to_mee_batch", "circular_velocity", "eccentric_to_mean",
                 "eccentric_to_true", "kep_to_cart", "kep_to_cart_batch", "kep_to_mee",
                 "kep_to_mee_batch", "mean_motion", "mean_to_eccentric", "mean_to_true",
                 "mee_to_cart", "mee_to_cart_batch", "mee_to_kep", "mee_to_kep_batch",
                 "normalize_kep", "period", "semi_major_axis_from_period", "true_to_eccentric",
                 "true_to_mean", "wrap_2pi", "wrap_pi"),
    "epochs": ("gmst", "iso_to_jd", "jd_to_iso", "jd_to_mjd", "mjd_to_jd"),
    "j2": ("SSO_RAAN_RATE", "TROPICAL_YEAR_DAYS", "a_for_raan_rate", "drift_elements",
           "drift_elements_batch", "relative_raan_drift_wait", "relative_raan_drift_wait_batch",
           "secular_rates", "secular_rates_batch", "sso_inclination"),
    "kepler": ("propagate", "propagate_batch"),
    "sun": ("equation_of_time", "ltan_to_raan", "mean_sun_right_ascension", "raan_to_ltan",
            "sun_direction", "sun_position", "sun_right_ascension"),
}
_WHERE = {name: module for module, names in _EXPORTS.items() for name in names}
__all__ = sorted(_WHERE)


def __getattr__(name):
    module = _WHERE.get(name)
    if module is None:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    value = getattr(importlib.import_module(f".{module}", __name__), name)
    globals()[name] = value
    return value


def __dir__():
    return sorted(set(globals()) | set(__all__))
