# A batch of candidate vectors to evaluate (/deploy/eval/request).
uint16 INTERFACE_VERSION = 1

string request_id
ProblemRef problem
uint32 n_candidates
uint32 width                 # values per candidate
# n_candidates x width, row by row: one route per row (prefix state, order block, leg
# variables: docs/operations.md, Evaluation protocol); finite values only
float64[] candidates
bool want_legs               # also return the legs of every candidate
