# A payload and its target orbit.
string id
float64 mass_kg
Orbit orbit                  # target orbit at the manifest's start epoch
# Anomaly offset [deg] of its slot when several satellites share an orbit. empty: any anomaly.
float64[<=1] slot_deg
