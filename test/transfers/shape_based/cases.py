"""Single-arc test cases shared by the shape-based tests (km, rad; kep layout of conventions.md)."""
import math

import numpy as np

from deploy_planner.astro.constants import MU_EARTH, R_EARTH
from deploy_planner.astro.elements import kep_to_cart

D = math.pi / 180.0
MU_MOON = 4902.8  # seed 002 "Physical Constants"
DU_MOON = 1738.0

# seed 002 Table 3.2 (lunar), Table 3.1 spacecraft: Isp 3800 s, dry mass 1000 kg
TABLE_3_2 = (
    MU_MOON,
    np.array([4.5 * DU_MOON, 0.2, 5 * D, 0.0, 20 * D, 10 * D]),
    np.array([7.0 * DU_MOON, 0.1, 15 * D, 10 * D, 5 * D, 350 * D]),
)

# single-revolution Earth cases: (name, kep1, kep2)
LEO_CASES = [
    ("leo_raise", np.array([1.10 * R_EARTH, 0.001, 28 * D, 10 * D, 0.0, 0.0]),
     np.array([1.15 * R_EARTH, 0.001, 28.5 * D, 10.2 * D, 0.0, 300 * D])),
    ("leo_eccentric", np.array([1.30 * R_EARTH, 0.3, 50 * D, 40 * D, 30 * D, 20 * D]),
     np.array([1.33 * R_EARTH, 0.28, 50.5 * D, 40.5 * D, 32 * D, 330 * D])),
    ("leo_polar", np.array([1.12 * R_EARTH, 0.01, 90 * D, 80 * D, 10 * D, 5 * D]),
     np.array([1.14 * R_EARTH, 0.012, 90.5 * D, 81 * D, 12 * D, 320 * D])),
    ("leo_retrograde", np.array([1.11 * R_EARTH, 0.002, 150 * D, 200 * D, 0.0, 40 * D]),
     np.array([1.13 * R_EARTH, 0.004, 149.5 * D, 200.5 * D, 5 * D, 10 * D])),
]


def rv(mu, kep):
    return kep_to_cart(mu, np.asarray(kep, dtype=float))


def earth_case(name):
    for n, k1, k2 in LEO_CASES:
        if n == name:
            return MU_EARTH, k1, k2
    raise KeyError(name)
