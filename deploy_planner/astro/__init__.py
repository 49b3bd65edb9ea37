"""Astrodynamics kernels (numba, km/s/rad inside; layouts in docs/conventions.md).

Public surface: constants, central bodies, Kepler propagation, element sets and
anomalies, secular J2, epochs, Sun and LTAN, cylindrical eclipses. Other
submodules (``lambert``, ``rocket``) are imported by name, e.g.
``from deploy_planner.astro import lambert``; they are not re-exported here.
"""
from .bodies import BODIES, EARTH, SUN, CentralBody, body_by_name
from .constants import (AU, DAY, DEG, G0, G0_KM, J2_EARTH, JD_J2000, MJD_OFFSET, MU_EARTH,
                        MU_SUN, R_EARTH, R_SUN, TWO_PI)
from .eclipse import (eclipse_entry_exit, eclipse_entry_exit_batch, eclipse_entry_exit_mee,
                      eclipse_exit_entry, in_shadow_cylindrical)
from .elements import (E_TOL, I_TOL, cart_to_kep, cart_to_kep_batch, cart_to_mee,
                       cart_to_mee_batch, circular_velocity, eccentric_to_mean, eccentric_to_true,
                       kep_to_cart, kep_to_cart_batch, kep_to_mee, kep_to_mee_batch,
                       mean_motion, mean_to_eccentric, mean_to_true, mee_to_cart,
                       mee_to_cart_batch, mee_to_kep, mee_to_kep_batch, normalize_kep, period,
                       semi_major_axis_from_period, true_to_eccentric, true_to_mean, wrap_2pi,
                       wrap_pi)
from .epochs import gmst, iso_to_jd, jd_to_iso, jd_to_mjd, mjd_to_jd
from .j2 import (SSO_RAAN_RATE, TROPICAL_YEAR_DAYS, a_for_raan_rate, drift_elements,
                 drift_elements_batch, relative_raan_drift_wait, relative_raan_drift_wait_batch,
                 secular_rates, secular_rates_batch, sso_inclination)
from .kepler import propagate, propagate_batch
from .sun import (equation_of_time, ltan_to_raan, mean_sun_right_ascension, raan_to_ltan,
                  sun_direction, sun_position, sun_right_ascension)
