# The latest release of one satellite.
string satellite_id
float64 days                 # after the start epoch [d], > 0
