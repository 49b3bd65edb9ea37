# The dated timeline of one plan of a run (/deploy/timeline, latched).
uint16 INTERFACE_VERSION = 1

string run_id
string manifest_id
uint32 plan_index            # index into the run's front
TimelineEvent[] events
string request_id       # the Select it answers; "": scheduled on a new plan
