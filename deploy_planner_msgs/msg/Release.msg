# The release of one satellite.
string satellite_id
Leg leg                      # the leg that brought the vehicle to its orbit
Epoch epoch                  # release epoch
Orbit arrival                # elements at release
float64 mass_after_kg        # vehicle mass after the release
