# The deployer (upper stage or orbital tug).
uint8 PROPULSION_IMPULSIVE = 0
uint8 PROPULSION_LOW_THRUST = 1

float64 dry_mass_kg          # without payloads and propellant
float64 propellant_kg        # loaded propellant
float64 isp_s                # specific impulse
float64 thrust_n             # per thruster (0 for an impulsive vehicle)
uint32 n_thrusters 1
uint8 propulsion             # PROPULSION_*
float64[<=1] payload_capacity_kg   # most payload it carries; empty: not stated
