# One point of the Pareto front: a release order, its releases and totals.
string[] order    # satellite ids in release order
Release[] releases
float64 propellant_kg
float64 duration_d
bool feasible
string[] violations   # violated constraints (empty when feasible)
Leg[<=1] disposal            # empty: none
string found_by          # optimiser that found it ("mopso", "beam", ...; "" unknown)
