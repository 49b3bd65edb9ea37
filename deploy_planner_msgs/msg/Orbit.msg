# Keplerian elements of an orbit at the epoch it is given for.
float64 a_du        # semi-major axis [DU of the central body: Earth radius, or AU for the Sun]
float64 e           # eccentricity [-], 0 <= e < 1
float64 i_deg       # inclination [deg], 0..180
float64 raan_deg    # right ascension of the ascending node [deg]
float64 argp_deg    # argument of periapsis [deg]
float64 nu_deg      # true anomaly [deg]
# Local time of the ascending node [h], 0 <= ltan_h < 24, of a sun-synchronous orbit: replaces
# raan_deg at the epoch of use. empty: not given (raan_deg holds).
float64[<=1] ltan_h
