# Which plan of a run to schedule (/deploy/select): an index into its front, or a policy.
uint16 INTERFACE_VERSION = 1

string POLICY_MIN_PROPELLANT = "min_propellant"
string POLICY_MIN_DURATION = "min_duration"
string POLICY_KNEE = "knee"
int64 NO_INDEX = -1

string run_id
int64 plan_index -1          # NO_INDEX: by policy
string policy            # POLICY_*, or "" when plan_index is given
string request_id       # echoed in the Timeline or ErrorReport that answers it; "": none
