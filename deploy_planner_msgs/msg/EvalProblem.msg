# The inputs of the planner's running run, for an evaluator that starts mid-run
# (/deploy/eval/problem, latched).
uint16 INTERFACE_VERSION = 1

string run_id
Manifest manifest
Constraints[<=1] constraints   # empty: none were published
