# Costs of an evaluated batch (/deploy/eval/result).
uint16 INTERFACE_VERSION = 1

string request_id       # that of the EvalRequest
ProblemRef problem
float64[] propellant_kg      # one per candidate
float64[] duration_d         # one per candidate
CandidateLegs[] legs         # empty, or one per candidate (want_legs)
string evaluator        # node that evaluated it
