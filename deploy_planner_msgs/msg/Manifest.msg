# What the planner is asked to deploy (topic /deploy/manifest, latched).
# INTERFACE_VERSION: the version of the deploy_planner_msgs interface (docs/wire_formats.md,
# "Versions"); the same constant is in every top-level message.
uint16 INTERFACE_VERSION = 1

string BODY_EARTH = "earth"
string BODY_SUN = "sun"

string id
string body "earth"          # central body: BODY_*
string strategy "auto"       # transfer strategy (auto, or one of the route models)
Epoch start_epoch
Vehicle vehicle
Orbit start_orbit            # at start_epoch
Satellite[] satellites
Orbit[<=1] disposal_orbit    # empty: no disposal leg
