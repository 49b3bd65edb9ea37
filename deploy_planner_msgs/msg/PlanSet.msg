# The Pareto front of one planning run (/deploy/plan, latched; interim fronts of a running run
# on /deploy/plan/interim with final false).
uint16 INTERFACE_VERSION = 1

string run_id
string manifest_id
string body "earth"          # central body (Manifest.BODY_*)
bool final true
Plan[] plans
