# A batch of candidate vectors to evaluate (/deploy/eval/request).
uint16 INTERFACE_VERSION = 1

string request_id
ProblemRef problem
uint32 n_candidates
uint32 width                 # values per candidate
float64[] candidates         # n_candidates x width, row by row (encoding: docs/optimisers.md)
bool want_legs               # also return the legs of every candidate
