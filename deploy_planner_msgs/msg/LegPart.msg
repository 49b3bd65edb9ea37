# The duration of one part of a leg (coast, transfer_1, drift_wait, transfer_2, phasing, ...).
string name
float64 duration_d           # [d]
