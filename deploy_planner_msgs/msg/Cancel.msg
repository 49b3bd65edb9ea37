# Abort a run, running or queued (/deploy/cancel).
uint16 INTERFACE_VERSION = 1
string RUN_ALL = "*"

string run_id           # or RUN_ALL: the running run and every queued one
string request_id       # echoed in the Status or ErrorReport that answers it
