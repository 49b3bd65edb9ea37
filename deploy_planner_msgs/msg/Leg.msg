# One transfer of a plan.
string kind              # phasing, j2_drift, lambert, low_thrust_j2_drift, not_flown, ...
float64 propellant_kg
LegPart[] durations      # its parts in flight order
float64[] dv_km_s        # impulses [km/s]
LegVariable[] variables
