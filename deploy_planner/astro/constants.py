"""Physical constants and unit conversions (DESIGN.md "Units and constants").

Kernels work in km, s, rad, kg; the interfaces use DU (the central body's
distance unit), degrees, days and UTC epochs.
"""
import math

MU_EARTH = 398600.4418  # km^3/s^2
R_EARTH = 6378.137  # km, equatorial radius; also Earth's DU
J2_EARTH = 1.08262668e-3
G0 = 9.80665  # m/s^2
G0_KM = G0 * 1e-3  # km/s^2

AU = 149597870.7  # km
MU_SUN = 1.32712440018e11  # km^3/s^2
R_SUN = 695700.0  # km

DAY = 86400.0  # s
JD_J2000 = 2451545.0
MJD_OFFSET = 2400000.5

DEG = math.pi / 180.0
TWO_PI = 2.0 * math.pi
