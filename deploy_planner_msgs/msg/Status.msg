# Progress of a planning run (/deploy/status).
uint16 INTERFACE_VERSION = 1

string STATE_IDLE = "idle"
string STATE_QUEUED = "queued"
string STATE_RUNNING = "running"
string STATE_CANCELLING = "cancelling"
string STATE_FINISHED = "finished"
string STATE_ABORTED = "aborted"

string run_id
string node
string state             # STATE_*
uint64 generation
uint64 evaluations
uint64 front_size
float64[<=1] hypervolume     # of the front; empty: unknown
float64[<=1] eta_s           # [s] to the end of the run; empty: unknown
string request_id       # the Cancel it answers; "": none
